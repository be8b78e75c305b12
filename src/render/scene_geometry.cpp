#include "scene_geometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "lc3sim/kinematics/robot_model.h"

namespace lc3sim::render {
namespace {

using kinematics::Geometry;

constexpr double kDegrees = M_PI / 180.0;
const Colour kDefaultMaterial{0.72, 0.72, 0.74, 1.0};  // URDF without <material>

// Extends `bounds` by the corners of a part's local box, and keeps the corners (a much
// tighter outline of a posed robot than one world-aligned box) in `outline`.
void ExtendBounds(Eigen::AlignedBox3d& bounds, std::vector<Eigen::Vector3d>& outline,
                  const Eigen::Matrix4d& X_WG, const Eigen::AlignedBox3d& local) {
  if (local.isEmpty()) return;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p = local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner));
    outline.push_back((X_WG * p.homogeneous()).head<3>());
    bounds.extend(outline.back());
  }
}

Colour FromRgba(const Eigen::Vector4d& rgba) { return Colour{rgba[0], rgba[1], rgba[2], rgba[3]}; }

Eigen::Matrix4d Scaled(const Eigen::Isometry3d& X, const Eigen::Vector3d& scale) {
  Eigen::Matrix4d M = X.matrix();
  M.col(0) *= scale.x();
  M.col(1) *= scale.y();
  M.col(2) *= scale.z();
  return M;
}

// The rods of a frame: x, y, z, and a small grey ball at the origin.
void AddFrame(const FrameAxes& frame, const PrimitiveParts& parts, std::vector<DrawItem>& out) {
  const double r = 0.5 * frame.thickness_m, L = frame.length_m;
  const Colour colours[3] = {{0.86, 0.12, 0.10, frame.alpha},
                             {0.12, 0.68, 0.16, frame.alpha},
                             {0.12, 0.30, 0.92, frame.alpha}};
  const Eigen::Matrix3d z_to_axis[3] = {
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix(),
      Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix(),
      Eigen::Matrix3d::Identity()};
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Isometry3d X_FG = Eigen::Isometry3d::Identity();
    X_FG.linear() = z_to_axis[axis];
    X_FG.translation() = 0.5 * L * Eigen::Vector3d::Unit(axis);
    out.push_back(
        {Scaled(frame.X_WF * X_FG, Eigen::Vector3d(r, r, L)), parts.cylinder, colours[axis]});
  }
  out.push_back({Scaled(frame.X_WF, Eigen::Vector3d::Constant(1.3 * r)), parts.sphere,
                 Colour{0.55, 0.55, 0.55, frame.alpha}});
}

// The boxes the unit primitives fill in their own frame, before scaling.
const Eigen::AlignedBox3d kUnitBoxBounds(Eigen::Vector3d::Constant(-0.5),
                                         Eigen::Vector3d::Constant(0.5));
const Eigen::AlignedBox3d kUnitCylinderBounds(Eigen::Vector3d(-1, -1, -0.5),
                                              Eigen::Vector3d(1, 1, 0.5));
const Eigen::AlignedBox3d kUnitSphereBounds(Eigen::Vector3d::Constant(-1),
                                            Eigen::Vector3d::Constant(1));

// Rejects a drawing that cannot be posed: no robot, or not one pose per link.
void CheckRobotDrawing(const RobotDrawing& drawing, size_t index) {
  const std::string where = "scene.robots[" + std::to_string(index) + "]";
  if (drawing.robot == nullptr) throw std::invalid_argument(where + ".robot: is null");
  if (drawing.X_WL.size() != drawing.robot->links().size()) {
    throw std::invalid_argument(where + ".X_WL: expected " +
                                std::to_string(drawing.robot->links().size()) +
                                " link poses (robot '" + drawing.robot->name() + "'), got " +
                                std::to_string(drawing.X_WL.size()));
  }
}

// The colour of one URDF shape: its material (or a neutral grey without one), replaced
// by the drawing's tint, faded by the drawing's opacity.
Colour ShapeColour(const LinkDrawable& drawable, const RobotDrawing& drawing, double alpha) {
  Colour colour = drawable.shape.rgba ? FromRgba(*drawable.shape.rgba) : kDefaultMaterial;
  if (drawing.tint) colour = *drawing.tint;
  colour.a *= alpha;
  return colour;
}

// The colour of one part of a mesh: the file's own colour wins over the URDF's, as in
// RViz; a tint wins over both.
Colour MeshPartColour(const MeshPart& part, const Colour& shape_colour, const RobotDrawing& drawing,
                      double alpha) {
  if (drawing.tint || !part.colour) return shape_colour;
  Colour colour = *part.colour;
  colour.a *= alpha;
  return colour;
}

// One posed robot's parts, before they are sorted into solid and translucent.
struct PlacedRobot {
  std::vector<DrawItem> items;
  Eigen::AlignedBox3d bounds;  // world [m]
};

// Adds the part(s) of one link shape at X_WG; their box corners go into `outline_W`.
void PlaceShape(const LinkDrawable& drawable, const Eigen::Isometry3d& X_WG,
                const RobotDrawing& drawing, double alpha, const PrimitiveParts& parts,
                PlacedRobot& robot, std::vector<Eigen::Vector3d>& outline_W) {
  const Geometry& g = drawable.shape.geometry;
  const Colour colour = ShapeColour(drawable, drawing, alpha);
  auto add = [&](const Eigen::Matrix4d& M, const MeshPart* part, const Colour& c,
                 const Eigen::AlignedBox3d& local) {
    robot.items.push_back({M, part, c});
    ExtendBounds(robot.bounds, outline_W, M, local);
  };
  switch (g.type) {
    case Geometry::Type::kBox:
      add(Scaled(X_WG, g.box_size), parts.box, colour, kUnitBoxBounds);
      break;
    case Geometry::Type::kCylinder:
      add(Scaled(X_WG, Eigen::Vector3d(g.radius, g.radius, g.length)), parts.cylinder, colour,
          kUnitCylinderBounds);
      break;
    case Geometry::Type::kSphere:
      add(Scaled(X_WG, Eigen::Vector3d::Constant(g.radius)), parts.sphere, colour,
          kUnitSphereBounds);
      break;
    case Geometry::Type::kMesh:
      if (!drawable.mesh) break;
      for (const MeshPart& part : drawable.mesh->parts) {
        add(Scaled(X_WG, g.mesh_scale), &part, MeshPartColour(part, colour, drawing, alpha),
            drawable.mesh->bounds);
      }
      break;
  }
}

// Every shape of every link of `drawing` at its link's pose.
PlacedRobot PlaceRobot(const RobotDrawing& drawing, double alpha, const RobotGeometry& geometry,
                       const PrimitiveParts& parts, std::vector<Eigen::Vector3d>& outline_W) {
  PlacedRobot robot;
  for (size_t l = 0; l < geometry.links.size(); ++l) {
    for (const LinkDrawable& drawable : geometry.links[l]) {
      PlaceShape(drawable, drawing.X_WL[l] * drawable.shape.X_LG, drawing, alpha, parts, robot,
                 outline_W);
    }
  }
  return robot;
}

// A ghost robot is drawn whole as a ghost; a solid robot may still have translucent
// parts (URDF colours with alpha < 1), drawn after everything solid.
void AddPlacedRobot(PlacedRobot robot, double alpha, SceneItems& result) {
  result.bounds.extend(robot.bounds);
  result.robot_bounds.extend(robot.bounds);
  const Eigen::Vector3d centre_W =
      robot.bounds.isEmpty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(robot.bounds.center());
  if (alpha < 1.0) {
    result.ghosts.push_back({std::move(robot.items), centre_W});
    return;
  }
  std::vector<DrawItem> solid, translucent;
  for (DrawItem& item : robot.items) (item.colour.a < 1.0 ? translucent : solid).push_back(item);
  result.opaque_robots.push_back(std::move(solid));
  if (!translucent.empty()) result.ghosts.push_back({std::move(translucent), centre_W});
}

// Target frames: the rod tips and the origin outline them.
void AddFrames(const std::vector<FrameAxes>& frames, const PrimitiveParts& parts,
               SceneItems& result) {
  for (const FrameAxes& frame : frames) {
    std::vector<DrawItem> items;
    AddFrame(frame, parts, items);
    for (int axis = 0; axis < 3; ++axis) {
      result.outline_W.push_back(frame.X_WF * (frame.length_m * Eigen::Vector3d::Unit(axis)));
    }
    result.outline_W.push_back(frame.X_WF.translation());
    if (frame.alpha < 1.0) {
      result.ghosts.push_back({std::move(items), frame.X_WF.translation()});
    } else {
      result.opaque_extras.insert(result.opaque_extras.end(), items.begin(), items.end());
    }
  }
}

void AddMarkers(const std::vector<Marker>& markers, const PrimitiveParts& parts,
                SceneItems& result) {
  for (const Marker& marker : markers) {
    Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();
    X_WM.translation() = marker.p_W;
    DrawItem item{Scaled(X_WM, Eigen::Vector3d::Constant(marker.radius_m)), parts.sphere,
                  marker.colour};
    result.outline_W.push_back(marker.p_W + Eigen::Vector3d::Constant(marker.radius_m));
    result.outline_W.push_back(marker.p_W - Eigen::Vector3d::Constant(marker.radius_m));
    if (marker.colour.a < 1.0)
      result.ghosts.push_back({{item}, marker.p_W});
    else
      result.opaque_extras.push_back(item);
  }
}

}  // namespace

SceneItems BuildSceneItems(const Scene& scene, MeshLibrary& meshes, const PrimitiveParts& parts) {
  SceneItems result;
  for (size_t r = 0; r < scene.robots.size(); ++r) {
    const RobotDrawing& drawing = scene.robots[r];
    CheckRobotDrawing(drawing, r);
    if (!(drawing.alpha > 0.0)) continue;  // fully transparent: nothing to draw
    const double alpha = std::min(drawing.alpha, 1.0);
    const RobotGeometry geometry = ResolveRobotGeometry(*drawing.robot, meshes, drawing.geometry);
    AddPlacedRobot(PlaceRobot(drawing, alpha, geometry, parts, result.outline_W), alpha, result);
  }
  AddFrames(scene.frames, parts, result);
  AddMarkers(scene.markers, parts, result);
  // polylines are not drawn as parts, but the camera must see them
  for (const Polyline& line : scene.polylines) {
    for (const Eigen::Vector3d& p : line.points_W) result.outline_W.push_back(p);
  }
  for (const Eigen::Vector3d& p : result.outline_W) result.bounds.extend(p);
  return result;
}

PlacedGround PlaceGround(const Scene& scene, const Eigen::AlignedBox3d& robot_bounds) {
  PlacedGround placed;
  placed.radius_m = scene.ground.radius_m;
  if (!robot_bounds.isEmpty()) placed.height_m = robot_bounds.min().z();
  Eigen::Vector2d root_sum = Eigen::Vector2d::Zero();
  int roots = 0;
  for (const RobotDrawing& drawing : scene.robots) {
    const int root = drawing.robot != nullptr ? drawing.robot->root_link() : -1;
    if (root < 0 || root >= static_cast<int>(drawing.X_WL.size())) continue;
    root_sum += drawing.X_WL[root].translation().head<2>();
    ++roots;
  }
  if (roots > 0) placed.centre_xy = root_sum / roots;
  if (scene.ground.height_m) placed.height_m = *scene.ground.height_m;
  if (scene.ground.centre_xy) placed.centre_xy = *scene.ground.centre_xy;
  return placed;
}

Camera FitCameraToPoints(const std::vector<Eigen::Vector3d>& points_W, double azimuth_deg,
                         double elevation_deg, double vertical_fov_deg, double aspect) {
  if (points_W.empty()) {
    return OrbitCamera(Eigen::Vector3d(0.0, 0.0, 0.5), 3.0, azimuth_deg, elevation_deg,
                       vertical_fov_deg);
  }
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : points_W) box.extend(p);
  Eigen::Vector3d target = box.center();
  const Camera unit = OrbitCamera(target, 1.0, azimuth_deg, elevation_deg, vertical_fov_deg);
  const Eigen::Vector3d back = (unit.eye - target).normalized();
  const Eigen::Vector3d right = (-back).cross(unit.up).normalized();
  const Eigen::Vector3d up = right.cross(-back);
  const double tan_vertical = std::tan(0.5 * vertical_fov_deg * kDegrees);
  const double tan_horizontal = tan_vertical * aspect;
  constexpr double kMargin = 1.06;
  // The nearest distance at which every point projects inside the view; then the target
  // moves to the middle of the projected extent and the distance is found again.
  double distance = 0.1;
  for (int pass = 0; pass < 2; ++pass) {
    distance = 0.1;
    for (const Eigen::Vector3d& point : points_W) {
      const Eigen::Vector3d p = point - target;
      distance =
          std::max(distance, kMargin * std::abs(p.dot(right)) / tan_horizontal + p.dot(back));
      distance = std::max(distance, kMargin * std::abs(p.dot(up)) / tan_vertical + p.dot(back));
    }
    if (pass == 1) break;
    double low_x = 1e9, high_x = -1e9, low_y = 1e9, high_y = -1e9;
    for (const Eigen::Vector3d& point : points_W) {
      const Eigen::Vector3d p = point - target;
      const double depth = distance - p.dot(back);
      if (!(depth > 1e-6)) continue;
      low_x = std::min(low_x, p.dot(right) / depth);
      high_x = std::max(high_x, p.dot(right) / depth);
      low_y = std::min(low_y, p.dot(up) / depth);
      high_y = std::max(high_y, p.dot(up) / depth);
    }
    if (low_x <= high_x) {
      target += distance * (0.5 * (low_x + high_x) * right + 0.5 * (low_y + high_y) * up);
    }
  }
  return OrbitCamera(target, distance, azimuth_deg, elevation_deg, vertical_fov_deg);
}

Camera OrbitCamera(const Eigen::Vector3d& target, double distance_m, double azimuth_deg,
                   double elevation_deg, double vertical_fov_deg) {
  const double azimuth = azimuth_deg * kDegrees, elevation = elevation_deg * kDegrees;
  Camera camera;
  camera.target = target;
  camera.eye = target + distance_m * Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                                                     std::cos(elevation) * std::sin(azimuth),
                                                     std::sin(elevation));
  camera.up = Eigen::Vector3d::UnitZ();
  camera.vertical_fov_deg = vertical_fov_deg;
  return camera;
}

RobotDrawing DrawRobot(const kinematics::RobotModel& robot, const Eigen::Isometry3d& X_WR,
                       const std::vector<double>& joint_positions, double alpha,
                       std::optional<Colour> tint) {
  if (joint_positions.size() != robot.joints().size()) {
    throw std::invalid_argument("DrawRobot: robot '" + robot.name() + "' has " +
                                std::to_string(robot.joints().size()) + " joints, got " +
                                std::to_string(joint_positions.size()) + " joint positions");
  }
  RobotDrawing drawing;
  drawing.robot = &robot;
  drawing.alpha = alpha;
  drawing.tint = tint;
  const std::vector<Eigen::Isometry3d> X_RL = kinematics::ComputeLinkPoses(robot, joint_positions);
  drawing.X_WL.reserve(X_RL.size());
  for (const Eigen::Isometry3d& X : X_RL) drawing.X_WL.push_back(X_WR * X);
  return drawing;
}

void AddGhostTrail(Scene& scene, const kinematics::RobotModel& robot, const Eigen::Isometry3d& X_WR,
                   const std::vector<std::vector<double>>& earlier_joint_positions,
                   double alpha_oldest, double alpha_newest, std::optional<Colour> tint) {
  const size_t n = earlier_joint_positions.size();
  for (size_t i = 0; i < n; ++i) {
    const double t = n == 1 ? 1.0 : static_cast<double>(i) / static_cast<double>(n - 1);
    scene.robots.push_back(DrawRobot(robot, X_WR, earlier_joint_positions[i],
                                     alpha_oldest + (alpha_newest - alpha_oldest) * t, tint));
  }
}

}  // namespace lc3sim::render
