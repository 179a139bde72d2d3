// SPDX-License-Identifier: Apache-2.0
#include "hrvo/log/log.h"

#include <spdlog/logger.h>
#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/sinks/stdout_sinks.h>

#include <algorithm>
#include <mutex>
#include <utility>

#include "hrvo/log/rate_limiter.h"

namespace hrvo::log {
namespace {

spdlog::level::level_enum toSpdlog(Level level) {
  switch (level) {
    case Level::kTrace:
      return spdlog::level::trace;
    case Level::kDebug:
      return spdlog::level::debug;
    case Level::kInfo:
      return spdlog::level::info;
    case Level::kWarn:
      return spdlog::level::warn;
    case Level::kError:
      return spdlog::level::err;
    case Level::kOff:
      break;
  }
  return spdlog::level::off;
}

Level fromSpdlog(spdlog::level::level_enum level) {
  switch (level) {
    case spdlog::level::trace:
      return Level::kTrace;
    case spdlog::level::debug:
      return Level::kDebug;
    case spdlog::level::info:
      return Level::kInfo;
    case spdlog::level::warn:
      return Level::kWarn;
    case spdlog::level::err:
    case spdlog::level::critical:
      return Level::kError;
    default:
      return Level::kOff;
  }
}

/// %* in the pattern: the level as --log-level names it ("warn"; spdlog's own says "warning").
class LevelNameFlag : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg& message, const std::tm& /*time*/,
              spdlog::memory_buf_t& out) override {
    const std::string_view name = levelName(fromSpdlog(message.level));
    out.append(name.data(), name.data() + name.size());
  }
  [[nodiscard]] std::unique_ptr<custom_flag_formatter> clone() const override {
    return std::make_unique<LevelNameFlag>();
  }
};

/// One event, one line.
std::string oneLine(std::string_view message) {
  std::string line(message);
  std::replace(line.begin(), line.end(), '\n', ' ');
  std::replace(line.begin(), line.end(), '\r', ' ');
  return line;
}

}  // namespace

std::optional<Level> parseLevel(std::string_view name) {
  for (std::size_t i = 0; i < kLevelNames.size(); ++i) {
    if (name == kLevelNames[i]) return static_cast<Level>(i);
  }
  return std::nullopt;
}

std::string_view levelName(Level level) { return kLevelNames[static_cast<std::size_t>(level)]; }

struct Logger::Impl {
  std::shared_ptr<spdlog::logger> logger;
  Clocks clocks;
  std::mutex limiter_mutex;
  RateLimiter limiter;  // guarded by limiter_mutex

  void write(Level level, std::string_view message) {
    const std::string line = oneLine(message);
    logger->log(clocks.wall(), spdlog::source_loc{}, toSpdlog(level), line);
  }
};

Logger::Logger(std::string service, Level level, std::ostream* out, Clocks clocks)
    : impl_(std::make_unique<Impl>()) {
  spdlog::sink_ptr sink;
  if (out != nullptr) {
    sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(*out, /*force_flush=*/true);
  } else {
    sink = std::make_shared<spdlog::sinks::stderr_sink_mt>();  // flushes every line
  }
  auto formatter =
      std::make_unique<spdlog::pattern_formatter>(spdlog::pattern_time_type::utc, "\n");
  formatter->add_flag<LevelNameFlag>('*').set_pattern("%Y-%m-%dT%H:%M:%S.%eZ %n [%*] %v");
  sink->set_formatter(std::move(formatter));
  impl_->logger = std::make_shared<spdlog::logger>(std::move(service), std::move(sink));
  impl_->logger->set_level(toSpdlog(level));
  impl_->clocks = std::move(clocks);
}

Logger::~Logger() = default;

void Logger::setLevel(Level level) { impl_->logger->set_level(toSpdlog(level)); }

Level Logger::level() const { return fromSpdlog(impl_->logger->level()); }

bool Logger::enabled(Level level) const {
  return level != Level::kOff && impl_->logger->should_log(toSpdlog(level));
}

void Logger::log(Level level, std::string_view message) {
  if (enabled(level)) impl_->write(level, message);
}

void Logger::logLimited(Level level, std::string_view key,
                        std::chrono::steady_clock::duration period, std::string_view message) {
  if (!enabled(level)) return;  // a filtered event is not held back either: nobody would see it
  std::optional<std::uint64_t> held_back;
  {
    const std::lock_guard lock(impl_->limiter_mutex);
    held_back = impl_->limiter.admit(key, period, impl_->clocks.steady());
  }
  if (!held_back) return;
  if (*held_back == 0) {
    impl_->write(level, message);
  } else {
    impl_->write(level,
                 std::string(message) + " (" + std::to_string(*held_back) + " more suppressed)");
  }
}

namespace {

std::unique_ptr<Logger>& processLoggerSlot() {
  static std::unique_ptr<Logger> logger = std::make_unique<Logger>("hrvo", Level::kInfo);
  return logger;
}

}  // namespace

Logger& processLogger() { return *processLoggerSlot(); }

void configure(std::string service, Level level) {
  processLoggerSlot() = std::make_unique<Logger>(std::move(service), level);
}

}  // namespace hrvo::log
