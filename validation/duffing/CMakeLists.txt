# Suite 2 (issue 6): Duffing oscillator, rubtm on both stable branches against rubhb.
rub_add_suite(validation_duffing SOURCES test_duffing.cpp TIMEOUT 180)
