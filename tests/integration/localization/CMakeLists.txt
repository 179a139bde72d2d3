# SPDX-License-Identifier: Apache-2.0
# Localization integration tests: the real hrvo-localization with its DDS source, fed rendered
# CameraFrames of known poses by the test; the RobotStates and Health that come back are checked.
add_executable(localization_integration_test localization_integration_test.cpp)
target_include_directories(localization_integration_test PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/integration/dds
  ${PROJECT_SOURCE_DIR}/services/localization/test)
target_link_libraries(localization_integration_test PRIVATE
  localization_core hrvo::dds hrvo::sys hrvo::vision opencv_imgcodecs GTest::gtest GTest::gtest_main)
target_compile_definitions(localization_integration_test PRIVATE
  HRVO_DDS_QOS_FILE="${HRVO_DDS_QOS_FILE}"
  HRVO_LOCALIZATION_PATH="$<TARGET_FILE:hrvo-localization>"
  HRVO_SIMULATOR_PATH="$<TARGET_FILE:hrvo-simulator>"
  HRVO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
  DDS_PROBE_PATH="$<TARGET_FILE:dds_probe>"
  HRVO_FASTDDS_TOOL="${HRVO_FASTDDS_TOOL}")
hrvo_target_warnings(localization_integration_test)
add_dependencies(localization_integration_test hrvo-localization hrvo-simulator)
gtest_discover_tests(localization_integration_test
  TEST_PREFIX "localization_integration."
  PROPERTIES LABELS integration TIMEOUT 120
             FAIL_REGULAR_EXPRESSION "${HRVO_SANITIZER_FAIL_REGEX}"
  DISCOVERY_TIMEOUT 60)
