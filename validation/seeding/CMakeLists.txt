# Suite 5: rubhb points seed rubtm (stable points stay periodic, unstable ones depart).
# validation_seeding: 40 periods per seed; validation_seeding_long: 80 (label long).
rub_add_suite(validation_seeding SOURCES test_seeding.cpp TIMEOUT 300)
rub_add_suite(validation_seeding_long SOURCES test_seeding.cpp LABELS long TIMEOUT 1800)
target_compile_definitions(validation_seeding_long PRIVATE RUB_LONG=1)
