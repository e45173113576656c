# fuzz/: a harness per parser (see harness.hpp) and a small corpus per harness
# in corpus/<harness>/.
#
# -DRUB_FUZZ=ON (clang): the harnesses link libFuzzer, everything is built with
#   ASan and UBSan and coverage instrumentation; run one with scripts/fuzz.sh.
# Otherwise: each harness is linked with replay_main.cpp and its corpus is
#   replayed as a CTest test `fuzz_<name>` (label `fuzz`, part of the default suite).
set(_rub_fuzz_harnesses
  "case_toml=rub::cases"
  "mtx=rub::model"
  "dmig=rub::model"
  "op4_ascii=rub::model"
  "op4_binary=rub::model"
  "csv=rub::elements"
  "point_file=rub::cases"
  "checkpoint=rub::cases"
  "calculix=rub::model"
  "calculix_deck=rub::model"
  "wear=rub::elements")

if(RUB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RUB_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
else()
  add_library(rub_fuzz_replay STATIC replay_main.cpp)
  target_compile_options(rub_fuzz_replay PRIVATE -Wall -Wextra)
  target_compile_features(rub_fuzz_replay PUBLIC cxx_std_20)
endif()

foreach(entry ${_rub_fuzz_harnesses})
  string(REPLACE "=" ";" entry "${entry}")
  list(GET entry 0 name)
  list(GET entry 1 lib)
  set(target fuzz_${name})
  add_executable(${target} fuzz_${name}.cpp)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/libs/model/src ${PROJECT_SOURCE_DIR}/libs/elements/src
    ${PROJECT_SOURCE_DIR}/libs/cases/src
    ${PROJECT_SOURCE_DIR}/tests/support)  # gap_oscillator_case.hpp (fuzz_checkpoint)
  target_link_libraries(${target} PRIVATE ${lib})
  if(RUB_FUZZ)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    target_link_libraries(${target} PRIVATE rub_fuzz_replay)
    add_test(NAME ${target} COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(${target} PROPERTIES LABELS fuzz TIMEOUT 120)
  endif()
endforeach()
