# SPDX-License-Identifier: Apache-2.0
# hrvo::dds_settings: the `dds:` section of a service's YAML and the HRVO_DDS_* environment read
# strictly into a ParticipantConfig (namespace hrvo::dds), and the errors of hrvo::dds. No Fast
# DDS: the simulator's and the lab's cores read these settings without linking it; hrvo::dds
# creates participants from them.
add_library(hrvo_dds_settings src/participant_config.cpp)
add_library(hrvo::dds_settings ALIAS hrvo_dds_settings)
target_include_directories(hrvo_dds_settings PUBLIC include)
target_link_libraries(hrvo_dds_settings
  PUBLIC hrvo::config
  PRIVATE yaml-cpp
)
hrvo_target_warnings(hrvo_dds_settings)

if(HRVO_BUILD_TESTS)
  hrvo_add_test(dds_settings_test SOURCES test/participant_config_test.cpp
    LIBS hrvo::dds_settings yaml-cpp)
endif()
