# SPDX-License-Identifier: Apache-2.0
# Integration tests of hrvo-bridge: the real binary against emulated robots on pseudo-terminals,
# driven and observed over DDS. One DDS domain per test (bridge_test_support.h).

add_executable(bridge_integration_test
  bridge_integration_test.cpp
  bridge_qos_test.cpp
  pty_emulated_robot.cpp
)
target_include_directories(bridge_integration_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/integration/dds)
target_link_libraries(bridge_integration_test PRIVATE
  hrvo::bridge_core hrvo::dds hrvo::sys hrvo::oi hrvo::simulator_robot hrvo::serial Threads::Threads
  GTest::gtest GTest::gtest_main)
target_compile_definitions(bridge_integration_test PRIVATE
  HRVO_DDS_QOS_FILE="${HRVO_DDS_QOS_FILE}"
  HRVO_BRIDGE_PATH="$<TARGET_FILE:hrvo-bridge>")
hrvo_target_warnings(bridge_integration_test)
add_dependencies(bridge_integration_test hrvo-bridge)
gtest_discover_tests(bridge_integration_test
  TEST_PREFIX "bridge_integration."
  PROPERTIES LABELS integration
             TIMEOUT 60
             FAIL_REGULAR_EXPRESSION "${HRVO_SANITIZER_FAIL_REGEX}"
  DISCOVERY_TIMEOUT 60)
