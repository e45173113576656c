# Harmonic-balance benchmark (bench_hb.cpp): points per second, corrector
# iterations per point, AFT / linear-part / stability time shares. Printed only.
add_executable(bench_hb ${CMAKE_CURRENT_LIST_DIR}/bench_hb.cpp)
target_compile_options(bench_hb PRIVATE -Wall -Wextra)
target_link_libraries(bench_hb PRIVATE rub::harmonic rub::elements rub::model)
add_test(NAME bench_hb COMMAND bench_hb)
set_tests_properties(bench_hb PROPERTIES LABELS performance TIMEOUT 900
                                         ENVIRONMENT OPENBLAS_NUM_THREADS=1)
