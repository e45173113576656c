# Element library tests: one file per element (label unit).
rub_add_test(test_textbook SOURCES test_textbook.cpp LIBS rub::elements)
