# Work-precision of the marcher on the issue-13 rub case (bench_work_precision.cpp):
# error of the peak and of the history against CPU time, tolerance 1e-3 ... 1e-9.
add_executable(bench_work_precision ${CMAKE_CURRENT_LIST_DIR}/bench_work_precision.cpp)
target_compile_options(bench_work_precision PRIVATE -Wall -Wextra)
target_link_libraries(bench_work_precision PRIVATE rub::cases)
target_include_directories(bench_work_precision PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(bench_work_precision PRIVATE
  RUB_PAPER_ROTOR_DIR="${PROJECT_SOURCE_DIR}/data/models/paper_rotor")
add_test(NAME bench_work_precision COMMAND bench_work_precision)
set_tests_properties(bench_work_precision PROPERTIES LABELS performance TIMEOUT 1800)
