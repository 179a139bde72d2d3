# SPDX-License-Identifier: Apache-2.0
# hrvo::config: strict loading of YAML configuration (YamlMap) and of scenario files into plain
# structs.
add_library(hrvo_config
  src/map_file.cpp
  src/map_reader.cpp
  src/scenario.cpp
  src/yaml_detail.cpp
  src/yaml_map.cpp
)
add_library(hrvo::config ALIAS hrvo_config)
target_include_directories(hrvo_config PUBLIC include)
target_link_libraries(hrvo_config
  PUBLIC Eigen3::Eigen hrvo::arena
  PRIVATE yaml-cpp
)
hrvo_target_warnings(hrvo_config)

if(HRVO_BUILD_TESTS)
  hrvo_add_test(config_test SOURCES test/scenario_test.cpp test/yaml_map_test.cpp
    test/map_file_test.cpp
    LIBS hrvo::config yaml-cpp)
endif()

# Fuzz checks shared by the seeded random test and the libFuzzer targets.
hrvo_add_fuzz_checks(config_fuzz_checks SOURCES fuzz/config_fuzz_checks.cpp LIBS hrvo::config)
if(HRVO_BUILD_TESTS)
  hrvo_add_test(config_fuzz_test SOURCES test/config_fuzz_test.cpp LIBS config_fuzz_checks)
endif()
if(HRVO_BUILD_FUZZERS)
  hrvo_add_fuzzer(config_scenario_fuzz SOURCES fuzz/scenario_fuzz.cpp LIBS config_fuzz_checks
                  DICT ${HRVO_FUZZ_YAML_DICT} SEEDS ${PROJECT_SOURCE_DIR}/config/scenarios)
  hrvo_add_fuzzer(config_yaml_map_fuzz SOURCES fuzz/yaml_map_fuzz.cpp LIBS config_fuzz_checks
                  DICT ${HRVO_FUZZ_YAML_DICT} SEEDS ${PROJECT_SOURCE_DIR}/config/scenarios)
endif()
