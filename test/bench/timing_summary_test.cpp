// The bench's summaries of step times (src/bench/timing.h), against hand-computed values.
#include <gtest/gtest.h>

#include <vector>

#include "../../src/bench/timing.h"

namespace lc3sim::bench::internal {
namespace {

TEST(TimingSummaryTest, MedianP99MeanAndMaxOfTheSamples) {
  std::vector<double> samples = {3.0, 1.0, 2.0, 10.0};
  const Timing timing = Summarise(samples);
  EXPECT_DOUBLE_EQ(timing.median_us, 3.0);  // samples[4 / 2] of 1, 2, 3, 10
  EXPECT_DOUBLE_EQ(timing.p99_us, 10.0);    // index min(3, 4 · 99 / 100 = 3)
  EXPECT_DOUBLE_EQ(timing.mean_us, 4.0);
  EXPECT_DOUBLE_EQ(timing.max_us, 10.0);
}

TEST(TimingSummaryTest, PerStateSpreadIgnoresASingleInterruptedSample) {
  // Two states sampled in turn, three times each: state 0 costs 1 µs, state 1 costs 2 µs,
  // and one sample of state 0 was interrupted (50 µs). Each state's median is its own cost.
  const std::vector<double> samples = {1.0, 2.0, 50.0, 2.0, 1.0, 2.0};
  Timing timing;
  SummarisePerState(samples, 2, timing);
  EXPECT_DOUBLE_EQ(timing.state_median_us, 2.0);  // the medians {1, 2}: index 2 / 2 = 1
  EXPECT_DOUBLE_EQ(timing.state_p99_us, 2.0);
}

TEST(TimingSummaryTest, PerStateSpreadKeepsAStateThatAlwaysCostsMore) {
  // 100 states at 1 µs and two at 3 µs (every sample): the p99 over states (index
  // 102 · 99 / 100 = 100 of the sorted medians) is one of the costly ones.
  std::vector<double> samples;
  for (int round = 0; round < 5; ++round) {
    for (int s = 0; s < 102; ++s) samples.push_back(s < 100 ? 1.0 : 3.0);
  }
  Timing timing;
  SummarisePerState(samples, 102, timing);
  EXPECT_DOUBLE_EQ(timing.state_median_us, 1.0);
  EXPECT_DOUBLE_EQ(timing.state_p99_us, 3.0);
}

TEST(TimingSummaryTest, PerStateSpreadIsZeroWithoutSamples) {
  Timing timing;
  SummarisePerState({}, 4, timing);
  EXPECT_EQ(timing.state_median_us, 0.0);
  EXPECT_EQ(timing.state_p99_us, 0.0);
}

}  // namespace
}  // namespace lc3sim::bench::internal
