#include "lc3sim/figures/figure.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "lc3sim/common/input_error.h"
#include "lc3sim/render/compose.h"
#include "scenario/yaml_reader.h"

namespace lc3sim::figures {
namespace {

namespace fs = std::filesystem;
using scenario::Index;
using scenario::Join;
using scenario::YamlReader;

constexpr int kMinWidth = 1280, kMinHeight = 720, kMaxSize = 8192;
constexpr int kPanelsPerRow = 4;  // snapshot panels per row when the figure does not say

Eigen::Vector3d Vector3(const YamlReader& reader, const YAML::Node& node,
                        const std::string& field) {
  const std::vector<double> v = reader.Numbers(node, field, 3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Origin OriginOf(const YamlReader& reader, const YAML::Node& node, const std::string& field) {
  return Origin{reader.file(), YamlReader::Line(node), field};
}

void ReadSize(const YamlReader& reader, const YAML::Node& node, int& width, int& height) {
  const std::vector<double> size = reader.Numbers(node, "size", 2);
  for (double v : size) {
    if (v != std::floor(v))
      reader.Fail(node, "size", "expected whole pixels, got " + YamlReader::Describe(node));
  }
  if (size[0] < kMinWidth || size[1] < kMinHeight || size[0] > kMaxSize || size[1] > kMaxSize) {
    reader.Fail(node, "size",
                "expected at least 1280 × 720 and at most 8192 × 8192 px, got " +
                    std::to_string(static_cast<long long>(size[0])) + " × " +
                    std::to_string(static_cast<long long>(size[1])));
  }
  width = static_cast<int>(size[0]);
  height = static_cast<int>(size[1]);
}

std::string RunId(const YamlReader& reader, const YAML::Node& node, const std::string& field) {
  const std::string id = reader.String(node, field);
  if (id.find('/') != std::string::npos || id == "." || id == "..") {
    reader.Fail(
        node, field,
        "expected a run id (a folder name in the batch folder), got " + YamlReader::Describe(node));
  }
  return id;
}

void ReadCamera(const YamlReader& reader, const YAML::Node& node, CameraSpec& camera) {
  reader.AllowKeys(node, "camera", {"azimuth", "elevation", "fov", "zoom", "eye", "target", "up"});
  const bool fixed = node["eye"] || node["target"] || node["up"];
  if (fixed && (node["azimuth"] || node["elevation"] || node["zoom"])) {
    reader.Fail(node, "camera",
                "give either eye/target/up/fov (a fixed camera) or azimuth/elevation/fov/zoom "
                "(fitted to the robots), not both");
  }
  if (node["fov"]) {
    camera.vertical_fov_deg = reader.Number(node["fov"], "camera.fov");
    if (!(camera.vertical_fov_deg > 1.0 && camera.vertical_fov_deg < 170.0)) {
      reader.Fail(node["fov"], "camera.fov",
                  "expected a vertical field of view in (1, 170) degrees, got " +
                      YamlReader::Describe(node["fov"]));
    }
  }
  if (fixed) {
    if (!node["eye"])
      reader.Fail(node, "camera.eye", "missing (a fixed camera needs eye and target)");
    if (!node["target"])
      reader.Fail(node, "camera.target", "missing (a fixed camera needs eye and target)");
    render::Camera c;
    c.eye = Vector3(reader, node["eye"], "camera.eye");
    c.target = Vector3(reader, node["target"], "camera.target");
    if (node["up"]) c.up = Vector3(reader, node["up"], "camera.up");
    c.vertical_fov_deg = camera.vertical_fov_deg;
    const Eigen::Vector3d forward = c.target - c.eye;
    if (!(forward.norm() > 1e-6))
      reader.Fail(node["target"], "camera.target", "must differ from camera.eye");
    if (!(c.up.norm() > 1e-9) || !(forward.normalized().cross(c.up.normalized()).norm() > 1e-6)) {
      reader.Fail(node["up"] ? node["up"] : node, "camera.up",
                  "must be a direction not parallel to the view (target − eye)");
    }
    camera.fixed = c;
    return;
  }
  if (node["azimuth"]) camera.azimuth_deg = reader.Number(node["azimuth"], "camera.azimuth");
  if (node["elevation"]) {
    camera.elevation_deg = reader.Number(node["elevation"], "camera.elevation");
    if (!(camera.elevation_deg > -89.0 && camera.elevation_deg < 89.0)) {
      reader.Fail(node["elevation"], "camera.elevation",
                  "expected degrees in (−89, 89), got " + YamlReader::Describe(node["elevation"]));
    }
  }
  if (node["zoom"]) {
    camera.zoom = reader.Number(node["zoom"], "camera.zoom");
    if (!(camera.zoom >= 0.2 && camera.zoom <= 5.0)) {
      reader.Fail(node["zoom"], "camera.zoom",
                  "expected a factor in [0.2, 5], got " + YamlReader::Describe(node["zoom"]));
    }
  }
}

void ReadShow(const YamlReader& reader, const YAML::Node& node, SnapshotOptions& show) {
  reader.AllowKeys(node, "show", {"targets", "paths", "ghosts", "ghost_spacing"});
  if (node["targets"]) show.targets = reader.Bool(node["targets"], "show.targets");
  if (node["paths"]) show.paths = reader.Bool(node["paths"], "show.paths");
  if (node["ghosts"]) {
    const long long ghosts = reader.Integer(node["ghosts"], "show.ghosts");
    if (ghosts < 0 || ghosts > 20) {
      reader.Fail(node["ghosts"], "show.ghosts",
                  "expected 0–20, got " + YamlReader::Describe(node["ghosts"]));
    }
    show.ghosts = static_cast<int>(ghosts);
  }
  if (node["ghost_spacing"]) {
    show.ghost_spacing_s = reader.Number(node["ghost_spacing"], "show.ghost_spacing");
    if (!(show.ghost_spacing_s > 0.0)) {
      reader.Fail(
          node["ghost_spacing"], "show.ghost_spacing",
          "expected a positive time [s], got " + YamlReader::Describe(node["ghost_spacing"]));
    }
  }
}

void ReadTimes(const YamlReader& reader, const YAML::Node& node, std::vector<FigureTime>& times) {
  reader.RequireSequence(node, "times");
  if (node.size() == 0) reader.Fail(node, "times", "expected at least one time");
  for (size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    const std::string field = Index("times", i);
    FigureTime time;
    if (item.IsMap()) {
      reader.AllowKeys(item, field, {"t", "label"});
      if (!item["t"]) reader.Fail(item, Join(field, "t"), "missing (the time [s])");
      time.t = reader.Number(item["t"], Join(field, "t"));
      time.origin = OriginOf(reader, item["t"], Join(field, "t"));
      if (item["label"]) time.label = reader.String(item["label"], Join(field, "label"));
    } else {
      time.t = reader.Number(item, field);
      time.origin = OriginOf(reader, item, field);
    }
    times.push_back(time);
  }
}

void ReadRobots(const YamlReader& reader, const YAML::Node& node,
                std::vector<FigureRobotSpec>& robots) {
  reader.RequireSequence(node, "robots");
  if (node.size() == 0) reader.Fail(node, "robots", "expected at least one robot");
  for (size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    const std::string field = Index("robots", i);
    reader.AllowKeys(item, field, {"run", "robot", "position", "rpy", "label", "chains"});
    FigureRobotSpec robot;
    if (!item["run"])
      reader.Fail(item, Join(field, "run"), "missing (a run id of the batch folder)");
    robot.run = RunId(reader, item["run"], Join(field, "run"));
    robot.origin = OriginOf(reader, item["run"], Join(field, "run"));
    if (item["robot"]) robot.robot = reader.String(item["robot"], Join(field, "robot"));
    if (item["position"])
      robot.X_WS.translation() = Vector3(reader, item["position"], Join(field, "position"));
    if (item["rpy"])
      robot.X_WS.linear() =
          scenario::RollPitchYaw(Vector3(reader, item["rpy"], Join(field, "rpy")));
    if (item["label"]) robot.label = reader.String(item["label"], Join(field, "label"));
    if (item["chains"]) {
      const YAML::Node chains = item["chains"];
      const std::string chains_field = Join(field, "chains");
      reader.RequireSequence(chains, chains_field);
      for (size_t j = 0; j < chains.size(); ++j) {
        const YAML::Node c = chains[j];
        const std::string chain_field = Index(chains_field, j);
        reader.AllowKeys(c, chain_field, {"chain", "run", "label"});
        FigureChainSpec chain;
        if (!c["chain"])
          reader.Fail(c, Join(chain_field, "chain"), "missing (a chain name of the run)");
        chain.chain = reader.String(c["chain"], Join(chain_field, "chain"));
        chain.origin = OriginOf(reader, c["chain"], Join(chain_field, "chain"));
        if (c["run"]) {
          chain.run = RunId(reader, c["run"], Join(chain_field, "run"));
          chain.origin = OriginOf(reader, c["run"], Join(chain_field, "run"));
        }
        if (c["label"]) chain.label = reader.String(c["label"], Join(chain_field, "label"));
        for (const FigureChainSpec& other : robot.chains) {
          if (other.chain == chain.chain)
            reader.Fail(c["chain"], Join(chain_field, "chain"),
                        "chain listed twice, got '" + chain.chain + "'");
        }
        robot.chains.push_back(chain);
      }
    }
    robots.push_back(robot);
  }
}

void ReadPlotColumns(const YamlReader& reader, const YAML::Node& node,
                     std::vector<PlotColumnSpec>& columns) {
  reader.RequireSequence(node, "columns");
  if (node.size() == 0 || node.size() > 6) {
    reader.Fail(node, "columns", "expected 1–6 columns, got " + std::to_string(node.size()));
  }
  for (size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    const std::string field = Index("columns", i);
    reader.AllowKeys(item, field, {"run", "chain", "label"});
    PlotColumnSpec column;
    if (!item["run"])
      reader.Fail(item, Join(field, "run"), "missing (a run id of the batch folder)");
    if (!item["chain"])
      reader.Fail(item, Join(field, "chain"), "missing (a chain name of the run)");
    column.run = RunId(reader, item["run"], Join(field, "run"));
    column.chain = reader.String(item["chain"], Join(field, "chain"));
    column.origin = OriginOf(reader, item["run"], Join(field, "run"));
    column.chain_origin = OriginOf(reader, item["chain"], Join(field, "chain"));
    if (item["label"]) column.label = reader.String(item["label"], Join(field, "label"));
    columns.push_back(column);
  }
}

// --- rendering -------------------------------------------------------------------------

[[noreturn]] void Fail(const Origin& origin, const std::string& problem) {
  throw InputError(origin.file, origin.line, origin.field, problem);
}

// Loads each run folder once.
class RunCache {
 public:
  RunCache(const FigureSpec& figure, const std::string& runs_dir) {
    const fs::path batch(figure.batch);
    folder_ = batch.is_absolute() ? batch : fs::path(runs_dir) / batch;
  }

  const RunData& Get(const std::string& id, const Origin& origin) {
    auto found = runs_.find(id);
    if (found != runs_.end()) return *found->second;
    const fs::path dir = folder_ / id;
    std::error_code error;
    if (!fs::is_directory(dir, error)) {
      Fail(origin, "no run folder " + dir.lexically_normal().string() +
                       " (run `lc3sim run … -o DIR` first, and pass --runs DIR), got '" + id + "'");
    }
    return *runs_.emplace(id, LoadRun(dir.string())).first->second;
  }

 private:
  fs::path folder_;
  std::map<std::string, std::unique_ptr<RunData>> runs_;
};

// The figure's robots and their chains, from the runs they name; `used` gets every run
// whose trace a time must lie in.
std::vector<SnapshotRobot> ResolveRobots(const SnapshotFigureSpec& spec, RunCache& runs,
                                         std::vector<const RunData*>& used) {
  std::vector<SnapshotRobot> robots;
  for (const FigureRobotSpec& r : spec.robots) {
    SnapshotRobot robot;
    robot.run = &runs.Get(r.run, r.origin);
    try {
      robot.robot = robot.run->FindRobot(r.robot);
    } catch (const InputError& error) {
      Fail(r.origin, error.problem());
    }
    robot.X_WS = r.X_WS;
    robot.label = r.label;
    // a failed run's robot is labelled so: its poses are those of a run that stopped early
    // (briefly: the label sits over the robot; the reason is in a run folder's title)
    if (robot.run->failed) robot.label = r.label.empty() ? "failed" : r.label + " (failed)";
    used.push_back(robot.run);
    for (const FigureChainSpec& c : r.chains) {
      ChainSource source;
      source.chain = c.chain;
      source.run = c.run.empty() ? robot.run : &runs.Get(c.run, c.origin);
      source.label = c.label;
      try {
        const RunChain& chain = robot.run->chain(c.chain);
        if (chain.robot != robot.robot) {
          Fail(c.origin, "chain '" + c.chain + "' is not on robot '" +
                             robot.run->spec.scenario.robots[robot.robot].name + "' of run " +
                             robot.run->id);
        }
        source.run->chain(c.chain);
      } catch (const InputError& error) {
        if (error.file() == c.origin.file) throw;
        Fail(c.origin, error.problem());
      }
      used.push_back(source.run);
      robot.chains.push_back(source);
    }
    robots.push_back(robot);
  }
  return robots;
}

// "`when` s is outside the trace of run ID (start–end s)": a time or a range a figure asked for.
std::string OutsideTheTrace(const std::string& when, const RunData& run) {
  return when + " s is outside the trace of run " + run.id + " (" +
         FormatSeconds(run.trace.start_time()) + "–" + FormatSeconds(run.trace.end_time()) + " s)";
}

// The figure's times (default: the first robot's run's start, middle and end), each
// checked to lie in the trace of every run used.
std::vector<FigureTime> ResolveTimes(const SnapshotFigureSpec& spec,
                                     const std::vector<SnapshotRobot>& robots,
                                     const std::vector<const RunData*>& used) {
  std::vector<FigureTime> times = spec.times;
  if (times.empty()) {
    const Trace& trace = robots.front().run->trace;
    std::vector<size_t> rows;  // a run of one or two steps has fewer distinct rows
    for (double t :
         {trace.start_time(), 0.5 * (trace.start_time() + trace.end_time()), trace.end_time()}) {
      const std::optional<size_t> row = trace.FindRow(t);
      if (row && std::find(rows.begin(), rows.end(), *row) != rows.end()) continue;
      if (row) rows.push_back(*row);
      times.push_back(FigureTime{t, "", {}});
    }
  }
  for (const FigureTime& time : times) {
    for (const RunData* run : used) {
      if (!run->trace.FindRow(time.t))
        Fail(time.origin, OutsideTheTrace(FormatSeconds(time.t), *run));
    }
  }
  return times;
}

RenderedFigure RenderSnapshots(const FigureSpec& figure, RunCache& runs) {
  const SnapshotFigureSpec& spec = figure.snapshots;
  std::vector<const RunData*> used;  // every run a time must lie in
  const std::vector<SnapshotRobot> robots = ResolveRobots(spec, runs, used);
  const std::vector<FigureTime> times = ResolveTimes(spec, robots, used);

  // try the scenes (they check the chains) before the renderer starts
  std::vector<Snapshot> snapshots;
  for (const FigureTime& time : times)
    snapshots.push_back(BuildSnapshot(robots, time.t, spec.show));

  render::Renderer renderer(spec.width, spec.height, spec.supersampling);
  render::Camera camera;
  if (spec.camera.fixed) {
    camera = *spec.camera.fixed;
  } else {
    camera = FitCameraToSnapshots(renderer, snapshots, spec.camera.azimuth_deg,
                                  spec.camera.elevation_deg, spec.camera.vertical_fov_deg);
    camera.eye = camera.target + (camera.eye - camera.target) / spec.camera.zoom;
  }
  RenderedFigure result;
  std::vector<render::Panel> panels;
  double total_ms = 0.0;
  const Trace& first = robots.front().run->trace;
  for (size_t i = 0; i < snapshots.size(); ++i) {
    const render::Image image = renderer.Render(snapshots[i].scene, camera);
    total_ms += renderer.stats().last_render_ms;
    // the time of the trace row drawn (the nearest to the one asked for): --at 0.005 on a
    // 10 ms run draws the row at 0, and says so
    const double drawn = first.times().at(*first.FindRow(times[i].t));
    const std::string label =
        times[i].label.empty() ? "t = " + FormatSeconds(drawn) + " s" : times[i].label;
    panels.push_back({AddLabels(image, camera, snapshots[i].labels), label});
  }
  render::CompositionLayout layout;
  // one row up to kPanelsPerRow panels, then rows of that many (12 --at times made one
  // row of 15 000 px); a figure's panels_per_row is kept
  layout.columns = spec.panels_per_row > 0
                       ? spec.panels_per_row
                       : std::min(static_cast<int>(panels.size()), kPanelsPerRow);
  layout.title = figure.title;
  result.image = render::ComposePanels(panels, layout);
  result.panels = static_cast<int>(panels.size());
  result.panel_width = spec.width;
  result.panel_height = spec.height;
  result.mean_panel_render_ms = total_ms / std::max<size_t>(1, panels.size());
  return result;
}

// A time range that misses a run's trace would draw its column empty, as if there were no
// data: refused, as a snapshot time outside a trace is (ResolveTimes()).
// A range that reaches more than a step past either end of a run's trace would draw it in
// a corner of an axis that is mostly empty (--time 0,100 on a 3 s run): refused, saying
// how long the run is. A run of one step has no curve to draw: refused too.
void RequireTimeInEveryRun(const PlotFigureSpec& spec,
                           const std::vector<JointPlotColumn>& columns) {
  for (const JointPlotColumn& column : columns) {
    const Trace& trace = column.run->trace;
    if (trace.rows() < 2) {
      throw InputError(column.run->metrics_file, 0, "steps",
                       "run " + column.run->id + FailedNote(*column.run) + " recorded " +
                           std::to_string(trace.rows()) +
                           " step(s): a plot over time needs at least 2 (render it with `lc3sim "
                           "render`, or run it for longer)");
    }
    if (!spec.options.time_range) continue;
    const auto [from, to] = *spec.options.time_range;
    const double step = column.run->chain(column.chain).metrics.dt;
    const double slack = step + 1e-9;
    const bool overlaps = to >= trace.start_time() && from <= trace.end_time();
    if (overlaps && from >= trace.start_time() - slack && to <= trace.end_time() + slack) continue;
    Fail(spec.time_origin,
         OutsideTheTrace(FormatSeconds(from) + "–" + FormatSeconds(to), *column.run) +
             ": the run lasted " + FormatSeconds(trace.end_time() - trace.start_time() + step) +
             " s; give a range within it");
  }
}

RenderedFigure RenderPlot(const FigureSpec& figure, RunCache& runs) {
  std::vector<JointPlotColumn> columns;
  for (const PlotColumnSpec& c : figure.plot.columns) {
    JointPlotColumn column;
    column.run = &runs.Get(c.run, c.origin);
    try {
      column.run->chain(c.chain);
    } catch (const InputError& error) {
      Fail(c.chain_origin, error.problem());
    }
    column.chain = c.chain;
    column.label = c.label;
    columns.push_back(column);
  }
  JointPlotOptions options = figure.plot.options;
  options.title = figure.title;
  RequireTimeInEveryRun(figure.plot, columns);
  RenderedFigure result;
  result.image = RenderJointPlot(columns, options);
  return result;
}

// A run folder alone: its parent is the batch folder, its name the run id.
std::pair<std::string, std::string> SplitRunDir(const std::string& run_dir) {
  std::error_code error;
  if (!fs::is_directory(run_dir, error)) {
    throw InputError(run_dir, 0, "", "no such run folder or figure file");
  }
  fs::path path = fs::absolute(run_dir, error).lexically_normal();
  if (path.filename().empty()) path = path.parent_path();
  return {path.parent_path().string(), path.filename().string()};
}

}  // namespace

std::string FormatSeconds(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", t);
  std::string s = text;
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

FigureSpec LoadFigure(const std::string& path) {
  const YamlReader reader(path);
  const YAML::Node root = reader.Load();
  reader.RequireMap(root, "");
  FigureSpec figure;
  figure.file = path;
  if (!root["figure"]) reader.Fail(root, "figure", "missing (snapshots or plot)");
  const std::string kind = reader.String(root["figure"], "figure");
  if (kind == "snapshots") {
    figure.kind = FigureSpec::Kind::kSnapshots;
    reader.AllowKeys(root, "",
                     {"figure", "title", "batch", "size", "supersampling", "times",
                      "panels_per_row", "camera", "show", "robots"});
  } else if (kind == "plot") {
    figure.kind = FigureSpec::Kind::kPlot;
    reader.AllowKeys(root, "", {"figure", "title", "batch", "size", "columns", "rows", "time"});
  } else {
    reader.Fail(root["figure"], "figure",
                "expected snapshots or plot, got " + YamlReader::Describe(root["figure"]));
  }
  if (root["title"]) figure.title = reader.String(root["title"], "title");
  if (root["batch"]) figure.batch = reader.String(root["batch"], "batch");

  if (figure.kind == FigureSpec::Kind::kSnapshots) {
    SnapshotFigureSpec& s = figure.snapshots;
    if (root["size"]) ReadSize(reader, root["size"], s.width, s.height);
    if (root["supersampling"]) {
      const long long factor = reader.Integer(root["supersampling"], "supersampling");
      if (factor < 1 || factor > 4) {
        reader.Fail(root["supersampling"], "supersampling",
                    "expected 1–4, got " + YamlReader::Describe(root["supersampling"]));
      }
      s.supersampling = static_cast<int>(factor);
    }
    // without times: the first robot's run's start, middle and end (ResolveTimes()), as
    // `lc3sim render RUN-DIR` without --at (docs/figures.md)
    if (root["times"]) ReadTimes(reader, root["times"], s.times);
    if (root["panels_per_row"]) {
      const long long columns = reader.Integer(root["panels_per_row"], "panels_per_row");
      if (columns < 0 || columns > 16) {
        reader.Fail(root["panels_per_row"], "panels_per_row",
                    "expected 0–16, got " + YamlReader::Describe(root["panels_per_row"]));
      }
      s.panels_per_row = static_cast<int>(columns);
    }
    if (root["camera"]) ReadCamera(reader, root["camera"], s.camera);
    if (root["show"]) ReadShow(reader, root["show"], s.show);
    if (!root["robots"]) reader.Fail(root, "robots", "missing (which runs' robots to draw)");
    ReadRobots(reader, root["robots"], s.robots);
  } else {
    PlotFigureSpec& p = figure.plot;
    if (root["size"]) ReadSize(reader, root["size"], p.options.width, p.options.height);
    if (!root["columns"]) reader.Fail(root, "columns", "missing (one run chain per column)");
    ReadPlotColumns(reader, root["columns"], p.columns);
    if (root["rows"]) {
      const YAML::Node rows = root["rows"];
      reader.RequireSequence(rows, "rows");
      if (rows.size() == 0 || rows.size() > 4)
        reader.Fail(rows, "rows", "expected 1–4 rows, got " + std::to_string(rows.size()));
      p.options.rows.clear();
      for (size_t i = 0; i < rows.size(); ++i) {
        const std::string name = reader.String(rows[i], Index("rows", i));
        const std::optional<JointQuantity> quantity = ParseJointQuantity(name);
        if (!quantity)
          reader.Fail(rows[i], Index("rows", i),
                      "expected " + JointQuantityNames() + ", got '" + name + "'");
        p.options.rows.push_back(*quantity);
      }
    }
    if (root["time"]) {
      const std::vector<double> range = reader.Numbers(root["time"], "time", 2);
      if (!(range[1] > range[0]))
        reader.Fail(root["time"], "time", "expected [start, end] with end > start [s]");
      p.options.time_range = std::array<double, 2>{range[0], range[1]};
      p.time_origin = OriginOf(reader, root["time"], "time");
    }
  }
  return figure;
}

FigureSpec SnapshotFigureForRun(const std::string& run_dir, const std::vector<double>& times,
                                const Origin& times_origin) {
  const auto [batch, id] = SplitRunDir(run_dir);
  const std::unique_ptr<RunData> run = LoadRun(run_dir);
  FigureSpec figure;
  figure.kind = FigureSpec::Kind::kSnapshots;
  figure.file = run_dir;
  figure.batch = batch;
  std::string controllers;
  for (const RunChain& chain : run->chains) {
    controllers += (controllers.empty() ? "" : ", ") + chain.spec->name + ": " +
                   ControllerLabel(chain.metrics);
  }
  figure.title = run->id + FailedNote(*run) + " (" + controllers + ")";
  for (double t : times) figure.snapshots.times.push_back(FigureTime{t, "", times_origin});
  for (size_t r = 0; r < run->robots.size(); ++r) {
    FigureRobotSpec robot;
    robot.run = id;
    robot.robot = run->spec.scenario.robots[r].name;
    robot.origin = Origin{run_dir, 0, ""};
    robot.label = run->robots.size() > 1 ? robot.robot : "";
    for (const RunChain& chain : run->chains) {
      if (chain.robot != static_cast<int>(r) || run->chains.size() < 2) continue;
      robot.chains.push_back(FigureChainSpec{chain.spec->name, "", chain.spec->name, robot.origin});
    }
    figure.snapshots.robots.push_back(robot);
  }
  return figure;
}

FigureSpec PlotFigureForRun(const std::string& run_dir, const std::vector<JointQuantity>& rows) {
  const auto [batch, id] = SplitRunDir(run_dir);
  const std::unique_ptr<RunData> run = LoadRun(run_dir);
  FigureSpec figure;
  figure.kind = FigureSpec::Kind::kPlot;
  figure.file = run_dir;
  figure.batch = batch;
  figure.plot.options.rows = rows;
  figure.title = run->id + FailedNote(*run) + ": " + DescribeRows(rows);
  for (const RunChain& chain : run->chains) {
    const Origin origin{run_dir, 0, ""};
    figure.plot.columns.push_back(PlotColumnSpec{id, chain.spec->name, "", origin, origin});
  }
  if (figure.plot.columns.size() > 6) figure.plot.columns.resize(6);
  figure.plot.options.width = std::max(1280, 800 * static_cast<int>(figure.plot.columns.size()));
  figure.plot.options.height = 1000;
  return figure;
}

RenderedFigure RenderFigure(const FigureSpec& figure, const std::string& runs_dir) {
  RunCache runs(figure, runs_dir);
  return figure.kind == FigureSpec::Kind::kSnapshots ? RenderSnapshots(figure, runs)
                                                     : RenderPlot(figure, runs);
}

}  // namespace lc3sim::figures
