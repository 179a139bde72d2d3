# SPDX-License-Identifier: Apache-2.0
# hrvo::serial: POSIX serial links (termios raw 8N1, non-blocking I/O that tells a hang-up from
# other errors) and pseudo-terminals for emulated robots. The C library only; no DDS.

add_library(hrvo_serial
  src/serial_port.cpp
  src/pseudo_terminal.cpp
)
add_library(hrvo::serial ALIAS hrvo_serial)
target_include_directories(hrvo_serial PUBLIC include)
target_link_libraries(hrvo_serial PUBLIC hrvo::sys)  # descriptors are sys::UniqueFd
target_compile_features(hrvo_serial PUBLIC cxx_std_20)
hrvo_target_warnings(hrvo_serial)

if(HRVO_BUILD_TESTS)
  hrvo_add_test(serial_test SOURCES test/serial_test.cpp LIBS hrvo::serial)
endif()
