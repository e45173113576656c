# KLU (SuiteSparse, Debian's libsuitesparse-dev): found by hand as CHOLMOD is (libs/model).
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(KLU_LIBRARY klu REQUIRED)

rub_add_library(harmonic
  SOURCES src/aft.cpp src/condensation.cpp src/modal_receptance.cpp src/klu_lu.cpp src/jacobian.cpp
          src/system.cpp src/corrector.cpp src/ceres_corrector.cpp src/newton_corrector.cpp
          src/dogleg.cpp src/continuation.cpp src/stability.cpp src/hill.cpp src/solution.cpp
          src/options.cpp
  PUBLIC_DEPS rub::timedomain
  PRIVATE_DEPS PkgConfig::FFTW3 Ceres::ceres ${KLU_LIBRARY})
target_include_directories(rub_harmonic PRIVATE ${KLU_INCLUDE_DIR})
