rub_add_library(timedomain
  SOURCES src/marcher.cpp
  PUBLIC_DEPS rub::elements)
