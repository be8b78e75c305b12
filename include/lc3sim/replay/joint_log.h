#pragma once
/// \file
/// Recorded joint-state logs (README, "Replaying a robot log"): a CSV file with a header
/// row and one row per control step,
///
///     t, <chain>.q.<joint>, <chain>.dq.<joint>          required, every joint of every chain
///     <chain>.dq_cmd.<joint>                            optional: the recorded command
///     <chain>.ref_x/ref_y/ref_z, ref_qw/qx/qy/qz        optional: the reference pose in world
///
/// in any order; other columns are ignored, so a trace.csv lc3sim wrote is a log. Units:
/// t [s], q [rad], dq and dq_cmd [rad/s], ref position [m], quaternion unit (w, x, y, z).
/// Separated by commas, tabs or semicolons (the header's); fields trimmed of spaces and of
/// one pair of double quotes; '#' comment lines, empty lines at the end and a UTF-8
/// byte-order mark skipped.

#include <string>
#include <vector>

#include "lc3sim/runner/replay.h"
#include "lc3sim/scenario/scenario.h"

namespace lc3sim::replay {

/// A log read for the chains of one scenario.
struct JointLog {
  std::string file;
  /// q, dq (and X_WR when asked for) per chain; t counts from the first row (the log's t
  /// − t0), as a run's time does, so that the scenario's reference and the metrics' times
  /// start at 0 for a log of time stamps (ROS time: seconds since 1970) too.
  runner::RecordedStates states;
  double t0 = 0.0;  ///< the log's t of its first row [s]
  /// The recorded command q̇_u per chain (k·n + i) [rad/s]; empty when the log has none.
  std::vector<std::vector<double>> dq_cmd;
  /// Line of the file that holds step k (1 is the header), for messages.
  std::vector<int> line;
  /// What reading it found worth saying (`file:line: field: text`): the columns of chains
  /// the scenario does not have, which are not replayed.
  std::vector<std::string> notes;

  bool has_commands() const { return !dq_cmd.empty(); }
};

/// Reads and checks a log for `scenario`'s chains; with `log_reference`, every chain's
/// ref_* columns are required and become the reference. Throws InputError naming the file,
/// the line and the column (`log.csv:14: column 5 (arm.dq.elbow_joint): not a finite
/// number, got 'nan'`) for a missing, duplicate or unknown-joint column, a row with the
/// wrong number of fields, a number that is not finite, a t that does not increase, a
/// quaternion that is not a unit one, a chain with only some of its command columns, or a
/// log without rows.
JointLog ReadJointLog(const std::string& path, const scenario::Scenario& scenario,
                      bool log_reference);

/// The same for the text of a log that `path` names.
JointLog ParseJointLog(const std::string& text, const std::string& path,
                       const scenario::Scenario& scenario, bool log_reference);

}  // namespace lc3sim::replay
