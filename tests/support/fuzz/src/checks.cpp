// SPDX-License-Identifier: Apache-2.0
#include "hrvo/fuzz/checks.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <system_error>

#include "hrvo/fuzz/fuzz_input.h"
#include "hrvo/fuzz/yaml_mutator.h"

namespace hrvo::fuzz {
namespace {

std::string hex(std::span<const std::uint8_t> bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  out.reserve(2 * bytes.size());
  for (const std::uint8_t b : bytes) {
    out += kDigits[b >> 4U];
    out += kDigits[b & 0xfU];
  }
  return out;
}

std::span<const std::uint8_t> bytesOf(std::string_view text) {
  return {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()};
}

}  // namespace

void enforce(const Problem& problem) {
  if (problem) {
    std::fprintf(stderr, "fuzz invariant broken: %s\n", problem->c_str());
    std::abort();
  }
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a swap fails every check at once.
Problem checkConfigMessage(std::string_view message, std::string_view origin) {
  std::string prefix(origin);
  prefix += ": ";
  if (!message.starts_with(prefix)) {
    std::string problem = "message does not begin with '";
    problem += prefix;
    problem += "': ";
    problem += message;
    return problem;
  }
  if (message.size() == prefix.size()) return std::string("message says nothing after the file");
  const bool control = std::ranges::any_of(
      message, [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; });
  if (control) {
    std::string problem = "message is not one clean line (control characters): ";
    problem += message;
    return problem;
  }
  return std::nullopt;
}

ScratchConfig::ScratchConfig(const std::filesystem::path& config_root, const std::string& subdir) {
  namespace fs = std::filesystem;
  std::string name = "hrvo_fuzz_";
  name += std::to_string(::getpid());
  name += '_';
  name += subdir;
  root_ = fs::temp_directory_path() / name;
  fs::remove_all(root_);
  fs::create_directories(root_ / subdir);
  for (const fs::directory_entry& entry : fs::directory_iterator(config_root)) {
    if (entry.path().filename() != subdir) {
      fs::create_directory_symlink(fs::absolute(entry.path()), root_ / entry.path().filename());
    }
  }
  file_ = root_ / subdir / "fuzz_input.yaml";
}

ScratchConfig::~ScratchConfig() {
  std::error_code ignored;
  std::filesystem::remove_all(root_, ignored);
}

const std::filesystem::path& ScratchConfig::write(std::string_view text) {
  std::ofstream out(file_, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  return file_;
}

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): the fuzz drivers' seed, count, size order.
Problem runRandomInputs(const Check& check, std::uint64_t seed, int iterations,
                        std::size_t max_size) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> size(0, max_size);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<std::uint8_t> input;
  for (int i = 0; i < iterations; ++i) {
    input.resize(size(rng));
    for (std::uint8_t& b : input) b = static_cast<std::uint8_t>(byte(rng));
    if (Problem problem = check(input)) {
      std::string report = "iteration ";
      report += std::to_string(i);
      report += ", input ";
      report += hex(input);
      report += ": ";
      report += *problem;
      return report;
    }
  }
  return std::nullopt;
}

Problem runMutatedYaml(const Check& check, const std::vector<std::string>& seeds,
                       // NOLINTNEXTLINE(bugprone-easily-swappable-parameters): seed, then count.
                       std::uint64_t seed, int iterations) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<std::uint8_t> choices(64);
  for (int i = 0; i < iterations; ++i) {
    for (std::uint8_t& b : choices) b = static_cast<std::uint8_t>(byte(rng));
    FuzzInput in(choices);
    const std::string& base = seeds[in.index(seeds.size())];
    // Every tenth input is the seed itself, or nearly: the loaders' happy path stays covered.
    const std::string text = i % 10 == 0 ? base : mutateYaml(base, in);
    if (Problem problem = check(bytesOf(text))) {
      std::string report = "iteration ";
      report += std::to_string(i);
      report += ", text:\n";
      report += text;
      report += "\n-> ";
      report += *problem;
      return report;
    }
  }
  return std::nullopt;
}

}  // namespace hrvo::fuzz
