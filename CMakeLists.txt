# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.25)
project(hrvo_lab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HRVO_BUILD_TESTS "Build the unit and integration tests" ON)
option(HRVO_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(HRVO_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(HRVO_BUILD_FUZZERS "Build the libFuzzer targets (clang only; tests/fuzz/run_fuzzers.sh)" OFF)
set(HRVO_SANITIZER "" CACHE STRING "Sanitizers: empty, address, undefined, thread, or address,undefined")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/common/cmake)
include(HrvoProject)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

if(HRVO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(HRVO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Test support shared by the unit tests and the libFuzzer targets beside each component (their
# fuzz checks link it), so before the components.
if(HRVO_BUILD_TESTS OR HRVO_BUILD_FUZZERS)
  add_subdirectory(tests/support/fuzz)
endif()

# Core libraries (no DDS).
add_subdirectory(common/base)
add_subdirectory(common/sys)
add_subdirectory(common/run_logs)
add_subdirectory(common/log)
add_subdirectory(common/cli)
add_subdirectory(common/hrvo)
add_subdirectory(common/arena)
add_subdirectory(common/kinematics)
add_subdirectory(common/estimation)
add_subdirectory(common/config)
add_subdirectory(common/dds_settings)
add_subdirectory(common/world)
add_subdirectory(common/agent)
# The DDS-free libraries above as a CMake package for other projects: find_package(hrvo).
include(HrvoPackage)

# DDS contracts: types generated from idl/ at build time, and the typed wrappers.
option(HRVO_WITH_DDS "Build the DDS types, the dds library and the DDS services" ON)
if(HRVO_WITH_DDS)
  # The lab's one QoS profiles file.
  set(HRVO_DDS_QOS_FILE ${PROJECT_SOURCE_DIR}/config/dds/hrvo_qos.xml)
  add_subdirectory(idl)
  add_subdirectory(common/dds)
endif()

# Open Interface codec shared by the simulator's emulated robots and the bridge.
add_subdirectory(common/oi)
add_subdirectory(common/serial)
add_subdirectory(common/vision)

# Services.
add_subdirectory(services/batch_sim)
if(HRVO_WITH_DDS)
  add_subdirectory(services/bridge)
  add_subdirectory(services/simulator)
  add_subdirectory(services/agent)
  add_subdirectory(services/localization)
  add_subdirectory(services/lab)
  add_subdirectory(services/ctl)
  add_subdirectory(deploy/systemd)
endif()

if(HRVO_BUILD_TESTS)
  add_subdirectory(tests)
endif()
