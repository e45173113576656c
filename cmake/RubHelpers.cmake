# rub_add_library(NAME SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Creates target rub_<NAME> with alias rub::<NAME>, headers in include/, warnings on,
# and installs it into the exported package.
function(rub_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(rub_${name} ${ARG_SOURCES})
  add_library(rub::${name} ALIAS rub_${name})
  set_target_properties(rub_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME rub_${name}
                                               POSITION_INDEPENDENT_CODE ON)
  target_include_directories(rub_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(rub_${name} PUBLIC cxx_std_20)
  target_compile_options(rub_${name} PRIVATE -Wall -Wextra)
  target_link_libraries(rub_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  install(TARGETS rub_${name} EXPORT rubTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# rub_add_test(NAME SOURCES ... LIBS ... LABELS ...)
# One doctest executable registered as one CTest test. doctest's main comes from
# tests/support/doctest_main.cpp (target rub_doctest_main).
function(rub_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_link_libraries(${name} PRIVATE rub_doctest_main ${ARG_LIBS})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
  if(ARG_TIMEOUT)
    set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT})
  endif()
endfunction()
