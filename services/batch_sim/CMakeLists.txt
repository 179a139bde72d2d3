# SPDX-License-Identifier: Apache-2.0
add_library(batch_sim_core batch_sim_core.cpp)
add_library(hrvo::batch_sim_core ALIAS batch_sim_core)
target_include_directories(batch_sim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(batch_sim_core PUBLIC hrvo::world hrvo::estimation hrvo::hrvo hrvo::config
                                            hrvo::kinematics hrvo::agent_core)
hrvo_target_warnings(batch_sim_core)

add_executable(hrvo-sim main.cpp)
target_link_libraries(hrvo-sim PRIVATE hrvo::batch_sim_core hrvo::sys hrvo::base hrvo::cli hrvo::log)
hrvo_target_warnings(hrvo-sim)
install(TARGETS hrvo-sim COMPONENT hrvo_sim)

if(HRVO_BUILD_TESTS)
  hrvo_add_test(batch_sim_test SOURCES test/batch_sim_test.cpp LIBS hrvo::batch_sim_core)
  target_compile_definitions(batch_sim_test PRIVATE HRVO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  # Random rooms and jittered circles, ~300 runs: seconds, so with the shipped scenarios.
  hrvo_add_test(generated_scenes_test SOURCES test/generated_scenes_test.cpp
                LIBS hrvo::batch_sim_core LABEL scenario)
endif()
