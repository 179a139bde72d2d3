# SPDX-License-Identifier: Apache-2.0
# hrvo::world: the simulated ground truth a scenario describes (World) and the run metrics
# measured on it (MetricsRecorder, the metrics JSON, the trace CSV).
find_package(nlohmann_json 3.11 REQUIRED)

add_library(hrvo_world src/world.cpp src/metrics.cpp)
add_library(hrvo::world ALIAS hrvo_world)
target_include_directories(hrvo_world PUBLIC include)
target_link_libraries(hrvo_world PUBLIC hrvo::arena hrvo::config hrvo::kinematics nlohmann_json::nlohmann_json)
hrvo_target_warnings(hrvo_world)

if(HRVO_BUILD_TESTS)
  hrvo_add_test(world_test SOURCES test/world_test.cpp test/metrics_test.cpp LIBS hrvo::world)
endif()
