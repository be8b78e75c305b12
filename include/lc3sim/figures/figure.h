#pragma once
/// \file
/// Figure definitions (docs/figures.md, files in render/): which runs of a batch folder, which
/// chains and times, camera, size and labels, loaded from YAML and validated before
/// anything is rendered; and the same figures made from a single run folder. See
/// render/fig5.yaml (snapshots) and render/fig4.yaml (plot) for the annotated format.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "lc3sim/figures/joint_plot.h"
#include "lc3sim/figures/snapshot.h"
#include "lc3sim/render/image.h"
#include "lc3sim/render/renderer.h"

namespace lc3sim::figures {

/// Where a value of a figure came from, for error messages: `file:line: field`.
struct Origin {
  std::string file;
  int line = 0;
  std::string field;
};

/// `times[i]`: one snapshot panel.
struct FigureTime {
  double t = 0.0;     ///< [s]
  std::string label;  ///< panel label; empty: "t = 0.15 s"
  Origin origin;
};

/// `camera:` of a snapshot figure: either fixed, or fitted to every panel at once.
struct CameraSpec {
  std::optional<render::Camera> fixed;  ///< eye, target, up, fov given
  double azimuth_deg = -50.0;           ///< fitted camera: from +x towards +y [deg]
  double elevation_deg = 22.0;          ///< above the horizontal [deg]
  double vertical_fov_deg = 35.0;       ///< [deg]
  double zoom = 1.0;                    ///< > 1 moves the fitted camera closer
};

/// `robots[i].chains[j]`: a chain posed from another run, or labelled.
struct FigureChainSpec {
  std::string chain;
  std::string run;  ///< run id; empty: the robot's run
  std::string label;
  Origin origin;  ///< of the `run` entry (or of the chain entry)
};

/// `robots[i]`: one robot of the snapshots.
struct FigureRobotSpec {
  std::string run;    ///< run id in the batch folder
  std::string robot;  ///< instance name in the run's scenario; empty: its only robot
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();  ///< placement in the figure [m]
  std::string label;
  std::vector<FigureChainSpec> chains;
  Origin origin;  ///< of the `run` entry
};

/// A snapshot figure (Figs. 5, 7): one panel per time.
struct SnapshotFigureSpec {
  std::vector<FigureTime> times;  ///< empty: start, middle and end of the first robot's run
  int panels_per_row = 0;         ///< 0: all panels in one row
  int width = 1280;               ///< each panel [px], ≥ 1280
  int height = 720;               ///< each panel [px], ≥ 720
  int supersampling = 2;          ///< 1–4
  CameraSpec camera;
  SnapshotOptions show;
  std::vector<FigureRobotSpec> robots;
};

/// `columns[i]` of a plot figure.
struct PlotColumnSpec {
  std::string run;
  std::string chain;
  std::string label;
  Origin origin;        ///< of `run`
  Origin chain_origin;  ///< of `chain`
};

/// A joint plot figure (Figs. 4, 6, 8).
struct PlotFigureSpec {
  std::vector<PlotColumnSpec> columns;  ///< empty: every chain of `run_dir`'s run
  JointPlotOptions options;             ///< title is FigureSpec::title
  Origin time_origin;                   ///< where options.time_range was given
};

/// A whole figure definition.
struct FigureSpec {
  /// `figure: snapshots` (lc3sim render) or `figure: plot` (lc3sim plot).
  enum class Kind { kSnapshots, kPlot };
  Kind kind = Kind::kSnapshots;
  std::string file;         ///< the figure file, or the run folder it was made from
  std::string title;        ///< empty: none (figures from a run folder get the run id)
  std::string batch = ".";  ///< folder of the run folders, relative to the --runs folder
                            ///< (an absolute path stands alone)
  SnapshotFigureSpec snapshots;
  PlotFigureSpec plot;
};

/// Loads and validates a figure file. Throws InputError `file:line: field: problem` for
/// an unknown key, a wrong type or length, or an out-of-range value.
FigureSpec LoadFigure(const std::string& path);

/// Snapshots of the run in `run_dir` (every robot; chains labelled by name when there are
/// several; the title names each chain's controller) at `times` [s] (empty: start,
/// middle, end), `times_origin` naming where the times came from (e.g. the --at option).
FigureSpec SnapshotFigureForRun(const std::string& run_dir, const std::vector<double>& times = {},
                                const Origin& times_origin = {});

/// The joint plot of every chain of the run in `run_dir`, one column per chain, with
/// `rows`; its title names the run and the rows.
FigureSpec PlotFigureForRun(const std::string& run_dir,
                            const std::vector<JointQuantity>& rows = JointPlotOptions{}.rows);

/// A rendered figure and what it took.
struct RenderedFigure {
  render::Image image;
  int panels = 0;                     ///< snapshot panels rendered (0 for a plot)
  int panel_width = 0;                ///< [px]
  int panel_height = 0;               ///< [px]
  double mean_panel_render_ms = 0.0;  ///< OSMesa time of one panel [ms]
};

/// Loads the runs a figure names from `runs_dir`/batch/<run-id> and renders it. Throws
/// InputError (naming the figure's file:line: field) for a missing run folder, an unknown
/// robot or chain, or a time outside a run's trace; nothing is written.
RenderedFigure RenderFigure(const FigureSpec& figure, const std::string& runs_dir);

/// "0.15", "5", "7.999": a time for labels, with at most 3 decimals [s].
std::string FormatSeconds(double t);

}  // namespace lc3sim::figures
