rub_add_test(test_marcher_linear SOURCES test_marcher_linear.cpp LIBS rub::timedomain)
rub_add_test(test_marcher_nonlinear SOURCES test_marcher_nonlinear.cpp LIBS rub::timedomain)
rub_add_test(test_marcher_sparse SOURCES test_marcher_sparse.cpp LIBS rub::timedomain)
rub_add_test(test_step_control SOURCES test_step_control.cpp LIBS rub::timedomain)
