add_executable(rubhb main.cpp)
target_link_libraries(rubhb PRIVATE rub::cases Boost::program_options)
target_compile_options(rubhb PRIVATE -Wall -Wextra)
install(TARGETS rubhb RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
