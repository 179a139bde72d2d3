# SPDX-License-Identifier: Apache-2.0
# End-to-end tests of the executables. Unit tests live beside each component; support/fuzz (the
# fuzz checks' library) is added by the top-level CMakeLists.txt before the components.

if(HRVO_WITH_DDS)
  add_subdirectory(integration/dds)
  add_subdirectory(integration/agent)
  add_subdirectory(integration/bridge)
  add_subdirectory(integration/simulator)
  add_subdirectory(integration/localization)
  add_subdirectory(integration/lab)
  add_subdirectory(integration/security)
  add_subdirectory(integration/interop)
  add_subdirectory(deploy)
endif()

set(HRVO_SCENARIO_DIR ${PROJECT_SOURCE_DIR}/config/scenarios)
set(HRVO_TEST_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${HRVO_TEST_OUT})

# Every shipped scenario, in hrvo mode, with both kinematics: hrvo-sim exits 0 only when all
# robots arrived and nothing collided. The *_dropouts ones see through the sensing model with
# dropouts (seed 1). parked_in_the_way and the random rooms have goals on others' paths: robots
# that arrived must give way and come back. doorway, blocks, lab_room and u_trap have walls and
# static obstacles (a robot touching one is a collision too).
set(_scenarios four_corners moving_obstacle four_corners_5hz headon circle_16 circle_128
               four_corners_dropouts circle_16_dropouts parked_in_the_way random_room_20
               random_room_32 doorway blocks lab_room u_trap)
foreach(scenario IN LISTS _scenarios)
  foreach(kinematics holonomic differential_drive)
    add_test(NAME scenario.${scenario}.${kinematics}
             COMMAND hrvo-sim --scenario ${HRVO_SCENARIO_DIR}/${scenario}.yaml --kinematics ${kinematics}
                     --quiet --metrics ${HRVO_TEST_OUT}/${scenario}.${kinematics}.json)
    set_tests_properties(scenario.${scenario}.${kinematics} PROPERTIES LABELS scenario TIMEOUT 300)
  endforeach()
endforeach()
add_test(NAME scenario.crowd_1024.holonomic
         COMMAND hrvo-sim --scenario ${HRVO_SCENARIO_DIR}/crowd_1024.yaml --quiet
                 --metrics ${HRVO_TEST_OUT}/crowd_1024.holonomic.json)
set_tests_properties(scenario.crowd_1024.holonomic PROPERTIES LABELS scenario TIMEOUT 900)
# The dense antipodal circle at the shipped dt 0.1 s and at 0.2 s (the fallback's speed limit
# scales with the time step).
foreach(time_step 0.1 0.2)
  add_test(NAME scenario.circle_1024.dt_${time_step}
           COMMAND hrvo-sim --scenario ${HRVO_SCENARIO_DIR}/circle_1024.yaml --time-step ${time_step}
                   --quiet --metrics ${HRVO_TEST_OUT}/circle_1024.dt_${time_step}.json)
  set_tests_properties(scenario.circle_1024.dt_${time_step} PROPERTIES LABELS scenario TIMEOUT 900)
endforeach()

# The command line: bad input gives one clear line, exit code 2, and writes nothing.
add_test(NAME cli.hrvo_sim_bad_input
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/hrvo_sim_bad_input_test.sh
                 $<TARGET_FILE:hrvo-sim> ${HRVO_TEST_OUT}/cli)
set_tests_properties(cli.hrvo_sim_bad_input PROPERTIES LABELS cli TIMEOUT 60)

# The launcher on bad flags and scenarios: exit code 2, one line naming flag or file, key and
# value, nothing started and no output directory.
if(HRVO_WITH_DDS)
  add_test(NAME cli.hrvo_lab_bad_input
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/hrvo_lab_bad_input_test.sh
                   $<TARGET_FILE:hrvo-lab> ${HRVO_TEST_OUT}/cli_lab_input ${PROJECT_SOURCE_DIR}/config)
  set_tests_properties(cli.hrvo_lab_bad_input PROPERTIES LABELS cli TIMEOUT 120)
  # --out on a full filesystem: refused before the mission, not lost after it.
  add_test(NAME cli.hrvo_lab_full_disk
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/hrvo_lab_full_disk_test.sh
                   $<TARGET_FILE:hrvo-lab> ${HRVO_SCENARIO_DIR}/four_corners.yaml)
  set_tests_properties(cli.hrvo_lab_full_disk PROPERTIES LABELS cli TIMEOUT 60 SKIP_RETURN_CODE 77)
  # A container's small /dev/shm: the lab runs in 64 MiB and refuses in 4 MiB with one line.
  add_test(NAME lab.small_shm_arrives
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/hrvo_lab_small_shm_test.sh arrives
                   $<TARGET_FILE:hrvo-lab> ${HRVO_SCENARIO_DIR}/four_corners.yaml
                   ${HRVO_TEST_OUT}/lab_small_shm_arrives)
  set_tests_properties(lab.small_shm_arrives PROPERTIES LABELS lab TIMEOUT 300 SKIP_RETURN_CODE 77)
  add_test(NAME cli.small_shm_refused
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/hrvo_lab_small_shm_test.sh refuses
                   $<TARGET_FILE:hrvo-lab> ${HRVO_SCENARIO_DIR}/four_corners.yaml
                   ${HRVO_TEST_OUT}/cli_small_shm_refused $<TARGET_FILE:hrvo-agent>
                   ${PROJECT_SOURCE_DIR}/config/agent/agent.yaml)
  set_tests_properties(cli.small_shm_refused PROPERTIES LABELS cli TIMEOUT 60 SKIP_RETURN_CODE 77)
  # The operator's tool against a running lab: status, echo, e-stop engage and release, goal.
  add_test(NAME lab.hrvo_ctl
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/hrvo_ctl_lab_test.sh
                   $<TARGET_FILE:hrvo-lab> $<TARGET_FILE:hrvo-ctl>
                   ${HRVO_SCENARIO_DIR}/four_corners.yaml ${HRVO_TEST_OUT}/lab_hrvo_ctl 192)
  set_tests_properties(lab.hrvo_ctl PROPERTIES LABELS lab TIMEOUT 300)
endif()

# Every executable on bad arguments (unknown option, bad number, missing value or required
# option): exit code 2 and one line naming the option and the value; --help exits 0.
set(_cli_programs sim:hrvo-sim)
if(HRVO_WITH_DDS)
  list(APPEND _cli_programs agent:hrvo-agent bridge:hrvo-bridge localization:hrvo-localization
                            calibrate:hrvo-localization-calibrate simulator:hrvo-simulator
                            lab:hrvo-lab ctl:hrvo-ctl)
endif()
foreach(entry IN LISTS _cli_programs)
  string(REPLACE ":" ";" entry ${entry})
  list(GET entry 0 program)
  list(GET entry 1 target)
  add_test(NAME cli.${program}_bad_arguments
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_arguments_test.sh ${program}
                   $<TARGET_FILE:${target}>)
  set_tests_properties(cli.${program}_bad_arguments PROPERTIES LABELS cli TIMEOUT 60)
endforeach()

# Every service on a bad settings file: exit code 2 and one line naming file, key and value.
set(_cli_services sim:hrvo-sim)
if(HRVO_WITH_DDS)
  list(APPEND _cli_services agent:hrvo-agent bridge:hrvo-bridge localization:hrvo-localization
                            simulator:hrvo-simulator lab:hrvo-lab)
endif()
foreach(entry IN LISTS _cli_services)
  string(REPLACE ":" ";" entry ${entry})
  list(GET entry 0 service)
  list(GET entry 1 target)
  add_test(NAME cli.${service}_bad_config
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/service_bad_config_test.sh ${service}
                   $<TARGET_FILE:${target}> ${HRVO_TEST_OUT}/cli_${service} ${PROJECT_SOURCE_DIR}/config)
  set_tests_properties(cli.${service}_bad_config PROPERTIES LABELS cli TIMEOUT 120)
endforeach()
