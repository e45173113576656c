# Tests of the shared linear structure (label unit).
rub_add_test(test_linear_structure SOURCES test_linear_structure.cpp LIBS rub::structure)
