# CHOLMOD (SuiteSparse, Debian's libsuitesparse-dev): no CMake config in 5.12, so
# found by hand; linked by full path, which the exported targets carry as is.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)

rub_add_library(model
  SOURCES src/error.cpp src/input_file.cpp src/dof_map.cpp src/linear_model.cpp src/text_input.cpp
          src/matrix_market.cpp src/dof_csv.cpp src/dmig.cpp src/op4.cpp src/op4_binary.cpp
          src/model_files.cpp src/modal.cpp
          src/sparse_cholesky.cpp src/sparse_eigen.cpp src/craig_bampton.cpp src/calculix.cpp
          src/model_writers.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS Spectra::Spectra ${CHOLMOD_LIBRARY})
target_include_directories(rub_model PRIVATE ${CHOLMOD_INCLUDE_DIR})
