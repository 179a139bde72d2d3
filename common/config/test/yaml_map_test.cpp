// SPDX-License-Identifier: Apache-2.0
#include "hrvo/config/yaml_map.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "hrvo/config/scenario.h"

namespace hrvo::config {
namespace {

const std::string kOrigin = "bridge.yaml";

YamlMap parse(const std::string& yaml) { return YamlMap::parse(yaml, kOrigin); }

/// The message of the ConfigError that `read` throws on the map of `yaml`, or "<no error>".
std::string errorOf(const std::string& yaml, const std::function<void(const YamlMap&)>& read) {
  try {
    read(parse(yaml));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<no error>";
}

/// The message of the ConfigError that parsing `yaml` throws, or "<no error>".
std::string parseErrorOf(const std::string& yaml) {
  return errorOf(yaml, [](const YamlMap&) {});
}

// ---------------------------------------------------------------------------------------------
// Values.

TEST(YamlMap, ReadsEveryKindOfValue) {
  const YamlMap map = parse(R"(rate: 15
gain: -0.5
margin: 0
count: +7
domain: 42
enabled: TRUE
port: /dev/ttyUSB0
mode: full
start: [1.5, -2, 3e-1]
)");
  EXPECT_DOUBLE_EQ(map.positive("rate"), 15.0);
  EXPECT_DOUBLE_EQ(map.number("gain"), -0.5);
  EXPECT_DOUBLE_EQ(map.nonNegative("margin"), 0.0);
  EXPECT_EQ(map.integer("count"), 7);
  EXPECT_EQ(map.integerIn("domain", 0, 232), 42);
  EXPECT_TRUE(map.boolean("enabled"));
  EXPECT_EQ(map.string("port"), "/dev/ttyUSB0");
  EXPECT_EQ(map.oneOf("mode", {"passive", "safe", "full"}), "full");
  EXPECT_EQ(map.numbers("start", 3), (std::vector<double>{1.5, -2.0, 0.3}));
  EXPECT_NO_THROW(map.finish());
}

TEST(YamlMap, FallbacksApplyOnlyWhenTheKeyIsAbsent) {
  const YamlMap map = parse("rate: 30\n");
  EXPECT_DOUBLE_EQ(map.number("gain", 2.5), 2.5);
  EXPECT_DOUBLE_EQ(map.positive("speed", 0.25), 0.25);
  EXPECT_DOUBLE_EQ(map.nonNegative("margin", 0.1), 0.1);
  EXPECT_EQ(map.integer("count", 3), 3);
  EXPECT_EQ(map.integerIn("domain", 0, 232, 5), 5);
  EXPECT_FALSE(map.boolean("enabled", false));
  EXPECT_EQ(map.string("port", "/dev/null"), "/dev/null");
  EXPECT_EQ(map.oneOf("mode", {"safe", "full"}, "safe"), "safe");
  EXPECT_FALSE(map.optionalMap("serial").has_value());
  EXPECT_DOUBLE_EQ(map.positive("rate", 15.0), 30.0);
  EXPECT_NO_THROW(map.finish());
}

TEST(YamlMap, FallbackAccessorsStillCheckAPresentValue) {
  EXPECT_EQ(errorOf("rate: -1\n", [](const YamlMap& m) { (void)m.positive("rate", 15.0); }),
            "bridge.yaml: rate: must be > 0 (got '-1')");
  EXPECT_EQ(
      errorOf("domain: 300\n", [](const YamlMap& m) { (void)m.integerIn("domain", 0, 232, 0); }),
      "bridge.yaml: domain: must be an integer in [0, 232] (got '300')");
  EXPECT_EQ(errorOf("mode: ~\n", [](const YamlMap& m) { (void)m.oneOf("mode", {"a"}, "a"); }),
            "bridge.yaml: mode: expected a string (got 'null')");
}

TEST(YamlMap, HasDoesNotMarkAKeyRead) {
  const YamlMap map = parse("rate: 15\n");
  EXPECT_TRUE(map.has("rate"));
  EXPECT_FALSE(map.has("gain"));
  try {
    map.finish();
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "bridge.yaml: rate: unknown key (got '15')");
  }
}

TEST(YamlMap, CopiesShareWhatWasRead) {
  const YamlMap map = parse("rate: 15\n");
  const YamlMap copy = map;  // NOLINT(performance-unnecessary-copy-initialization): the point
  EXPECT_DOUBLE_EQ(copy.number("rate"), 15.0);
  EXPECT_NO_THROW(map.finish());
}

// ---------------------------------------------------------------------------------------------
// Errors of each accessor.

TEST(YamlMapErrors, MissingRequiredKey) {
  const auto missing = [](const std::function<void(const YamlMap&)>& read) {
    return errorOf("other: 1\n", read);
  };
  const std::string expected = "bridge.yaml: rate: missing required key";
  EXPECT_EQ(missing([](const YamlMap& m) { (void)m.number("rate"); }), expected);
  EXPECT_EQ(missing([](const YamlMap& m) { (void)m.positive("rate"); }), expected);
  EXPECT_EQ(missing([](const YamlMap& m) { (void)m.nonNegative("rate"); }), expected);
  EXPECT_EQ(missing([](const YamlMap& m) { (void)m.integer("rate"); }), expected);
  EXPECT_EQ(missing([](const YamlMap& m) { (void)m.integerIn("rate", 0, 1); }), expected);
  EXPECT_EQ(missing([](const YamlMap& m) { (void)m.integer64In("rate", 0, 1); }), expected);
  EXPECT_EQ(missing([](const YamlMap& m) { (void)m.numberIn("rate", 0.0, 1.0); }), expected);
  EXPECT_EQ(missing([](const YamlMap& m) { (void)m.positiveUpTo("rate", 1.0); }), expected);
  EXPECT_EQ(missing([](const YamlMap& m) { (void)m.boolean("rate"); }), expected);
  EXPECT_EQ(missing([](const YamlMap& m) { (void)m.string("rate"); }), expected);
  EXPECT_EQ(missing([](const YamlMap& m) { (void)m.oneOf("rate", {"a", "b"}); }), expected);
  EXPECT_EQ(missing([](const YamlMap& m) { (void)m.numbers("rate", 2); }), expected);
  EXPECT_EQ(missing([](const YamlMap& m) { (void)m.map("rate"); }), expected);
  EXPECT_EQ(missing([](const YamlMap& m) { (void)m.maps("rate"); }), expected);
  EXPECT_EQ(missing([](const YamlMap& m) { (void)m.node("rate"); }), expected);
}

TEST(YamlMapErrors, ExpectedANumber) {
  const auto number = [](const YamlMap& m) { (void)m.number("gain"); };
  EXPECT_EQ(errorOf("gain: abc\n", number), "bridge.yaml: gain: expected a number (got 'abc')");
  EXPECT_EQ(errorOf("gain: '0.5'\n", number),
            "bridge.yaml: gain: expected a number (got '\"0.5\"')");
  EXPECT_EQ(errorOf("gain: ~\n", number), "bridge.yaml: gain: expected a number (got 'null')");
  EXPECT_EQ(errorOf("gain: [1, 2]\n", number),
            "bridge.yaml: gain: expected a number (got '[1, 2]')");
  EXPECT_EQ(errorOf("gain: .nan\n", number), "bridge.yaml: gain: must be finite (got '.nan')");
  EXPECT_EQ(errorOf("gain: -.inf\n", number), "bridge.yaml: gain: must be finite (got '-.inf')");
}

TEST(YamlMapErrors, OutOfRangeNumbers) {
  EXPECT_EQ(errorOf("rate: 0\n", [](const YamlMap& m) { (void)m.positive("rate"); }),
            "bridge.yaml: rate: must be > 0 (got '0')");
  EXPECT_EQ(errorOf("rate: '2'\n", [](const YamlMap& m) { (void)m.positive("rate"); }),
            "bridge.yaml: rate: expected a number (got '\"2\"')");
  EXPECT_EQ(errorOf("margin: -0.01\n", [](const YamlMap& m) { (void)m.nonNegative("margin"); }),
            "bridge.yaml: margin: must be >= 0 (got '-0.01')");
}

TEST(YamlMapErrors, NumberIn) {
  const auto gain = [](const YamlMap& m) { return m.numberIn("gain", -0.5, 2.5); };
  EXPECT_DOUBLE_EQ(gain(parse("gain: -0.5\n")), -0.5);  // both ends are in
  EXPECT_DOUBLE_EQ(gain(parse("gain: 2.5\n")), 2.5);
  EXPECT_EQ(errorOf("gain: 2.51\n", gain),
            "bridge.yaml: gain: must be in [-0.5, 2.5] (got '2.51')");
  EXPECT_EQ(errorOf("gain: -1\n", gain), "bridge.yaml: gain: must be in [-0.5, 2.5] (got '-1')");
  EXPECT_EQ(errorOf("gain: high\n", gain), "bridge.yaml: gain: expected a number (got 'high')");
  EXPECT_EQ(errorOf("gain: .inf\n", gain), "bridge.yaml: gain: must be finite (got '.inf')");
  EXPECT_EQ(errorOf("t: 2e6\n", [](const YamlMap& m) { (void)m.numberIn("t", 0.0, 1e6); }),
            "bridge.yaml: t: must be in [0, 1e+06] (got '2e6')");
  EXPECT_DOUBLE_EQ(parse("a: 1\n").numberIn("gain", 0.0, 1.0, 0.25), 0.25);
  EXPECT_EQ(errorOf("gain: 3\n", [](const YamlMap& m) { (void)m.numberIn("gain", 0.0, 1.0, 0.5); }),
            "bridge.yaml: gain: must be in [0, 1] (got '3')");
}

TEST(YamlMapErrors, PositiveUpTo) {
  const auto rate = [](const YamlMap& m) { return m.positiveUpTo("rate", 100.0); };
  EXPECT_DOUBLE_EQ(rate(parse("rate: 100\n")), 100.0);  // the upper end is in
  EXPECT_DOUBLE_EQ(rate(parse("rate: 1e-9\n")), 1e-9);
  EXPECT_EQ(errorOf("rate: 0\n", rate), "bridge.yaml: rate: must be in (0, 100] (got '0')");
  EXPECT_EQ(errorOf("rate: -3\n", rate), "bridge.yaml: rate: must be in (0, 100] (got '-3')");
  EXPECT_EQ(errorOf("rate: 100.5\n", rate), "bridge.yaml: rate: must be in (0, 100] (got '100.5')");
  EXPECT_EQ(errorOf("rate: [1]\n", rate), "bridge.yaml: rate: expected a number (got '[1]')");
  EXPECT_DOUBLE_EQ(parse("a: 1\n").positiveUpTo("step", 0.05, 0.005), 0.005);
  EXPECT_EQ(
      errorOf("step: 0.06\n", [](const YamlMap& m) { (void)m.positiveUpTo("step", 0.05, 0.005); }),
      "bridge.yaml: step: must be in (0, 0.05] (got '0.06')");
}

TEST(YamlMapErrors, Integer64In) {
  const auto seed = [](const YamlMap& m) {
    return m.integer64In("seed", 0, std::numeric_limits<std::int64_t>::max());
  };
  EXPECT_EQ(seed(parse("seed: 9223372036854775807\n")), std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(seed(parse("seed: 4294967296\n")), std::int64_t{1} << 32);  // beyond int
  const std::string rule = "bridge.yaml: seed: must be an integer in [0, 9223372036854775807]";
  EXPECT_EQ(errorOf("seed: -1\n", seed), rule + " (got '-1')");
  EXPECT_EQ(errorOf("seed: 9223372036854775808\n", seed), rule + " (got '9223372036854775808')");
  EXPECT_EQ(errorOf("seed: 1.5\n", seed), rule + " (got '1.5')");
  EXPECT_EQ(errorOf("seed: '7'\n", seed), rule + " (got '\"7\"')");
  EXPECT_EQ(parse("a: 1\n").integer64In("seed", 0, 10, 3), 3);
}

TEST(YamlMapErrors, ExpectedAnInteger) {
  const auto integer = [](const YamlMap& m) { (void)m.integer("count"); };
  EXPECT_EQ(errorOf("count: 1.5\n", integer),
            "bridge.yaml: count: expected an integer (got '1.5')");
  EXPECT_EQ(errorOf("count: \"3\"\n", integer),
            "bridge.yaml: count: expected an integer (got '\"3\"')");
  EXPECT_EQ(errorOf("count: 99999999999\n", integer),
            "bridge.yaml: count: out of range for an integer (got '99999999999')");
}

TEST(YamlMapErrors, IntegerIn) {
  const auto domain = [](const YamlMap& m) { (void)m.integerIn("domain", 0, 232); };
  EXPECT_EQ(errorOf("domain: 233\n", domain),
            "bridge.yaml: domain: must be an integer in [0, 232] (got '233')");
  EXPECT_EQ(errorOf("domain: -1\n", domain),
            "bridge.yaml: domain: must be an integer in [0, 232] (got '-1')");
  EXPECT_EQ(errorOf("domain: 2.5\n", domain),
            "bridge.yaml: domain: must be an integer in [0, 232] (got '2.5')");
  EXPECT_EQ(errorOf("domain: [1]\n", domain),
            "bridge.yaml: domain: must be an integer in [0, 232] (got '[1]')");
}

TEST(YamlMapErrors, ExpectedTrueOrFalse) {
  const auto boolean = [](const YamlMap& m) { (void)m.boolean("enabled"); };
  EXPECT_EQ(errorOf("enabled: yes\n", boolean),
            "bridge.yaml: enabled: expected true or false (got 'yes')");
  EXPECT_EQ(errorOf("enabled: 1\n", boolean),
            "bridge.yaml: enabled: expected true or false (got '1')");
  EXPECT_EQ(errorOf("enabled: 'true'\n", boolean),
            "bridge.yaml: enabled: expected true or false (got '\"true\"')");
  EXPECT_FALSE(parse("enabled: False\n").boolean("enabled"));
}

TEST(YamlMapErrors, ExpectedAString) {
  const auto string = [](const YamlMap& m) { (void)m.string("port"); };
  EXPECT_EQ(errorOf("port: {a: 1}\n", string),
            "bridge.yaml: port: expected a string (got '{a: 1}')");
  EXPECT_EQ(errorOf("port: ''\n", string), "bridge.yaml: port: must not be empty");
  EXPECT_EQ(parse("port: 42\n").string("port"), "42");
}

TEST(YamlMapErrors, OneOf) {
  const auto mode = [](const YamlMap& m) { (void)m.oneOf("mode", {"passive", "safe", "full"}); };
  EXPECT_EQ(errorOf("mode: fast\n", mode),
            "bridge.yaml: mode: must be one of passive, safe, full (got 'fast')");
  EXPECT_EQ(errorOf("mode: [safe]\n", mode), "bridge.yaml: mode: expected a string (got '[safe]')");
}

TEST(YamlMapErrors, NumbersCount) {
  const auto start = [](const YamlMap& m) { (void)m.numbers("start", 3); };
  EXPECT_EQ(errorOf("start: [1, 2]\n", start),
            "bridge.yaml: start: expected a sequence of 3 numbers (got '[1, 2]')");
  EXPECT_EQ(errorOf("start: 3\n", start),
            "bridge.yaml: start: expected a sequence of 3 numbers (got '3')");
  EXPECT_EQ(errorOf("start: [1, x, 3]\n", start),
            "bridge.yaml: start[1]: expected a number (got 'x')");
}

TEST(YamlMapErrors, ExpectedAMapping) {
  EXPECT_EQ(errorOf("serial: 7\n", [](const YamlMap& m) { (void)m.map("serial"); }),
            "bridge.yaml: serial: expected a mapping (got '7')");
  EXPECT_EQ(errorOf("serial: [1]\n", [](const YamlMap& m) { (void)m.optionalMap("serial"); }),
            "bridge.yaml: serial: expected a mapping (got '[1]')");
}

TEST(YamlMapErrors, Maps) {
  const auto robots = [](const YamlMap& m) { (void)m.maps("robots"); };
  EXPECT_EQ(errorOf("robots: []\n", robots),
            "bridge.yaml: robots: expected a non-empty sequence of mappings (got '[]')");
  EXPECT_EQ(errorOf("robots: {id: 1}\n", robots),
            "bridge.yaml: robots: expected a non-empty sequence of mappings (got '{id: 1}')");
  EXPECT_EQ(errorOf("robots: [{id: 1}, 7]\n", robots),
            "bridge.yaml: robots[1]: expected a mapping (got '7')");
}

TEST(YamlMapErrors, OptionalMaps) {
  const YamlMap map = parse("faults:\n  - {kind: a}\n  - {kind: b, colour: red}\nnone: []\n");
  EXPECT_TRUE(map.optionalMaps("absent").empty());
  EXPECT_TRUE(map.optionalMaps("none").empty());
  const std::vector<YamlMap> faults = map.optionalMaps("faults");
  ASSERT_EQ(faults.size(), 2U);
  EXPECT_EQ(faults[1].pathOf("kind"), "faults[1].kind");
  EXPECT_EQ(faults[0].string("kind"), "a");
  EXPECT_EQ(faults[1].string("kind"), "b");
  try {
    map.finish();  // finish() checks the elements too
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "bridge.yaml: faults[1].colour: unknown key (got 'red')");
  }
  const auto faults_of = [](const YamlMap& m) { (void)m.optionalMaps("faults"); };
  EXPECT_EQ(errorOf("faults: {kind: a}\n", faults_of),
            "bridge.yaml: faults: expected a sequence of mappings (got '{kind: a}')");
  EXPECT_EQ(errorOf("faults: ~\n", faults_of),
            "bridge.yaml: faults: expected a sequence of mappings (got 'null')");
  EXPECT_EQ(errorOf("faults: [{kind: a}, 7]\n", faults_of),
            "bridge.yaml: faults[1]: expected a mapping (got '7')");
}

TEST(YamlMap, KeysOfAMappingKeyedByIds) {
  const YamlMap ids = parse("tag_ids: {7: 1, -3: 2, +2: 3, \"4\": 4}\n").map("tag_ids");
  EXPECT_EQ(ids.keys(), (std::vector<std::string>{"7", "-3", "+2", "4"}));
  EXPECT_EQ(ids.integerKey("7"), 7);
  EXPECT_EQ(ids.integerKey("-3"), -3);
  EXPECT_EQ(ids.integerKey("+2"), 2);
  EXPECT_EQ(ids.integerKey("4"), 4);
  try {
    ids.finish();  // keys() reads nothing
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "bridge.yaml: tag_ids.7: unknown key (got '1')");
  }
  for (const std::string& key : ids.keys()) {
    (void)ids.integer(key);
  }
  EXPECT_NO_THROW(ids.finish());
}

TEST(YamlMapErrors, IntegerKey) {
  const auto key = [](std::string_view k) {
    return [k](const YamlMap& m) { (void)m.map("tag_ids").integerKey(k); };
  };
  const std::string yaml = "tag_ids: {}\n";
  EXPECT_EQ(errorOf(yaml, key("one")), "bridge.yaml: tag_ids: expected an integer key (got 'one')");
  EXPECT_EQ(errorOf(yaml, key("1.5")), "bridge.yaml: tag_ids: expected an integer key (got '1.5')");
  EXPECT_EQ(errorOf(yaml, key("99999999999")),
            "bridge.yaml: tag_ids: expected an integer key (got '99999999999')");
  EXPECT_EQ(errorOf(yaml, key("a\nb")),
            "bridge.yaml: tag_ids: expected an integer key (got 'a\\nb')");
  EXPECT_EQ(errorOf("a: 1\n", [](const YamlMap& m) { (void)m.integerKey("a"); }),
            "bridge.yaml: (document): expected an integer key (got 'a')");
}

TEST(YamlMapErrors, UnknownKeyIsTheFirstUnreadInFileOrder) {
  EXPECT_EQ(errorOf("rate: 15\ncolour: red\nshape: [1, 'x']\n",
                    [](const YamlMap& m) {
                      (void)m.number("rate");
                      m.finish();
                    }),
            "bridge.yaml: colour: unknown key (got 'red')");
  EXPECT_EQ(errorOf("extra:\n  a: [1, 'x']\n  b: ~\n", [](const YamlMap& m) { m.finish(); }),
            "bridge.yaml: extra: unknown key (got '{a: [1, \"x\"], b: null}')");
}

TEST(YamlMapErrors, DuplicateKey) {
  EXPECT_EQ(parseErrorOf("rate: 15\ngain: 1\nrate: 30\n"),
            "bridge.yaml: rate: duplicate key (got '30')");
  EXPECT_EQ(
      errorOf("serial: {port: a, port: b}\n", [](const YamlMap& m) { (void)m.map("serial"); }),
      "bridge.yaml: serial.port: duplicate key (got 'b')");
}

TEST(YamlMapErrors, NestedPaths) {
  const std::string yaml = R"(serial:
  port: /dev/ttyUSB0
  baud: fast
  timing: {timeout: -1}
)";
  EXPECT_EQ(errorOf(yaml, [](const YamlMap& m) { (void)m.map("serial").integer("baud"); }),
            "bridge.yaml: serial.baud: expected an integer (got 'fast')");
  EXPECT_EQ(
      errorOf(yaml,
              [](const YamlMap& m) { (void)m.map("serial").map("timing").positive("timeout"); }),
      "bridge.yaml: serial.timing.timeout: must be > 0 (got '-1')");
  EXPECT_EQ(errorOf(yaml, [](const YamlMap& m) { (void)m.map("serial").string("device"); }),
            "bridge.yaml: serial.device: missing required key");
  const YamlMap serial = parse(yaml).map("serial");
  EXPECT_EQ(serial.path(), "serial");
  EXPECT_EQ(serial.pathOf("port"), "serial.port");
  EXPECT_EQ(serial.origin(), kOrigin);
}

TEST(YamlMapErrors, SequenceElementPaths) {
  const std::string yaml = R"(robots:
  - {id: 1, device: /dev/a}
  - {id: 2, device: /dev/b}
  - {id: 3, device: [x]}
)";
  EXPECT_EQ(errorOf(yaml,
                    [](const YamlMap& m) {
                      for (const YamlMap& robot : m.maps("robots")) {
                        (void)robot.string("device");
                      }
                    }),
            "bridge.yaml: robots[2].device: expected a string (got '[x]')");
  EXPECT_EQ(parse(yaml).maps("robots")[2].pathOf("device"), "robots[2].device");
}

TEST(YamlMapErrors, FinishChecksNestedMapsInFileOrder) {
  const std::string yaml = R"(serial: {port: a, parity: even}
robots:
  - {id: 1}
  - {id: 2, colour: red}
extra: 1
)";
  const auto read = [](const YamlMap& m) {
    (void)m.map("serial").string("port");
    for (const YamlMap& robot : m.maps("robots")) {
      (void)robot.integer("id");
    }
  };
  EXPECT_EQ(errorOf(yaml,
                    [&](const YamlMap& m) {
                      read(m);
                      m.finish();
                    }),
            "bridge.yaml: serial.parity: unknown key (got 'even')");
  EXPECT_EQ(errorOf(yaml,
                    [&](const YamlMap& m) {
                      read(m);
                      (void)m.map("serial").string("parity");
                      m.finish();
                    }),
            "bridge.yaml: robots[1].colour: unknown key (got 'red')");
  EXPECT_EQ(errorOf(yaml,
                    [&](const YamlMap& m) {
                      read(m);
                      const std::vector<YamlMap> robots = m.maps("robots");
                      robots[1].finish();
                    }),
            "bridge.yaml: robots[1].colour: unknown key (got 'red')");
}

TEST(YamlMapErrors, FailNamesKeyAndValue) {
  EXPECT_EQ(
      errorOf("min: 3\nmax: 2\n", [](const YamlMap& m) { m.fail("max", "must be >= min (3)"); }),
      "bridge.yaml: max: must be >= min (3) (got '2')");
  EXPECT_EQ(errorOf("serial: {port: a}\n",
                    [](const YamlMap& m) { m.map("serial").fail("baud", "needed with port"); }),
            "bridge.yaml: serial.baud: needed with port");
  EXPECT_EQ(errorOf("a: 1\n", [](const YamlMap& m) { m.fail("", "is inconsistent"); }),
            "bridge.yaml: (document): is inconsistent");
}

// ---------------------------------------------------------------------------------------------
// Raw nodes, documents and files.

TEST(YamlMap, NodeGivesTheRawValueAndMarksItRead) {
  const YamlMap map = parse("dds: {profiles_file: qos.xml, domain_id: 3}\n");
  const YAML::Node dds = map.node("dds");
  ASSERT_TRUE(dds.IsMap());
  EXPECT_EQ(dds["profiles_file"].as<std::string>(), "qos.xml");
  EXPECT_NO_THROW(map.finish());
}

TEST(YamlMapErrors, Documents) {
  EXPECT_EQ(parseErrorOf("[1, 2]\n"), "bridge.yaml: (document): expected a mapping (got '[1, 2]')");
  EXPECT_EQ(parseErrorOf("# nothing here\n"), "bridge.yaml: (document): empty document");
  EXPECT_EQ(parseErrorOf("a: 1\n---\nb: 2\n"),
            "bridge.yaml: (document): expected one YAML document, found 2");
  EXPECT_EQ(parseErrorOf("[a, b]: 1\n"),
            "bridge.yaml: (document): expected a string key (got '[a, b]')");
}

TEST(YamlMap, AnEmptyDocumentMayMeanAnEmptyMapping) {
  for (const char* empty : {"", "# nothing here\n", "~\n"}) {
    const YamlMap map = YamlMap::parse(empty, kOrigin, {}, YamlMap::EmptyDocument::kEmptyMapping);
    EXPECT_TRUE(map.keys().empty()) << empty;
    EXPECT_DOUBLE_EQ(map.positive("rate", 15.0), 15.0) << empty;
    EXPECT_FALSE(map.optionalMap("serial")) << empty;
    EXPECT_NO_THROW(map.finish()) << empty;
    EXPECT_EQ(errorOf(empty, [](const YamlMap& m) { (void)m; }),
              "bridge.yaml: (document): empty document")
        << empty;  // the default
  }
  EXPECT_EQ(parseErrorOf("[1]\n"), "bridge.yaml: (document): expected a mapping (got '[1]')");
}

TEST(YamlMapErrors, SyntaxErrorNamesOriginAndLine) {
  const std::string message = parseErrorOf("rate: 15\nrobots: [{id: 1, start: [0, 0, 0]\n");
  EXPECT_EQ(message.rfind("bridge.yaml: line ", 0), 0U) << message;
  EXPECT_NE(message.find("YAML syntax error"), std::string::npos) << message;
}

class YamlMapFile : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("hrvo_yaml_map_test_" +
                  std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }

  // NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a name, then what the file holds.
  [[nodiscard]] std::filesystem::path write(const std::string& name,
                                            const std::string& text) const {
    std::filesystem::path file = directory_ / name;
    std::ofstream(file) << text;
    return file;
  }

  std::filesystem::path directory_;
};

TEST_F(YamlMapFile, LoadFileNamesTheFileAndItsDirectory) {
  const std::filesystem::path file = write("bridge.yaml", "rate: 15\n");
  const YamlMap map = YamlMap::loadFile(file);
  EXPECT_EQ(map.origin(), file.string());
  EXPECT_EQ(map.baseDirectory(), directory_);
  EXPECT_EQ(map.path(), "");
  EXPECT_DOUBLE_EQ(map.positive("rate"), 15.0);
}

TEST_F(YamlMapFile, AnEmptyFileMayMeanAnEmptyMapping) {
  const std::filesystem::path file = write("empty.yaml", "# all defaults\n");
  const YamlMap map = YamlMap::loadFile(file, YamlMap::EmptyDocument::kEmptyMapping);
  EXPECT_EQ(map.baseDirectory(), directory_);
  EXPECT_EQ(map.integer("count", 3), 3);
  try {
    (void)YamlMap::loadFile(file);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.what(), file.string() + ": (document): empty document");
  }
}

TEST_F(YamlMapFile, ParsedTextHasNoBaseDirectory) {
  EXPECT_TRUE(parse("rate: 1\n").baseDirectory().empty());
}

TEST_F(YamlMapFile, ErrorsNameTheFile) {
  const std::filesystem::path file = write("bridge.yaml", "rate: 15\n\nrate: [\n");
  try {
    (void)YamlMap::loadFile(file);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(file.string() + ": line ", 0), 0U) << message;
  }
  const std::filesystem::path missing = directory_ / "missing.yaml";
  try {
    (void)YamlMap::loadFile(missing);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.what(), missing.string() + ": cannot open file");
  }
}

TEST_F(YamlMapFile, AFileUpToTheCapLoadsAndOneByteMoreIsRefused) {
  // "rate: 15\n" and a comment that brings the file to exactly kMaxConfigFileBytes.
  std::string text = "rate: 15\n#";
  text.append(kMaxConfigFileBytes - text.size() - 1, 'x');
  text += '\n';
  ASSERT_EQ(text.size(), kMaxConfigFileBytes);
  EXPECT_DOUBLE_EQ(YamlMap::loadFile(write("at_cap.yaml", text)).positive("rate"), 15.0);

  const std::filesystem::path file = write("over_cap.yaml", text + "\n");
  try {
    (void)YamlMap::loadFile(file);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.what(), file.string() +
                            ": larger than 4194304 bytes, the most a settings or scenario file "
                            "may hold");
  }
}

TEST(YamlMap, ScenarioErrorIsAConfigError) {
  try {
    (void)parseScenario("name: s\n", "four.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "four.yaml: time_step: missing required key");
    EXPECT_NE(dynamic_cast<const ScenarioError*>(&e), nullptr);
  }
}

}  // namespace
}  // namespace hrvo::config

namespace hrvo::config {
namespace {

TEST(YamlMapErrors, DistinctIntegersNameTheBadElement) {
  const auto ids = [](const YamlMap& m) { (void)m.distinctIntegersIn("ids", 0, 586); };
  EXPECT_EQ(parse("ids: [4, 1, 9]\n").distinctIntegersIn("ids", 0, 586),
            (std::vector<int>{4, 1, 9}));
  EXPECT_EQ(errorOf("ids: []\n", ids),
            "bridge.yaml: ids: expected a non-empty sequence of integers (got '[]')");
  EXPECT_EQ(errorOf("ids: 3\n", ids),
            "bridge.yaml: ids: expected a non-empty sequence of integers (got '3')");
  EXPECT_EQ(errorOf("ids: [1, x]\n", ids),
            "bridge.yaml: ids[1]: must be an integer in [0, 586] (got 'x')");
  EXPECT_EQ(errorOf("ids: [1, 600]\n", ids),
            "bridge.yaml: ids[1]: must be an integer in [0, 586] (got '600')");
  EXPECT_EQ(errorOf("ids: [1, 2, 1]\n", ids), "bridge.yaml: ids[2]: appears twice (got '1')");
}

}  // namespace
}  // namespace hrvo::config
