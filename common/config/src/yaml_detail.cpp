// SPDX-License-Identifier: Apache-2.0
#include "yaml_detail.h"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <system_error>

#include "hrvo/config/yaml_map.h"

namespace hrvo::config::detail {
namespace {

/// Longest rendering of an offending value in a message; longer ones end in "...".
constexpr std::size_t kMaxValueChars = 80;
/// Nesting depth beyond which a value is rendered as "..." (also guards recursive aliases).
constexpr int kMaxRenderDepth = 6;

constexpr std::string_view kPlainTag = "?";
constexpr std::string_view kFloatTag = "tag:yaml.org,2002:float";
constexpr std::string_view kIntTag = "tag:yaml.org,2002:int";
constexpr std::string_view kBoolTag = "tag:yaml.org,2002:bool";
/// yaml-cpp gives quoted and block scalars the non-specific tag "!".
constexpr std::string_view kQuotedTag = "!";

void appendEscaped(std::string& out, std::string_view text) {
  for (const char c : text) {
    switch (c) {
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          std::array<char, 8> hex{};
          std::snprintf(hex.data(), hex.size(), "\\x%02x", static_cast<unsigned>(c));
          out += hex.data();
        } else {
          out += c;
        }
    }
  }
}

void renderNode(std::string& out, const YAML::Node& node, int depth) {
  if (out.size() > kMaxValueChars) {
    return;
  }
  if (depth > kMaxRenderDepth) {
    out += "...";
    return;
  }
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      out += "null";
      return;
    case YAML::NodeType::Scalar:
      if (node.Tag() == kQuotedTag) {
        out += '"';
        appendEscaped(out, node.Scalar());
        out += '"';
      } else {
        appendEscaped(out, node.Scalar());
      }
      return;
    case YAML::NodeType::Sequence: {
      out += '[';
      bool first = true;
      for (const YAML::Node& element : node) {
        if (!first) {
          out += ", ";
        }
        first = false;
        renderNode(out, element, depth + 1);
        if (out.size() > kMaxValueChars) {
          return;
        }
      }
      out += ']';
      return;
    }
    case YAML::NodeType::Map: {
      out += '{';
      bool first = true;
      for (const auto& entry : node) {
        if (!first) {
          out += ", ";
        }
        first = false;
        renderNode(out, entry.first, depth + 1);
        out += ": ";
        renderNode(out, entry.second, depth + 1);
        if (out.size() > kMaxValueChars) {
          return;
        }
      }
      out += '}';
      return;
    }
  }
}

/// `text` with control characters escaped, so that a message stays one line.
std::string escaped(std::string_view text) {
  std::string out;
  appendEscaped(out, text);
  return out;
}

/// Counts the documents of a stream; `stuck` when one starts where the previous one did.
class DocumentCounter : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& start) override {
    stuck = documents > 0 && start.pos == mark.pos;
    mark = start;
    ++documents;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& /*mark*/, YAML::anchor_t /*anchor*/) override {}
  void OnAlias(const YAML::Mark& /*mark*/, YAML::anchor_t /*anchor*/) override {}
  void OnScalar(const YAML::Mark& /*mark*/, const std::string& /*tag*/, YAML::anchor_t /*anchor*/,
                const std::string& /*value*/) override {}
  void OnSequenceStart(const YAML::Mark& /*mark*/, const std::string& /*tag*/,
                       YAML::anchor_t /*anchor*/, YAML::EmitterStyle::value /*style*/) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& /*mark*/, const std::string& /*tag*/, YAML::anchor_t /*anchor*/,
                  YAML::EmitterStyle::value /*style*/) override {}
  void OnMapEnd() override {}

  std::size_t documents = 0;
  YAML::Mark mark = YAML::Mark::null_mark();
  bool stuck = false;
};

}  // namespace

std::string render(const YAML::Node& node) {
  std::string out;
  renderNode(out, node, 0);
  if (out.size() > kMaxValueChars) {
    out.resize(kMaxValueChars - 3);
    out += "...";
  }
  return out;
}

std::string formatNumber(double value) {
  std::array<char, 32> text{};
  std::snprintf(text.data(), text.size(), "%g", value);
  return text.data();
}

std::string concat(std::initializer_list<std::string_view> parts) {
  std::size_t size = 0;
  for (const std::string_view part : parts) {
    size += part.size();
  }
  std::string out;
  out.reserve(size);
  for (const std::string_view part : parts) {
    out += part;
  }
  return out;
}

std::string childPath(std::string_view parent, std::string_view key) {
  if (parent.empty()) {
    return std::string(key);
  }
  return concat({parent, ".", key});
}

std::string indexPath(std::string_view parent, std::size_t index) {
  return concat({parent, "[", std::to_string(index), "]"});
}

std::string readFile(const std::filesystem::path& file) {
  const std::string origin = file.string();
  std::error_code error;
  if (std::filesystem::is_directory(file, error)) {
    throw ConfigError(origin + ": cannot open file");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw ConfigError(origin + ": cannot open file");
  }
  // One byte beyond the cap tells a file that is too large; reading stops there, so a file
  // without end (/dev/zero) costs the cap and not all memory.
  std::string text;
  std::array<char, std::size_t{64} * 1024> chunk{};
  while (in && text.size() <= kMaxConfigFileBytes) {
    const std::size_t wanted = std::min(chunk.size(), kMaxConfigFileBytes + 1 - text.size());
    in.read(chunk.data(), static_cast<std::streamsize>(wanted));
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) {
    throw ConfigError(origin + ": cannot read file");
  }
  if (text.size() > kMaxConfigFileBytes) {
    throw ConfigError(concat({origin, ": larger than ", std::to_string(kMaxConfigFileBytes),
                              " bytes, the most a settings or scenario file may hold"}));
  }
  return text;
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): the text, then the file it came from.
YAML::Node parseDocument(const std::string& text, const std::string& origin) {
  const auto syntax_error = [&](const YAML::Mark& mark, std::string_view message) {
    std::string where(kDocumentPath);
    if (!mark.is_null()) {
      where = concat({"line ", std::to_string(mark.line + 1), ", column ",
                      std::to_string(mark.column + 1)});
    }
    return ConfigError(concat({origin, ": ", where, ": YAML syntax error: ", escaped(message)}));
  };
  std::size_t documents = 0;
  try {
    // yaml-cpp 0.7 loops for ever in LoadAll() on a ',' where a document should begin (",",
    // "- a\n,"): its parser starts a document at the same mark again and again, without end.
    // Counting the documents first, a start that does not move on is that error.
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentCounter counter;
    while (parser.HandleNextDocument(counter)) {
      if (counter.stuck) {
        const auto at = static_cast<std::size_t>(counter.mark.pos);
        throw syntax_error(counter.mark,
                           concat({"unexpected '", at < text.size() ? text.substr(at, 1) : "",
                                   "'"}));
      }
    }
    documents = counter.documents;
  } catch (const YAML::Exception& e) {
    throw syntax_error(e.mark, e.msg);
  }
  if (documents > 1) {
    throw ConfigError(concat({origin, ": ", kDocumentPath, ": expected one YAML document, found ",
                              std::to_string(documents)}));
  }
  if (documents == 0) return YAML::Node{};
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw syntax_error(e.mark, e.msg);
  }
}

const YAML::Node* find(const std::vector<Entry>& entries, std::string_view key) {
  const auto it = std::ranges::find(entries, key, &Entry::key);
  return it == entries.end() ? nullptr : &it->value;
}

void NodeReader::fail(std::string_view path, std::string_view problem) const {
  // A key from the file may hold control characters: escaped, the message stays one line.
  throw ConfigError(concat({origin_, ": ", escaped(path), ": ", problem}));
}

void NodeReader::fail(std::string_view path, std::string_view problem,
                      std::string_view value_text) const {
  throw ConfigError(
      concat({origin_, ": ", escaped(path), ": ", problem, " (got '", value_text, "')"}));
}

void NodeReader::fail(std::string_view path, std::string_view problem,
                      const YAML::Node& value) const {
  fail(path, problem, render(value));
}

std::vector<Entry> NodeReader::entries(const YAML::Node& node, const std::string& path,
                                       const KeyCheck& check) const {
  const std::string_view where = path.empty() ? kDocumentPath : std::string_view(path);
  if (!node.IsMap()) {
    fail(where, "expected a mapping", node);
  }
  std::vector<Entry> result;
  result.reserve(node.size());
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) {
      fail(where, "expected a string key", entry.first);
    }
    const std::string& key = entry.first.Scalar();
    const std::string key_path = childPath(path, key);
    if (check) {
      check(key, key_path, entry.second);
    }
    if (find(result, key) != nullptr) {
      fail(key_path, "duplicate key", entry.second);
    }
    result.push_back(Entry{key, entry.second});
  }
  return result;
}

const YAML::Node& NodeReader::require(const std::vector<Entry>& entries, const std::string& path,
                                      std::string_view key) const {
  const YAML::Node* node = find(entries, key);
  if (node == nullptr) {
    fail(childPath(path, key), "missing required key");
  }
  return *node;
}

double NodeReader::number(const YAML::Node& node, const std::string& path) const {
  if (!node.IsScalar() ||
      (node.Tag() != kPlainTag && node.Tag() != kFloatTag && node.Tag() != kIntTag)) {
    fail(path, "expected a number", node);
  }
  const std::string& text = node.Scalar();
  // YAML 1.2 core schema spellings of infinity and not-a-number.
  static constexpr std::array<std::string_view, 12> kNonFinite = {
      ".inf",  ".Inf",  ".INF",  "+.inf", "+.Inf", "+.INF",
      "-.inf", "-.Inf", "-.INF", ".nan",  ".NaN",  ".NAN"};
  if (std::ranges::find(kNonFinite, text) != kNonFinite.end()) {
    fail(path, "must be finite", node);
  }
  std::string_view digits = text;
  if (digits.starts_with('+')) {
    // std::from_chars takes no leading '+'; YAML does.
    digits.remove_prefix(1);
    if (digits.starts_with('+') || digits.starts_with('-')) {
      fail(path, "expected a number", node);
    }
  }
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range) {
    fail(path, "out of range for a number", node);
  }
  if (error != std::errc{} || end != digits.data() + digits.size()) {
    fail(path, "expected a number", node);
  }
  if (!std::isfinite(value)) {
    fail(path, "must be finite", node);
  }
  return value;
}

double NodeReader::positive(const YAML::Node& node, const std::string& path) const {
  const double value = number(node, path);
  if (!(value > 0.0)) {
    fail(path, "must be > 0", node);
  }
  return value;
}

double NodeReader::nonNegative(const YAML::Node& node, const std::string& path) const {
  const double value = number(node, path);
  if (!(value >= 0.0)) {
    fail(path, "must be >= 0", node);
  }
  return value;
}

namespace {

/// Reads `text` as a plain decimal integer: an optional '+' (which std::from_chars does not take)
/// or '-', then digits only.
template <typename Int>
std::errc parseDecimal(std::string_view text, Int& value) {
  if (text.starts_with('+')) {
    text.remove_prefix(1);
    if (text.starts_with('-')) {
      return std::errc::invalid_argument;
    }
  }
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{}) {
    return error;
  }
  return end == text.data() + text.size() ? std::errc{} : std::errc::invalid_argument;
}

template <typename Int>
Int parseInteger(const NodeReader& reader, const YAML::Node& node, const std::string& path) {
  if (!node.IsScalar() || (node.Tag() != kPlainTag && node.Tag() != kIntTag)) {
    reader.fail(path, "expected an integer", node);
  }
  Int value = 0;
  const std::errc error = parseDecimal(node.Scalar(), value);
  if (error == std::errc::result_out_of_range) {
    reader.fail(path, "out of range for an integer", node);
  }
  if (error != std::errc{}) {
    reader.fail(path, "expected an integer", node);
  }
  return value;
}

}  // namespace

std::optional<int> decimalInteger(std::string_view text) {
  int value = 0;
  if (parseDecimal(text, value) != std::errc{}) {
    return std::nullopt;
  }
  return value;
}

int NodeReader::integer(const YAML::Node& node, const std::string& path) const {
  return parseInteger<int>(*this, node, path);
}

std::int64_t NodeReader::integer64(const YAML::Node& node, const std::string& path) const {
  return parseInteger<std::int64_t>(*this, node, path);
}

bool NodeReader::boolean(const YAML::Node& node, const std::string& path) const {
  if (node.IsScalar() && (node.Tag() == kPlainTag || node.Tag() == kBoolTag)) {
    // YAML 1.2 core schema booleans only: "yes", "on", "1" are not booleans here.
    const std::string& text = node.Scalar();
    if (text == "true" || text == "True" || text == "TRUE") {
      return true;
    }
    if (text == "false" || text == "False" || text == "FALSE") {
      return false;
    }
  }
  fail(path, "expected true or false", node);
}

std::string NodeReader::string(const YAML::Node& node, const std::string& path) const {
  if (!node.IsScalar()) {
    fail(path, "expected a string", node);
  }
  return node.Scalar();
}

std::string NodeReader::nonEmptyString(const YAML::Node& node, const std::string& path) const {
  std::string text = string(node, path);
  if (text.empty()) {
    fail(path, "must not be empty");
  }
  return text;
}

std::vector<double> NodeReader::numbers(const YAML::Node& node, const std::string& path,
                                        std::size_t count, std::string_view shape) const {
  if (!node.IsSequence() || node.size() != count) {
    fail(path, concat({"expected ", shape}), node);
  }
  std::vector<double> values;
  values.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    values.push_back(number(node[i], indexPath(path, i)));
  }
  return values;
}

}  // namespace hrvo::config::detail
