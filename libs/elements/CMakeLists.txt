rub_add_library(elements
  SOURCES src/factory.cpp src/schedule.cpp src/table_file.cpp src/textbook.cpp src/damping.cpp
          src/gyroscopic.cpp src/loads.cpp src/centreline_snub.cpp src/casing_profile.cpp
          src/annular_snub.cpp
  PUBLIC_DEPS rub::model)
