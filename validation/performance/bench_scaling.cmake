# Scaling benchmark (bench_scaling.cpp, issue 13 item 7): rubtm cost per step and rubhb
# cost per point against the DOF count (100 .. 10,000, a generated chain) and the number
# of harmonics; writes scaling.csv for plot_scaling.py. Prints figures; asserts no timing.
add_executable(bench_scaling ${CMAKE_CURRENT_LIST_DIR}/bench_scaling.cpp)
target_compile_options(bench_scaling PRIVATE -Wall -Wextra)
target_link_libraries(bench_scaling PRIVATE rub::harmonic rub::timedomain rub::elements rub::model)
add_test(NAME bench_scaling COMMAND bench_scaling ${CMAKE_CURRENT_BINARY_DIR}/scaling)
set_tests_properties(bench_scaling PROPERTIES LABELS performance TIMEOUT 3600
                                              ENVIRONMENT OPENBLAS_NUM_THREADS=1)
