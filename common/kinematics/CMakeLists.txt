# SPDX-License-Identifier: Apache-2.0
add_library(hrvo_kinematics src/differential_drive.cpp)
add_library(hrvo::kinematics ALIAS hrvo_kinematics)
target_include_directories(hrvo_kinematics PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(hrvo_kinematics PUBLIC cxx_std_20)
target_link_libraries(hrvo_kinematics PUBLIC Eigen3::Eigen)
hrvo_target_warnings(hrvo_kinematics)
# In the hrvo CMake package (find_package(hrvo)) as hrvo::kinematics.
hrvo_install_library(hrvo_kinematics EXPORT_NAME kinematics)

if(HRVO_BUILD_TESTS)
  hrvo_add_test(kinematics_test SOURCES test/differential_drive_test.cpp LIBS hrvo::kinematics)
endif()
