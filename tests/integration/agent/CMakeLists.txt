# SPDX-License-Identifier: Apache-2.0
# Agent integration tests: real hrvo-agent processes fed by a scripted RobotState publisher.
add_executable(agent_integration_test agent_integration_test.cpp)
target_include_directories(agent_integration_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/integration/dds)
target_link_libraries(agent_integration_test PRIVATE hrvo::dds hrvo::sys GTest::gtest GTest::gtest_main)
target_compile_definitions(agent_integration_test PRIVATE
  HRVO_DDS_QOS_FILE="${HRVO_DDS_QOS_FILE}"
  HRVO_AGENT_PATH="$<TARGET_FILE:hrvo-agent>"
  DDS_PROBE_PATH="$<TARGET_FILE:dds_probe>"
  HRVO_FASTDDS_TOOL="${HRVO_FASTDDS_TOOL}")
hrvo_target_warnings(agent_integration_test)
add_dependencies(agent_integration_test hrvo-agent)
gtest_discover_tests(agent_integration_test
  TEST_PREFIX "agent_integration."
  PROPERTIES LABELS integration TIMEOUT 120
             FAIL_REGULAR_EXPRESSION "${HRVO_SANITIZER_FAIL_REGEX}"
  DISCOVERY_TIMEOUT 60)
