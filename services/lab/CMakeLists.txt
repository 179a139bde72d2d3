# SPDX-License-Identifier: Apache-2.0
# hrvo-lab: the simulated lab end to end (README.md). lab_core is the launcher without DDS
# (settings, staging, processes, the mission loop, metrics and reports); hrvo-lab adds the DDS
# side and runs the pieces in order (lab_runner).
add_subdirectory(figure)

add_library(lab_core lab_config.cpp lab_plan.cpp lab_metrics.cpp lab_report.cpp lab_staging.cpp
                     mission_loop.cpp process_group.cpp fastdds_shm.cpp)
add_library(hrvo::lab_core ALIAS lab_core)
target_include_directories(lab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# hrvo::dds_settings for the strict parsing of the `dds:` section (the core links no Fast DDS);
# hrvo::simulator_core for the simulator's own reading of its settings, faults and camera, so
# that the launcher refuses up front what the simulator would.
target_link_libraries(lab_core PUBLIC hrvo::base hrvo::config hrvo::dds_settings hrvo::world
                                      hrvo::simulator_core hrvo::sys hrvo::run_logs
                               PRIVATE yaml-cpp hrvo::vision hrvo::oi hrvo::agent_core)
hrvo_target_warnings(lab_core)

add_executable(hrvo-lab main.cpp lab_runner.cpp lab_node.cpp)
target_link_libraries(hrvo-lab PRIVATE hrvo::lab_core hrvo::lab_figure hrvo::dds hrvo::world
                                       hrvo::sys hrvo::base hrvo::cli hrvo::log yaml-cpp Threads::Threads)
target_compile_definitions(hrvo-lab PRIVATE
  HRVO_LAB_DEFAULT_CONFIG="${PROJECT_SOURCE_DIR}/config/lab/lab.yaml")
hrvo_target_warnings(hrvo-lab)
# The services it starts are found next to it (installed: <prefix>/bin; in the build tree
# build/services/<service>/hrvo-<service>), its lab file in the installed configs
# (deploy/systemd/CMakeLists.txt) or the source tree.
add_dependencies(hrvo-lab hrvo-simulator hrvo-localization hrvo-bridge hrvo-agent)
install(TARGETS hrvo-lab COMPONENT hrvo_lab)

# The services' own loaders judge the settings the lab writes for them.
hrvo_add_fuzz_checks(lab_fuzz_checks SOURCES fuzz/lab_fuzz_checks.cpp LIBS hrvo::lab_core
                     PRIVATE_LIBS agent_node hrvo::bridge_config hrvo::simulator_core)
if(HRVO_BUILD_FUZZERS)
  hrvo_add_fuzzer(lab_config_fuzz SOURCES fuzz/lab_config_fuzz.cpp LIBS lab_fuzz_checks
                  DICT ${HRVO_FUZZ_YAML_DICT} SEEDS ${PROJECT_SOURCE_DIR}/config/lab)
  hrvo_add_fuzzer(lab_scenario_fuzz SOURCES fuzz/lab_scenario_fuzz.cpp LIBS lab_fuzz_checks
                  DICT ${HRVO_FUZZ_YAML_DICT}
                  SEEDS ${PROJECT_SOURCE_DIR}/config/scenarios)
endif()
if(HRVO_BUILD_TESTS)
  hrvo_add_test(lab_fuzz_test SOURCES test/lab_fuzz_test.cpp LIBS lab_fuzz_checks)
  target_compile_definitions(lab_fuzz_test PRIVATE HRVO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
endif()
if(HRVO_BUILD_TESTS)
  hrvo_add_test(lab_test
    SOURCES test/lab_plan_test.cpp test/lab_metrics_test.cpp test/lab_report_test.cpp
            test/lab_staging_test.cpp test/mission_loop_test.cpp test/process_group_test.cpp
            test/fastdds_shm_test.cpp
    LIBS hrvo::lab_core yaml-cpp)
  target_compile_definitions(lab_test PRIVATE
    HRVO_LAB_CONFIG="${PROJECT_SOURCE_DIR}/config/lab/lab.yaml"
    HRVO_LAB_HD_CONFIG="${PROJECT_SOURCE_DIR}/config/lab/lab_hd.yaml"
    HRVO_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/config/scenarios")
endif()
