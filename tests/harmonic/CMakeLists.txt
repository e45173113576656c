# Harmonic-balance tests (label unit).
set(_rub_hb_tests aft linear jacobian structured duffing gap continuation stability hill_arnoldi history
    receptance)
if(NOT RUB_SANITIZE)  # the allocation counter interposes malloc, which ASan owns
  list(APPEND _rub_hb_tests no_allocation)
endif()
foreach(t ${_rub_hb_tests})
  rub_add_test(test_hb_${t} SOURCES test_${t}.cpp LIBS rub::harmonic)
endforeach()
