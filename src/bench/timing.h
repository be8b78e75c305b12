#pragma once
// What the benchmarks (bench.cpp, sim_bench.cpp) share.
#include <cstddef>
#include <vector>

#include "lc3sim/bench/bench.h"

namespace lc3sim::bench::internal {

// Median, 99th percentile, mean and maximum of wall-time samples [µs] (sorts a copy).
Timing Summarise(std::vector<double> samples_us);

// Sets timing.state_median_us and state_p99_us for samples taken on `state_count` states
// in turn (sample k on the state k mod state_count after the first, whichever that was):
// each state's median, then their median and p99.
void SummarisePerState(const std::vector<double>& samples_us, std::size_t state_count,
                       Timing& timing);

}  // namespace lc3sim::bench::internal
