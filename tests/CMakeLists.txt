# Unit tests (label `unit`): one doctest file per unit under test, grouped by library.
add_library(rub_doctest_main STATIC support/doctest_main.cpp)
target_link_libraries(rub_doctest_main PUBLIC doctest::doctest)
target_include_directories(rub_doctest_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)

foreach(dir model elements timedomain harmonic cases)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
