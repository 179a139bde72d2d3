# SPDX-License-Identifier: Apache-2.0
# hrvo::cli: what every executable's command line shares (CLI11): option checks that say their
# rule in words, one parse that turns --help into exit 0 and a bad argument into one line on
# stderr and exit 2, and the services' --log-level.
find_package(CLI11 REQUIRED)

add_library(hrvo_cli
  src/command_line.cpp
  src/log_level_option.cpp
  src/validators.cpp
)
add_library(hrvo::cli ALIAS hrvo_cli)
target_include_directories(hrvo_cli PUBLIC include)
target_link_libraries(hrvo_cli PUBLIC CLI11::CLI11 hrvo::log)
hrvo_target_warnings(hrvo_cli)

if(HRVO_BUILD_TESTS)
  hrvo_add_test(cli_test
    SOURCES test/command_line_test.cpp test/log_level_option_test.cpp test/validators_test.cpp
    LIBS hrvo::cli)
endif()
