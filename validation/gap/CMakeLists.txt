# Suite 3 (issue 6): gap oscillator, free period vs the exact piecewise-linear period and
# forced response rubhb vs rubtm.
rub_add_suite(validation_gap SOURCES test_gap.cpp TIMEOUT 180)
# Long variant: more amplitudes, a finer continuation, both stable branches in the bistable range.
rub_add_suite(validation_gap_long SOURCES test_gap.cpp LABELS long TIMEOUT 900)
target_compile_definitions(validation_gap_long PRIVATE RUB_VALIDATION_LONG=1)
