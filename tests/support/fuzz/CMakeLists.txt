# SPDX-License-Identifier: Apache-2.0
# hrvo::fuzz_support (test support, not a runtime library): what the seeded random tests and the
# libFuzzer targets of common/*/fuzz and services/*/fuzz share: a reader that turns fuzz bytes
# into hostile field values, a YAML text mutator and its dictionary (yaml.dict), and the checks
# every loader and core check reports through. Namespace hrvo::fuzz; the standard library only.
add_library(hrvo_fuzz_support
  src/checks.cpp
  src/fuzz_input.cpp
  src/yaml_mutator.cpp
)
add_library(hrvo::fuzz_support ALIAS hrvo_fuzz_support)
target_include_directories(hrvo_fuzz_support PUBLIC include)
hrvo_target_warnings(hrvo_fuzz_support)

if(HRVO_BUILD_TESTS)
  hrvo_add_test(fuzz_support_test SOURCES test/fuzz_support_test.cpp LIBS hrvo::fuzz_support)
endif()
