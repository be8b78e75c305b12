#pragma once
/// \file
/// A check the controllers' constructors and the pseudo-inverse's share. Not installed.

#include <stdexcept>
#include <string>

namespace lc3sim::control::internal {

/// Throws std::invalid_argument ("<owner>: unknown <field> <value>", as MakeLpSolver()'s
/// "unknown backend") unless `value` is an enumerator from the first to `last`: a value cast
/// from an integer out of range was taken for one of them (an LC³ objective of 9 commanded
/// zero with status ok, a pose error of 7 was the dual-quaternion log).
template <typename Enum>
void RequireKnown(const char* owner, const char* field, Enum value, Enum last) {
  const int index = static_cast<int>(value);
  if (index >= 0 && index <= static_cast<int>(last)) return;
  throw std::invalid_argument(std::string(owner) + ": unknown " + field + " " +
                              std::to_string(index));
}

}  // namespace lc3sim::control::internal
