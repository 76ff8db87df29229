cmake_minimum_required(VERSION 3.25)
project(picket VERSION 0.1.0 LANGUAGES C CXX)

# options: tests, warnings as errors, sanitizers
option(PICKET_BUILD_TESTS "build the Catch2 unit and integration tests" ON)
# -Werror is for the project's own CI and scripts (scripts/setup, .ci/run pass -DPICKET_WERROR=ON): a
# user's plain cmake build with another compiler or build type never fails on a new warning
option(PICKET_WERROR "treat compiler warnings as errors" OFF)
option(PICKET_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PicketOptions)
include(PicketDependencies)

picket_add_parts(idl scenarios simulator services)

if(PICKET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
