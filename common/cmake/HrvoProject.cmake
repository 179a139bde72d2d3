# SPDX-License-Identifier: Apache-2.0
# Project-wide helpers: one warnings policy and one sanitizer switch for every target.

include(GNUInstallDirs)

set(_hrvo_known_sanitizers "" address undefined thread "address,undefined")
if(NOT HRVO_SANITIZER IN_LIST _hrvo_known_sanitizers)
  message(FATAL_ERROR "HRVO_SANITIZER='${HRVO_SANITIZER}' is not one of: address, undefined, thread, address,undefined (or empty)")
endif()
if(HRVO_SANITIZER)
  add_compile_options(-fsanitize=${HRVO_SANITIZER} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${HRVO_SANITIZER})
endif()

# Fuzz builds: every target gets libFuzzer's coverage instrumentation, so that a fuzzer sees the
# code it tests, and ASan + UBSan unless another sanitizer was asked for.
if(HRVO_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HRVO_BUILD_FUZZERS=ON needs clang (CMAKE_CXX_COMPILER_ID is ${CMAKE_CXX_COMPILER_ID})")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
  if(NOT HRVO_SANITIZER)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
    add_link_options(-fsanitize=address,undefined)
  endif()
  # One line per fuzzer for tests/fuzz/run_fuzzers.sh: name|executable|dictionary|seed dirs (comma-separated).
  set(HRVO_FUZZER_MANIFEST ${CMAKE_BINARY_DIR}/fuzzers.txt)
  file(WRITE ${HRVO_FUZZER_MANIFEST} "")
endif()

# The dictionary of every fuzzer whose input is YAML.
set(HRVO_FUZZ_YAML_DICT ${PROJECT_SOURCE_DIR}/tests/support/fuzz/yaml.dict)

# hrvo_add_fuzz_checks(<name> SOURCES ... LIBS ... [PRIVATE_LIBS ...] [PRIVATE_INCLUDES ...]):
# the checks a component's seeded fuzz test and its libFuzzer targets share: a library with the
# component's fuzz/ directory public, hrvo::fuzz_support (tests/support/fuzz), and
# HRVO_CONFIG_DIR for the shipped seeds. Only when tests or fuzzers are built.
function(hrvo_add_fuzz_checks name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PRIVATE_LIBS;PRIVATE_INCLUDES" ${ARGN})
  if(NOT (HRVO_BUILD_TESTS OR HRVO_BUILD_FUZZERS))
    return()
  endif()
  add_library(${name} ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
  if(ARG_PRIVATE_INCLUDES)
    target_include_directories(${name} PRIVATE ${ARG_PRIVATE_INCLUDES})
  endif()
  target_link_libraries(${name} PUBLIC ${ARG_LIBS} hrvo::fuzz_support)
  if(ARG_PRIVATE_LIBS)
    target_link_libraries(${name} PRIVATE ${ARG_PRIVATE_LIBS})
  endif()
  target_compile_definitions(${name} PRIVATE HRVO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  hrvo_target_warnings(${name})
endfunction()

# hrvo_add_fuzzer(<name> SOURCES ... LIBS ... [DICT file] [SEEDS dir...]): a libFuzzer target,
# listed in the fuzzer manifest with its dictionary and seed corpus directories.
function(hrvo_add_fuzzer name)
  cmake_parse_arguments(ARG "" "DICT" "SOURCES;LIBS;SEEDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  hrvo_target_warnings(${name})
  list(JOIN ARG_SEEDS "," seeds)
  file(APPEND ${HRVO_FUZZER_MANIFEST}
       "${name}|${CMAKE_CURRENT_BINARY_DIR}/${name}|${ARG_DICT}|${seeds}\n")
endfunction()

# hrvo_target_warnings(<target>): the warning set of every project target.
function(hrvo_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wnull-dereference)
  if(HRVO_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(HRVO_SANITIZER)
    # GCC's flow analysis under sanitizers reports std::optional<Eigen::Vector2d> copies as
    # maybe-uninitialized (false positives); the release build keeps the warning.
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()

# A sanitizer report fails a test even when the process exits 0. One alternation, not a list:
# gtest_discover_tests keeps only the first element of a list-valued property.
set(HRVO_SANITIZER_FAIL_REGEX
    "ERROR: AddressSanitizer|runtime error:|ERROR: LeakSanitizer|WARNING: ThreadSanitizer")

# hrvo_add_test(<name> SOURCES ... LIBS ... [LABEL label]): one gtest binary per component, its
# tests labelled `unit` unless told otherwise.
function(hrvo_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  hrvo_target_warnings(${name})
  set(label unit)
  if(ARG_LABEL)
    set(label ${ARG_LABEL})
  endif()
  gtest_discover_tests(${name}
    PROPERTIES LABELS ${label} FAIL_REGULAR_EXPRESSION "${HRVO_SANITIZER_FAIL_REGEX}"
    DISCOVERY_TIMEOUT 60)
endfunction()

# hrvo_add_benchmark(<name> SOURCES ... LIBS ...): Google Benchmark binaries print numbers, never fail a build.
function(hrvo_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  hrvo_target_warnings(${name})
endfunction()

# hrvo_install_library(<target> EXPORT_NAME <name>): <target> and the headers under its include/
# installed into the hrvo CMake package (HrvoPackage.cmake), where find_package(hrvo) gives it as
# hrvo::<name>, component hrvo_dev. For the DDS-free libraries only: the package needs Eigen
# alone. The target's include directory must be $<BUILD_INTERFACE:...>$<INSTALL_INTERFACE:...>.
function(hrvo_install_library target)
  cmake_parse_arguments(ARG "" "EXPORT_NAME" "" ${ARGN})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${ARG_EXPORT_NAME})
  install(TARGETS ${target} EXPORT hrvoTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT hrvo_dev
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT hrvo_dev)
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          COMPONENT hrvo_dev)
endfunction()
