add_executable(rubstudy main.cpp)
target_link_libraries(rubstudy PRIVATE rub::cases Boost::program_options)
target_compile_options(rubstudy PRIVATE -Wall -Wextra)
install(TARGETS rubstudy RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
