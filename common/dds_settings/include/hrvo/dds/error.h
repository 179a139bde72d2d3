// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdexcept>

namespace hrvo::dds {

/// Creating a DDS entity failed (profiles file missing or malformed, unknown profile, entity
/// refused by Fast DDS). what() is one line that names the file, profile or topic involved.
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A participant setting from YAML or the environment breaks its rule. what() is one line:
/// "<origin>: <key>: <rule> (got '<value>')".
class DdsConfigError : public DdsError {
 public:
  using DdsError::DdsError;
};

}  // namespace hrvo::dds
