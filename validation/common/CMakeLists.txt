# Shared support of the validation suites: closed forms and in-process app runs.
add_library(rub_validation_support STATIC suite.cpp)
target_include_directories(rub_validation_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rub_validation_support PUBLIC rub::cases)
target_compile_options(rub_validation_support PRIVATE -Wall -Wextra)
target_compile_definitions(rub_validation_support PRIVATE
  RUB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RUB_VALIDATION_OUT="${PROJECT_BINARY_DIR}/validation-out")

rub_add_test(test_closed_forms SOURCES test_closed_forms.cpp LABELS "unit;validation")
target_include_directories(test_closed_forms PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# rub_add_suite(NAME SOURCES ... [LABELS ...]): a validation suite (doctest) with
# the support library; label `validation` (add `long` for runs CI skips).
function(rub_add_suite name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LABELS" ${ARGN})
  rub_add_test(${name} SOURCES ${ARG_SOURCES} LIBS rub_validation_support
               LABELS validation ${ARG_LABELS})
  if(ARG_TIMEOUT)
    set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT})
  endif()
endfunction()
