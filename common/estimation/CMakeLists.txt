# SPDX-License-Identifier: Apache-2.0
add_library(hrvo_estimation src/kalman_filter.cpp)
add_library(hrvo::estimation ALIAS hrvo_estimation)
target_include_directories(hrvo_estimation PUBLIC include)
target_link_libraries(hrvo_estimation PUBLIC hrvo::base Eigen3::Eigen)
hrvo_target_warnings(hrvo_estimation)

if(HRVO_BUILD_TESTS)
  hrvo_add_test(estimation_test SOURCES test/kalman_filter_test.cpp LIBS hrvo::estimation)
endif()
