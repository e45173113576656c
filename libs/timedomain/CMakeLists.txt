rub_add_library(timedomain
  SOURCES src/marcher.cpp src/marcher_checkpoint.cpp src/scheme.cpp src/linear_part.cpp src/condensed_newton.cpp
          src/step_controller.cpp src/contact_tracker.cpp
  PUBLIC_DEPS rub::structure)
