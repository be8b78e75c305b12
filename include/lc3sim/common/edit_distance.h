#pragma once
/// \file
/// How far apart two names are, for the "did you mean" of an error (a metric name in
/// `plot --compare`, a joint of a limits file).

#include <cstddef>
#include <string>

namespace lc3sim {

/// Levenshtein distance: single-character insertions, deletions and substitutions.
size_t EditDistance(const std::string& a, const std::string& b);

}  // namespace lc3sim
