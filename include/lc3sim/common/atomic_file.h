#pragma once
/// \file
/// Every output file is written through here: to a temporary beside the target, then
/// renamed over it, so a crash or a signal never leaves a half-written file.

#include <string>

namespace lc3sim {

/// Writes `content` to `path` atomically, creating parent folders. Throws
/// std::runtime_error naming the path and the system's reason when it cannot.
void WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace lc3sim
