#include "simulator_config.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "hrvo/dds/error.h"

namespace hrvo::simulator {
namespace {

constexpr int kMaxTagId = 586;  // tag36h11

/// `message` with control characters replaced by '?': keys, values and yaml-cpp's messages may
/// hold them, and a config error stays one line.
std::string oneLine(std::string message) {
  for (char& c : message) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  }
  return message;
}

class Loader {
 public:
  Loader(std::string origin, std::filesystem::path base_dir)
      : origin_(std::move(origin)), base_dir_(std::move(base_dir)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& rule,
                         const std::optional<std::string>& value = std::nullopt) const {
    std::string message = origin_ + ": " + key + ": " + rule;
    if (value) message += " (got '" + *value + "')";
    throw SimulatorConfigError(oneLine(std::move(message)));
  }

  static std::string text(const YAML::Node& node) {
    if (node.IsScalar()) return node.Scalar();
    std::ostringstream out;
    out << YAML::Dump(node);
    std::string flat = out.str();
    for (char& c : flat) {
      if (c == '\n') c = ' ';
    }
    return flat;
  }

  void requireMap(const YAML::Node& node, const std::string& key,
                  const std::set<std::string>& allowed) const {
    if (!node.IsMap()) fail(key, "must be a mapping", text(node));
    for (const auto& entry : node) {
      // A key that is a sequence or mapping (`? [1, 2]: x`) has no string (as<> would throw).
      if (!entry.first.IsScalar()) fail(key, "expected a string key", text(entry.first));
      const std::string name = entry.first.as<std::string>();
      if (!allowed.contains(name)) {
        std::string known;
        for (const std::string& k : allowed) known += (known.empty() ? "" : ", ") + k;
        fail(key.empty() || key == "(document)" ? name : key + "." + name, "unknown key; known: " + known);
      }
    }
  }

  double number(const YAML::Node& node, const std::string& key, double min, double max,
                bool min_open, const std::string& rule) const {
    double value = 0.0;
    bool ok = node.IsScalar();
    if (ok) {
      const std::string& s = node.Scalar();
      const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
      ok = error == std::errc() && end == s.data() + s.size() && std::isfinite(value);
    }
    if (!ok) fail(key, "must be a number", text(node));
    if (value > max || value < min || (min_open && value == min)) fail(key, rule, text(node));
    return value;
  }

  long integer(const YAML::Node& node, const std::string& key, long min, long max,
               const std::string& rule) const {
    long value = 0;
    bool ok = node.IsScalar();
    if (ok) {
      const std::string& s = node.Scalar();
      const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
      ok = error == std::errc() && end == s.data() + s.size();
    }
    if (!ok) fail(key, "must be an integer", text(node));
    if (value < min || value > max) fail(key, rule, text(node));
    return value;
  }

  std::filesystem::path path(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar() || node.Scalar().empty()) fail(key, "must be a non-empty path", text(node));
    const std::filesystem::path p(node.Scalar());
    return p.is_absolute() || base_dir_.empty() ? p : base_dir_ / p;
  }

  const std::string& origin() const { return origin_; }
  const std::filesystem::path& baseDir() const { return base_dir_; }

 private:
  std::string origin_;
  std::filesystem::path base_dir_;
};

void parseCamera(const Loader& l, const YAML::Node& node, CameraConfig& camera) {
  l.requireMap(node, "camera",
               {"id", "frame_rate", "width", "height", "position", "yaw", "mount_height",
                "margin", "intrinsics", "distortion", "noise_sigma", "blur_sigma",
                "supersampling", "seed", "floor_grey", "floor_texture", "disc_grey"});
  for (const auto& entry : node) {
    const std::string name = entry.first.as<std::string>();
    const std::string key = "camera." + name;
    const YAML::Node& v = entry.second;
    if (name == "id") {
      camera.id = static_cast<int>(l.integer(v, key, 0, std::numeric_limits<std::int32_t>::max(),
                                             "must be >= 0"));
    } else if (name == "frame_rate") {
      camera.frame_rate = l.number(v, key, 0.0, 100.0, true, "must be in (0, 100]");
    } else if (name == "width") {
      camera.width = static_cast<int>(l.integer(v, key, 64, 4096, "must be in [64, 4096]"));
    } else if (name == "height") {
      camera.height = static_cast<int>(l.integer(v, key, 64, 4096, "must be in [64, 4096]"));
    } else if (name == "position") {
      if (!v.IsSequence() || v.size() != 3) l.fail(key, "must be [x, y, z]", Loader::text(v));
      const double big = 1e4;
      Eigen::Vector3d p;
      for (int i = 0; i < 3; ++i) {
        p[i] = l.number(v[static_cast<std::size_t>(i)], key + "[" + std::to_string(i) + "]", -big,
                        big, false, "must be within +-1e4 m");
      }
      if (!(p.z() > 0.0)) l.fail(key + "[2]", "must be > 0 (above the floor)", Loader::text(v[2]));
      camera.position = p;
    } else if (name == "yaw") {
      camera.yaw = l.number(v, key, -10.0, 10.0, false, "must be in [-10, 10] rad");
    } else if (name == "mount_height") {
      camera.mount_height = l.number(v, key, 0.0, 100.0, true, "must be in (0, 100]");
    } else if (name == "margin") {
      camera.margin = l.number(v, key, 0.0, 100.0, false, "must be in [0, 100]");
    } else if (name == "intrinsics") {
      l.requireMap(v, key, {"fx", "fy", "cx", "cy"});
      vision::Intrinsics k;
      for (const char* field : {"fx", "fy", "cx", "cy"}) {
        if (!v[field]) l.fail(key + "." + field, "is required");
      }
      k.fx = l.number(v["fx"], key + ".fx", 0.0, 1e5, true, "must be in (0, 1e5]");
      k.fy = l.number(v["fy"], key + ".fy", 0.0, 1e5, true, "must be in (0, 1e5]");
      k.cx = l.number(v["cx"], key + ".cx", -1e4, 1e4, false, "must be within +-1e4");
      k.cy = l.number(v["cy"], key + ".cy", -1e4, 1e4, false, "must be within +-1e4");
      camera.intrinsics = k;
    } else if (name == "distortion") {
      l.requireMap(v, key, {"k1", "k2", "p1", "p2", "k3"});
      vision::Distortion& d = camera.distortion;
      const auto coefficient = [&](const char* field, double& out) {
        if (v[field]) out = l.number(v[field], key + "." + field, -10.0, 10.0, false, "must be in [-10, 10]");
      };
      coefficient("k1", d.k1);
      coefficient("k2", d.k2);
      coefficient("p1", d.p1);
      coefficient("p2", d.p2);
      coefficient("k3", d.k3);
    } else if (name == "noise_sigma") {
      camera.noise_sigma = l.number(v, key, 0.0, 50.0, false, "must be in [0, 50]");
    } else if (name == "blur_sigma") {
      camera.blur_sigma = l.number(v, key, 0.0, 10.0, false, "must be in [0, 10]");
    } else if (name == "supersampling") {
      camera.supersampling = static_cast<int>(l.integer(v, key, 1, 16, "must be in [1, 16]"));
    } else if (name == "seed") {
      camera.seed = static_cast<std::uint64_t>(
          l.integer(v, key, 0, std::numeric_limits<long>::max(), "must be >= 0"));
    } else if (name == "floor_grey") {
      camera.floor_grey = static_cast<int>(l.integer(v, key, 0, 255, "must be in [0, 255]"));
    } else if (name == "floor_texture") {
      camera.floor_texture = l.number(v, key, 0.0, 100.0, false, "must be in [0, 100]");
    } else if (name == "disc_grey") {
      camera.disc_grey = static_cast<int>(l.integer(v, key, 0, 255, "must be in [0, 255]"));
    }
  }
}

void parseAppearance(const Loader& l, const YAML::Node& node, AppearanceConfig& appearance) {
  l.requireMap(node, "robots", {"robot_height", "tag_size", "tag_ids"});
  if (node["robot_height"]) {
    appearance.robot_height =
        l.number(node["robot_height"], "robots.robot_height", 0.0, 2.0, false, "must be in [0, 2]");
  }
  if (node["tag_size"]) {
    appearance.tag_size =
        l.number(node["tag_size"], "robots.tag_size", 0.0, 1.0, true, "must be in (0, 1]");
  }
  if (const YAML::Node ids = node["tag_ids"]) {
    if (!ids.IsMap()) l.fail("robots.tag_ids", "must be a mapping robot id: tag id", Loader::text(ids));
    std::set<long> tags;
    for (const auto& entry : ids) {
      const std::string key = "robots.tag_ids." + Loader::text(entry.first);
      const long robot = l.integer(entry.first, key, std::numeric_limits<std::int32_t>::min(),
                                   std::numeric_limits<std::int32_t>::max(), "must be a robot id");
      const long tag = l.integer(entry.second, key, 0, kMaxTagId, "must be a tag36h11 id in [0, 586]");
      if (!tags.insert(tag).second) l.fail(key, "tag id used twice", Loader::text(entry.second));
      appearance.tag_ids[static_cast<int>(robot)] = static_cast<int>(tag);
    }
  }
}

void parseLink(const Loader& l, const YAML::Node& node, LinkConfig& link) {
  l.requireMap(node, "link", {"latency", "model", "mode_encoding", "command_timeout"});
  if (node["latency"]) link.latency = l.number(node["latency"], "link.latency", 0.0, 5.0, false, "must be in [0, 5]");
  if (node["command_timeout"]) {
    link.command_timeout = l.number(node["command_timeout"], "link.command_timeout", 0.0, 60.0,
                                    false, "must be in [0, 60]");
  }
  if (const YAML::Node model = node["model"]) {
    const std::string m = Loader::text(model);
    if (m == "create1") {
      link.model = oi::Model::kCreate1;
    } else if (m == "create2") {
      link.model = oi::Model::kCreate2;
    } else {
      l.fail("link.model", "must be create1 or create2", m);
    }
  }
  if (const YAML::Node encoding = node["mode_encoding"]) {
    const std::string e = Loader::text(encoding);
    if (e == "spec") {
      link.mode_encoding = oi::OiModeEncoding::kSpec;
    } else if (e == "plus_one") {
      link.mode_encoding = oi::OiModeEncoding::kPlusOne;
    } else {
      l.fail("link.mode_encoding", "must be spec or plus_one", e);
    }
  }
}

FaultSpec parseFaultNode(const Loader& l, const YAML::Node& node, const std::string& key) {
  l.requireMap(node, key, {"kind", "robot", "start", "duration", "latency"});
  FaultSpec fault;
  if (!node["kind"]) l.fail(key + ".kind", "is required");
  const std::string kind = Loader::text(node["kind"]);
  if (kind == "link_drop") {
    fault.kind = FaultSpec::Kind::kLinkDrop;
  } else if (kind == "camera_stall") {
    fault.kind = FaultSpec::Kind::kCameraStall;
  } else if (kind == "latency") {
    fault.kind = FaultSpec::Kind::kLatency;
  } else if (kind == "wheel_drop") {
    fault.kind = FaultSpec::Kind::kWheelDrop;
  } else {
    l.fail(key + ".kind", "must be link_drop, camera_stall, latency or wheel_drop", kind);
  }
  const bool needs_robot = fault.kind != FaultSpec::Kind::kCameraStall;
  if (needs_robot && !node["robot"]) l.fail(key + ".robot", "is required for " + kind);
  if (!needs_robot && node["robot"]) l.fail(key + ".robot", "not allowed for camera_stall");
  if (node["robot"]) {
    fault.robot_id = static_cast<int>(l.integer(node["robot"], key + ".robot",
                                                std::numeric_limits<std::int32_t>::min(),
                                                std::numeric_limits<std::int32_t>::max(),
                                                "must be a robot id"));
  }
  for (const char* field : {"start", "duration"}) {
    if (!node[field]) l.fail(key + "." + field, "is required");
  }
  fault.start = l.number(node["start"], key + ".start", 0.0, 1e6, false, "must be in [0, 1e6]");
  fault.duration = l.number(node["duration"], key + ".duration", 0.0, 1e6, true, "must be in (0, 1e6]");
  if (fault.kind == FaultSpec::Kind::kLatency) {
    if (!node["latency"]) l.fail(key + ".latency", "is required for latency");
    fault.latency = l.number(node["latency"], key + ".latency", 0.0, 5.0, false, "must be in [0, 5]");
  } else if (node["latency"]) {
    l.fail(key + ".latency", "only allowed for latency faults");
  }
  return fault;
}

}  // namespace

SimulatorConfig parseSimulatorConfig(const std::string& yaml_text, const std::string& origin,
                                     const std::filesystem::path& base_dir) {
  const Loader l(origin, base_dir);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw SimulatorConfigError(oneLine(origin + ": line " + std::to_string(e.mark.line + 1) +
                                       ", column " + std::to_string(e.mark.column + 1) +
                                       ": YAML syntax error: " + e.msg));
  }
  SimulatorConfig config;
  if (root.IsNull()) return config;
  l.requireMap(root, "(document)",
               {"scenario", "run_dir", "trace", "metrics", "physics_step", "real_time_factor",
                "trace_period", "dds", "camera", "robots", "link", "faults"});
  for (const auto& entry : root) {
    const std::string name = entry.first.as<std::string>();
    const YAML::Node& v = entry.second;
    if (name == "scenario") {
      config.scenario = l.path(v, name);
    } else if (name == "run_dir") {
      config.run_dir = l.path(v, name);
    } else if (name == "trace") {
      config.trace = l.path(v, name);
    } else if (name == "metrics") {
      config.metrics = l.path(v, name);
    } else if (name == "physics_step") {
      config.physics_step = l.number(v, name, 0.0, 0.05, true, "must be in (0, 0.05]");
    } else if (name == "real_time_factor") {
      config.real_time_factor = l.number(v, name, 0.0, 100.0, true, "must be in (0, 100]");
    } else if (name == "trace_period") {
      config.trace_period = l.number(v, name, 0.0, 60.0, false, "must be in [0, 60]");
    } else if (name == "dds") {
      try {
        config.dds = dds::parseParticipantConfig(v, origin, base_dir);
      } catch (const dds::DdsConfigError& e) {
        throw SimulatorConfigError(e.what());
      }
    } else if (name == "camera") {
      parseCamera(l, v, config.camera);
    } else if (name == "robots") {
      parseAppearance(l, v, config.appearance);
    } else if (name == "link") {
      parseLink(l, v, config.link);
    } else if (name == "faults") {
      if (!v.IsSequence()) l.fail(name, "must be a sequence of faults", Loader::text(v));
      for (std::size_t i = 0; i < v.size(); ++i) {
        config.faults.push_back(parseFaultNode(l, v[i], "faults[" + std::to_string(i) + "]"));
      }
    }
  }
  return config;
}

SimulatorConfig loadSimulatorConfig(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw SimulatorConfigError(file.string() + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseSimulatorConfig(text.str(), file.string(), file.parent_path());
}

std::optional<FaultSpec> parseFault(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t colon = text.find(':', begin);
    parts.push_back(text.substr(begin, colon == std::string::npos ? std::string::npos : colon - begin));
    if (colon == std::string::npos) break;
    begin = colon + 1;
  }
  const auto num = [](const std::string& s) -> std::optional<double> {
    double value = 0.0;
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (error != std::errc() || end != s.data() + s.size() || !std::isfinite(value)) return std::nullopt;
    return value;
  };
  const auto robot = [](const std::string& s) -> std::optional<int> {
    int value = 0;
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (error != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return value;
  };
  FaultSpec fault;
  std::size_t times = 1;
  const std::string& kind = parts[0];
  if (kind == "camera_stall" && parts.size() == 3) {
    fault.kind = FaultSpec::Kind::kCameraStall;
  } else if ((kind == "link_drop" || kind == "wheel_drop") && parts.size() == 4) {
    fault.kind = kind == "link_drop" ? FaultSpec::Kind::kLinkDrop : FaultSpec::Kind::kWheelDrop;
    times = 2;
  } else if (kind == "latency" && parts.size() == 5) {
    fault.kind = FaultSpec::Kind::kLatency;
    times = 2;
  } else {
    return std::nullopt;
  }
  if (times == 2) {
    const auto id = robot(parts[1]);
    if (!id) return std::nullopt;
    fault.robot_id = *id;
  }
  const auto start = num(parts[times]);
  const auto duration = num(parts[times + 1]);
  if (!start || !duration || *start < 0.0 || !(*duration > 0.0)) return std::nullopt;
  fault.start = *start;
  fault.duration = *duration;
  if (fault.kind == FaultSpec::Kind::kLatency) {
    const auto latency = num(parts[4]);
    if (!latency || *latency < 0.0 || *latency > 5.0) return std::nullopt;
    fault.latency = *latency;
  }
  return fault;
}

}  // namespace hrvo::simulator
