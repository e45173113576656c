# Cross-validation suites (label `validation`) and benchmarks (validation/performance).
foreach(dir performance)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
