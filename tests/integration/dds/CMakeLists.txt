# SPDX-License-Identifier: Apache-2.0
# DDS integration tests: real processes (dds_probe) talking to the test process over DDS.
# Every test has its own domain id (test_support.h), so `ctest -j` may run them in parallel.

find_program(HRVO_FASTDDS_TOOL fastdds REQUIRED)
find_program(HRVO_DISCOVERY_SERVER_TOOL fast-discovery-server REQUIRED)

add_library(dds_probe_samples STATIC probe_samples.cpp)
target_link_libraries(dds_probe_samples PUBLIC hrvo::msgs)
hrvo_target_warnings(dds_probe_samples)

add_executable(dds_probe dds_probe.cpp)
target_link_libraries(dds_probe PRIVATE hrvo::dds dds_probe_samples)
target_compile_definitions(dds_probe PRIVATE HRVO_DDS_QOS_FILE="${HRVO_DDS_QOS_FILE}")
hrvo_target_warnings(dds_probe)

add_executable(dds_integration_test
  discovery_test.cpp
  failure_detection_test.cpp
  late_joiner_test.cpp
  ownership_test.cpp
  round_trip_test.cpp
)
target_link_libraries(dds_integration_test PRIVATE hrvo::dds hrvo::sys dds_probe_samples GTest::gtest GTest::gtest_main)
target_compile_definitions(dds_integration_test PRIVATE
  HRVO_DDS_QOS_FILE="${HRVO_DDS_QOS_FILE}"
  DDS_PROBE_PATH="$<TARGET_FILE:dds_probe>"
  HRVO_FASTDDS_TOOL="${HRVO_FASTDDS_TOOL}"
  HRVO_DISCOVERY_SERVER_TOOL="${HRVO_DISCOVERY_SERVER_TOOL}")
hrvo_target_warnings(dds_integration_test)
add_dependencies(dds_integration_test dds_probe)
gtest_discover_tests(dds_integration_test
  TEST_PREFIX "dds_integration."
  PROPERTIES LABELS integration
             TIMEOUT 120
             FAIL_REGULAR_EXPRESSION "${HRVO_SANITIZER_FAIL_REGEX}"
  DISCOVERY_TIMEOUT 60)
