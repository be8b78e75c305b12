#pragma once
/// \file
/// Splitting a line or a dotted name into its parts.

#include <string>
#include <vector>

namespace lc3sim {

/// The parts of `text` between each `separator`, empty parts kept: "a,,b" → {"a", "", "b"},
/// "" → {""}. For lines of a CSV file lc3sim writes (never quoted) and metric paths.
std::vector<std::string> SplitAt(const std::string& text, char separator);

/// `text` without the spaces and tabs around it: " 0.1 " → "0.1", "  " → "".
std::string TrimSpaces(const std::string& text);

}  // namespace lc3sim
