#include "lc3sim/common/quantile.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace lc3sim {

double QuantileOfSorted(const std::vector<double>& sorted, double p) {
  const double position = p * static_cast<double>(sorted.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(position));
  const size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (position - static_cast<double>(below)) * (sorted[above] - sorted[below]);
}

}  // namespace lc3sim
