#pragma once
/// \file
/// Offscreen robot snapshots (docs/figures.md): a Scene of posed robots, target frames, ghost
/// trails and a ground grid, drawn by software OpenGL (OSMesa, no display, no GPU) into an
/// Image. Lit by two directional lights fixed to the camera plus ambient, depth-tested,
/// anti-aliased by supersampling. No OSMesa/GL type appears here.

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "lc3sim/kinematics/robot_model.h"
#include "lc3sim/render/image.h"
#include "lc3sim/render/mesh_library.h"

namespace lc3sim::render {

/// A pinhole camera in the world frame W (z up).
struct Camera {
  Eigen::Vector3d eye{2.6, -2.2, 1.7};            ///< camera position [m]
  Eigen::Vector3d target{0.0, 0.0, 0.5};          ///< point seen at the image centre [m]
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  ///< direction that appears up (≠ eye−target)
  double vertical_fov_deg = 35.0;                 ///< vertical field of view [deg], (0, 180)
};

/// A camera `distance_m` from `target`, at `azimuth_deg` (from world +x towards +y) and
/// `elevation_deg` (above the horizontal), looking at `target`, z up.
Camera OrbitCamera(const Eigen::Vector3d& target, double distance_m, double azimuth_deg,
                   double elevation_deg, double vertical_fov_deg = 35.0);

/// One posed robot.
struct RobotDrawing {
  const kinematics::RobotModel* robot = nullptr;  ///< not owned; must outlive Render()
  std::vector<Eigen::Isometry3d> X_WL;  ///< pose of each link in world, like robot->links()
  double alpha = 1.0;                   ///< opacity in (0, 1]; below 1 draws a ghost
  std::optional<Colour> tint;           ///< when set, replaces every material colour
  GeometrySet geometry = GeometrySet::kVisual;
};

/// `robot` with its root link at X_WR and joints at `joint_positions` [rad or m]
/// (indexed like robot.joints(), see kinematics::ComputeLinkPoses).
RobotDrawing DrawRobot(const kinematics::RobotModel& robot, const Eigen::Isometry3d& X_WR,
                       const std::vector<double>& joint_positions, double alpha = 1.0,
                       std::optional<Colour> tint = std::nullopt);

/// A coordinate frame drawn as three rods: x red, y green, z blue.
struct FrameAxes {
  Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();  ///< the frame in world
  double length_m = 0.15;                                  ///< rod length [m]
  double thickness_m = 0.01;                               ///< rod diameter [m]
  double alpha = 1.0;                                      ///< opacity in (0, 1]
};

/// A line through world points: an end-effector trail, a reference path. Hidden by
/// geometry in front of it, not lit.
struct Polyline {
  std::vector<Eigen::Vector3d> points_W;  ///< vertices in world [m]
  Colour colour{0.95, 0.70, 0.05, 1.0};
  double width_px = 3.0;  ///< [px] in the output image
  bool dotted = false;
};

/// A sphere, e.g. a target point.
struct Marker {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< centre in world [m]
  double radius_m = 0.02;                         ///< [m]
  Colour colour{0.95, 0.70, 0.05, 1.0};
};

/// A horizontal ground disc with a grid that fades into the background, and planar
/// shadows of the opaque robots cast by the key light.
/// Unset placement fields follow the robots, but not their poses, so panels of one robot
/// at different times share one ground.
struct Ground {
  bool visible = true;
  std::optional<double> height_m;  ///< z of the plane [m]; default: the lowest robot point
  std::optional<Eigen::Vector2d> centre_xy;  ///< disc centre [m]; default: the mean of the
                                             ///< robots' root-link positions
  double radius_m = 3.0;                     ///< the disc fades out towards this radius [m]
  double grid_spacing_m = 0.25;              ///< [m]; 0 draws no grid
  Colour colour{0.90, 0.90, 0.89, 1.0};
  Colour line_colour{0.76, 0.76, 0.75, 1.0};
  bool shadows = true;
};

/// Everything one snapshot shows.
struct Scene {
  std::vector<RobotDrawing> robots;  ///< opaque ones and ghosts (alpha < 1), any order
  std::vector<FrameAxes> frames;
  std::vector<Polyline> polylines;
  std::vector<Marker> markers;
  Ground ground;
  Colour background{1.0, 1.0, 1.0, 1.0};
};

/// Appends ghosts of `robot` (root at X_WR) at each of `earlier_joint_positions`, oldest
/// first, with opacity rising linearly from `alpha_oldest` to `alpha_newest`.
void AddGhostTrail(Scene& scene, const kinematics::RobotModel& robot, const Eigen::Isometry3d& X_WR,
                   const std::vector<std::vector<double>>& earlier_joint_positions,
                   double alpha_oldest = 0.10, double alpha_newest = 0.30,
                   std::optional<Colour> tint = std::nullopt);

/// Work done by a Renderer so far.
struct RenderStats {
  int frames_rendered = 0;
  int64_t triangles_last_frame = 0;  ///< triangles submitted in the last Render(), shadows incl.
  double last_render_ms = 0.0;       ///< wall time of the last Render() [ms]
  MeshLibraryStats meshes;           ///< mesh files loaded (of the renderer's library)
};

/// An offscreen OpenGL context of a fixed output size. Not copyable; use one per thread.
class Renderer {
 public:
  /// Output images are width × height px (each ≥ 16); the scene is drawn at
  /// `supersampling` × that size and box-filtered down (1 = no anti-aliasing, max 4).
  /// `meshes` may be shared between renderers; a private library is made when null.
  /// Throws std::invalid_argument for a bad size, std::runtime_error when OSMesa fails.
  Renderer(int width, int height, int supersampling = 2,
           std::shared_ptr<MeshLibrary> meshes = nullptr);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws `scene` seen by `camera`. Throws std::invalid_argument naming the element for a
  /// robot drawing without a robot or with X_WL of the wrong size.
  Image Render(const Scene& scene, const Camera& camera);

  /// A camera at `azimuth_deg`/`elevation_deg` (see OrbitCamera) that frames every robot,
  /// frame, marker and polyline of `scene` (not the ground) with a small margin.
  Camera FitCamera(const Scene& scene, double azimuth_deg = -50.0, double elevation_deg = 22.0,
                   double vertical_fov_deg = 35.0);

  int width() const;   ///< output width [px]
  int height() const;  ///< output height [px]
  int supersampling() const;
  RenderStats stats() const;
  MeshLibrary& meshes();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lc3sim::render
