// SPDX-License-Identifier: Apache-2.0
#include "hrvo/fuzz/yaml_mutator.h"

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace hrvo::fuzz {
namespace {

constexpr std::array<std::string_view, 40> kHostileScalars = {
    ".nan", ".NaN", ".inf", "-.inf", "+.inf", "1e999", "-1e999", "1e308", "-1e308", "4.9e-324",
    "-1", "0", "-0", "-0.0", "2147483648", "-2147483649", "99999999999999999999", "1e9",
    "0x10", "0o17", "1_000", "\"0.5\"", "'1'", "~", "null", "", "[]", "{}", "[1, 2, 3]",
    "[.nan, 0]", "{a: 1}", "yes", "on", "True", "!!str 3", "!!binary aGk=", "&anchor 1",
    "*anchor", R"("a\nb\tc\x01")", R"("\u00e9\U0001F600")"};

constexpr std::array<std::string_view, 12> kKeys = {
    "id", "radius", "robots", "dds", "camera", "domain_id", "profiles_file", R"("a\nb")",
    "? [1, 2]", "<<", "time_step", "unknown_key"};

std::vector<std::string> splitLines(std::string_view text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) {
      lines.emplace_back(text.substr(start));
      break;
    }
    lines.emplace_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i > 0) out += '\n';
    out += lines[i];
  }
  return out;
}

std::string deepNesting(FuzzInput& in) {
  static constexpr std::array<std::size_t, 4> kDepths = {8, 64, 600, 5000};
  const std::size_t depth = kDepths[in.index(kDepths.size())];
  if (in.flag()) return std::string(depth, '[') + "1" + std::string(depth, ']');
  std::string nested;
  for (std::size_t i = 0; i < depth; ++i) nested += "{a: ";
  nested += '1';
  nested += std::string(depth, '}');
  return nested;
}

std::string hostileValue(FuzzInput& in) {
  const std::uint8_t choice = in.byte();
  if (choice < 200) return std::string(kHostileScalars[choice % kHostileScalars.size()]);
  if (choice < 230) return deepNesting(in);
  return std::string(1 + in.index(4000), 'x');
}

/// Replaces one value of the line: what follows one of its ": " (or its "- ") up to the next
/// ',', '}' or ']' of a flow mapping, or to the end of the line.
void replaceValue(std::string& line, FuzzInput& in) {
  std::vector<std::size_t> starts;
  for (std::size_t at = line.find(": "); at != std::string::npos; at = line.find(": ", at + 1)) {
    starts.push_back(at + 2);
  }
  if (starts.empty()) {
    const std::size_t dash = line.find("- ");
    if (dash == std::string::npos) return;
    starts.push_back(dash + 2);
  }
  const std::size_t start = starts[in.index(starts.size())];
  std::size_t end = line.size();
  if (line[start] != '[' && line[start] != '{') {
    end = std::min(end, line.find_first_of(",}]", start));
  }
  line = line.substr(0, start) + hostileValue(in) + line.substr(end);
}

void renameKey(std::string& line, FuzzInput& in) {
  const std::size_t colon = line.find(':');
  if (colon == std::string::npos) return;
  std::size_t start = line.find_first_not_of(" -");
  if (start == std::string::npos || start >= colon) start = 0;
  line = line.substr(0, start) + std::string(kKeys[in.index(kKeys.size())]) + line.substr(colon);
}

}  // namespace

std::string mutateYaml(std::string_view text, FuzzInput& in) {
  std::vector<std::string> lines = splitLines(text);
  const std::size_t mutations = 1 + in.index(4);
  for (std::size_t m = 0; m < mutations && !lines.empty(); ++m) {
    const std::size_t at = in.index(lines.size());
    switch (in.index(10)) {
      case 0:
      case 1:
      case 2:
        replaceValue(lines[at], in);
        break;
      case 3:  // a duplicate key
        lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(at), lines[at]);
        break;
      case 4:
        lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(at));
        break;
      case 5:
        renameKey(lines[at], in);
        break;
      case 6:  // re-indent
        if (in.flag()) {
          lines[at].insert(0, 1 + in.index(3), ' ');
        } else if (!lines[at].empty() && lines[at][0] == ' ') {
          lines[at].erase(0, 1);
        }
        break;
      case 7:  // flip a byte
        if (!lines[at].empty()) {
          lines[at][in.index(lines[at].size())] = static_cast<char>(in.byte());
        }
        break;
      case 8: {  // move a line elsewhere
        std::string moved = lines[at];
        lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(at));
        lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(in.index(lines.size() + 1)),
                     moved);
        break;
      }
      default: {  // cut short
        std::string cut = joinLines(lines);
        cut.resize(in.index(cut.size() + 1));
        lines = splitLines(cut);
        break;
      }
    }
  }
  return joinLines(lines);
}

}  // namespace hrvo::fuzz
