# SPDX-License-Identifier: Apache-2.0
# The hrvo CMake package: `find_package(hrvo CONFIG REQUIRED)` in another project gives the
# libraries installed with hrvo_install_library (hrvo::base, hrvo::hrvo, hrvo::kinematics,
# hrvo::estimation, hrvo::agent_core) under <prefix>/lib/cmake/hrvo, component hrvo_dev.
# Included by the top-level CMakeLists.txt after those libraries.
include(CMakePackageConfigHelpers)

set(HRVO_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/hrvo CACHE STRING
    "Where hrvoConfig.cmake is installed, relative to the install prefix")

install(EXPORT hrvoTargets
        NAMESPACE hrvo::
        DESTINATION ${HRVO_INSTALL_CMAKEDIR}
        COMPONENT hrvo_dev)

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/hrvoConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/hrvoConfig.cmake
                              INSTALL_DESTINATION ${HRVO_INSTALL_CMAKEDIR})
# 0.y.z: a minor version may break the API.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hrvoConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION}
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hrvoConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/hrvoConfigVersion.cmake
        DESTINATION ${HRVO_INSTALL_CMAKEDIR}
        COMPONENT hrvo_dev)
