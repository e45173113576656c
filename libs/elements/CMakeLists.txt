rub_add_library(elements
  SOURCES src/factory.cpp src/schedule.cpp src/table_file.cpp src/textbook.cpp
  PUBLIC_DEPS rub::model)
