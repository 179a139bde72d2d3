// SPDX-License-Identifier: Apache-2.0
#include "hrvo/cli/validators.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>
#include <system_error>
#include <utility>

namespace hrvo::cli {
namespace {

struct Bound {
  double value = 0.0;
  bool inclusive = true;
};

/// 5, 0.1, 1000000: whole numbers without exponent, others in the shortest exact form.
std::string numberText(double value) {
  char text[32];
  std::to_chars_result end{};
  if (value == std::floor(value) && std::abs(value) < 1e15) {
    end = std::to_chars(text, text + sizeof text, static_cast<long long>(value));
  } else {
    end = std::to_chars(text, text + sizeof text, value);
  }
  return std::string(text, end.ptr);
}

/// ">= 0", "> 0", "[0, 5]", "(0, 100]".
std::string rangeText(std::optional<Bound> low, std::optional<Bound> high) {
  if (low && high) {
    return std::string(low->inclusive ? "[" : "(") + numberText(low->value) + ", " +
           numberText(high->value) + (high->inclusive ? "]" : ")");
  }
  if (low) return std::string(low->inclusive ? ">= " : "> ") + numberText(low->value);
  if (high) return std::string(high->inclusive ? "<= " : "< ") + numberText(high->value);
  return "finite";
}

bool within(double value, std::optional<Bound> low, std::optional<Bound> high) {
  if (low && !(low->inclusive ? value >= low->value : value > low->value)) return false;
  if (high && !(high->inclusive ? value <= high->value : value < high->value)) return false;
  return true;
}

template <typename Number>
std::optional<Number> readWhole(const std::string& text) {
  Number value{};
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || stop != end) return std::nullopt;
  return value;
}

std::string gotText(const std::string& text) { return " (got '" + text + "')"; }

CLI::Validator number(std::optional<Bound> low, std::optional<Bound> high) {
  const std::string range = rangeText(low, high);
  const std::string words = !low && !high ? "a finite number"
                            : low && high ? "a number in " + range
                                          : "a number " + range;
  return CLI::Validator(
      [=](std::string& text) {
        const std::optional<double> value = readWhole<double>(text);
        if (value && std::isfinite(*value) && within(*value, low, high)) return std::string();
        return "expected " + words + gotText(text);
      },
      range);
}

}  // namespace

CLI::Validator finiteNumber() { return number(std::nullopt, std::nullopt); }

CLI::Validator numberAtLeast(double min) { return number(Bound{min, true}, std::nullopt); }

CLI::Validator numberAbove(double min) { return number(Bound{min, false}, std::nullopt); }

CLI::Validator numberIn(double min, double max) {
  return number(Bound{min, true}, Bound{max, true});
}

CLI::Validator numberAboveAtMost(double min, double max) {
  return number(Bound{min, false}, Bound{max, true});
}

CLI::Validator integerIn(long long min, long long max) {
  const std::string range = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
  return CLI::Validator(
      [=](std::string& text) {
        const std::optional<long long> value = readWhole<long long>(text);
        if (!value || *value < min || *value > max) {
          return "expected an integer in " + range + gotText(text);
        }
        // CLI11's own conversion reads "010" as octal: hand it the decimal it was.
        text = std::to_string(*value);
        return std::string();
      },
      range);
}

CLI::Validator nonNegativeInteger() {
  return CLI::Validator(
      [](std::string& text) {
        // A leading '-' fails here: CLI11 alone would wrap "-3" around to 2^64 - 3.
        const std::optional<std::uint64_t> value = readWhole<std::uint64_t>(text);
        if (!value) return "expected a non-negative integer" + gotText(text);
        text = std::to_string(*value);
        return std::string();
      },
      ">= 0");
}

CLI::Validator oneOf(std::vector<std::string> names) {
  std::string words;
  std::string choices;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) words += i + 1 == names.size() ? " or " : ", ";
    words += names[i];
    choices += (i > 0 ? "|" : "") + names[i];
  }
  return CLI::Validator(
      [names = std::move(names), words](std::string& text) {
        for (const std::string& name : names) {
          if (text == name) return std::string();
        }
        return "expected " + words + gotText(text);
      },
      choices);
}

}  // namespace hrvo::cli
