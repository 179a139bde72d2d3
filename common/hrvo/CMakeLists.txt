# SPDX-License-Identifier: Apache-2.0
add_library(hrvo_core
  src/velocity_obstacle.cpp
  src/velocity_solver.cpp
  src/neighbor_index.cpp
  src/planner.cpp
  src/half_plane_program.cpp
  src/unseen_neighbor.cpp
)
add_library(hrvo::hrvo ALIAS hrvo_core)
target_include_directories(hrvo_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(hrvo_core PUBLIC cxx_std_20)
target_link_libraries(hrvo_core PUBLIC Eigen3::Eigen)
hrvo_target_warnings(hrvo_core)
# In the hrvo CMake package (find_package(hrvo)) as hrvo::hrvo.
hrvo_install_library(hrvo_core EXPORT_NAME hrvo)

if(HRVO_BUILD_TESTS)
  hrvo_add_test(hrvo_test
    SOURCES test/velocity_obstacle_test.cpp test/velocity_solver_test.cpp
            test/neighbor_index_test.cpp test/solver_property_test.cpp
            test/half_plane_program_test.cpp test/unseen_neighbor_test.cpp
            test/wall_obstacle_test.cpp
    LIBS hrvo::hrvo hrvo::arena)
endif()

if(HRVO_BUILD_BENCHMARKS)
  hrvo_add_benchmark(hrvo_bench SOURCES bench/solver_bench.cpp LIBS hrvo::hrvo)
  hrvo_add_benchmark(hrvo_step_bench SOURCES bench/step_bench.cpp LIBS hrvo::hrvo)
endif()
