rub_add_library(cases
  SOURCES src/version.cpp
  PUBLIC_DEPS rub::harmonic
  PRIVATE_DEPS tomlplusplus::tomlplusplus)
target_compile_definitions(rub_cases PRIVATE RUB_VERSION="${PROJECT_VERSION}")
