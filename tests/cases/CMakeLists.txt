# libs/cases: the case loader, point files, spectra, the transient job, and the
# bad-input corpus run through the rubtm executable.
set(_examples "${PROJECT_SOURCE_DIR}/data/examples")
foreach(t test_case_loader test_point_file test_fft)
  rub_add_test(${t} SOURCES ${t}.cpp LIBS rub::cases)
  target_compile_definitions(${t} PRIVATE RUB_EXAMPLES_DIR="${_examples}")
endforeach()
