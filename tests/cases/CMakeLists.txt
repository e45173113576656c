# libs/cases: the case loader, point files, spectra, the transient job, and the
# bad-input corpus run through the rubtm executable.
set(_examples "${PROJECT_SOURCE_DIR}/data/examples")
foreach(t test_case_loader test_point_file test_fft test_output_folder)
  rub_add_test(${t} SOURCES ${t}.cpp LIBS rub::cases)
  target_compile_definitions(${t} PRIVATE RUB_EXAMPLES_DIR="${_examples}")
endforeach()

# The bad-input corpus, run through the rubtm executable (exit 2, file:line, fragment).
rub_add_test(test_corpus SOURCES test_corpus.cpp LIBS rub::cases)
target_compile_definitions(test_corpus PRIVATE RUB_RUBTM="$<TARGET_FILE:rubtm>"
                                               RUB_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/corpus")
add_dependencies(test_corpus rubtm)

# The transient job (needs the marcher); includes the private history writer header.
rub_add_test(test_transient_job SOURCES test_transient_job.cpp LIBS rub::cases util TIMEOUT 300)
target_include_directories(test_transient_job PRIVATE ${PROJECT_SOURCE_DIR}/libs/cases/src)
target_compile_definitions(test_transient_job PRIVATE RUB_RUBTM="$<TARGET_FILE:rubtm>"
                                                      RUB_EXAMPLES_DIR="${_examples}")
add_dependencies(test_transient_job rubtm)

# The examples of every element declaration, through the case loader.
rub_add_test(test_element_examples SOURCES test_element_examples.cpp
             LIBS rub::cases tomlplusplus::tomlplusplus)

# The steady-state job on the paper-sized model (data/models).
rub_add_test(test_harmonic_job SOURCES test_harmonic_job.cpp LIBS rub::cases TIMEOUT 300)
target_compile_definitions(test_harmonic_job PRIVATE RUB_MODELS_DIR="${PROJECT_SOURCE_DIR}/data/models")

rub_add_test(test_cli SOURCES test_cli.cpp LIBS rub::cases)
target_compile_definitions(test_cli PRIVATE RUB_RUBTM="$<TARGET_FILE:rubtm>" RUB_RUBHB="$<TARGET_FILE:rubhb>"
                                            RUB_EXAMPLES_DIR="${_examples}")
add_dependencies(test_cli rubtm rubhb)

# Faults: a NaN element, SIGINT/SIGTERM/SIGKILL at random moments and restarts, a
# second run into a busy folder (spawns rubtm and rubhb).
rub_add_test(test_faults SOURCES test_faults.cpp LIBS rub::cases TIMEOUT 600)
target_compile_definitions(test_faults PRIVATE RUB_RUBTM="$<TARGET_FILE:rubtm>" RUB_RUBHB="$<TARGET_FILE:rubhb>"
                                               RUB_EXAMPLES_DIR="${_examples}")
add_dependencies(test_faults rubtm rubhb)
# The issue's count: SIGINT and SIGTERM at 20 moments each, SIGKILL at 10 (about 30 s).
add_test(NAME test_faults_long COMMAND test_faults)
set_tests_properties(test_faults_long PROPERTIES LABELS "unit;long" ENVIRONMENT RUB_FAULT_MOMENTS=20
                                                 TIMEOUT 900)

# Resource bounds: huge or lying inputs end in exit 2 under a 1 GiB address-space limit.
rub_add_test(test_resource_bounds SOURCES test_resource_bounds.cpp LIBS rub::cases)
target_compile_definitions(test_resource_bounds PRIVATE RUB_RUBTM="$<TARGET_FILE:rubtm>"
                                                        RUB_RUBHB="$<TARGET_FILE:rubhb>")
if(RUB_SANITIZE)
  target_compile_definitions(test_resource_bounds PRIVATE RUB_SANITIZED=1)
endif()
add_dependencies(test_resource_bounds rubtm rubhb)

# Studies (issue 14): study files, metrics, runs, resume, shards, threshold search.
rub_add_test(test_study SOURCES test_study.cpp LIBS rub::cases TIMEOUT 300)
target_compile_definitions(test_study PRIVATE RUB_EXAMPLES_DIR="${_examples}")

# contacts.csv (the contacts-per-revolution writer of the transient job).
rub_add_test(test_contacts_writer SOURCES test_contacts_writer.cpp LIBS rub::cases)
# wear.csv and the liner summary through the transient job (includes the private
# wear writer header).
rub_add_test(test_wear_writer SOURCES test_wear_writer.cpp LIBS rub::cases)
target_include_directories(test_wear_writer PRIVATE ${PROJECT_SOURCE_DIR}/libs/cases/src)
target_compile_definitions(test_wear_writer PRIVATE RUB_EXAMPLES_DIR="${_examples}")

# results.h5 read back with h5py against the CSV tables (skipped without python3-h5py).
add_test(NAME test_results_h5
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_results_h5.py $<TARGET_FILE:rubstudy>
                 ${PROJECT_SOURCE_DIR}/data/examples $<TARGET_FILE:rubtm> $<TARGET_FILE:rubhb>)
set_tests_properties(test_results_h5 PROPERTIES LABELS "unit" TIMEOUT 300 SKIP_RETURN_CODE 77)

# rubhb on periodic problems only, the frozen liner (spawns rubtm and rubhb).
rub_add_test(test_hb_periodic SOURCES test_hb_periodic.cpp LIBS rub::cases)
target_compile_definitions(test_hb_periodic PRIVATE RUB_RUBTM="$<TARGET_FILE:rubtm>" RUB_RUBHB="$<TARGET_FILE:rubhb>")
add_dependencies(test_hb_periodic rubtm rubhb)

# The blade law's committed history: rubtm's blade_history.csv read back by
# blade_law.history_file (rubhb starts the Fig 3 law's plasticity there).
rub_add_test(test_blade_history SOURCES test_blade_history.cpp LIBS rub::cases TIMEOUT 300)
