rub_add_library(structure
  SOURCES src/linear_structure.cpp
  PUBLIC_DEPS rub::elements)
