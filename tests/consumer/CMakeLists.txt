# Install consumer test (label unit): `cmake --install` this build into a scratch
# prefix, then build and run the tiny project in project/ that does
# find_package(rub) and links rub::model. Needs the whole tree built first, as
# `cmake --install` does.
set(_extra_flags "")
if(RUB_SANITIZE)
  set(_extra_flags "-fsanitize=address,undefined -fno-omit-frame-pointer")
endif()
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND}
                 "-DRUB_BUILD_DIR=${PROJECT_BINARY_DIR}"
                 "-DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/project"
                 "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work"
                 "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
                 "-DGENERATOR=${CMAKE_GENERATOR}"
                 "-DEXTRA_FLAGS=${_extra_flags}"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake")
set_tests_properties(install_consumer PROPERTIES LABELS unit TIMEOUT 600)
