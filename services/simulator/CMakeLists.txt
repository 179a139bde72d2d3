# SPDX-License-Identifier: Apache-2.0
# hrvo-simulator: the world, emulated Create robots on ptys and the simulated camera (README.md).
# The emulated Create alone (the Open Interface core and the link's latency): kinematics and the
# OI codec only, so that the bridge's integration tests drive their pty robots with it.
add_library(simulator_robot
  delay_line.cpp
  emulated_robot.cpp
)
add_library(hrvo::simulator_robot ALIAS simulator_robot)
target_include_directories(simulator_robot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(simulator_robot PUBLIC hrvo::kinematics hrvo::oi)
hrvo_target_warnings(simulator_robot)

add_library(simulator_core
  simulator_config.cpp
  simulator_core.cpp
)
add_library(hrvo::simulator_core ALIAS simulator_core)
target_include_directories(simulator_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# hrvo::dds_settings for the strict reading of the `dds:` section: the core links no Fast DDS.
target_link_libraries(simulator_core
  PUBLIC hrvo::simulator_robot hrvo::world hrvo::config hrvo::kinematics hrvo::oi hrvo::vision
         hrvo::dds_settings
)
hrvo_target_warnings(simulator_core)

add_library(simulator_node simulator_node.cpp pty_port.cpp)
target_link_libraries(simulator_node PUBLIC simulator_core hrvo::dds
                                     PRIVATE hrvo::sys hrvo::run_logs hrvo::log)
hrvo_target_warnings(simulator_node)

add_executable(hrvo-simulator main.cpp)
target_link_libraries(hrvo-simulator PRIVATE simulator_node hrvo::sys hrvo::base hrvo::cli
                                             hrvo::log)
target_compile_definitions(hrvo-simulator PRIVATE HRVO_DDS_QOS_FILE="${HRVO_DDS_QOS_FILE}")
hrvo_target_warnings(hrvo-simulator)

hrvo_add_fuzz_checks(simulator_fuzz_checks SOURCES fuzz/simulator_fuzz_checks.cpp LIBS simulator_core)
if(HRVO_BUILD_FUZZERS)
  hrvo_add_fuzzer(simulator_config_fuzz SOURCES fuzz/simulator_config_fuzz.cpp LIBS simulator_fuzz_checks
                  DICT ${HRVO_FUZZ_YAML_DICT} SEEDS ${PROJECT_SOURCE_DIR}/config/simulator)
  hrvo_add_fuzzer(simulator_core_fuzz SOURCES fuzz/simulator_core_fuzz.cpp LIBS simulator_fuzz_checks)
endif()
if(HRVO_BUILD_TESTS)
  hrvo_add_test(simulator_fuzz_test SOURCES test/simulator_fuzz_test.cpp LIBS simulator_fuzz_checks)
endif()
if(HRVO_BUILD_TESTS)
  hrvo_add_test(simulator_test
    SOURCES test/emulated_robot_test.cpp test/pty_robot_test.cpp test/simulator_config_test.cpp
            test/simulator_core_test.cpp pty_port.cpp
    LIBS simulator_core)
endif()

install(TARGETS hrvo-simulator COMPONENT hrvo_simulator)
