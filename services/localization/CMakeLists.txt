# SPDX-License-Identifier: Apache-2.0
# hrvo-localization: camera frames -> AprilTag -> floor poses -> Kalman filter -> RobotState.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)

# The logic: no DDS, threads or clock.
add_library(localization_core localization_core.cpp calibration.cpp scan_plan.cpp tag_contrast.cpp
  lighting_report.cpp)
add_library(hrvo::localization_core ALIAS localization_core)
target_include_directories(localization_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(localization_core
  PUBLIC hrvo::base hrvo::vision hrvo::estimation hrvo::kinematics Eigen3::Eigen
  PRIVATE opencv_calib3d)
hrvo_target_warnings(localization_core)

add_library(localization_node localization_node.cpp localization_config.cpp)
target_link_libraries(localization_node
  PUBLIC localization_core hrvo::dds hrvo::config
  PRIVATE yaml-cpp opencv_videoio opencv_imgproc hrvo::log)
hrvo_target_warnings(localization_node)

add_executable(hrvo-localization main.cpp)
target_link_libraries(hrvo-localization PRIVATE localization_node hrvo::base hrvo::cli hrvo::log)
hrvo_target_warnings(hrvo-localization)

add_executable(hrvo-localization-calibrate calibrate_main.cpp)
target_link_libraries(hrvo-localization-calibrate
  PRIVATE localization_node hrvo::base hrvo::cli hrvo::log opencv_imgcodecs opencv_imgproc)
hrvo_target_warnings(hrvo-localization-calibrate)

hrvo_add_fuzz_checks(localization_fuzz_checks SOURCES fuzz/localization_fuzz_checks.cpp LIBS localization_node)
if(HRVO_BUILD_FUZZERS)
  hrvo_add_fuzzer(localization_config_fuzz SOURCES fuzz/localization_config_fuzz.cpp LIBS localization_fuzz_checks
                  DICT ${HRVO_FUZZ_YAML_DICT} SEEDS ${PROJECT_SOURCE_DIR}/config/localization)
  hrvo_add_fuzzer(localization_core_fuzz SOURCES fuzz/localization_core_fuzz.cpp LIBS localization_fuzz_checks)
endif()
if(HRVO_BUILD_TESTS)
  hrvo_add_test(localization_fuzz_test SOURCES test/localization_fuzz_test.cpp LIBS localization_fuzz_checks)
endif()
if(HRVO_BUILD_TESTS)
  hrvo_add_test(localization_test
    SOURCES test/localization_core_test.cpp test/localization_config_test.cpp
            test/calibration_test.cpp test/scan_plan_test.cpp test/localization_light_test.cpp
    LIBS localization_node hrvo::config)
  target_compile_definitions(localization_test PRIVATE
    HRVO_DDS_QOS_FILE="${HRVO_DDS_QOS_FILE}"
    HRVO_LOCALIZATION_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config/localization"
    HRVO_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/config/scenarios")
endif()
if(HRVO_BUILD_BENCHMARKS)
  hrvo_add_benchmark(localization_bench SOURCES bench/localization_bench.cpp
                     LIBS localization_node)
  target_compile_definitions(localization_bench PRIVATE HRVO_DDS_QOS_FILE="${HRVO_DDS_QOS_FILE}")
  # Prints a recall-per-gain table (README "Lighting"); a plain main, no Google Benchmark loop.
  hrvo_add_benchmark(localization_light_bench SOURCES bench/light_bench.cpp LIBS localization_core)
endif()

install(TARGETS hrvo-localization hrvo-localization-calibrate COMPONENT hrvo_localization)
