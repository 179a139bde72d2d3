# SPDX-License-Identifier: Apache-2.0
# hrvo::sys: POSIX plumbing every service shares: UniqueFd (serial links, signalfd, eventfd,
# inotify, lock files), child processes, the atomic output file, free space and where an
# installed executable finds its configs. The C library only.
add_library(hrvo_sys
  src/child_process.cpp
  src/free_space.cpp
  src/install_layout.cpp
  src/output_file.cpp
  src/unique_fd.cpp
)
add_library(hrvo::sys ALIAS hrvo_sys)
target_include_directories(hrvo_sys PUBLIC include)
target_compile_features(hrvo_sys PUBLIC cxx_std_20)
hrvo_target_warnings(hrvo_sys)

if(HRVO_BUILD_TESTS)
  hrvo_add_test(sys_test SOURCES test/sys_test.cpp test/child_process_test.cpp LIBS hrvo::sys)
endif()
