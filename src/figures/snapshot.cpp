#include "lc3sim/figures/snapshot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lc3sim/common/input_error.h"
#include "lc3sim/common/utf8.h"
#include "lc3sim/json/reader.h"

namespace lc3sim::figures {
namespace {

std::string Seconds(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", t);
  return text;
}

size_t RowAt(const RunData& run, double t) {
  const std::optional<size_t> row = run.trace.FindRow(t);
  if (!row) {
    throw InputError(run.trace.file(), 0, "t",
                     "time " + Seconds(t) + " s is outside run " + run.id + " (" +
                         Seconds(run.trace.start_time()) + "–" + Seconds(run.trace.end_time()) +
                         " s)");
  }
  return *row;
}

// A chain of a snapshot robot and the run it is posed from.
struct PosedChain {
  const RunData* run;
  const RunChain* chain;
  // The source run's world in the figure's world: its targets and tip path are in it.
  Eigen::Isometry3d X_W_source;
  std::string label;
};

// Every chain on `robot`, each with the run it comes from. Checks the ChainSources.
std::vector<PosedChain> ChainsOf(const SnapshotRobot& robot) {
  const RunData& run = *robot.run;
  const kinematics::RobotModel& model = run.robots.at(robot.robot);
  const Eigen::Isometry3d X_W_root = robot.X_WS * run.spec.scenario.robots.at(robot.robot).X_W_root;
  for (const ChainSource& source : robot.chains) {
    bool on_robot = false;
    for (const RunChain& c : run.chains)
      on_robot = on_robot || (c.spec->name == source.chain && c.robot == robot.robot);
    if (!on_robot) {
      run.chain(source.chain);  // throws for an unknown chain, listing the known ones
      throw InputError(run.metrics_file,
                       json::FieldLine(run.metrics_file, "chains." + source.chain),
                       "chains." + source.chain, "chain is on another robot of run " + run.id);
    }
  }
  std::vector<PosedChain> posed;
  for (const RunChain& c : run.chains) {
    if (c.robot != robot.robot) continue;
    PosedChain p{&run, &c, robot.X_WS, ""};
    for (const ChainSource& source : robot.chains) {
      if (source.chain != c.spec->name) continue;
      p.label = source.label;
      if (source.run == nullptr || source.run == &run) continue;
      const RunData& other = *source.run;
      const RunChain& oc = other.chain(source.chain);
      const kinematics::RobotModel& other_model = other.robots.at(oc.robot);
      bool same = other_model.source() == model.source() &&
                  oc.model.joints().size() == c.model.joints().size();
      for (size_t i = 0; same && i < oc.model.joints().size(); ++i) {
        same = oc.model.joints()[i].name == c.model.joints()[i].name;
      }
      if (!same) {
        throw InputError(other.metrics_file,
                         json::FieldLine(other.metrics_file, "chains." + source.chain),
                         "chains." + source.chain,
                         "chain of run " + other.id +
                             " is not the same chain of the same robot "
                             "model as in run " +
                             run.id + ", so it cannot pose it");
      }
      // the other run's targets and tip path are in its world: its robot's root there
      // goes onto this robot's root in the figure
      p.run = &other;
      p.chain = &oc;
      p.X_W_source = X_W_root * other.spec.scenario.robots.at(oc.robot).X_W_root.inverse();
    }
    posed.push_back(p);
  }
  return posed;
}

std::vector<double> PoseAt(const kinematics::RobotModel& model,
                           const std::vector<PosedChain>& chains, double t) {
  std::vector<double> q(model.joints().size(), 0.0);
  for (const PosedChain& p : chains) SetChainJointPositions(*p.run, *p.chain, RowAt(*p.run, t), q);
  return q;
}

Eigen::Vector3d MeanOf(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) sum += p;
  return points.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(points.size()));
}

}  // namespace

Snapshot BuildSnapshot(const std::vector<SnapshotRobot>& robots, double t,
                       const SnapshotOptions& options) {
  Snapshot snapshot;
  snapshot.time_s = t;
  for (const SnapshotRobot& robot : robots) {
    const RunData& run = *robot.run;
    const kinematics::RobotModel& model = run.robots.at(robot.robot);
    const Eigen::Isometry3d X_W_root =
        robot.X_WS * run.spec.scenario.robots.at(robot.robot).X_W_root;
    const std::vector<PosedChain> chains = ChainsOf(robot);
    const std::vector<double> q = PoseAt(model, chains, t);

    // ghosts first, oldest first
    if (options.ghosts > 0) {
      std::vector<std::vector<double>> earlier;
      for (int k = options.ghosts; k >= 1; --k) {
        const double t_ghost = t - k * options.ghost_spacing_s;
        bool inside = true;
        for (const PosedChain& p : chains) inside = inside && t_ghost >= p.run->trace.start_time();
        if (inside) earlier.push_back(PoseAt(model, chains, t_ghost));
      }
      if (!earlier.empty()) render::AddGhostTrail(snapshot.scene, model, X_W_root, earlier);
    }
    snapshot.scene.robots.push_back(render::DrawRobot(model, X_W_root, q));

    const std::vector<Eigen::Isometry3d> X_RL = kinematics::ComputeLinkPoses(model, q);
    std::vector<Eigen::Vector3d> robot_points;
    for (const Eigen::Isometry3d& X : X_RL) robot_points.push_back(X_W_root * X.translation());
    if (!robot.label.empty()) snapshot.labels.push_back({robot.label, MeanOf(robot_points)});

    for (const PosedChain& p : chains) {
      const std::string& name = p.chain->spec->name;
      const Trace& trace = p.run->trace;
      if (options.targets) {
        for (const Eigen::Isometry3d& X_SR : TargetPoses(*p.run, *p.chain)) {
          render::FrameAxes axes;
          axes.X_WF = p.X_W_source * X_SR;
          axes.length_m = options.target_axis_length_m;
          axes.thickness_m = 0.08 * options.target_axis_length_m;
          snapshot.scene.frames.push_back(axes);
        }
      }
      if (options.paths) {
        const size_t row = RowAt(*p.run, t);
        const std::vector<double>& x = trace.Column(name + ".ee_x");
        const std::vector<double>& y = trace.Column(name + ".ee_y");
        const std::vector<double>& z = trace.Column(name + ".ee_z");
        const size_t every = std::max<size_t>(
            1,
            static_cast<size_t>(std::lround(options.path_sample_s / std::max(trace.step(), 1e-9))));
        render::Polyline path;
        path.dotted = true;
        for (size_t k = 0; k <= row; k += every)
          path.points_W.push_back(p.X_W_source * Eigen::Vector3d(x[k], y[k], z[k]));
        if (row % every != 0)
          path.points_W.push_back(p.X_W_source * Eigen::Vector3d(x[row], y[row], z[row]));
        if (path.points_W.size() >= 2) snapshot.scene.polylines.push_back(path);
      }
      if (!p.label.empty()) {
        std::vector<Eigen::Vector3d> chain_points;
        for (const kinematics::ChainJoint& joint : p.chain->model.joints()) {
          chain_points.push_back(
              X_W_root * X_RL.at(model.joints().at(joint.urdf_joint).child_link).translation());
        }
        snapshot.labels.push_back({p.label, MeanOf(chain_points)});
      }
    }
  }
  return snapshot;
}

std::optional<Eigen::Vector2d> ProjectToImage(const render::Camera& camera, int width, int height,
                                              const Eigen::Vector3d& p_W) {
  // the renderer's view (gluLookAt) and projection (glFrustum from the vertical fov)
  const Eigen::Vector3d forward = (camera.target - camera.eye).normalized();
  const Eigen::Vector3d right = forward.cross(camera.up).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  const Eigen::Vector3d d = p_W - camera.eye;
  const double depth = d.dot(forward);
  if (!(depth > 1e-9)) return std::nullopt;
  const double half_height = std::tan(0.5 * camera.vertical_fov_deg * M_PI / 180.0);
  const double aspect = static_cast<double>(width) / height;
  const double x_ndc = d.dot(right) / (depth * half_height * aspect);
  const double y_ndc = d.dot(up) / (depth * half_height);
  return Eigen::Vector2d(0.5 * (x_ndc + 1.0) * width, 0.5 * (1.0 - y_ndc) * height);
}

render::Camera FitCameraToSnapshots(render::Renderer& renderer,
                                    const std::vector<Snapshot>& snapshots, double azimuth_deg,
                                    double elevation_deg, double vertical_fov_deg) {
  render::Scene all;
  for (const Snapshot& s : snapshots) {
    all.robots.insert(all.robots.end(), s.scene.robots.begin(), s.scene.robots.end());
    all.frames.insert(all.frames.end(), s.scene.frames.begin(), s.scene.frames.end());
    all.polylines.insert(all.polylines.end(), s.scene.polylines.begin(), s.scene.polylines.end());
    all.markers.insert(all.markers.end(), s.scene.markers.begin(), s.scene.markers.end());
  }
  return renderer.FitCamera(all, azimuth_deg, elevation_deg, vertical_fov_deg);
}

render::Image AddLabels(const render::Image& image, const render::Camera& camera,
                        const std::vector<SnapshotLabel>& labels, double label_size_px) {
  if (labels.empty()) return image;
  // label positions along x, left to right
  std::vector<std::pair<double, std::string>> placed;
  for (const SnapshotLabel& label : labels) {
    const auto p = ProjectToImage(camera, image.width, image.height, label.p_W);
    const double x =
        p ? std::clamp(p->x(), 0.0, static_cast<double>(image.width)) : 0.5 * image.width;
    placed.emplace_back(x, label.text);
  }
  std::stable_sort(placed.begin(), placed.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  // labels whose points project close together are pushed apart so their text does not
  // overlap (width estimated from the number of characters)
  auto half_width = [&](const std::string& text) {
    const double characters = static_cast<double>(Utf8Length(text));
    return 0.5 * (0.6 * label_size_px * characters + label_size_px);
  };
  for (size_t i = 1; i < placed.size(); ++i) {
    const double gap = half_width(placed[i - 1].second) + half_width(placed[i].second);
    if (placed[i].first - placed[i - 1].first < gap) {
      const double push = 0.5 * (gap - (placed[i].first - placed[i - 1].first));
      placed[i - 1].first -= push;
      placed[i].first += push;
      for (size_t j = i - 1; j > 0; --j) {  // keep the earlier ones apart too
        const double g = half_width(placed[j - 1].second) + half_width(placed[j].second);
        if (placed[j].first - placed[j - 1].first < g) placed[j - 1].first = placed[j].first - g;
      }
    }
  }
  for (auto& [x, text] : placed) x = std::clamp(x, 0.0, static_cast<double>(image.width));
  // cut the image into vertical strips, one centred on each label (as wide as the
  // neighbours allow) with unlabelled strips between; ComposePanels centres each label
  // over its strip and puts the strips back together without gaps
  std::vector<std::pair<int, std::string>> cuts;  // strip end x, label
  int left = 0;
  for (size_t i = 0; i < placed.size(); ++i) {
    const double x = placed[i].first;
    double half = std::min(x, image.width - x);
    if (i > 0) half = std::min(half, 0.5 * (x - placed[i - 1].first));
    if (i + 1 < placed.size()) half = std::min(half, 0.5 * (placed[i + 1].first - x));
    const int begin = std::max(left, static_cast<int>(std::lround(x - half)));
    const int end =
        std::min(image.width, std::max(begin + 1, static_cast<int>(std::lround(x + half))));
    if (begin > left) cuts.emplace_back(begin, "");
    cuts.emplace_back(end, placed[i].second);
    left = end;
  }
  if (left < image.width) cuts.emplace_back(image.width, "");
  std::vector<render::Panel> strips;
  left = 0;
  for (const auto& [end, text] : cuts) {
    if (end <= left) continue;
    render::Image strip(end - left, image.height);
    for (int y = 0; y < image.height; ++y) {
      std::copy(image.pixel(left, y), image.pixel(left, y) + 4 * (end - left), strip.pixel(0, y));
    }
    strips.push_back({std::move(strip), text});
    left = end;
  }
  render::CompositionLayout layout;
  layout.gap_px = 0;
  layout.margin_px = 0;
  layout.label_size_px = label_size_px;
  return render::ComposePanels(strips, layout);
}

}  // namespace lc3sim::figures
