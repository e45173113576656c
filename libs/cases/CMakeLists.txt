# rub::cases: case files -> model + elements + schedule; jobs and result writers;
# the command-line logic shared by rubtm and rubhb (rub/cases/cli.hpp).
file(GLOB _rub_cases_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
rub_add_library(cases
  SOURCES ${_rub_cases_sources}
  PUBLIC_DEPS rub::harmonic
  PRIVATE_DEPS tomlplusplus::tomlplusplus PkgConfig::FFTW3 PkgConfig::HDF5 Boost::program_options)
target_compile_definitions(rub_cases PRIVATE RUB_VERSION="${PROJECT_VERSION}")
