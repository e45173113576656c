# rubstudy: overhead per case against rubtm alone, parallel efficiency with GNU parallel
# on 2 slots (bench_study.sh; issue 14).
add_test(NAME bench_study
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/bench_study.sh $<TARGET_FILE:rubtm> $<TARGET_FILE:rubstudy>
                 ${PROJECT_SOURCE_DIR}/data/examples ${PROJECT_SOURCE_DIR}/scripts)
set_tests_properties(bench_study PROPERTIES LABELS performance TIMEOUT 900)
