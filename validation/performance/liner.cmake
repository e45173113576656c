# Liner benchmark: cost per liner-track step against the cell count (printed, never asserted).
add_executable(bench_liner ${CMAKE_CURRENT_LIST_DIR}/bench_liner.cpp)
target_link_libraries(bench_liner PRIVATE rub::elements)
target_compile_options(bench_liner PRIVATE -Wall -Wextra)
add_test(NAME bench_liner COMMAND bench_liner)
set_tests_properties(bench_liner PROPERTIES LABELS performance)
