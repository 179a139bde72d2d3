# SPDX-License-Identifier: Apache-2.0
# hrvo-ctl: the operator's tool (estop, goal, status, echo). ctl_core is what needs no DDS
# participant (settings, the status table, samples as JSON); ctl_commands and main the DDS side.

find_package(nlohmann_json 3.11 REQUIRED)

add_library(ctl_core ctl_config.cpp ctl_json.cpp lab_status.cpp)
add_library(hrvo::ctl_core ALIAS ctl_core)
target_include_directories(ctl_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ctl_core PUBLIC hrvo::dds hrvo::msgs nlohmann_json::nlohmann_json
                               PRIVATE hrvo::config)
hrvo_target_warnings(ctl_core)

add_executable(hrvo-ctl main.cpp ctl_commands.cpp)
target_link_libraries(hrvo-ctl PRIVATE hrvo::ctl_core hrvo::dds hrvo::base hrvo::cli
                                       Threads::Threads)
hrvo_target_warnings(hrvo-ctl)

if(HRVO_BUILD_TESTS)
  hrvo_add_test(ctl_test SOURCES test/ctl_test.cpp LIBS hrvo::ctl_core)
  target_compile_definitions(ctl_test PRIVATE
    HRVO_CTL_CONFIG="${PROJECT_SOURCE_DIR}/config/ctl/ctl.yaml")
endif()

install(TARGETS hrvo-ctl COMPONENT hrvo_ctl)
