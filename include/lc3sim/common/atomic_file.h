#pragma once
/// \file
/// Every output file is written through here: to a temporary beside the target, then
/// renamed over it, so a crash or a signal never leaves a half-written file.

#include <string>

namespace lc3sim {

/// What marks a temporary: `<path>.lc3sim-tmp.<pid>`, a name no user's file has, so that
/// the next lc3sim to take an output folder removes what a killed one left and nothing else.
inline constexpr const char* kTemporaryMarker = ".lc3sim-tmp.";

/// The temporary WriteFileAtomically writes `path` to first, in process `pid`.
std::string TemporaryPath(const std::string& path, long pid);

/// True when `path` is a device, a FIFO or a socket: what the rename of a temporary would
/// replace (as root, `-o /dev/null` replaced the machine's). A file, a link (replaced, not
/// followed) or nothing is not.
bool IsSpecialFile(const std::string& path);

/// Writes `content` to `path` atomically, creating parent folders; refuses an IsSpecialFile().
/// Throws std::runtime_error naming the path and the system's reason when it cannot.
void WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace lc3sim
