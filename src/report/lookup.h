#pragma once
// Finding a run's chain in the report's evidence (private to report/): one place for the
// "missing" errors.
#include <map>
#include <stdexcept>
#include <string>

#include "lc3sim/metrics/metrics.h"

namespace lc3sim::report {

inline const metrics::RunMetrics& FindRun(const std::map<std::string, metrics::RunMetrics>& runs,
                                          const std::string& run) {
  const auto found = runs.find(run);
  if (found == runs.end()) throw std::out_of_range("report: run '" + run + "' is missing");
  return found->second;
}

inline const metrics::ChainMetrics& FindChain(
    const std::map<std::string, metrics::RunMetrics>& runs, const std::string& run,
    const std::string& chain) {
  const metrics::ChainMetrics* found = FindRun(runs, run).FindChain(chain);
  if (found == nullptr)
    throw std::out_of_range("report: run '" + run + "' chain '" + chain + "' is missing");
  return *found;
}

// The run of a chain reference's prefix under `variant`: "ur10_point" + "dls".
inline std::string RunId(const std::string& prefix, const std::string& variant) {
  return prefix + "-" + variant;
}

}  // namespace lc3sim::report
