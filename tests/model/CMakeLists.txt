rub_add_test(test_dof_map SOURCES test_dof_map.cpp LIBS rub::model)
