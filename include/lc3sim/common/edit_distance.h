#pragma once
/// \file
/// How far apart two names are, for the "did you mean" of an error (a metric name in
/// `plot --compare`, a joint of a limits file).

#include <cstddef>
#include <string>
#include <vector>

namespace lc3sim {

/// Levenshtein distance: single-character insertions, deletions and substitutions.
size_t EditDistance(const std::string& a, const std::string& b);

/// The first of `candidates` nearest to `name` within a quarter of its length in edits (at
/// least 2): what a typo of it would have meant; "" when none is that near.
std::string NearestName(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace lc3sim
