#pragma once
/// \file
/// metrics.json: a run's RunMetrics as JSON (README, "Outputs"). The one writer and the one
/// reader; the chain metrics are laid out by metric_table.h. The reader validates the file
/// against that schema: every key present with its type, one limit per joint, nesting at
/// most json::kMaxDepth (keys it does not know are ignored).

#include <string>

#include "lc3sim/metrics/metrics.h"

namespace lc3sim::metrics {

/// metrics.json text of a run (what WriteMetricsJson writes).
std::string MetricsJson(const RunMetrics& run);

/// Writes metrics.json of `run` to `path`, atomically. Throws std::runtime_error naming the
/// path when it cannot.
void WriteMetricsJson(const std::string& path, const RunMetrics& run);

/// Parses metrics.json text (what ReadMetricsJson reads); `file` names it in errors. Throws
/// InputError `file: chains.arm.violations.commanded.position: expected an integer, got "x"` for a
/// missing key or a wrong type, and for malformed or too deeply nested JSON.
RunMetrics ParseMetricsJson(const std::string& text, const std::string& file);

/// Reads and parses the metrics.json at `path`. Throws InputError.
RunMetrics ReadMetricsJson(const std::string& path);

}  // namespace lc3sim::metrics
