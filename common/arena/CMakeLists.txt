# SPDX-License-Identifier: Apache-2.0
# hrvo::arena: the static map (an arena polygon, obstacle polygons), its geometry (validation,
# clearance, the walls as segments for the planner) and the routes through it (Roadmap).
add_library(hrvo_arena src/static_map.cpp src/roadmap.cpp)
add_library(hrvo::arena ALIAS hrvo_arena)
target_include_directories(hrvo_arena PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(hrvo_arena PUBLIC cxx_std_20)
target_link_libraries(hrvo_arena PUBLIC hrvo::hrvo)
hrvo_target_warnings(hrvo_arena)
# In the hrvo CMake package (find_package(hrvo)) as hrvo::arena.
hrvo_install_library(hrvo_arena EXPORT_NAME arena)

if(HRVO_BUILD_TESTS)
  hrvo_add_test(arena_test SOURCES test/static_map_test.cpp test/roadmap_test.cpp LIBS hrvo::arena)
endif()
