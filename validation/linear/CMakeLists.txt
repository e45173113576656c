# Suite 1 (issue 6): linear 3-mass chain, rubhb and rubtm against the receptance.
rub_add_suite(validation_linear SOURCES test_linear_chain.cpp TIMEOUT 120)
# Long variant: rubtm at nine speeds, three of them on the natural frequencies.
rub_add_suite(validation_linear_long SOURCES test_linear_chain.cpp LABELS long TIMEOUT 600)
target_compile_definitions(validation_linear_long PRIVATE RUB_VALIDATION_LONG=1)
