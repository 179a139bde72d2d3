// SPDX-License-Identifier: Apache-2.0
#include "hrvo/config/map_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <string_view>

#include "map_reader.h"
#include "yaml_detail.h"

namespace hrvo::config {

arena::StaticMap parseMapFile(const std::string& yaml_text, const std::string& origin) {
  static constexpr std::array<std::string_view, 2> kKeys = {"arena", "obstacles"};
  const detail::NodeReader reader(origin);
  const YAML::Node root = detail::parseDocument(yaml_text, origin);
  if (!root.IsDefined() || root.IsNull()) reader.fail(detail::kDocumentPath, "empty document");
  const std::vector<detail::Entry> top = reader.entries(
      root, "",
      // NOLINTNEXTLINE(bugprone-easily-swappable-parameters): NodeReader's KeyCheck signature.
      [&](const std::string& key, const std::string& key_path, const YAML::Node& value) {
        if (std::ranges::find(kKeys, key) == kKeys.end()) {
          reader.fail(key_path, "unknown key (a map file has arena and obstacles)", value);
        }
      });
  return detail::readStaticMap(reader, top);
}

arena::StaticMap loadMapFile(const std::filesystem::path& file) {
  return parseMapFile(detail::readFile(file), file.string());
}

}  // namespace hrvo::config
