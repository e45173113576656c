rub_add_library(harmonic
  SOURCES src/aft.cpp src/condensation.cpp src/jacobian.cpp src/system.cpp src/corrector.cpp
          src/ceres_corrector.cpp src/newton_corrector.cpp src/dogleg.cpp
          src/continuation.cpp src/stability.cpp src/hill.cpp src/solution.cpp src/options.cpp
  PUBLIC_DEPS rub::timedomain
  PRIVATE_DEPS PkgConfig::FFTW3 Ceres::ceres)
