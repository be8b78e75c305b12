// Mesh URIs and files. assimp does the reading; what we add is ROS's conventions: package
// lookup through the environment, COLLADA files kept in their own (Z-up) axes with their
// unit scale applied, and a fallback to collision geometry that is announced once.
#include "lc3sim/render/mesh_library.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

#include "lc3sim/common/input_error.h"
#include "lc3sim/common/input_file.h"

namespace lc3sim::render {
namespace {

namespace fs = std::filesystem;
using kinematics::Geometry;
using kinematics::RobotModel;
using kinematics::Shape;

std::vector<std::string> SplitPathList(const char* list) {
  std::vector<std::string> entries;
  if (list == nullptr) return entries;
  std::stringstream stream(list);
  std::string entry;
  while (std::getline(stream, entry, ':')) {
    if (!entry.empty()) entries.push_back(entry);
  }
  return entries;
}

bool IsRegularFile(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error);
}

bool StartsWith(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

std::string LowerExtension(const std::string& path) {
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

// The package name of a package:// URI, or "".
std::string PackageOf(const std::string& uri) {
  const std::string prefix = "package://";
  if (!StartsWith(uri, prefix)) return "";
  const std::string rest = uri.substr(prefix.size());
  return rest.substr(0, rest.find('/'));
}

std::shared_ptr<Mesh> ReadMesh(const std::string& path, std::string* error) {
  Assimp::Importer importer;
  // ROS tools draw COLLADA meshes in the file's own axes (URDF is Z-up, like the files);
  // assimp would otherwise rotate Z_UP files to its Y-up convention. Unit scale stays.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                   aiProcess_PreTransformVertices | aiProcess_GenSmoothNormals |
                   aiProcess_SortByPType;
  // STL stores one normal per facet, which makes curved castings look faceted: drop
  // them and smooth across edges sharper than a crease angle instead.
  if (LowerExtension(path) == ".stl") {
    importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS);
    importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, 40.0f);
    flags |= aiProcess_RemoveComponent;
  }
  try {  // a FIFO or a device would hang assimp, a huge file exhaust memory
    RequireInputFile(path, InputLimits::kMeshBytes, "mesh");
  } catch (const InputError& problem) {
    if (error != nullptr) *error = problem.problem();
    return nullptr;
  }
  const aiScene* scene = importer.ReadFile(path, flags);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    if (error != nullptr) *error = importer.GetErrorString();
    return nullptr;
  }

  auto mesh = std::make_shared<Mesh>();
  mesh->path = path;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& in = *scene->mMeshes[m];
    if (!(in.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || in.mNumVertices == 0) continue;
    MeshPart part;
    part.positions.reserve(in.mNumVertices * 3);
    part.normals.reserve(in.mNumVertices * 3);
    for (unsigned v = 0; v < in.mNumVertices; ++v) {
      const aiVector3D& p = in.mVertices[v];
      part.positions.insert(part.positions.end(), {p.x, p.y, p.z});
      mesh->bounds.extend(Eigen::Vector3d(p.x, p.y, p.z));
      aiVector3D n = in.mNormals != nullptr ? in.mNormals[v] : aiVector3D(0, 0, 1);
      const float length = n.Length();
      if (!(length > 0.0f) || !std::isfinite(length))
        n = aiVector3D(0, 0, 1);
      else
        n /= length;
      part.normals.insert(part.normals.end(), {n.x, n.y, n.z});
    }
    for (unsigned f = 0; f < in.mNumFaces; ++f) {
      const aiFace& face = in.mFaces[f];
      if (face.mNumIndices != 3) continue;
      part.indices.insert(part.indices.end(),
                          {face.mIndices[0], face.mIndices[1], face.mIndices[2]});
    }
    if (part.indices.empty()) continue;
    if (in.mMaterialIndex < scene->mNumMaterials) {
      const aiMaterial& material = *scene->mMaterials[in.mMaterialIndex];
      aiString name;
      material.Get(AI_MATKEY_NAME, name);
      aiColor4D diffuse;
      // assimp gives STL/OBJ-without-mtl a stand-in material: not the file's colour.
      if (std::string(name.C_Str()) != AI_DEFAULT_MATERIAL_NAME &&
          material.Get(AI_MATKEY_COLOR_DIFFUSE, diffuse) == AI_SUCCESS) {
        float opacity = 1.0f;
        material.Get(AI_MATKEY_OPACITY, opacity);
        part.colour = Colour{diffuse.r, diffuse.g, diffuse.b,
                             std::clamp(static_cast<double>(opacity), 0.0, 1.0)};
      }
    }
    mesh->triangle_count += static_cast<int64_t>(part.indices.size() / 3);
    mesh->parts.push_back(std::move(part));
  }
  if (mesh->parts.empty()) {
    if (error != nullptr) *error = "file has no triangles";
    return nullptr;
  }
  return mesh;
}

// A rod from the link origin to `p_LC` (a child joint), for links with nothing to draw.
Shape StickShape(const Eigen::Vector3d& p_LC, const std::optional<Eigen::Vector4d>& rgba) {
  constexpr double kStickRadius = 0.025;  // [m]: visible at arm scale, thinner than links
  Shape shape;
  shape.rgba = rgba;
  shape.geometry.type = Geometry::Type::kCylinder;
  shape.geometry.radius = kStickRadius;
  shape.geometry.length = p_LC.norm();
  shape.X_LG.translation() = 0.5 * p_LC;
  shape.X_LG.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), p_LC).toRotationMatrix();
  return shape;
}

Shape JointBallShape(const std::optional<Eigen::Vector4d>& rgba) {
  Shape shape;
  shape.rgba = rgba;
  shape.geometry.type = Geometry::Type::kSphere;
  shape.geometry.radius = 0.035;  // [m]
  return shape;
}

struct NoticeLog {
  std::mutex mutex;
  std::set<std::string> robots_noticed;  // "set|name|source"
  std::vector<std::string> lines;
};

NoticeLog& Notices() {
  static NoticeLog log;
  return log;
}

// A ball at link `l`'s origin and a rod to each child joint, for a link with nothing else
// to draw.
void AppendStick(const RobotModel& robot, size_t l, const std::optional<Eigen::Vector4d>& rgba,
                 std::vector<LinkDrawable>& out) {
  out.push_back({JointBallShape(rgba), nullptr});
  for (const kinematics::Joint& joint : robot.joints()) {
    if (joint.parent_link != static_cast<int>(l)) continue;
    const Eigen::Vector3d p_LC = joint.X_PJ.translation();
    if (p_LC.norm() > 1e-6) out.push_back({StickShape(p_LC, rgba), nullptr});
  }
}

// The colour of the link's first coloured visual, for the shapes that stand in for it.
std::optional<Eigen::Vector4d> VisualColour(const kinematics::Link& link) {
  for (const Shape& visual : link.visuals) {
    if (visual.rgba) return visual.rgba;
  }
  return std::nullopt;
}

// True when some link that a non-fixed joint moves has a <visual>. When none has (a
// description written for dynamics or planning only), ResolveRobotGeometry() draws each
// link without a <visual> by its collision geometry or as a stick, so that the arm does
// not vanish from the figure. Where the moving links have visuals, a link without one is
// taken for a frame or a helper body (vendors give those tiny masses and collision
// stand-ins) and stays invisible.
bool AnyMovingLinkHasVisual(const RobotModel& robot) {
  const auto& links = robot.links();
  const auto& joints = robot.joints();
  for (const kinematics::Link& link : links) {
    if (link.visuals.empty()) continue;
    for (int joint = link.parent_joint; joint >= 0;) {
      if (joints[static_cast<size_t>(joint)].type != kinematics::JointType::kFixed) return true;
      joint =
          links[static_cast<size_t>(joints[static_cast<size_t>(joint)].parent_link)].parent_joint;
    }
  }
  return false;
}

// Says once per robot model how its links without a <visual> are drawn.
void NoticeWithoutVisualsOnce(const RobotModel& robot, int links, int sticks) {
  NoticeLog& log = Notices();
  std::lock_guard<std::mutex> lock(log.mutex);
  if (!log.robots_noticed.insert("no visual|" + robot.name() + "|" + robot.source()).second) return;
  std::ostringstream line;
  line << "lc3sim: note: " << links << " link" << (links == 1 ? "" : "s") << " of robot '"
       << robot.name() << "' (" << robot.source() << ") ha" << (links == 1 ? "s" : "ve")
       << " no <visual>: drawing " << links - sticks << " with collision geometry and " << sticks
       << " as sticks.";
  log.lines.push_back(line.str());
  std::cerr << log.lines.back() << std::endl;
}

struct MissingMesh {
  std::string uri;
  std::string reason;  // empty: not found
};

void NoticeOnce(const RobotModel& robot, GeometrySet set, const std::vector<MissingMesh>& missing,
                int fallback_links, int links_drawn_as_sticks) {
  NoticeLog& log = Notices();
  const std::string key =
      std::to_string(static_cast<int>(set)) + "|" + robot.name() + "|" + robot.source();
  std::lock_guard<std::mutex> lock(log.mutex);
  if (!log.robots_noticed.insert(key).second) return;

  std::set<std::string> packages;
  int not_found = 0;
  for (const MissingMesh& m : missing) {
    if (m.reason.empty()) ++not_found;
    const std::string package = PackageOf(m.uri);
    if (m.reason.empty() && !package.empty()) packages.insert(package);
  }
  const int not_loaded = static_cast<int>(missing.size()) - not_found;
  const char* kind = set == GeometrySet::kVisual ? "visual" : "collision";
  std::ostringstream line;
  line << "lc3sim: note: " << missing.size() << " " << kind << " mesh"
       << (missing.size() == 1 ? "" : "es") << " of robot '" << robot.name() << "' could not be ";
  if (not_loaded == 0)
    line << "resolved";
  else if (not_found == 0)
    line << "loaded";
  else
    line << "resolved (" << not_found << ") or loaded (" << not_loaded << ")";
  line << " (" << missing.front().uri;
  if (!missing.front().reason.empty()) line << ": " << missing.front().reason;
  if (missing.size() > 1) line << ", ...";
  line << ")";
  if (set == GeometrySet::kVisual) {
    if (links_drawn_as_sticks >= fallback_links) {
      line << "; no usable collision geometry either: drawing those links as sticks";
    } else {
      line << "; drawing collision geometry";
    }
    if (links_drawn_as_sticks > 0 && links_drawn_as_sticks < fallback_links) {
      line << " (" << links_drawn_as_sticks << " of " << fallback_links
           << " links have none and are drawn as sticks)";
    }
  } else {
    line << "; drawing " << links_drawn_as_sticks << " link"
         << (links_drawn_as_sticks == 1 ? "" : "s") << " as sticks";
  }
  line << ".";
  // where the first unresolved mesh was looked for, so a wrong folder shows at once
  for (const MissingMesh& m : missing) {
    if (!m.reason.empty()) continue;
    const std::vector<std::string> folders = MeshSearchFolders(m.uri, robot.source());
    line << " Searched for " << m.uri << " in: ";
    for (size_t i = 0; i < folders.size(); ++i) line << (i == 0 ? "" : ", ") << folders[i];
    if (folders.empty() && !PackageOf(m.uri).empty()) {
      line << "no folder: no package path is set (LC3SIM_PACKAGE_PATH, ROS_PACKAGE_PATH, "
              "AMENT_PREFIX_PATH), and no folder named "
           << PackageOf(m.uri) << " is above the URDF or beside a folder above it";
    } else if (folders.empty()) {
      line << "no folder (an unsupported URI)";
    }
    line << ".";
    break;
  }
  if (!packages.empty()) {
    line << " Set LC3SIM_PACKAGE_PATH to the folder that holds ";
    bool first = true;
    for (const std::string& package : packages) {
      line << (first ? "" : ", ") << package;
      first = false;
    }
    line << ".";
  }
  log.lines.push_back(line.str());
  std::cerr << log.lines.back() << std::endl;
}

}  // namespace

std::vector<std::string> PackageSearchPath() {
  std::vector<std::string> folders = SplitPathList(std::getenv("LC3SIM_PACKAGE_PATH"));
  for (const std::string& entry : SplitPathList(std::getenv("ROS_PACKAGE_PATH"))) {
    folders.push_back(entry);
  }
  for (const std::string& prefix : SplitPathList(std::getenv("AMENT_PREFIX_PATH"))) {
    folders.push_back(prefix + "/share");
  }
  return folders;
}

namespace {

// A URI split into the folders to search and the part to append to each; `searched` is
// false for a URI that names one file (absolute) or none (http://, a bad package URI).
struct MeshSearch {
  std::vector<std::string> folders;
  std::string inside;
  bool searched = false;
};

// After the package path: where a description's own layout puts the package, found from
// the URDF without any environment variable. A folder above the URDF named like the package
// (PKG/urdf/robot.urdf, the layout of every ROS description package), and a folder PKG
// beside one above it (a workspace's src/ with the URDF in another package).
void AddPackageFoldersAroundUrdf(const std::string& package, const std::string& urdf_path,
                                 std::vector<std::string>& folders) {
  constexpr int kLevelsUp = 6;
  if (urdf_path.empty()) return;
  std::error_code error;
  fs::path folder = fs::absolute(fs::path(urdf_path), error).parent_path().lexically_normal();
  auto add = [&folders](const fs::path& candidate) {
    if (std::find(folders.begin(), folders.end(), candidate.string()) == folders.end())
      folders.push_back(candidate.string());
  };
  for (int level = 0; level < kLevelsUp && !folder.empty(); ++level) {
    if (folder.filename() == package) add(folder);
    const fs::path beside = folder / package;
    if (fs::is_directory(beside, error)) add(beside);
    if (folder == folder.parent_path()) break;
    folder = folder.parent_path();
  }
}

MeshSearch PlanMeshSearch(const std::string& uri, const std::string& urdf_path) {
  MeshSearch search;
  if (uri.empty()) return search;
  const std::string package_prefix = "package://";
  if (StartsWith(uri, package_prefix)) {
    const std::string rest = uri.substr(package_prefix.size());
    const size_t slash = rest.find('/');
    if (slash == std::string::npos || slash == 0) return search;
    const std::string package = rest.substr(0, slash);
    search.inside = rest.substr(slash + 1);
    search.searched = true;
    for (const std::string& folder : PackageSearchPath()) {
      search.folders.push_back((fs::path(folder) / package).lexically_normal().string());
      // ROS_PACKAGE_PATH entries may also name the package folder itself.
      const fs::path normal = fs::path(folder).lexically_normal();
      if (normal.filename() == package || normal.parent_path().filename() == package)
        search.folders.push_back(normal.string());
    }
    AddPackageFoldersAroundUrdf(package, urdf_path, search.folders);
    return search;
  }
  std::string path = uri;
  const std::string file_prefix = "file://";
  if (StartsWith(path, file_prefix))
    path = path.substr(file_prefix.size());
  else if (path.find("://") != std::string::npos)
    return search;  // http:// etc.
  search.inside = path;
  if (fs::path(path).is_absolute()) {
    search.folders.push_back("");
    return search;
  }
  // relative: the URDF's folder first, then the package path (a description whose meshes
  // sit in a package folder but are written relative to it)
  search.searched = true;
  search.folders.push_back(fs::path(urdf_path).parent_path().lexically_normal().string());
  for (const std::string& folder : PackageSearchPath())
    search.folders.push_back(fs::path(folder).lexically_normal().string());
  return search;
}

}  // namespace

std::vector<std::string> MeshSearchFolders(const std::string& uri, const std::string& urdf_path) {
  MeshSearch search = PlanMeshSearch(uri, urdf_path);
  return search.searched ? search.folders : std::vector<std::string>();
}

std::optional<std::string> ResolveMeshUri(const std::string& uri, const std::string& urdf_path) {
  const MeshSearch search = PlanMeshSearch(uri, urdf_path);
  for (const std::string& folder : search.folders) {
    // Normalised first: "../meshes/x.stl" works even when the URDF's own folder is gone.
    const fs::path candidate =
        (folder.empty() ? fs::path(search.inside) : fs::path(folder) / search.inside)
            .lexically_normal();
    if (IsRegularFile(candidate)) return candidate.string();
  }
  return std::nullopt;
}

std::shared_ptr<const Mesh> MeshLibrary::Load(const std::string& path, std::string* error) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto found = entries_.find(path);
    if (found != entries_.end()) {
      if (!found->second.mesh && error != nullptr) *error = found->second.error;
      return found->second.mesh;
    }
  }
  // Read outside the lock: files are large and other threads may want other meshes.
  Entry entry;
  entry.mesh = ReadMesh(path, &entry.error);
  if (!entry.mesh && entry.error.empty()) entry.error = "unreadable mesh file";
  std::lock_guard<std::mutex> lock(mutex_);
  const auto [it, inserted] = entries_.emplace(path, entry);
  if (inserted) {
    if (it->second.mesh) {
      ++stats_.meshes_loaded;
      stats_.triangles_loaded += it->second.mesh->triangle_count;
    } else {
      ++stats_.load_failures;
    }
  }
  if (!it->second.mesh && error != nullptr) *error = it->second.error;
  return it->second.mesh;
}

MeshLibraryStats MeshLibrary::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

RobotGeometry ResolveRobotGeometry(const RobotModel& robot, MeshLibrary& meshes, GeometrySet set) {
  const auto& links = robot.links();
  RobotGeometry geometry;
  geometry.links.resize(links.size());
  std::vector<MissingMesh> missing;
  int fallback_links = 0;

  // Loads each shape's mesh; false when a mesh is missing (recorded in `missing`).
  auto resolve = [&](const std::vector<Shape>& shapes, std::vector<LinkDrawable>& out,
                     bool record) {
    bool complete = true;
    for (const Shape& shape : shapes) {
      LinkDrawable drawable{shape, nullptr};
      if (shape.geometry.type == Geometry::Type::kMesh) {
        const auto path = ResolveMeshUri(shape.geometry.mesh_uri, robot.source());
        std::string error;
        if (path) drawable.mesh = meshes.Load(*path, &error);
        if (!drawable.mesh) {
          if (record) {
            missing.push_back({shape.geometry.mesh_uri, path ? error : std::string()});
          }
          complete = false;
          continue;
        }
      }
      out.push_back(std::move(drawable));
    }
    return complete;
  };

  int bare_sticks = 0;  // links without a <visual> drawn as sticks
  const bool stand_ins = set == GeometrySet::kVisual && !AnyMovingLinkHasVisual(robot);

  for (size_t l = 0; l < links.size(); ++l) {
    const kinematics::Link& link = links[l];
    std::vector<LinkDrawable>& out = geometry.links[l];
    if (stand_ins && link.visuals.empty()) {
      ++geometry.links_without_visual;
      resolve(link.collisions, out, false);
      if (out.empty()) {
        AppendStick(robot, l, std::nullopt, out);
        ++geometry.links_drawn_as_sticks;
        ++bare_sticks;
      }
      continue;
    }
    const std::vector<Shape>& primary =
        set == GeometrySet::kVisual ? link.visuals : link.collisions;
    if (primary.empty()) continue;
    if (resolve(primary, out, true)) continue;

    // Some shape of the chosen set is missing: fall back for the whole link.
    ++fallback_links;
    const std::optional<Eigen::Vector4d> link_rgba = VisualColour(link);
    if (set == GeometrySet::kVisual) {
      out.clear();
      resolve(link.collisions, out, false);
      for (LinkDrawable& drawable : out) {
        if (!drawable.shape.rgba) drawable.shape.rgba = link_rgba;
      }
    }
    if (out.empty()) {
      AppendStick(robot, l, link_rgba, out);
      ++geometry.links_drawn_as_sticks;
    }
  }
  geometry.unresolved_meshes = static_cast<int>(missing.size());
  if (!missing.empty()) {
    NoticeOnce(robot, set, missing, fallback_links, geometry.links_drawn_as_sticks - bare_sticks);
  }
  if (geometry.links_without_visual > 0) {
    NoticeWithoutVisualsOnce(robot, geometry.links_without_visual, bare_sticks);
  }
  return geometry;
}

std::vector<std::string> MeshNotices() {
  NoticeLog& log = Notices();
  std::lock_guard<std::mutex> lock(log.mutex);
  return log.lines;
}

void ForgetMeshNoticesForTesting() {
  NoticeLog& log = Notices();
  std::lock_guard<std::mutex> lock(log.mutex);
  log.robots_noticed.clear();
  log.lines.clear();
}

}  // namespace lc3sim::render
