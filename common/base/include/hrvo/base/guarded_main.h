// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdio>
#include <exception>

namespace hrvo::base {

/// Exit status of a program whose body let an exception escape.
inline constexpr int kExitUncaughtException = 1;

/// Runs a program's `body` (returning its exit status) so that no exception ends the program
/// through std::terminate: one that escapes — std::bad_alloc, a library's own error — becomes one
/// line on stderr, "<program>: <what>" (line breaks in it shown as spaces), and exit status
/// kExitUncaughtException. Exceptions thrown on other threads are not seen here.
template <typename Body>
int guardedMain(const char* program, Body&& body) noexcept {
  const auto report = [program](const char* what) {
    std::fprintf(stderr, "%s: ", program);
    for (const char* c = what; *c != '\0'; ++c) {
      std::fputc(*c == '\n' || *c == '\r' ? ' ' : *c, stderr);
    }
    std::fputc('\n', stderr);
  };
  try {
    return body();
  } catch (const std::exception& error) {
    report(error.what());
  } catch (...) {
    report("unknown exception");
  }
  return kExitUncaughtException;
}

}  // namespace hrvo::base
