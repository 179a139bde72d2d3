# SPDX-License-Identifier: Apache-2.0
# Interoperability with another DDS implementation: a C program on Cyclone DDS (Debian's
# cyclonedds-dev, and cyclonedds-tools for idlc), built from the project's IDL with idlc, joins a
# simulated lab run and drives its emergency stop with the QoS idl/README.md documents. Only when
# Cyclone DDS is found; otherwise the tests are not added (deploy/setup.sh installs it).
# Domains 223 and 224.

find_package(CycloneDDS CONFIG QUIET)
find_program(HRVO_CYCLONE_IDLC idlc)
if(NOT CycloneDDS_FOUND OR NOT HRVO_CYCLONE_IDLC)
  message(STATUS "Cyclone DDS or its idlc not found (Debian: cyclonedds-dev cyclonedds-tools): "
                 "the Cyclone DDS interoperability tests (interop.*) are not added")
  return()
endif()
message(STATUS "Cyclone DDS ${CycloneDDS_VERSION} found: adding the interoperability tests (interop.*)")
enable_language(C)

# The lab's types in Cyclone's C mapping. -t (NO_TYPE_INFO): no XTypes type information in the
# descriptors, whose type names the probe replaces by the Fast DDS side's (ROS 2) names.
set(_interop_idl Time RobotState WheelCommand EmergencyStop Health)
set(_interop_idl_files)
foreach(type IN LISTS _interop_idl)
  list(APPEND _interop_idl_files ${PROJECT_SOURCE_DIR}/idl/${type}.idl)
endforeach()
idlc_generate(TARGET hrvo_cyclone_idl FILES ${_interop_idl_files} NO_TYPE_INFO
              INCLUDES ${PROJECT_SOURCE_DIR}/idl)
# Generated code is compiled here, without the project's warnings; the probe gets the headers.
add_library(hrvo_cyclone_msgs STATIC)
target_link_libraries(hrvo_cyclone_msgs PRIVATE hrvo_cyclone_idl PUBLIC CycloneDDS::ddsc)
target_include_directories(hrvo_cyclone_msgs SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})

add_executable(cyclone_estop_probe cyclone_estop_probe.c)
set_target_properties(cyclone_estop_probe PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
target_link_libraries(cyclone_estop_probe PRIVATE hrvo_cyclone_msgs m)
# The project's warning set, as far as it applies to C (hrvo_target_warnings has C++-only flags).
target_compile_options(cyclone_estop_probe PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                                   -Wnull-dereference)
if(HRVO_WARNINGS_AS_ERRORS)
  target_compile_options(cyclone_estop_probe PRIVATE -Werror)
endif()

# The documented contract: the robots stop within bounds and drive again; the lab completes.
# A whole lab run: label and timeout as the lab tests (tests/integration/lab).
add_test(NAME interop.cyclone_estop_stops_the_lab
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cyclone_lab_test.sh $<TARGET_FILE:hrvo-lab>
                 $<TARGET_FILE:cyclone_estop_probe> ${PROJECT_SOURCE_DIR}/config/scenarios/four_corners.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/out/estop 223)
# Broken on purpose, as in issue 19: a volatile EmergencyStop writer is refused by every agent and
# the bridge (DURABILITY), the bridge names topic and policy on its Health, and the robots keep
# driving; a transient-local RobotState reader is refused by the localization, which names it on
# its Health.
add_test(NAME interop.cyclone_wrong_qos_is_refused_and_named
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cyclone_lab_test.sh $<TARGET_FILE:hrvo-lab>
                 $<TARGET_FILE:cyclone_estop_probe> ${PROJECT_SOURCE_DIR}/config/scenarios/four_corners.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/out/wrong_qos 224
                 --estop-writer volatile --state-reader transient-local --expect refused)
set_tests_properties(interop.cyclone_estop_stops_the_lab interop.cyclone_wrong_qos_is_refused_and_named
                     PROPERTIES LABELS lab TIMEOUT 240
                                FAIL_REGULAR_EXPRESSION "${HRVO_SANITIZER_FAIL_REGEX}")
