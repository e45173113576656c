# Element library tests: one file per element (label unit).
set(_rub_element_tests textbook schedule damping gyroscopic loads centreline_snub annular_snub factory)
if(NOT RUB_SANITIZE)  # the allocation counter interposes malloc, which ASan owns
  list(APPEND _rub_element_tests no_allocation)
endif()
foreach(t ${_rub_element_tests})
  rub_add_test(test_${t} SOURCES test_${t}.cpp LIBS rub::elements)
endforeach()
