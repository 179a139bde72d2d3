# SPDX-License-Identifier: Apache-2.0
add_library(agent_node agent_node.cpp agent_config.cpp)
target_include_directories(agent_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(agent_node PUBLIC hrvo::agent_core hrvo::dds hrvo::config
                                 PRIVATE yaml-cpp hrvo::log)
hrvo_target_warnings(agent_node)

add_executable(hrvo-agent main.cpp)
target_link_libraries(hrvo-agent PRIVATE agent_node hrvo::base hrvo::cli hrvo::log)
hrvo_target_warnings(hrvo-agent)

hrvo_add_fuzz_checks(agent_fuzz_checks SOURCES fuzz/agent_fuzz_checks.cpp LIBS agent_node)
if(HRVO_BUILD_FUZZERS)
  hrvo_add_fuzzer(agent_config_fuzz SOURCES fuzz/agent_config_fuzz.cpp LIBS agent_fuzz_checks
                  DICT ${HRVO_FUZZ_YAML_DICT} SEEDS ${PROJECT_SOURCE_DIR}/config/agent)
  hrvo_add_fuzzer(agent_core_fuzz SOURCES fuzz/agent_core_fuzz.cpp LIBS agent_fuzz_checks)
endif()
if(HRVO_BUILD_TESTS)
  hrvo_add_test(agent_test SOURCES test/agent_config_test.cpp
                test/agent_fuzz_test.cpp LIBS agent_node agent_fuzz_checks)
  target_compile_definitions(agent_test PRIVATE HRVO_DDS_QOS_FILE="${HRVO_DDS_QOS_FILE}")
endif()
if(HRVO_BUILD_BENCHMARKS)
  hrvo_add_benchmark(agent_bench SOURCES bench/agent_bench.cpp LIBS hrvo::agent_core hrvo::dds)
  target_compile_definitions(agent_bench PRIVATE HRVO_DDS_QOS_FILE="${HRVO_DDS_QOS_FILE}")
endif()

install(TARGETS hrvo-agent COMPONENT hrvo_agent)
