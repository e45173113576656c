rub_add_test(test_marcher_linear SOURCES test_marcher_linear.cpp LIBS rub::timedomain)
rub_add_test(test_marcher_nonlinear SOURCES test_marcher_nonlinear.cpp LIBS rub::timedomain)
rub_add_test(test_marcher_sparse SOURCES test_marcher_sparse.cpp LIBS rub::timedomain)
rub_add_test(test_step_control SOURCES test_step_control.cpp LIBS rub::timedomain)
rub_add_test(test_marcher_contacts SOURCES test_marcher_contacts.cpp LIBS rub::timedomain)
rub_add_test(test_spin_up SOURCES test_spin_up.cpp LIBS rub::timedomain)
rub_add_test(test_damping_at_speed SOURCES test_damping_at_speed.cpp LIBS rub::timedomain)
rub_add_test(test_tolerance_proportionality SOURCES test_tolerance_proportionality.cpp
             LIBS rub::cases TIMEOUT 600)  # ASan: ~200 s (the liner suites case)
target_compile_definitions(test_tolerance_proportionality PRIVATE
  RUB_PAPER_ROTOR_DIR="${PROJECT_SOURCE_DIR}/data/models/paper_rotor"
  RUB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/data/examples"
  RUB_VALIDATION_DIR="${PROJECT_SOURCE_DIR}/validation")
rub_add_test(test_discontinuities SOURCES test_discontinuities.cpp LIBS rub::timedomain)
rub_add_test(test_linear_propagator SOURCES test_linear_propagator.cpp LIBS rub::timedomain)
