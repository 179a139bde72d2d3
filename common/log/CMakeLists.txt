# SPDX-License-Identifier: Apache-2.0
# hrvo::log: every service's log on stderr (spdlog): one line per event, "<time> <service>
# [<level>] <message>", a level set by --log-level, and rate-limited repeats.
find_package(spdlog 1.10 REQUIRED)

add_library(hrvo_log
  src/log.cpp
  src/rate_limiter.cpp
)
add_library(hrvo::log ALIAS hrvo_log)
target_include_directories(hrvo_log PUBLIC include)
target_link_libraries(hrvo_log PRIVATE spdlog::spdlog)
hrvo_target_warnings(hrvo_log)

if(HRVO_BUILD_TESTS)
  hrvo_add_test(log_test SOURCES test/log_test.cpp test/rate_limiter_test.cpp LIBS hrvo::log)
endif()
