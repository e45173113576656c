# Shared support of the validation suites: closed forms and in-process app runs.
add_library(rub_validation_support STATIC suite.cpp)
target_include_directories(rub_validation_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rub_validation_support PUBLIC rub::cases)
target_compile_options(rub_validation_support PRIVATE -Wall -Wextra)
target_compile_definitions(rub_validation_support PRIVATE
  RUB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

rub_add_test(test_closed_forms SOURCES test_closed_forms.cpp LABELS "unit;validation")
target_include_directories(test_closed_forms PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# rub_add_suite(NAME SOURCES ... [LABELS ...]): a validation suite (doctest) with
# the support library; label `validation` (add `long` for the finer variants,
# `heavy` for the default suites of minutes under the sanitizers, which the ASan
# stage of scripts/run-tests.sh leaves out).
# Each suite target writes only below its own folder, validation-out/NAME
# (output_root()), so variants of one suite never share files under ctest -j.
set(RUB_SUITE_OUTPUT_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/suite_output.cpp CACHE INTERNAL "")
function(rub_add_suite name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LABELS" ${ARGN})
  rub_add_test(${name} SOURCES ${ARG_SOURCES} ${RUB_SUITE_OUTPUT_SOURCE}
               LIBS rub_validation_support LABELS validation ${ARG_LABELS})
  target_compile_definitions(${name} PRIVATE
    RUB_SUITE_OUT="${PROJECT_BINARY_DIR}/validation-out/${name}")
  if(ARG_TIMEOUT)
    set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT})
  endif()
endfunction()
