# SPDX-License-Identifier: Apache-2.0
# The robot agent's decision, free of DDS: the agent process and the batch simulator both run it.
add_library(hrvo_agent_core src/agent_core.cpp)
add_library(hrvo::agent_core ALIAS hrvo_agent_core)
target_include_directories(hrvo_agent_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(hrvo_agent_core PUBLIC cxx_std_20)
target_link_libraries(hrvo_agent_core PUBLIC hrvo::base hrvo::hrvo hrvo::arena hrvo::kinematics Eigen3::Eigen)
hrvo_target_warnings(hrvo_agent_core)
# In the hrvo CMake package (find_package(hrvo)) as hrvo::agent_core.
hrvo_install_library(hrvo_agent_core EXPORT_NAME agent_core)

if(HRVO_BUILD_TESTS)
  hrvo_add_test(agent_core_test SOURCES test/agent_core_test.cpp LIBS hrvo::agent_core)
endif()
