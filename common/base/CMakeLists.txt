# SPDX-License-Identifier: Apache-2.0
# Header-only basics every library may use: the one assert macro and the guard of every main.
add_library(hrvo_base INTERFACE)
add_library(hrvo::base ALIAS hrvo_base)
target_include_directories(hrvo_base INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(hrvo_base INTERFACE cxx_std_20)
# In the hrvo CMake package (find_package(hrvo)) as hrvo::base.
hrvo_install_library(hrvo_base EXPORT_NAME base)
