#pragma once
/// \file
/// claims.json of a report folder (`lc3sim report`): each claim with its number and
/// verdict, the file `lc3sim check` gates against the baseline's "claims". The one writer
/// and the one (validating) reader.

#include <string>
#include <vector>

namespace lc3sim::gate {

/// One claim: a qualitative statement of the paper or of the project, evaluated on the
/// reproduction batch, with one number (`value`) and a tolerance for the gate.
struct Claim {
  std::string id;         ///< stable key, e.g. "paper.lc3_within_acceleration_limits"
  std::string source;     ///< "paper Fig. 4, 6", "docs/controllers.md, …"
  std::string statement;  ///< the claim as its source makes it
  std::string evidence;   ///< the numbers, in words (markdown)
  std::string metric;     ///< what `value` is
  double value = 0.0;     ///< NaN: none (written as null)
  bool reproduced = false;
  double abs_tolerance = 0.0, rel_tolerance = 0.0;  ///< default gate for `value`
};

/// claims.json text: {"comment", "claims": {id: {source, statement, evidence, metric,
/// value, reproduced, abs, rel}}}.
std::string ClaimsJson(const std::vector<Claim>& claims);

/// Writes claims.json to `path`, atomically. Throws std::runtime_error naming the path.
void WriteClaimsFile(const std::string& path, const std::vector<Claim>& claims);

/// True when `dir` holds a claims.json.
bool IsReportFolder(const std::string& dir);

/// Reads and validates the claims.json at `path`, in file order. Throws InputError naming
/// the file and the field.
std::vector<Claim> ReadClaimsFile(const std::string& path);

}  // namespace lc3sim::gate
