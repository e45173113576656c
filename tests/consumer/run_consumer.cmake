# Installs the rub build tree into a scratch prefix, then configures, builds
# and runs the consumer project against it (CMAKE_PREFIX_PATH = the prefix).
# Variables: RUB_BUILD_DIR, CONSUMER_SOURCE, WORK_DIR, CXX_COMPILER, GENERATOR,
# EXTRA_FLAGS (sanitizer flags of the rub build, if any).
foreach(var RUB_BUILD_DIR CONSUMER_SOURCE WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_consumer.cmake: ${var} is not set")
  endif()
endforeach()

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer test: ${step} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
run("cmake --install" "${CMAKE_COMMAND}" --install "${RUB_BUILD_DIR}" --prefix "${prefix}")
if(NOT EXISTS "${prefix}/include/rub/model/modal.hpp")
  message(FATAL_ERROR "consumer test: the install did not put rub/model/modal.hpp under ${prefix}/include")
endif()

set(configure "${CMAKE_COMMAND}" -S "${CONSUMER_SOURCE}" -B "${WORK_DIR}/build"
    "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
if(GENERATOR)
  list(APPEND configure -G "${GENERATOR}")
endif()
if(CXX_COMPILER)
  list(APPEND configure "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif()
if(EXTRA_FLAGS)
  list(APPEND configure "-DCMAKE_CXX_FLAGS=${EXTRA_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${EXTRA_FLAGS}")
endif()
run("configuring the consumer" ${configure})
string(FIND "${last_output}" "rub package: ${prefix}/" found)
if(found EQUAL -1)
  message(FATAL_ERROR "consumer test: find_package(rub) did not find the installed package under ${prefix}:\n${last_output}")
endif()
run("building the consumer" "${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run("running the consumer" "${WORK_DIR}/build/rub_consumer")
message(STATUS "${last_output}")
string(FIND "${last_output}" "rub consumer: ok" found)
if(found EQUAL -1)
  message(FATAL_ERROR "consumer test: the consumer did not report ok:\n${last_output}")
endif()
