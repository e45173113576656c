cmake_minimum_required(VERSION 3.22)
project(rub VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Blade/casing rub simulation: implicit time marching and harmonic balance")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RUB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RUB_BUILD_TESTS "Build the unit tests and validation suites" ON)
option(RUB_BUILD_BENCHMARKS "Build the benchmarks (validation/performance, label performance)" ON)
option(RUB_FUZZ "Build the fuzz/ harnesses with libFuzzer, ASan and UBSan (clang)" OFF)

include(GNUInstallDirs)
include(cmake/RubHelpers.cmake)

# --- Packages: all from Debian's -dev packages, nothing vendored. -------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Spectra REQUIRED)
find_package(Ceres REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(tomlplusplus REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)  # results.h5 (libs/cases/src/results_h5.cpp)

if(RUB_SANITIZE)
  # -O1 after the build type's -O3 (the last -O wins): the sanitizer build compiles in about half
  # the time and ASan's reports keep their line numbers. GCC 12's flow analysis under
  # -fsanitize=address reports -Wmaybe-uninitialized inside libstdc++'s std::variant moves (a
  # known false positive); the Release build keeps the warning.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -O1 -g -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()
if(RUB_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The libraries, in dependency order: apps -> cases -> harmonic -> timedomain -> structure -> elements -> model.
add_subdirectory(libs/model)
add_subdirectory(libs/elements)
add_subdirectory(libs/structure)
add_subdirectory(libs/timedomain)
add_subdirectory(libs/harmonic)
add_subdirectory(libs/cases)
add_subdirectory(apps/rubtm)
add_subdirectory(apps/rubhb)
add_subdirectory(apps/rubcms)
add_subdirectory(apps/rubstudy)

if(RUB_BUILD_TESTS)
  enable_testing()
  find_package(doctest REQUIRED)
  add_subdirectory(tests)
  add_subdirectory(validation)
endif()
if(RUB_BUILD_TESTS OR RUB_FUZZ)
  add_subdirectory(fuzz)
endif()

# --- Install and export: find_package(rub) gives rub::model, rub::elements, ... --
include(CMakePackageConfigHelpers)
install(EXPORT rubTargets NAMESPACE rub:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rub)
configure_package_config_file(cmake/rubConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/rubConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rub)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rubConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rubConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/rubConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rub)
