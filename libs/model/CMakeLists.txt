rub_add_library(model
  SOURCES src/error.cpp src/dof_map.cpp src/linear_model.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS Spectra::Spectra)
