# Tolerance proportionality of rubtm on the validation suites' transient cases (issue 13
# item 1; bench_validation_precision.py): per case the default error control at tolerance
# 1e-3 .. 1e-5 against a tight reference, errors of a named output's peak and history,
# steps and CPU time, the ratio per decade. Printed, never asserted.
add_test(NAME bench_validation_precision
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/bench_validation_precision.py
                 $<TARGET_FILE:rubtm> ${PROJECT_SOURCE_DIR})
set_tests_properties(bench_validation_precision PROPERTIES LABELS performance TIMEOUT 3600)
