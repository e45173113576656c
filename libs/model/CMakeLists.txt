rub_add_library(model
  SOURCES src/error.cpp src/input_file.cpp src/dof_map.cpp src/linear_model.cpp src/text_input.cpp
          src/matrix_market.cpp src/dof_csv.cpp src/dmig.cpp src/op4.cpp src/op4_binary.cpp
          src/model_files.cpp src/modal.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS Spectra::Spectra)
