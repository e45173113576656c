# A project outside rub that uses the installed package: find_package(rub) and
# link rub::model. Built by tests/consumer/run_consumer.cmake against a fresh
# `cmake --install` prefix.
cmake_minimum_required(VERSION 3.22)
project(rub_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(rub REQUIRED)
message(STATUS "rub package: ${rub_DIR} (version ${rub_VERSION})")

add_executable(rub_consumer main.cpp)
target_link_libraries(rub_consumer PRIVATE rub::model)
