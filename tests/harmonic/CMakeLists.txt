# Harmonic-balance tests (label unit).
foreach(t aft linear jacobian duffing gap continuation no_allocation stability history)
  rub_add_test(test_hb_${t} SOURCES test_${t}.cpp LIBS rub::harmonic)
endforeach()
