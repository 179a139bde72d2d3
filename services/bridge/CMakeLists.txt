# SPDX-License-Identifier: Apache-2.0
# hrvo-bridge: the robots' serial links (Open Interface) <-> DDS. bridge_core is the logic,
# testable without DDS; bridge_config the strict YAML loader; bridge_node the DDS adapter.

add_library(bridge_core bridge_core.cpp)
add_library(hrvo::bridge_core ALIAS bridge_core)
target_include_directories(bridge_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bridge_core PUBLIC hrvo::base hrvo::oi)
hrvo_target_warnings(bridge_core)

add_library(bridge_config bridge_config.cpp)
add_library(hrvo::bridge_config ALIAS bridge_config)
target_include_directories(bridge_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bridge_config PUBLIC hrvo::bridge_core hrvo::dds_settings hrvo::config
                                    PRIVATE yaml-cpp)
hrvo_target_warnings(bridge_config)

add_executable(hrvo-bridge main.cpp bridge_node.cpp)
target_link_libraries(hrvo-bridge PRIVATE hrvo::bridge_core hrvo::bridge_config hrvo::dds
                                          hrvo::serial hrvo::sys hrvo::run_logs hrvo::base hrvo::cli
                                          hrvo::log Threads::Threads)
hrvo_target_warnings(hrvo-bridge)

hrvo_add_fuzz_checks(bridge_fuzz_checks SOURCES fuzz/bridge_fuzz_checks.cpp LIBS hrvo::bridge_config PRIVATE_INCLUDES test)
if(HRVO_BUILD_FUZZERS)
  hrvo_add_fuzzer(bridge_config_fuzz SOURCES fuzz/bridge_config_fuzz.cpp LIBS bridge_fuzz_checks
                  DICT ${HRVO_FUZZ_YAML_DICT} SEEDS ${PROJECT_SOURCE_DIR}/config/bridge)
  hrvo_add_fuzzer(bridge_core_fuzz SOURCES fuzz/bridge_core_fuzz.cpp LIBS bridge_fuzz_checks)
endif()
if(HRVO_BUILD_TESTS)
  hrvo_add_test(bridge_fuzz_test SOURCES test/bridge_fuzz_test.cpp LIBS bridge_fuzz_checks)
  hrvo_add_test(bridge_test
    SOURCES test/robot_link_test.cpp test/bridge_core_test.cpp test/parser_fuzz_test.cpp
    LIBS hrvo::bridge_core)
  hrvo_add_test(bridge_config_test SOURCES test/bridge_config_test.cpp LIBS hrvo::bridge_config)
  target_compile_definitions(bridge_config_test PRIVATE
    HRVO_BRIDGE_EXAMPLE_CONFIG="${PROJECT_SOURCE_DIR}/config/bridge/bridge.yaml")
endif()

install(TARGETS hrvo-bridge COMPONENT hrvo_bridge)
