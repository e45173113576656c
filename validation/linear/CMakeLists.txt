# Suite 1 (issue 6): linear 3-mass chain, rubhb and rubtm against the receptance.
rub_add_suite(validation_linear SOURCES test_linear_chain.cpp TIMEOUT 120)
