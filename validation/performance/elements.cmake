# Element library benchmark: cost of one annular_snub evaluate() (printed, never asserted).
add_executable(bench_elements ${CMAKE_CURRENT_LIST_DIR}/bench_elements.cpp)
target_link_libraries(bench_elements PRIVATE rub::elements)
target_compile_options(bench_elements PRIVATE -Wall -Wextra)
add_test(NAME bench_elements COMMAND bench_elements)
set_tests_properties(bench_elements PROPERTIES LABELS performance)
