# SPDX-License-Identifier: Apache-2.0
# Integration tests of hrvo-simulator: the real binary, observed over DDS and through its ptys.
# One DDS domain per test (HRVO_SIMULATOR_TEST_DOMAIN_BASE, default 170, + offset).

add_executable(simulator_integration_test
  simulator_integration_test.cpp
)
target_include_directories(simulator_integration_test PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/integration/dds)
target_link_libraries(simulator_integration_test PRIVATE
  hrvo::dds hrvo::sys hrvo::oi GTest::gtest GTest::gtest_main)
target_compile_definitions(simulator_integration_test PRIVATE
  HRVO_DDS_QOS_FILE="${HRVO_DDS_QOS_FILE}"
  HRVO_SIMULATOR_PATH="$<TARGET_FILE:hrvo-simulator>"
  HRVO_SIMULATOR_CONFIG="${PROJECT_SOURCE_DIR}/config/simulator/four_corners.yaml")
hrvo_target_warnings(simulator_integration_test)
add_dependencies(simulator_integration_test hrvo-simulator)
gtest_discover_tests(simulator_integration_test
  TEST_PREFIX "simulator_integration."
  PROPERTIES LABELS integration
             TIMEOUT 60
             FAIL_REGULAR_EXPRESSION "${HRVO_SANITIZER_FAIL_REGEX}"
  DISCOVERY_TIMEOUT 60)
