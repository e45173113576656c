rub_add_test(test_closed_forms SOURCES test_closed_forms.cpp LABELS "unit;validation")
target_include_directories(test_closed_forms PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
