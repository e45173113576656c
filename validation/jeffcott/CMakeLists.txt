# Suite 4: Jeffcott rotor with a snubber ring (closed form, rubhb, rubtm, speed sweeps).
# validation_jeffcott: three sweep rates (default run); validation_jeffcott_long: four
# slower rates (label long).
rub_add_suite(validation_jeffcott SOURCES test_jeffcott.cpp TIMEOUT 300)
rub_add_suite(validation_jeffcott_long SOURCES test_jeffcott.cpp LABELS long TIMEOUT 1800)
target_compile_definitions(validation_jeffcott_long PRIVATE RUB_LONG=1)
