# SPDX-License-Identifier: Apache-2.0
# Integration tests of hrvo-lab: the whole simulated lab (simulator, localization, bridge, one
# agent per robot, all real processes over DDS and ptys) on the shipped lab scenarios and faults.
# One DDS domain per test (HRVO_LAB_TEST_DOMAIN_BASE, default 150, + offset).

add_executable(lab_integration_test lab_integration_test.cpp)
target_link_libraries(lab_integration_test PRIVATE
  hrvo::lab_core hrvo::lab_figure hrvo::config hrvo::dds yaml-cpp Threads::Threads GTest::gtest
  GTest::gtest_main)
target_compile_definitions(lab_integration_test PRIVATE
  HRVO_LAB_PATH="$<TARGET_FILE:hrvo-lab>"
  HRVO_DDS_QOS_FILE="${HRVO_DDS_QOS_FILE}"
  HRVO_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/config/scenarios"
  HRVO_LAB_CONFIG="${PROJECT_SOURCE_DIR}/config/lab/lab.yaml"
  HRVO_LAB_HD_CONFIG="${PROJECT_SOURCE_DIR}/config/lab/lab_hd.yaml"
  HRVO_LAB_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/out")
hrvo_target_warnings(lab_integration_test)
add_dependencies(lab_integration_test hrvo-lab)
gtest_discover_tests(lab_integration_test
  TEST_PREFIX "lab_integration."
  TEST_FILTER "-*WithDdsSecurity*:Starved/*"
  PROPERTIES LABELS lab
             TIMEOUT 240
             FAIL_REGULAR_EXPRESSION "${HRVO_SANITIZER_FAIL_REGEX}"
  DISCOVERY_TIMEOUT 60)
# The secured lab alone: once, with another lab run beside it on the 2 cores, the bridge never
# matched one agent's commands (the authentication of that pair did not complete in 60 s).
gtest_discover_tests(lab_integration_test
  TEST_PREFIX "lab_integration."
  TEST_FILTER "*WithDdsSecurity*"
  PROPERTIES LABELS lab
             TIMEOUT 240
             RUN_SERIAL TRUE
             FAIL_REGULAR_EXPRESSION "${HRVO_SANITIZER_FAIL_REGEX}"
  DISCOVERY_TIMEOUT 60)

# The starved lab (busy loops beside the lab at nice 10): alone, so that it starves itself and
# not the other tests, and for long, since it may start and arrive late.
gtest_discover_tests(lab_integration_test
  TEST_PREFIX "lab_integration."
  TEST_FILTER "Starved/*"
  PROPERTIES LABELS lab
             TIMEOUT 600
             RUN_SERIAL TRUE
             FAIL_REGULAR_EXPRESSION "${HRVO_SANITIZER_FAIL_REGEX}"
  DISCOVERY_TIMEOUT 60)

# The same lab with each agent in its own network namespace (root only; skipped otherwise).
set(_netns_scenarios four_corners moving_obstacle four_corners_5hz)
set(_netns_index 0)
foreach(scenario IN LISTS _netns_scenarios)
  math(EXPR _domain "${_netns_index} + 160")
  add_test(NAME lab_netns.${scenario}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/netns_lab_test.sh $<TARGET_FILE:hrvo-lab>
                   ${PROJECT_SOURCE_DIR}/config/scenarios/${scenario}.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/out/netns_${scenario} tn${_netns_index} ${_domain})
  set_tests_properties(lab_netns.${scenario} PROPERTIES LABELS lab TIMEOUT 240 SKIP_RETURN_CODE 77)
  math(EXPR _netns_index "${_netns_index} + 1")
endforeach()

# The four-corners lab with every service in its own podman container (root with podman and
# runc only; skipped otherwise). Builds the images from this build tree first.
add_test(NAME lab_container.four_corners
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/container_lab_test.sh $<TARGET_FILE:hrvo-lab>
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/config/scenarios/four_corners.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/out/container_four_corners ctest 170)
set_tests_properties(lab_container.four_corners PROPERTIES
  LABELS lab TIMEOUT 400 SKIP_RETURN_CODE 77)
