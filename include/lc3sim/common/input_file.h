#pragma once
/// \file
/// Every input file is read through here: it must be a regular file (not a folder, FIFO or
/// device, which would hang or never end) no larger than the limit for its kind, so that a
/// small mistake cannot exhaust memory (README, "What lc3sim guarantees").

#include <cstdint>
#include <string>

namespace lc3sim {

/// The size limits of lc3sim's inputs [bytes].
struct InputLimits {
  static constexpr std::uintmax_t kScenarioBytes = 4u << 20;  ///< scenario, limits, figure YAML
  static constexpr std::uintmax_t kUrdfBytes = 32u << 20;     ///< robot descriptions
  static constexpr std::uintmax_t kJsonBytes = 256u << 20;    ///< metrics, batch, baseline, claims
  static constexpr std::uintmax_t kTraceBytes = 4ull << 30;   ///< trace.csv read back by figures
  static constexpr std::uintmax_t kMeshBytes = 256u << 20;    ///< visual meshes
};

/// Throws InputError(path, 0, "", problem) unless `path` is a regular file (after following
/// symbolic links) of at most `max_bytes`. `what` names the kind of file in the message
/// ("scenario", "URDF", …).
void RequireInputFile(const std::string& path, std::uintmax_t max_bytes, const char* what);

/// RequireInputFile, then the whole file. Throws InputError when it cannot be read.
std::string ReadInputFile(const std::string& path, std::uintmax_t max_bytes, const char* what);

}  // namespace lc3sim
