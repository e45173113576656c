# Suite 3 (issue 6): gap oscillator, free period vs the exact piecewise-linear period and
# forced response rubhb vs rubtm.
rub_add_suite(validation_gap SOURCES test_gap.cpp TIMEOUT 180)
