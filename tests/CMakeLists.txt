# Unit tests (label `unit`): one doctest file per unit under test, grouped by library.
# Shared test helpers live in tests/support (header-only, besides doctest's main).
add_library(rub_doctest_main STATIC support/doctest_main.cpp)
target_link_libraries(rub_doctest_main PUBLIC doctest::doctest Eigen3::Eigen)
target_include_directories(rub_doctest_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)

file(GLOB _rub_test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${_rub_test_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
