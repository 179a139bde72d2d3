// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace YAML {
class Node;
}  // namespace YAML

namespace hrvo::config {

/// A configuration file that breaks its schema. what() is one line:
/// "<origin>: <key path>: <problem> (got '<value>')", or without the "(got ...)" part when there is
/// no value (a missing key).
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// [bytes] The most a settings or scenario file may hold: 4 MiB, some 45 times the largest
/// shipped file (a 1024-robot scenario, 90 kB). Loaders read at most one byte more, so a huge
/// file or one without end (/dev/zero) is refused at once, not read until memory runs out:
/// "<file>: larger than 4194304 bytes, the most a settings or scenario file may hold".
inline constexpr std::size_t kMaxConfigFileBytes = std::size_t{4} << 20U;

/// One YAML mapping of a configuration file, read strictly: every key must be read (an accessor
/// with a fallback reads it when present) before finish(), duplicate and unknown keys are errors,
/// numbers must be finite and of the right type (a quoted "0.5" is not a number), booleans are
/// true/false only (also True/TRUE/False/FALSE; not yes/no/on/off). Every error names the origin
/// (the file), the key path (e.g. `robots[2].device`) and the offending value, rendered on one
/// line as written: "four.yaml: robots[1].radius: must be > 0 (got '-0.1')".
/// A key that is present with a null value (`key: ~`) is present: it is a bad value, not absent.
/// Copies share the record of which keys were read.
///
/// Problems: "missing required key", "duplicate key", "unknown key", "expected a number",
/// "expected an integer", "expected true or false", "expected a string", "expected a mapping",
/// "must be finite", "must be > 0", "must be >= 0", "must not be empty",
/// "must be in [low, high]", "must be in (0, high]", "must be an integer in [low, high]",
/// "must be one of a, b, c", "expected a sequence of N numbers",
/// "expected a non-empty sequence of mappings", "expected a sequence of mappings",
/// "expected an integer key".
class YamlMap {
 public:
  /// What a file without a document (empty, only comments, or `~`) means.
  enum class EmptyDocument {
    kError,         ///< "<file>: (document): empty document"
    kEmptyMapping,  ///< no keys: every optional key takes its fallback
  };

  /// The root mapping of a file; origin() is `file` as given. @throws ConfigError
  /// ("<file>: cannot open file", "<file>: larger than <kMaxConfigFileBytes> bytes, ...",
  /// "<file>: line <n>, column <m>: YAML syntax error: <message>",
  /// "<file>: (document): empty document", "<file>: (document): expected a mapping (got ...)",
  /// "<file>: (document): expected one YAML document, found <n>", or a duplicate key)
  static YamlMap loadFile(const std::filesystem::path& file,
                          EmptyDocument empty = EmptyDocument::kError);
  /// The root mapping of YAML text; `origin` names it in messages; relative paths in it are taken
  /// from `base_directory`. @throws ConfigError
  static YamlMap parse(const std::string& text, const std::string& origin,
                       const std::filesystem::path& base_directory = {},
                       EmptyDocument empty = EmptyDocument::kError);
  /// A mapping node that some other reader already holds, at key path `path` of `origin`
  /// (relative paths in it are taken from `base_directory`). @throws ConfigError if not a mapping
  static YamlMap fromNode(const YAML::Node& node, const std::string& origin,
                          const std::string& path, const std::filesystem::path& base_directory);

  /// Whether the key is present. Does not mark it read.
  [[nodiscard]] bool has(std::string_view key) const;

  /// Required and optional values; `fallback` is used when the key is absent.
  /// @throws ConfigError on a missing required key or a bad value.
  [[nodiscard]] double number(std::string_view key) const;
  [[nodiscard]] double number(std::string_view key, double fallback) const;
  [[nodiscard]] double positive(std::string_view key) const;  ///< > 0
  [[nodiscard]] double positive(std::string_view key, double fallback) const;
  [[nodiscard]] double nonNegative(std::string_view key) const;  ///< >= 0
  [[nodiscard]] double nonNegative(std::string_view key, double fallback) const;
  /// A number in [low, high], else "must be in [low, high]" (not a number: "expected a number").
  [[nodiscard]] double numberIn(std::string_view key, double low, double high) const;
  [[nodiscard]] double numberIn(std::string_view key, double low, double high,
                                double fallback) const;
  /// A number in (0, high], else "must be in (0, high]" (a period, a rate, a size with a cap).
  [[nodiscard]] double positiveUpTo(std::string_view key, double high) const;
  [[nodiscard]] double positiveUpTo(std::string_view key, double high, double fallback) const;
  [[nodiscard]] int integer(std::string_view key) const;
  [[nodiscard]] int integer(std::string_view key, int fallback) const;
  /// An integer in [low, high]; any other value (also a non-integer) is
  /// "must be an integer in [low, high]".
  [[nodiscard]] int integerIn(std::string_view key, int low, int high) const;
  [[nodiscard]] int integerIn(std::string_view key, int low, int high, int fallback) const;
  /// The same for integers beyond int (seeds): "must be an integer in [low, high]".
  [[nodiscard]] std::int64_t integer64In(std::string_view key, std::int64_t low,
                                         std::int64_t high) const;
  [[nodiscard]] std::int64_t integer64In(std::string_view key, std::int64_t low, std::int64_t high,
                                         std::int64_t fallback) const;
  [[nodiscard]] bool boolean(std::string_view key) const;
  [[nodiscard]] bool boolean(std::string_view key, bool fallback) const;
  /// Any non-empty scalar, as written (`42` is the string "42"); "" is "must not be empty".
  [[nodiscard]] std::string string(std::string_view key) const;
  [[nodiscard]] std::string string(std::string_view key, const std::string& fallback) const;
  /// One of the given words, else "must be one of a, b, c".
  [[nodiscard]] std::string oneOf(std::string_view key,
                                  std::initializer_list<std::string_view> choices) const;
  [[nodiscard]] std::string oneOf(std::string_view key,
                                  std::initializer_list<std::string_view> choices,
                                  const std::string& fallback) const;
  /// The same for a list of names kept elsewhere (e.g. hrvo::kAvoidanceModeNames).
  [[nodiscard]] std::string oneOf(std::string_view key, std::span<const std::string_view> choices,
                                  const std::string& fallback) const;
  /// A sequence of exactly `count` numbers (e.g. [x, y]), else "expected a sequence of N
  /// numbers"; a bad element is reported as `key[i]`.
  [[nodiscard]] std::vector<double> numbers(std::string_view key, std::size_t count) const;
  /// A non-empty sequence of distinct integers in [low, high] (ids), else "expected a
  /// non-empty sequence of integers"; a bad element is `key[i]` ("must be an integer in [low,
  /// high]", "appears twice").
  [[nodiscard]] std::vector<int> distinctIntegersIn(std::string_view key, int low, int high) const;

  /// Nested mappings; their paths are `path.key`. finish() of this map checks them too.
  [[nodiscard]] YamlMap map(std::string_view key) const;
  [[nodiscard]] std::optional<YamlMap> optionalMap(std::string_view key) const;
  /// A non-empty sequence of mappings; their paths are `key[i]`.
  [[nodiscard]] std::vector<YamlMap> maps(std::string_view key) const;
  /// A sequence of mappings that may be empty (`[]`), or none when the key is absent; anything
  /// else is "expected a sequence of mappings".
  [[nodiscard]] std::vector<YamlMap> optionalMaps(std::string_view key) const;

  /// The keys of this map in file order, for a mapping whose keys are data rather than schema
  /// (robot id -> tag id): read each value by its key. Does not mark them read.
  [[nodiscard]] std::vector<std::string> keys() const;
  /// A key of such a mapping as an integer: plain decimal digits that fit an int, else
  /// "<path of this map>: expected an integer key (got '<key>')".
  [[nodiscard]] int integerKey(std::string_view key) const;

  /// The raw node of a key, for readers that take YAML themselves (hrvo::dds's `dds` section).
  /// Marks the key as read. @throws ConfigError when absent.
  [[nodiscard]] YAML::Node node(std::string_view key) const;

  /// @throws ConfigError "<origin>: <path>: unknown key (got '<value>')" for the first key, in file
  /// order, that was never read, in this map or a map obtained from it (map(), optionalMap(),
  /// maps()). Calling it on nested maps as well is harmless.
  void finish() const;

  /// A ConfigError for a problem this map's schema cannot express (cross-field rules):
  /// "<origin>: <path of key>: <problem> (got '<value of key>')", without the value when the key is
  /// absent; an empty `key` names this map itself (without a value).
  [[noreturn]] void fail(std::string_view key, const std::string& problem) const;

  [[nodiscard]] const std::string& origin() const;
  /// Key path of this map ("" at the root).
  [[nodiscard]] const std::string& path() const;
  /// Key path of a key of this map, e.g. "robots[2].device".
  [[nodiscard]] std::string pathOf(std::string_view key) const;
  /// The directory of the file (for relative paths in it): `file.parent_path()`, so empty for a
  /// bare file name and for parsed text (both mean the working directory).
  [[nodiscard]] const std::filesystem::path& baseDirectory() const;

 private:
  struct Impl;
  explicit YamlMap(std::shared_ptr<Impl> impl);
  // Without a fallback the key is required.
  [[nodiscard]] std::string oneOf(std::string_view key, std::span<const std::string_view> choices,
                                  const std::optional<std::string>& fallback) const;
  std::shared_ptr<Impl> impl_;
};

}  // namespace hrvo::config
