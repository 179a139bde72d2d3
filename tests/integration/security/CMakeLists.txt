# SPDX-License-Identifier: Apache-2.0
# DDS Security integration tests: the real hrvo-bridge (secured) against emulated robots, with
# legitimate and intruding participants (security_probe). Lab material made by
# deploy/security/hrvo-security at the start of each test. One DDS domain per test
# (HRVO_SECURITY_TEST_DOMAIN_BASE, default 180, offsets 0..9).

find_program(HRVO_OPENSSL openssl REQUIRED)

add_executable(security_probe security_probe.cpp)
target_link_libraries(security_probe PRIVATE hrvo::dds)
target_compile_definitions(security_probe PRIVATE HRVO_DDS_QOS_FILE="${HRVO_DDS_QOS_FILE}")
hrvo_target_warnings(security_probe)

add_executable(security_integration_test
  security_integration_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/integration/bridge/pty_emulated_robot.cpp
)
target_include_directories(security_integration_test PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/integration/dds ${PROJECT_SOURCE_DIR}/tests/integration/bridge)
target_link_libraries(security_integration_test PRIVATE
  hrvo::dds hrvo::sys hrvo::oi hrvo::simulator_robot hrvo::serial Threads::Threads GTest::gtest
  GTest::gtest_main)
target_compile_definitions(security_integration_test PRIVATE
  HRVO_DDS_QOS_FILE="${HRVO_DDS_QOS_FILE}"
  HRVO_BRIDGE_PATH="$<TARGET_FILE:hrvo-bridge>"
  HRVO_CTL_PATH="$<TARGET_FILE:hrvo-ctl>"
  SECURITY_PROBE_PATH="$<TARGET_FILE:security_probe>"
  HRVO_SECURITY_TOOL="${PROJECT_SOURCE_DIR}/deploy/security/hrvo-security")
hrvo_target_warnings(security_integration_test)
add_dependencies(security_integration_test hrvo-bridge hrvo-ctl security_probe)
gtest_discover_tests(security_integration_test
  TEST_PREFIX "security_integration."
  # One at a time: a secured participant's start and handshakes are CPU-heavy (once, beside a
  # lab run, a probe ended before its first status line).
  PROPERTIES LABELS integration
             TIMEOUT 90
             RUN_SERIAL TRUE
             FAIL_REGULAR_EXPRESSION "${HRVO_SANITIZER_FAIL_REGEX}"
  DISCOVERY_TIMEOUT 60)

# The tool alone: what it makes, idempotence, error messages.
add_test(NAME security_integration.tool
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/security_tool_test.sh
                 ${PROJECT_SOURCE_DIR}/deploy/security/hrvo-security
                 ${CMAKE_CURRENT_BINARY_DIR}/tool_test)
set_tests_properties(security_integration.tool PROPERTIES LABELS integration TIMEOUT 60)
