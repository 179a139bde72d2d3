# SPDX-License-Identifier: Apache-2.0
# Another project linking the installed HRVO core through its CMake package: configured by
# tests/deploy/install_package_test.sh with -DCMAKE_PREFIX_PATH=<install prefix> and nothing from
# the source tree.
cmake_minimum_required(VERSION 3.25)
project(hrvo_consumer LANGUAGES CXX)

find_package(hrvo 0.1 CONFIG REQUIRED)

add_executable(hrvo_consumer main.cpp)
target_link_libraries(hrvo_consumer PRIVATE hrvo::hrvo hrvo::kinematics hrvo::estimation
                                            hrvo::agent_core)
