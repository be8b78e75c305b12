#pragma once
/// \file
/// Mesh files behind URDF `<mesh filename=...>`: where a URI points (package://, file://,
/// relative, absolute), loading STL/DAE/OBJ… once per process path, and what to draw for
/// each link when a visual mesh is missing (its collision geometry, said once).

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "lc3sim/kinematics/robot_model.h"
#include "lc3sim/render/image.h"

namespace lc3sim::render {

/// Folders searched for `package://PKG/rest`, in order: the entries of
/// $LC3SIM_PACKAGE_PATH, then $ROS_PACKAGE_PATH, then each $AMENT_PREFIX_PATH entry +
/// "/share" (colon-separated lists, empty entries skipped). Each folder holds PKG/.
std::vector<std::string> PackageSearchPath();

/// The existing file a URDF mesh URI names, or nullopt when there is none:
/// `package://PKG/rest` through PackageSearchPath(); `file:///abs` and absolute paths as
/// they are; relative paths (and `file://rel`) relative to the folder of `urdf_path`, then
/// to each folder of PackageSearchPath().
std::optional<std::string> ResolveMeshUri(const std::string& uri, const std::string& urdf_path);

/// The folders ResolveMeshUri() searches for `uri`, in order (for a package:// URI the
/// package folders); empty for an absolute path or an unsupported URI. The notice about
/// unresolved meshes lists them.
std::vector<std::string> MeshSearchFolders(const std::string& uri, const std::string& urdf_path);

/// The part of a mesh that has one material.
struct MeshPart {
  std::vector<float> positions;   ///< x, y, z per vertex, mesh frame [m] (file units applied)
  std::vector<float> normals;     ///< unit normal per vertex, mesh frame
  std::vector<uint32_t> indices;  ///< three vertex indices per triangle
  std::optional<Colour> colour;   ///< the file's own diffuse colour, when it sets one
};

/// A triangle mesh as loaded from one file, node transforms and unit scale baked in,
/// in the file's own axes (a COLLADA Z_UP file is not turned Y-up, as in ROS tools).
struct Mesh {
  std::string path;             ///< resolved file path
  std::vector<MeshPart> parts;  ///< one per material
  int64_t triangle_count = 0;
  Eigen::AlignedBox3d bounds;  ///< axis-aligned bounds in the mesh frame [m]
};

/// What a MeshLibrary has loaded so far.
struct MeshLibraryStats {
  int meshes_loaded = 0;         ///< distinct files loaded successfully
  int64_t triangles_loaded = 0;  ///< triangles in those files
  int load_failures = 0;         ///< distinct files that could not be loaded
};

/// Loads mesh files with assimp and keeps them: each resolved path is read once.
/// Thread-safe.
class MeshLibrary {
 public:
  /// The mesh in the file at `path` (already resolved). Returns nullptr when it cannot be
  /// loaded, with the reason in *error when `error` is given. Failures are remembered too.
  std::shared_ptr<const Mesh> Load(const std::string& path, std::string* error = nullptr);

  MeshLibraryStats stats() const;

 private:
  struct Entry {
    std::shared_ptr<const Mesh> mesh;
    std::string error;
  };
  mutable std::mutex mutex_;
  std::unordered_map<std::string, Entry> entries_;
  MeshLibraryStats stats_;
};

/// Which of a link's URDF geometry to draw.
enum class GeometrySet {
  kVisual,     ///< <visual> elements; a link whose visual mesh is missing uses kCollision
  kCollision,  ///< <collision> elements
};

/// One thing to draw for a link: a URDF shape, with its mesh loaded when it is one.
struct LinkDrawable {
  kinematics::Shape shape;           ///< pose in the link frame, geometry, URDF colour
  std::shared_ptr<const Mesh> mesh;  ///< loaded mesh for kMesh shapes; null for primitives
};

/// What to draw for every link of a robot.
struct RobotGeometry {
  std::vector<std::vector<LinkDrawable>> links;  ///< indexed like RobotModel::links()
  int unresolved_meshes = 0;      ///< meshes of the chosen set that could not be used
  int links_drawn_as_sticks = 0;  ///< links with no usable geometry at all, drawn as a
                                  ///< rod to each child joint so the arm stays visible
  int links_without_visual = 0;   ///< with kVisual, when no moving link has a <visual>:
                                  ///< the links without one, drawn by their collision
                                  ///< geometry or as sticks so that the arm stays visible
};

/// The shapes to draw for `robot`. With kVisual, a link whose visual mesh cannot be
/// resolved or loaded is drawn with its collision geometry instead (and as a stick when
/// that is unusable too), and so is every link without a <visual> when no moving link has one; the
/// first time this happens for a robot model (by name and source file) one notice line is printed
/// to stderr and kept in MeshNotices().
RobotGeometry ResolveRobotGeometry(const kinematics::RobotModel& robot, MeshLibrary& meshes,
                                   GeometrySet set = GeometrySet::kVisual);

/// Every notice line printed so far in this process, oldest first (without the newline).
std::vector<std::string> MeshNotices();

/// Forgets the notices printed so far, so a robot can produce its notice again. For tests.
void ForgetMeshNoticesForTesting();

}  // namespace lc3sim::render
