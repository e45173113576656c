# The paper's 5 s twelve-blade sweep, with and without the liner (bench_paper_sweep.sh;
# issue 12): CPU time and load printed against the paper's 6 minutes, never asserted.
add_test(NAME bench_paper_sweep
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/bench_paper_sweep.sh $<TARGET_FILE:rubtm>
                 ${PROJECT_SOURCE_DIR}/data/paper)
set_tests_properties(bench_paper_sweep PROPERTIES LABELS performance TIMEOUT 3600)
