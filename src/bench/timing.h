#pragma once
// What the benchmarks (bench.cpp, sim_bench.cpp) share.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "lc3sim/bench/bench.h"

namespace lc3sim::bench::internal {

// Median, 99th percentile, mean and maximum of wall-time samples [µs]; sorts them.
Timing Summarise(std::vector<double>& samples_us);

// Sets timing.state_median_us and state_p99_us: sample k was taken on state
// sample_states[k] of `state_count`; each state's median, then their median and p99.
void SummarisePerState(const std::vector<double>& samples_us,
                       const std::vector<std::uint32_t>& sample_states, std::size_t state_count,
                       Timing& timing);

}  // namespace lc3sim::bench::internal
