#pragma once
// What the benchmarks (bench.cpp, sim_bench.cpp) share.
#include <vector>

#include "lc3sim/bench/bench.h"

namespace lc3sim::bench::internal {

// Median, 99th percentile, mean and maximum of wall-time samples [µs]; sorts them.
Timing Summarise(std::vector<double>& samples_us);

}  // namespace lc3sim::bench::internal
