# SPDX-License-Identifier: Apache-2.0
add_library(hrvo_estimation src/kalman_filter.cpp)
add_library(hrvo::estimation ALIAS hrvo_estimation)
target_include_directories(hrvo_estimation PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(hrvo_estimation PUBLIC cxx_std_20)
target_link_libraries(hrvo_estimation PUBLIC hrvo::base Eigen3::Eigen)
hrvo_target_warnings(hrvo_estimation)
# In the hrvo CMake package (find_package(hrvo)) as hrvo::estimation.
hrvo_install_library(hrvo_estimation EXPORT_NAME estimation)

if(HRVO_BUILD_TESTS)
  hrvo_add_test(estimation_test SOURCES test/kalman_filter_test.cpp LIBS hrvo::estimation)
endif()
