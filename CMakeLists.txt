cmake_minimum_required(VERSION 3.22)
project(vawt VERSION 0.1.0 DESCRIPTION "Darrieus VAWT structural dynamics, aerodynamics and design"
        LANGUAGES CXX)

option(VAWT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(VAWT_BUILD_BENCHMARKS "Build the benchmarks under scripts/benchmarks" OFF)
option(VAWT_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(VAWT_ENABLE_SANITIZERS "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VAWT_ENABLE_OPENMP "Use OpenMP for shared-memory parallelism" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(VawtOptions)
include(VawtDependencies)

add_subdirectory(src)
add_subdirectory(tools)
add_subdirectory(scripts/calibration)

if(VAWT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(VAWT_BUILD_BENCHMARKS)
  add_subdirectory(scripts/benchmarks)
endif()
