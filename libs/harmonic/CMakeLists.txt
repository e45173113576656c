rub_add_library(harmonic
  SOURCES src/version.cpp
  PUBLIC_DEPS rub::timedomain
  PRIVATE_DEPS PkgConfig::FFTW3 Ceres::ceres)
