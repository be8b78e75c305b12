#pragma once
/// \file
/// The joint plots of the paper's Figs. 4, 6 and 8: one column per run chain (DLS left,
/// LC³ right), one row per quantity (q_a on top, q̇_u below), one line per joint with a
/// legend of joint names, dashed lines at the limits.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "lc3sim/figures/run_data.h"
#include "lc3sim/render/image.h"

namespace lc3sim::figures {

/// What a row of the plot shows: per joint, or (the errors) one line per chain.
enum class JointQuantity {
  kPosition,           ///< measured q_a [rad] ([m] prismatic), trace `q`; limits q_min, q_max
  kVelocity,           ///< measured q̇_a [rad/s] ([m/s]), trace `dq`; limits dq_min, dq_max
  kCommandedVelocity,  ///< commanded q̇_u [rad/s] ([m/s]), trace `dq_cmd`; limits dq_min, dq_max
  /// commanded acceleration (q̇_u − q̇_a)/Δt (Eq. 5) over the joint's limit q̈_max [-], from
  /// the trace's `dq_cmd` and `dq`; limits ±1
  kCommandedAccelerationRatio,
  /// the command's own change (q̇_u[k] − q̇_u[k−1])/Δt, what the actuator sees (metrics
  /// group command_change; before the first command: from the start velocity), over q̈_max
  /// [-]; limits ±1. In a replay, where the commands are not applied, the row to read.
  kCommandChangeRatio,
  /// the command's jerk (q̇_u[k] − 2q̇_u[k−1] + q̇_u[k−2])/Δt² [rad/s³], as `jerk_rms` and
  /// `jerk.*` count it (none for the first two steps); limits ±jerk_max where the chain has
  /// one, the axis then cut at 4× the largest
  kCommandedJerk,
  /// the effort each joint's motor applied over its joint's URDF effort [-], trace
  /// `effort` (runs on an engine, not replays); limits ±1, which a motor cannot pass: a line
  /// along one is a motor at its cap (metrics effort.*). Joints without a finite effort
  /// draw no line.
  kEffortRatio,
  kPositionError,     ///< ‖p_R − p_E‖, trace `pos_err`, drawn in [mm]
  kOrientationError,  ///< angle of R_Eᵀ R_R [rad], trace `ori_err`
};

/// The row's name: "q", "dq", "dq_cmd", "ddq_cmd_ratio", "ddq_change_ratio", "jerk_cmd",
/// "effort_ratio", "pos_err" or "ori_err".
const char* ToString(JointQuantity quantity);
/// A row's name (ToString) → the quantity; nullopt for anything else.
std::optional<JointQuantity> ParseJointQuantity(const std::string& field);
/// Every row's name, for messages: "q, dq, …, pos_err or ori_err".
std::string JointQuantityNames();

/// What the rows show, in words for a title: "joint positions and commanded velocities",
/// "joint positions, commanded velocities and position error".
std::string DescribeRows(const std::vector<JointQuantity>& rows);

/// One column of the plot: a chain of a run.
struct JointPlotColumn {
  const RunData* run = nullptr;  ///< not owned
  std::string chain;
  std::string label;  ///< e.g. "DLS"; empty: the controller and mode, e.g. "LC³ (robust)"
};

/// Layout and content of a joint plot.
struct JointPlotOptions {
  std::vector<JointQuantity> rows = {JointQuantity::kPosition, JointQuantity::kCommandedVelocity};
  std::optional<std::array<double, 2>> time_range;  ///< [s]; default: the whole traces
  std::string title;
  int width = 1600;   ///< [px]
  int height = 1000;  ///< [px]
  /// Every column in one panel per row, one colour per column (all of a run's joints in
  /// its colour; the legend names the columns); limits in grey.
  bool overlay = false;
};

/// The values a row draws for `chain` of `run`, one vector per line (per joint, in chain
/// order; one for the errors), each the trace's length, before windowing and clipping.
/// Throws InputError for an unknown chain.
std::vector<std::vector<double>> JointRowValues(const RunData& run, const std::string& chain,
                                                JointQuantity quantity);

/// The names of a row's lines for `chain` of `run`, as its legend lists them: the joint
/// names (a prismatic joint's marked "[m]" where the chain also has revolute ones), or
/// "position error" / "orientation error". Throws InputError for an unknown chain.
std::vector<std::string> JointRowNames(const RunData& run, const std::string& chain,
                                       JointQuantity quantity);

/// A row's y axis label (markup) for the joints of `chains`: the quantity's symbol and its
/// unit, "[rad]" for revolute joints, "[m]" for prismatic ones (m/s, m/s³ for their
/// derivatives), "[rad, m]" where both share the axis; "[-]" for ratios, "[mm]" and "[rad]"
/// for the errors.
std::string JointRowAxisLabel(JointQuantity quantity, const std::vector<const RunChain*>& chains);

/// "DLS", "LC³ (robust)", "LC³ (paper)": how a chain's controller is named in figures.
std::string ControllerLabel(const metrics::ChainMetrics& chain);

/// The name of each column in the plot's titles and legend: its own label, else
/// ControllerLabel() (after the chain's name where the columns plot different chains).
/// Columns that would share a name without a label of their own are each prefixed by
/// their run id ("ur10_point-robust_jerk (LC³ (robust))"): variants of one mode, such as
/// robust LC³ with and without `jerk_limit`, carry the same controller label.
std::vector<std::string> JointPlotColumnLabels(const std::vector<JointPlotColumn>& columns);

/// The plot: rows × columns panels (rows × 1 with `overlay`) lettered (a), (b), … row by
/// row, axes "t [s]" and JointRowAxisLabel() ("q_{a} [rad]", "q̇_{u} [rad, m/s]", …), each row on
/// one y scale so columns compare directly. Limits are dashed in their joint's colour (a
/// limit several joints share alternates their colours), taken onto the axis from the
/// nearest outwards while it spans at most 2.2× the data (farther ones would squash the
/// curves); the panel title says when some are off-scale. Throws
/// InputError for an unknown chain, std::invalid_argument for no columns or rows.
render::Image RenderJointPlot(const std::vector<JointPlotColumn>& columns,
                              const JointPlotOptions& options = {});

}  // namespace lc3sim::figures
