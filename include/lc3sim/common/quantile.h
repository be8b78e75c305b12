#pragma once
/// \file
/// Quantiles of a sample, as the batch statistics, the comparison figure's boxes and the
/// replay's log period take them.

#include <vector>

namespace lc3sim {

/// The p-quantile (0 ≤ p ≤ 1) of `sorted` (ascending, not empty), linear between the order
/// statistics around position p · (n − 1): the median of an even count is the mean of the
/// two middle values.
double QuantileOfSorted(const std::vector<double>& sorted, double p);

}  // namespace lc3sim
