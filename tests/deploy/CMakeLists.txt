# SPDX-License-Identifier: Apache-2.0
# The lab's systemd units (deploy/systemd) pass `systemd-analyze verify`, with the installed paths
# mapped to this build tree (verify_units.sh). Skipped when systemd-analyze is missing.
add_test(NAME deploy.systemd_units
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verify_units.sh
                 ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/systemd_units
                 $<TARGET_FILE:hrvo-localization> $<TARGET_FILE:hrvo-bridge>
                 $<TARGET_FILE:hrvo-agent>)
set_tests_properties(deploy.systemd_units PROPERTIES LABELS deploy TIMEOUT 60 SKIP_RETURN_CODE 77)

# Everything installed into a temporary prefix runs from there (hrvo-lab, hrvo-sim), and a small
# project links the HRVO core through find_package(hrvo) (install_package_test.sh, consumer/).
add_test(NAME deploy.install_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_package_test.sh
                 ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_package
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CXX_COMPILER} "${CMAKE_GENERATOR}")
set_tests_properties(deploy.install_package PROPERTIES LABELS deploy TIMEOUT 600)
