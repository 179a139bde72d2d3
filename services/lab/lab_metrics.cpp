// SPDX-License-Identifier: Apache-2.0
#include "lab_metrics.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace hrvo::lab {
namespace {

// Splits a CSV file into rows of `columns` fields, checking the header.
class CsvReader {
 public:
  // NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a swap fails every header check.
  CsvReader(const std::string& text, std::string origin, const std::string& header)
      : in_(text), origin_(std::move(origin)) {
    std::string first;
    std::getline(in_, first);
    ++line_;
    if (first != header) fail("expected the header '" + header + "' (got '" + first + "')");
    columns_ = static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) + 1;
  }

  bool next(std::vector<std::string>& fields) {
    std::string row;
    while (std::getline(in_, row)) {
      ++line_;
      if (row.empty()) continue;
      fields.clear();
      std::size_t begin = 0;
      for (;;) {
        const std::size_t comma = row.find(',', begin);
        fields.push_back(row.substr(begin, comma - begin));
        if (comma == std::string::npos) break;
        begin = comma + 1;
      }
      if (fields.size() != columns_) {
        fail("expected " + std::to_string(columns_) + " fields (got '" + row + "')");
      }
      return true;
    }
    return false;
  }

  std::int64_t integer(const std::string& field) const {
    std::int64_t value = 0;
    const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (error != std::errc() || end != field.data() + field.size()) {
      fail("expected an integer (got '" + field + "')");
    }
    return value;
  }

  double number(const std::string& field) const {
    double value = 0.0;
    const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (error != std::errc() || end != field.data() + field.size() || !std::isfinite(value)) {
      fail("expected a finite number (got '" + field + "')");
    }
    return value;
  }

  [[noreturn]] void fail(const std::string& problem) const {
    throw std::runtime_error(origin_ + ": line " + std::to_string(line_) + ": " + problem);
  }

 private:
  std::istringstream in_;
  std::string origin_;
  std::size_t columns_ = 0;
  int line_ = 0;
};

double quantile(const std::vector<double>& sorted, double q) {
  const double rank = q * static_cast<double>(sorted.size() - 1);
  const auto low = static_cast<std::size_t>(std::floor(rank));
  const std::size_t high = std::min(low + 1, sorted.size() - 1);
  return sorted[low] + (rank - static_cast<double>(low)) * (sorted[high] - sorted[low]);
}

}  // namespace

Distribution distributionOf(std::vector<double> values) {
  Distribution d;
  d.samples = values.size();
  if (values.empty()) return d;
  std::sort(values.begin(), values.end());
  d.p50 = quantile(values, 0.50);
  d.p95 = quantile(values, 0.95);
  d.p99 = quantile(values, 0.99);
  d.max = values.back();
  return d;
}

Distribution localizationError(const std::string& frame_truth_csv, const std::string& origin,
                               const std::vector<StateSample>& states) {
  std::map<std::pair<std::int64_t, int>, std::pair<double, double>> truth;
  CsvReader csv(frame_truth_csv, origin, kFrameTruthHeader);
  std::vector<std::string> f;
  while (csv.next(f)) {
    truth[{csv.integer(f[1]), static_cast<int>(csv.integer(f[3]))}] = {csv.number(f[4]),
                                                                       csv.number(f[5])};
  }
  std::vector<double> errors;
  for (const StateSample& state : states) {
    const auto found =
        truth.find({nanosSinceEpoch(state.capture), state.robot_id});
    if (found == truth.end()) continue;  // a frame before the mission
    errors.push_back(std::hypot(state.x - found->second.first, state.y - found->second.second));
  }
  return distributionOf(std::move(errors));
}

std::optional<WallTime> firstCapture(const std::string& frame_truth_csv, const std::string& origin) {
  CsvReader csv(frame_truth_csv, origin, kFrameTruthHeader);
  std::vector<std::string> f;
  std::optional<WallTime> first;
  while (csv.next(f)) {
    const WallTime stamp{Duration(csv.integer(f[1]))};
    if (!first || stamp < *first) first = stamp;
  }
  return first;
}

CommandLatency commandLatency(const std::string& command_log_csv, const std::string& origin,
                              std::optional<WallTime> since) {
  CsvReader csv(command_log_csv, origin, kCommandLogHeader);
  std::vector<std::string> f;
  std::vector<double> to_command;
  std::vector<double> to_bridge;
  std::set<std::pair<std::int64_t, std::int64_t>> seen;  // (robot, capture stamp)
  while (csv.next(f)) {
    const std::int64_t robot = csv.integer(f[0]);
    // In the log, 0 is an unset stamp (a stop sent before any state).
    const WallTime capture{Duration(csv.integer(f[2]))};
    const WallTime stamp{Duration(csv.integer(f[3]))};
    const WallTime received{Duration(csv.integer(f[4]))};
    if (!since || capture <= WallTime() || capture < *since) continue;  // no state, pre-mission
    // Only the command the state triggered: the agent's periodic repeats of it are not latency.
    if (!seen.insert({robot, nanosSinceEpoch(capture)}).second) continue;
    to_command.push_back(seconds(stamp - capture));
    to_bridge.push_back(seconds(received - capture));
  }
  return {distributionOf(std::move(to_command)), distributionOf(std::move(to_bridge))};
}

Distribution stateLatency(const std::vector<StateSample>& states, std::optional<WallTime> since) {
  std::vector<double> latencies;
  for (const StateSample& state : states) {
    if (!since || !state.received || state.capture < *since) continue;
    latencies.push_back(seconds(*state.received - state.capture));
  }
  return distributionOf(std::move(latencies));
}

}  // namespace hrvo::lab
