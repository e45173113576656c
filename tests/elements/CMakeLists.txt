# Element library tests: one file per element (label unit).
rub_add_test(test_textbook SOURCES test_textbook.cpp LIBS rub::elements)
rub_add_test(test_schedule SOURCES test_schedule.cpp LIBS rub::elements)
