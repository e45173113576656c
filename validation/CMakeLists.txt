# Cross-validation suites (label `validation`; long ones also `long`) and
# benchmarks (validation/performance, label `performance`).
file(GLOB _rub_validation_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${_rub_validation_dirs})
  if(NOT RUB_BUILD_BENCHMARKS AND dir MATCHES "/performance$")
    continue()  # the sanitizer stage of scripts/run-tests.sh leaves them out
  endif()
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
