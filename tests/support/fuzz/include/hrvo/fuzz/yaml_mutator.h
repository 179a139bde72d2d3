// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <string_view>

#include "hrvo/fuzz/fuzz_input.h"

namespace hrvo::fuzz {

/// A few line-level mutations of YAML text, each chosen by `in`: a value replaced by a hostile
/// scalar or node (.nan, .inf, 1e999, -1, a huge integer, a quoted number, ~, [], {}, a deep
/// nesting, an alias, a tag, control bytes), a line duplicated (duplicate keys), deleted, moved
/// or re-indented, a key renamed, a byte flipped, the text cut short.
std::string mutateYaml(std::string_view text, FuzzInput& in);

}  // namespace hrvo::fuzz
