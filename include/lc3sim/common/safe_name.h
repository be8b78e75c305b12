#pragma once
/// \file
/// The names that become folder names inside `-o` (scenario, controller and chain names,
/// hence run ids): one path component of letters, digits, '_', '-' and '.', not starting
/// with '.' (so never "." or ".." or a hidden file), at most kMaxNameLength characters.

#include <string>

namespace lc3sim {

constexpr size_t kMaxNameLength = 100;
/// A run id joins names (scenario, sweep point, controller); it must fit a file name.
constexpr size_t kMaxRunIdLength = 255;

/// True when `name` follows the rule above, with at most `max_length` characters.
bool IsSafeName(const std::string& name, size_t max_length = kMaxNameLength);

/// What the rule is, for error messages.
const char* SafeNameRule();

}  // namespace lc3sim
