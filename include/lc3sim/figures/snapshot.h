#pragma once
/// \file
/// Robot snapshots of finished runs (paper Figs. 5 and 7): robots posed from a run's trace
/// at a given time, their target frames as axes, the end-effector path so far as a dotted
/// line, optional ghosts of earlier poses; labels ("LC³", "DLS") set above the robot they
/// belong to.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "lc3sim/figures/run_data.h"
#include "lc3sim/render/compose.h"
#include "lc3sim/render/renderer.h"

namespace lc3sim::figures {

/// A chain of a SnapshotRobot posed from another run than the robot's (Fig. 7: one Baxter,
/// right arm from the LC³ run, left arm from the DLS run).
struct ChainSource {
  std::string chain;             ///< chain name, in both runs
  const RunData* run = nullptr;  ///< the run its joints, path and target come from; not owned
  std::string label;             ///< set above this chain; empty for none
};

/// One robot of a snapshot and where its joint positions come from.
struct SnapshotRobot {
  const RunData* run = nullptr;  ///< the run that places the robot and poses its chains; not owned
  int robot = 0;                 ///< index into run->robots
  /// Placement of the run's world S in the figure's world W (robots side by side), applied
  /// to the robot, its targets and its path.
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  std::vector<ChainSource> chains;  ///< chains posed from another run or labelled; others: `run`
  std::string label;                ///< set above the robot; empty for none
};

/// What a snapshot shows besides the robots.
struct SnapshotOptions {
  bool targets = true;                 ///< each chain's target poses as axes
  bool paths = true;                   ///< each chain's end-effector path up to the time, dotted
  int ghosts = 0;                      ///< translucent earlier poses per robot
  double ghost_spacing_s = 0.1;        ///< time between ghosts [s]
  double path_sample_s = 0.004;        ///< path vertex spacing [s]
  double target_axis_length_m = 0.15;  ///< [m]
};

/// A label and the world point it belongs to.
struct SnapshotLabel {
  std::string text;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< [m]
};

/// One panel's content at one time.
struct Snapshot {
  double time_s = 0.0;  ///< [s]
  render::Scene scene;  ///< points into the runs' robot models
  std::vector<SnapshotLabel> labels;
};

/// The robots at time `t` [s]. Throws InputError naming the trace when t is outside a
/// run's trace, or when a ChainSource names a chain that is not on the robot (or on a
/// different robot model in its run).
Snapshot BuildSnapshot(const std::vector<SnapshotRobot>& robots, double t,
                       const SnapshotOptions& options = {});

/// Where `p_W` appears in a width × height image seen by `camera`, in pixels from the
/// top-left corner (x right, y down); nullopt when the point is behind the camera.
std::optional<Eigen::Vector2d> ProjectToImage(const render::Camera& camera, int width, int height,
                                              const Eigen::Vector3d& p_W);

/// A camera at `azimuth_deg`/`elevation_deg` that frames every snapshot at once, so panels
/// at different times share one view (render::Renderer::FitCamera on all of them).
render::Camera FitCameraToSnapshots(render::Renderer& renderer,
                                    const std::vector<Snapshot>& snapshots, double azimuth_deg,
                                    double elevation_deg, double vertical_fov_deg);

/// `image` (rendered with `camera`) with each label in a strip above it, centred over
/// where its point appears. Without labels the image comes back unchanged.
render::Image AddLabels(const render::Image& image, const render::Camera& camera,
                        const std::vector<SnapshotLabel>& labels, double label_size_px = 26.0);

}  // namespace lc3sim::figures
