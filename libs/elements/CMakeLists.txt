# rub::elements: the Element contract, every element type (one header and one
# source each, named for the type), the registry and its declarations, speed schedules.
file(GLOB _rub_elements_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
rub_add_library(elements
  SOURCES ${_rub_elements_sources}
  PUBLIC_DEPS rub::model)
