# libs/cases: the case loader, point files, spectra, the transient job, and the
# bad-input corpus run through the rubtm executable.
set(_examples "${PROJECT_SOURCE_DIR}/data/examples")
foreach(t test_case_loader test_point_file test_fft)
  rub_add_test(${t} SOURCES ${t}.cpp LIBS rub::cases)
  target_compile_definitions(${t} PRIVATE RUB_EXAMPLES_DIR="${_examples}")
endforeach()

# The bad-input corpus, run through the rubtm executable (exit 2, file:line, fragment).
rub_add_test(test_corpus SOURCES test_corpus.cpp LIBS rub::cases)
target_compile_definitions(test_corpus PRIVATE RUB_RUBTM="$<TARGET_FILE:rubtm>"
                                               RUB_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/corpus")
add_dependencies(test_corpus rubtm)
