// SPDX-License-Identifier: Apache-2.0
#pragma once

// Internal to hrvo::config: the strict YAML primitives that YamlMap and the scenario loader share
// (value rendering, scalar parsing, mapping reading and the message format).

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hrvo::config::detail {

/// Key path named in messages about the document as a whole.
inline constexpr std::string_view kDocumentPath = "(document)";

/// One-line rendering of a node for messages: scalars as written (quoted ones in double quotes,
/// control characters escaped), sequences as [a, b], mappings as {k: v}; at most 80 characters.
std::string render(const YAML::Node& node);

/// Shortest rendering of a number that a reader recognises ("%g").
std::string formatNumber(double value);

/// Joins parts into one string (a chain of operator+ trips a GCC 12 -Wrestrict false positive).
std::string concat(std::initializer_list<std::string_view> parts);

/// `text` as a plain decimal integer that fits an int ("7", "+7", "-7"; not "7.0", "0x7", " 7").
std::optional<int> decimalInteger(std::string_view text);

/// "parent.key", or "key" at the root.
std::string childPath(std::string_view parent, std::string_view key);
/// "parent[index]".
std::string indexPath(std::string_view parent, std::size_t index);

/// The whole content of a file of at most kMaxConfigFileBytes, reading no more than one byte
/// beyond. @throws ConfigError "<file>: cannot open file", "<file>: cannot read file" or
/// "<file>: larger than <kMaxConfigFileBytes> bytes, the most a settings or scenario file may hold"
std::string readFile(const std::filesystem::path& file);

/// The single document of `text`; a null node when the text holds none.
/// @throws ConfigError "<origin>: line <n>, column <m>: YAML syntax error: <parser message>" or
/// "<origin>: (document): expected one YAML document, found <n>"
YAML::Node parseDocument(const std::string& text, const std::string& origin);

/// One key of a mapping and its value.
struct Entry {
  std::string key;
  YAML::Node value;
};

/// The value of `key` among `entries`, or nullptr.
const YAML::Node* find(const std::vector<Entry>& entries, std::string_view key);

/// Runs on each entry of a mapping, in file order and before the duplicate test, so that a reader
/// can reject a key as soon as it is met (an unknown key). Throws to reject.
using KeyCheck =
    std::function<void(const std::string& key, const std::string& key_path, const YAML::Node&)>;

/// Reads the nodes of one file strictly. Every error is a ConfigError
/// "<origin>: <path>: <problem> (got '<value>')", where `path` is the key path of the node.
class NodeReader {
 public:
  explicit NodeReader(std::string origin) : origin_(std::move(origin)) {}

  [[nodiscard]] const std::string& origin() const { return origin_; }

  /// "<origin>: <path>: <problem>", for problems without a value (a missing key).
  [[noreturn]] void fail(std::string_view path, std::string_view problem) const;
  /// "<origin>: <path>: <problem> (got '<value_text>')".
  [[noreturn]] void fail(std::string_view path, std::string_view problem,
                         std::string_view value_text) const;
  /// "<origin>: <path>: <problem> (got '<rendered value>')".
  [[noreturn]] void fail(std::string_view path, std::string_view problem,
                         const YAML::Node& value) const;

  /// The entries of a mapping in file order: keys must be scalars and unique ("duplicate key").
  /// `path` is "" for the root, which messages call "(document)".
  [[nodiscard]] std::vector<Entry> entries(const YAML::Node& node, const std::string& path,
                                           const KeyCheck& check = {}) const;
  /// The value of `key`, or "missing required key".
  [[nodiscard]] const YAML::Node& require(const std::vector<Entry>& entries,
                                          const std::string& path, std::string_view key) const;

  /// A finite number; a quoted scalar is not a number.
  [[nodiscard]] double number(const YAML::Node& node, const std::string& path) const;
  [[nodiscard]] double positive(const YAML::Node& node, const std::string& path) const;
  [[nodiscard]] double nonNegative(const YAML::Node& node, const std::string& path) const;
  /// A plain decimal integer that fits an int.
  [[nodiscard]] int integer(const YAML::Node& node, const std::string& path) const;
  /// A plain decimal integer that fits 64 bits.
  [[nodiscard]] std::int64_t integer64(const YAML::Node& node, const std::string& path) const;
  /// true/false (also True, TRUE, False, FALSE); not yes/no/on/off/1/0.
  [[nodiscard]] bool boolean(const YAML::Node& node, const std::string& path) const;
  /// Any scalar, as written.
  [[nodiscard]] std::string string(const YAML::Node& node, const std::string& path) const;
  /// Any scalar but the empty one ("must not be empty").
  [[nodiscard]] std::string nonEmptyString(const YAML::Node& node, const std::string& path) const;
  /// A sequence of exactly `count` numbers; otherwise "expected <shape>". Elements are reported
  /// as "path[i]".
  [[nodiscard]] std::vector<double> numbers(const YAML::Node& node, const std::string& path,
                                            std::size_t count, std::string_view shape) const;

 private:
  std::string origin_;
};

}  // namespace hrvo::config::detail
