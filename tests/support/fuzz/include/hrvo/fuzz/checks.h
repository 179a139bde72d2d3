// SPDX-License-Identifier: Apache-2.0
#pragma once

// What a fuzz check returns and how the two drivers use it: the libFuzzer target aborts on a
// problem (enforce), the seeded random test reports it with the input that caused it
// (runRandomInputs, runMutatedYaml).

#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

namespace hrvo::fuzz {

/// A broken invariant, in one sentence; nullopt when the input was handled correctly.
using Problem = std::optional<std::string>;

/// Checks one input (the bytes a libFuzzer target gets).
using Check = std::function<Problem(std::span<const std::uint8_t>)>;

/// For LLVMFuzzerTestOneInput: prints the problem and aborts, so that libFuzzer saves the input.
void enforce(const Problem& problem);

/// `message` is a config error as the style asks: one line that begins "<origin>: " and says
/// something after it.
Problem checkConfigMessage(std::string_view message, std::string_view origin);

/// Runs `load` on one config text. Fine when it returns or throws one of `Accepted` whose
/// message passes checkConfigMessage(origin); a problem when it throws anything else.
template <typename... Accepted>
Problem checkLoad(std::string_view origin, const std::function<void()>& load) {
  try {
    load();
    return std::nullopt;
  } catch (const std::exception& error) {
    if (!((dynamic_cast<const Accepted*>(&error) != nullptr) || ...)) {
      std::string problem = "threw ";
      problem += typeid(error).name();
      problem += " (not a config error): ";
      problem += error.what();
      return problem;
    }
    return checkConfigMessage(error.what(), origin);
  } catch (...) {
    return std::string("threw something that is not a std::exception");
  }
}

/// A directory that mirrors a config tree (config/<sub> entries are symbolic links to the real
/// ones) except for one real subdirectory, where the text under test is written, so that its
/// relative paths (../dds/hrvo_qos.xml, ../simulator/four_corners.yaml) still resolve. Removed
/// on destruction. For loaders that read files only.
class ScratchConfig {
 public:
  /// @param config_root the shipped config/ directory; @param subdir where the file goes.
  ScratchConfig(const std::filesystem::path& config_root, const std::string& subdir);
  ~ScratchConfig();
  ScratchConfig(const ScratchConfig&) = delete;
  ScratchConfig& operator=(const ScratchConfig&) = delete;

  /// Writes `text` to the file and returns its path.
  const std::filesystem::path& write(std::string_view text);
  [[nodiscard]] const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path root_;
  std::filesystem::path file_;
};

/// The whole content of a file ("" when it cannot be read).
std::string readText(const std::filesystem::path& file);

/// Feeds `iterations` random inputs of up to `max_size` bytes, made from `seed`, to `check`;
/// returns the first problem with the iteration and the input in hex.
Problem runRandomInputs(const Check& check, std::uint64_t seed, int iterations,
                        std::size_t max_size);

/// Feeds `iterations` mutations (mutateYaml) of the seed texts to `check` (as the text's bytes);
/// returns the first problem with the iteration and the mutated text.
Problem runMutatedYaml(const Check& check, const std::vector<std::string>& seeds,
                       std::uint64_t seed, int iterations);

}  // namespace hrvo::fuzz
