# Element library tests: one file per element (label unit).
foreach(t textbook schedule damping gyroscopic loads centreline_snub annular_snub no_allocation factory)
  rub_add_test(test_${t} SOURCES test_${t}.cpp LIBS rub::elements)
endforeach()
