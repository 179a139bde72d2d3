// SPDX-License-Identifier: Apache-2.0
#include "hrvo/config/yaml_map.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <utility>

#include "yaml_detail.h"

namespace hrvo::config {

struct YamlMap::Impl {
  /// One key of the mapping, whether it was read, and the maps made from its value.
  struct Slot {
    detail::Entry entry;
    bool read = false;
    std::vector<std::shared_ptr<Impl>> children;
  };

  Impl(detail::NodeReader reader_in, std::string path_in, std::filesystem::path base_in,
       const YAML::Node& node)
      : reader(std::move(reader_in)), path(std::move(path_in)), base_directory(std::move(base_in)) {
    for (detail::Entry& entry : reader.entries(node, path)) {
      slots.push_back(Slot{std::move(entry), false, {}});
    }
  }

  [[nodiscard]] Slot* find(std::string_view key) {
    const auto it = std::ranges::find(
        slots, key, [](const Slot& slot) -> const std::string& { return slot.entry.key; });
    return it == slots.end() ? nullptr : &*it;
  }

  /// The slot of `key`, marked read; nullptr when absent.
  [[nodiscard]] Slot* take(std::string_view key) {
    Slot* slot = find(key);
    if (slot != nullptr) {
      slot->read = true;
    }
    return slot;
  }

  /// The slot of `key`, marked read. @throws ConfigError when absent
  [[nodiscard]] Slot& require(std::string_view key) {
    Slot* slot = take(key);
    if (slot == nullptr) {
      reader.fail(detail::childPath(path, key), "missing required key");
    }
    return *slot;
  }

  /// The maps made from the value of `slot` (one for a mapping, one per element for a sequence),
  /// made on first use and then shared, so that every caller reads into the same record and
  /// finish() checks them too.
  [[nodiscard]] const std::vector<std::shared_ptr<Impl>>& children(
      Slot& slot, const std::string& key_path) const {
    if (slot.children.empty()) {
      const YAML::Node& node = slot.entry.value;
      std::vector<std::shared_ptr<Impl>> made;
      if (node.IsSequence()) {
        for (std::size_t i = 0; i < node.size(); ++i) {
          made.push_back(std::make_shared<Impl>(reader, detail::indexPath(key_path, i),
                                                base_directory, node[i]));
        }
      } else {
        made.push_back(std::make_shared<Impl>(reader, key_path, base_directory, node));
      }
      slot.children = std::move(made);
    }
    return slot.children;
  }

  /// Throws for the first key, in file order, that this map or a map made from it never read.
  void finish() const {
    for (const Slot& slot : slots) {
      if (!slot.read) {
        reader.fail(detail::childPath(path, slot.entry.key), "unknown key", slot.entry.value);
      }
      for (const std::shared_ptr<Impl>& child_impl : slot.children) {
        child_impl->finish();
      }
    }
  }

  detail::NodeReader reader;
  std::string path;
  std::filesystem::path base_directory;
  std::vector<Slot> slots;  ///< in file order
};

YamlMap::YamlMap(std::shared_ptr<Impl> impl) : impl_(std::move(impl)) {}

YamlMap YamlMap::parse(const std::string& text, const std::string& origin,
                       const std::filesystem::path& base_directory, EmptyDocument empty) {
  const YAML::Node document = detail::parseDocument(text, origin);
  detail::NodeReader reader(origin);
  const bool no_document = !document.IsDefined() || document.IsNull();
  if (no_document && empty == EmptyDocument::kError) {
    reader.fail(detail::kDocumentPath, "empty document");
  }
  const YAML::Node root = no_document ? YAML::Node(YAML::NodeType::Map) : document;
  return YamlMap(std::make_shared<Impl>(std::move(reader), std::string(), base_directory, root));
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): the file, then the key path in it.
YamlMap YamlMap::fromNode(const YAML::Node& node, const std::string& origin,
                          const std::string& path, const std::filesystem::path& base_directory) {
  detail::NodeReader reader(origin);
  if (!node.IsMap()) {
    if (!node.IsDefined()) reader.fail(path, "missing required key");
    reader.fail(path, "expected a mapping", node);
  }
  return YamlMap(std::make_shared<Impl>(std::move(reader), path, base_directory, node));
}

YamlMap YamlMap::loadFile(const std::filesystem::path& file, EmptyDocument empty) {
  return parse(detail::readFile(file), file.string(), file.parent_path(), empty);
}

bool YamlMap::has(std::string_view key) const { return impl_->find(key) != nullptr; }

double YamlMap::number(std::string_view key) const {
  return impl_->reader.number(impl_->require(key).entry.value, pathOf(key));
}

double YamlMap::number(std::string_view key, double fallback) const {
  const Impl::Slot* slot = impl_->take(key);
  return slot == nullptr ? fallback : impl_->reader.number(slot->entry.value, pathOf(key));
}

double YamlMap::positive(std::string_view key) const {
  return impl_->reader.positive(impl_->require(key).entry.value, pathOf(key));
}

double YamlMap::positive(std::string_view key, double fallback) const {
  const Impl::Slot* slot = impl_->take(key);
  return slot == nullptr ? fallback : impl_->reader.positive(slot->entry.value, pathOf(key));
}

double YamlMap::nonNegative(std::string_view key) const {
  return impl_->reader.nonNegative(impl_->require(key).entry.value, pathOf(key));
}

double YamlMap::nonNegative(std::string_view key, double fallback) const {
  const Impl::Slot* slot = impl_->take(key);
  return slot == nullptr ? fallback : impl_->reader.nonNegative(slot->entry.value, pathOf(key));
}

double YamlMap::numberIn(std::string_view key, double low, double high) const {
  const double value = number(key);
  if (value < low || value > high) {
    fail(key, detail::concat({"must be in [", detail::formatNumber(low), ", ",
                              detail::formatNumber(high), "]"}));
  }
  return value;
}

double YamlMap::numberIn(std::string_view key, double low, double high, double fallback) const {
  return has(key) ? numberIn(key, low, high) : fallback;
}

double YamlMap::positiveUpTo(std::string_view key, double high) const {
  const double value = number(key);
  if (!(value > 0.0) || value > high) {
    fail(key, detail::concat({"must be in (0, ", detail::formatNumber(high), "]"}));
  }
  return value;
}

double YamlMap::positiveUpTo(std::string_view key, double high, double fallback) const {
  return has(key) ? positiveUpTo(key, high) : fallback;
}

int YamlMap::integer(std::string_view key) const {
  return impl_->reader.integer(impl_->require(key).entry.value, pathOf(key));
}

int YamlMap::integer(std::string_view key, int fallback) const {
  const Impl::Slot* slot = impl_->take(key);
  return slot == nullptr ? fallback : impl_->reader.integer(slot->entry.value, pathOf(key));
}

int YamlMap::integerIn(std::string_view key, int low, int high) const {
  return static_cast<int>(integer64In(key, low, high));
}

int YamlMap::integerIn(std::string_view key, int low, int high, int fallback) const {
  return has(key) ? integerIn(key, low, high) : fallback;
}

std::int64_t YamlMap::integer64In(std::string_view key, std::int64_t low, std::int64_t high) const {
  const YAML::Node& node = impl_->require(key).entry.value;
  const std::string key_path = pathOf(key);
  const std::string rule = detail::concat(
      {"must be an integer in [", std::to_string(low), ", ", std::to_string(high), "]"});
  std::int64_t value = 0;
  try {
    value = impl_->reader.integer64(node, key_path);
  } catch (const ConfigError&) {
    // Not an integer at all, or beyond 64 bits: the rule says what is wanted.
    impl_->reader.fail(key_path, rule, node);
  }
  if (value < low || value > high) {
    impl_->reader.fail(key_path, rule, node);
  }
  return value;
}

std::int64_t YamlMap::integer64In(std::string_view key, std::int64_t low, std::int64_t high,
                                  std::int64_t fallback) const {
  return has(key) ? integer64In(key, low, high) : fallback;
}

bool YamlMap::boolean(std::string_view key) const {
  return impl_->reader.boolean(impl_->require(key).entry.value, pathOf(key));
}

bool YamlMap::boolean(std::string_view key, bool fallback) const {
  const Impl::Slot* slot = impl_->take(key);
  return slot == nullptr ? fallback : impl_->reader.boolean(slot->entry.value, pathOf(key));
}

std::string YamlMap::string(std::string_view key) const {
  return impl_->reader.nonEmptyString(impl_->require(key).entry.value, pathOf(key));
}

std::string YamlMap::string(std::string_view key, const std::string& fallback) const {
  const Impl::Slot* slot = impl_->take(key);
  return slot == nullptr ? fallback : impl_->reader.nonEmptyString(slot->entry.value, pathOf(key));
}

std::string YamlMap::oneOf(std::string_view key,
                           std::initializer_list<std::string_view> choices) const {
  return oneOf(key, std::span(choices.begin(), choices.size()), std::nullopt);
}

std::string YamlMap::oneOf(std::string_view key, std::initializer_list<std::string_view> choices,
                           const std::string& fallback) const {
  return oneOf(key, std::span(choices.begin(), choices.size()), fallback);
}

std::string YamlMap::oneOf(std::string_view key, std::span<const std::string_view> choices,
                           const std::string& fallback) const {
  return oneOf(key, choices, std::optional<std::string>(fallback));
}

std::string YamlMap::oneOf(std::string_view key, std::span<const std::string_view> choices,
                           const std::optional<std::string>& fallback) const {
  if (fallback && !has(key)) return *fallback;
  const YAML::Node& node = impl_->require(key).entry.value;
  const std::string key_path = pathOf(key);
  std::string text = impl_->reader.string(node, key_path);
  if (std::ranges::find(choices, text) == choices.end()) {
    std::string rule = "must be one of ";
    bool first = true;
    for (const std::string_view choice : choices) {
      if (!first) {
        rule += ", ";
      }
      first = false;
      rule += choice;
    }
    impl_->reader.fail(key_path, rule, node);
  }
  return text;
}

std::vector<double> YamlMap::numbers(std::string_view key, std::size_t count) const {
  return impl_->reader.numbers(
      impl_->require(key).entry.value, pathOf(key), count,
      detail::concat({"a sequence of ", std::to_string(count), " numbers"}));
}

std::vector<int> YamlMap::distinctIntegersIn(std::string_view key, int low, int high) const {
  const YAML::Node& node = impl_->require(key).entry.value;
  const std::string key_path = pathOf(key);
  if (!node.IsSequence() || node.size() == 0) {
    impl_->reader.fail(key_path, "expected a non-empty sequence of integers", node);
  }
  const std::string rule = detail::concat(
      {"must be an integer in [", std::to_string(low), ", ", std::to_string(high), "]"});
  std::vector<int> values;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string element_path = detail::concat({key_path, "[", std::to_string(i), "]"});
    std::int64_t value = 0;
    try {
      value = impl_->reader.integer64(node[i], element_path);
    } catch (const ConfigError&) {
      impl_->reader.fail(element_path, rule, node[i]);
    }
    if (value < low || value > high) impl_->reader.fail(element_path, rule, node[i]);
    if (std::find(values.begin(), values.end(), value) != values.end()) {
      impl_->reader.fail(element_path, "appears twice", node[i]);
    }
    values.push_back(static_cast<int>(value));
  }
  return values;
}

YamlMap YamlMap::map(std::string_view key) const {
  Impl::Slot& slot = impl_->require(key);
  const std::string key_path = pathOf(key);
  if (!slot.entry.value.IsMap()) {
    impl_->reader.fail(key_path, "expected a mapping", slot.entry.value);
  }
  return YamlMap(impl_->children(slot, key_path).front());
}

std::optional<YamlMap> YamlMap::optionalMap(std::string_view key) const {
  if (!has(key)) {
    return std::nullopt;
  }
  return map(key);
}

std::vector<YamlMap> YamlMap::maps(std::string_view key) const {
  Impl::Slot& slot = impl_->require(key);
  const YAML::Node& node = slot.entry.value;
  const std::string key_path = pathOf(key);
  if (!node.IsSequence() || node.size() == 0) {
    impl_->reader.fail(key_path, "expected a non-empty sequence of mappings", node);
  }
  std::vector<YamlMap> result;
  for (const std::shared_ptr<Impl>& element : impl_->children(slot, key_path)) {
    result.push_back(YamlMap(element));
  }
  return result;
}

std::vector<YamlMap> YamlMap::optionalMaps(std::string_view key) const {
  Impl::Slot* slot = impl_->take(key);
  if (slot == nullptr) {
    return {};
  }
  const std::string key_path = pathOf(key);
  if (!slot->entry.value.IsSequence()) {
    impl_->reader.fail(key_path, "expected a sequence of mappings", slot->entry.value);
  }
  std::vector<YamlMap> result;
  for (const std::shared_ptr<Impl>& element : impl_->children(*slot, key_path)) {
    result.push_back(YamlMap(element));
  }
  return result;
}

std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> result;
  result.reserve(impl_->slots.size());
  for (const Impl::Slot& slot : impl_->slots) {
    result.push_back(slot.entry.key);
  }
  return result;
}

int YamlMap::integerKey(std::string_view key) const {
  const std::optional<int> value = detail::decimalInteger(key);
  if (!value) {
    impl_->reader.fail(impl_->path.empty() ? detail::kDocumentPath : std::string_view(impl_->path),
                       "expected an integer key", YAML::Node(std::string(key)));
  }
  return *value;
}

YAML::Node YamlMap::node(std::string_view key) const { return impl_->require(key).entry.value; }

void YamlMap::finish() const { impl_->finish(); }

void YamlMap::fail(std::string_view key, const std::string& problem) const {
  if (key.empty()) {
    impl_->reader.fail(impl_->path.empty() ? detail::kDocumentPath : std::string_view(impl_->path),
                       problem);
  }
  if (const Impl::Slot* slot = impl_->find(key)) {
    impl_->reader.fail(pathOf(key), problem, slot->entry.value);
  }
  impl_->reader.fail(pathOf(key), problem);
}

const std::string& YamlMap::origin() const { return impl_->reader.origin(); }

const std::string& YamlMap::path() const { return impl_->path; }

std::string YamlMap::pathOf(std::string_view key) const {
  return detail::childPath(impl_->path, key);
}

const std::filesystem::path& YamlMap::baseDirectory() const { return impl_->base_directory; }

}  // namespace hrvo::config
