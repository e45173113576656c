add_executable(rubtm main.cpp)
target_link_libraries(rubtm PRIVATE rub::cases Boost::program_options)
target_compile_options(rubtm PRIVATE -Wall -Wextra)
install(TARGETS rubtm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
