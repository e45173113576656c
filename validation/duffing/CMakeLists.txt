# Suite 2 (issue 6): Duffing oscillator, rubtm on both stable branches against rubhb.
rub_add_suite(validation_duffing SOURCES test_duffing.cpp TIMEOUT 180)
# Long variant: five speeds on both branches, three seeds on the middle branch.
rub_add_suite(validation_duffing_long SOURCES test_duffing.cpp LABELS long TIMEOUT 900)
target_compile_definitions(validation_duffing_long PRIVATE RUB_VALIDATION_LONG=1)
