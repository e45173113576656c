# rubstudy scale-out (issue 14 item 4): the GNU parallel recipe (default suite; skipped
# when parallel is missing) and the Slurm recipe on a single-node Slurm started by the
# test (label `cluster`; registered with -DRUB_CLUSTER_TESTS=ON only: it installs
# slurm-wlm and munge and starts daemons as root).
add_test(NAME test_study_parallel
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_study_parallel.sh $<TARGET_FILE:rubstudy>
                 ${PROJECT_SOURCE_DIR}/data/examples ${PROJECT_SOURCE_DIR}/scripts)
set_tests_properties(test_study_parallel PROPERTIES LABELS "integration" TIMEOUT 300 SKIP_RETURN_CODE 77)

option(RUB_CLUSTER_TESTS "register the Slurm recipe test (label cluster; needs root)" OFF)
if(RUB_CLUSTER_TESTS)
  add_test(NAME test_study_slurm
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_study_slurm.sh $<TARGET_FILE:rubstudy>
                   ${PROJECT_SOURCE_DIR}/data/examples ${PROJECT_SOURCE_DIR}/scripts)
  set_tests_properties(test_study_slurm PROPERTIES LABELS "cluster" TIMEOUT 900 SKIP_RETURN_CODE 77)
endif()
