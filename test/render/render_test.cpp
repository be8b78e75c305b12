// The render module: PNG in memory, mesh URIs and files, robot snapshots (coverage,
// pose sensitivity, a committed reference image), vendor meshes, the collision-geometry
// fallback and its one notice, panel composition, plots and bar charts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "lc3sim/common/input_error.h"
#include "lc3sim/kinematics/robot_model.h"
#include "lc3sim/render/compose.h"
#include "lc3sim/render/image.h"
#include "lc3sim/render/mesh_library.h"
#include "lc3sim/render/plot.h"
#include "lc3sim/render/renderer.h"
#include "lc3sim/urdf/urdf.h"
#include "support/test_paths.h"

// Under the Sanitize build: fontconfig (behind cairo's text) and Mesa keep process-wide
// caches they never free; those are not leaks of ours.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libfontconfig.so\nleak:libOSMesa.so\n";
}

namespace lc3sim::render {
namespace {

namespace fs = std::filesystem;
using kinematics::JointType;
using kinematics::RobotModel;
using urdf::LoadUrdf;

const Colour kWhite{1.0, 1.0, 1.0, 1.0};

std::string BuiltInUr10() { return test::SourceDir() + "/robots/ur10/ur10.urdf"; }
std::string ReferencePath() { return test::SourceDir() + "/test/render/reference/ur10_bent.png"; }
std::string TempPath(const std::string& name) {
  return testing::TempDir() + "/lc3sim_render_" + name;
}

// Sets (or unsets, for nullopt) an environment variable for the lifetime of the guard.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, std::optional<std::string> value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value)
      setenv(name, value->c_str(), 1);
    else
      unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_)
      setenv(name_.c_str(), old_->c_str(), 1);
    else
      unsetenv(name_.c_str());
  }

 private:
  std::string name_;
  std::optional<std::string> old_;
};

// No package path from the machine running the tests.
struct NoPackagePath {
  ScopedEnv lc3sim{"LC3SIM_PACKAGE_PATH", std::nullopt};
  ScopedEnv ros{"ROS_PACKAGE_PATH", std::nullopt};
  ScopedEnv ament{"AMENT_PREFIX_PATH", std::nullopt};
};

// Moving joints at `values` in document order; fixed joints at 0.
std::vector<double> PoseOf(const RobotModel& robot, const std::vector<double>& values) {
  std::vector<double> q(robot.joints().size(), 0.0);
  size_t next = 0;
  for (size_t j = 0; j < q.size() && next < values.size(); ++j) {
    if (robot.joints()[j].type != JointType::kFixed) q[j] = values[next++];
  }
  return q;
}

const std::vector<double> kBent = {0.4, -1.1, 1.5, -1.2, -1.5, 0.3};
const std::vector<double> kReaching = {-0.9, -0.4, 0.6, -1.9, 1.2, -0.5};

Camera TestCamera() { return OrbitCamera({0.25, 0.0, 0.45}, 2.4, -55.0, 20.0, 35.0); }

Scene RobotOnly(const RobotModel& robot, const std::vector<double>& q) {
  Scene scene;
  scene.ground.visible = false;  // only the robot differs from the background
  scene.robots.push_back(DrawRobot(robot, Eigen::Isometry3d::Identity(), q));
  return scene;
}

// Fraction of pixels in columns [x0, x1) that are not white.
double CoveredFractionOfColumns(const Image& image, int x0, int x1) {
  int covered = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = x0; x < x1; ++x) {
      const uint8_t* p = image.pixel(x, y);
      if (p[0] < 240 || p[1] < 240 || p[2] < 240) ++covered;
    }
  }
  return static_cast<double>(covered) / (static_cast<double>(x1 - x0) * image.height);
}

// Fraction of pixels dark enough to be text or a plotted line.
double DarkFraction(const Image& image) {
  size_t dark = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* p = image.pixel(x, y);
      if (0.30 * p[0] + 0.59 * p[1] + 0.11 * p[2] < 110.0) ++dark;
    }
  }
  return static_cast<double>(dark) / (static_cast<double>(image.width) * image.height);
}

size_t NoticesMentioning(const std::string& text) {
  size_t count = 0;
  for (const std::string& line : MeshNotices()) count += line.find(text) != std::string::npos;
  return count;
}

void WriteTextFile(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

// A one-triangle COLLADA file in millimetres, Z up: 100 mm along x, 200 mm along z.
const char* kMillimetreCollada = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="millimeter" meter="0.001"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tri" name="tri">
      <mesh>
        <source id="tri-pos">
          <float_array id="tri-pos-array" count="9">0 0 0 100 0 0 0 0 200</float_array>
          <technique_common>
            <accessor source="#tri-pos-array" count="3" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="tri-vtx"><input semantic="POSITION" source="#tri-pos"/></vertices>
        <triangles count="1"><input semantic="VERTEX" source="#tri-vtx" offset="0"/><p>0 1 2</p></triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene"><node id="n"><instance_geometry url="#tri"/></node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";

const char* kTetrahedronStl = R"(solid tetra
facet normal 0 0 -1
 outer loop
  vertex 0 0 0
  vertex 0 0.5 0
  vertex 0.5 0 0
 endloop
endfacet
facet normal 0 -1 0
 outer loop
  vertex 0 0 0
  vertex 0.5 0 0
  vertex 0 0 0.5
 endloop
endfacet
facet normal -1 0 0
 outer loop
  vertex 0 0 0
  vertex 0 0 0.5
  vertex 0 0.5 0
 endloop
endfacet
facet normal 0.577 0.577 0.577
 outer loop
  vertex 0.5 0 0
  vertex 0 0.5 0
  vertex 0 0 0.5
 endloop
endfacet
endsolid tetra
)";

// --- images ---------------------------------------------------------------------------

TEST(ImageTest, PngRoundTripKeepsEveryPixel) {
  Image image(7, 5, Colour{0.2, 0.4, 0.6, 1.0});
  image.pixel(3, 2)[0] = 255;
  image.pixel(6, 4)[3] = 17;
  const std::string path = TempPath("round_trip.png");
  WritePng(path, image);
  const Image decoded = DecodePng(path);
  EXPECT_EQ(decoded.width, 7);
  EXPECT_EQ(decoded.height, 5);
  EXPECT_EQ(decoded.rgba, image.rgba);
  EXPECT_EQ(EncodePng(image).substr(1, 3), "PNG");
}

TEST(ImageTest, DifferenceIsMeanAbsoluteChannelDifference) {
  const Image black(4, 4, Colour{0, 0, 0, 1});
  Image other = black;
  other.pixel(0, 0)[0] = 64;  // one channel of 64 channels differs by 64
  EXPECT_DOUBLE_EQ(ImageDifference(black, black), 0.0);
  EXPECT_DOUBLE_EQ(ImageDifference(black, other), 1.0);
  EXPECT_THROW(ImageDifference(black, Image(4, 5)), std::invalid_argument);
}

TEST(ImageTest, DecodingAMissingFileNamesIt) {
  try {
    DecodePng(TempPath("does_not_exist.png"));
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("does_not_exist.png"), std::string::npos);
  }
}

// --- mesh URIs and files --------------------------------------------------------------

TEST(MeshLibraryTest, ResolvesPackageUrisInSearchOrder) {
  const fs::path root = fs::path(TempPath("packages")).lexically_normal();
  fs::remove_all(root);
  for (const char* where : {"first", "second", "ament/share"}) {
    WriteTextFile(root / where / "pkg/meshes/part.stl", kTetrahedronStl);
  }
  WriteTextFile(root / "second/pkg/meshes/only_second.stl", kTetrahedronStl);
  const std::string uri = "package://pkg/meshes/part.stl";
  {
    ScopedEnv lc3sim("LC3SIM_PACKAGE_PATH",
                     (root / "missing").string() + ":" + (root / "first").string());
    ScopedEnv ros("ROS_PACKAGE_PATH", (root / "second").string());
    ScopedEnv ament("AMENT_PREFIX_PATH", (root / "ament").string());
    EXPECT_EQ(ResolveMeshUri(uri, "/any/robot.urdf"),
              (root / "first/pkg/meshes/part.stl").string());
    EXPECT_EQ(ResolveMeshUri("package://pkg/meshes/only_second.stl", "/any/robot.urdf"),
              (root / "second/pkg/meshes/only_second.stl").string());
    EXPECT_EQ(ResolveMeshUri("package://pkg/meshes/nowhere.stl", "/any/robot.urdf"), std::nullopt);
    EXPECT_EQ(ResolveMeshUri("package://other/meshes/part.stl", "/any/robot.urdf"), std::nullopt);
  }
  {
    NoPackagePath none;
    EXPECT_EQ(ResolveMeshUri(uri, "/any/robot.urdf"), std::nullopt);
    ScopedEnv ament("AMENT_PREFIX_PATH", (root / "ament").string());
    EXPECT_EQ(ResolveMeshUri(uri, "/any/robot.urdf"),
              (root / "ament/share/pkg/meshes/part.stl").string());
  }
  const std::string urdf = (root / "first/pkg/urdf/robot.urdf").string();
  EXPECT_EQ(ResolveMeshUri("../meshes/part.stl", urdf),
            (root / "first/pkg/meshes/part.stl").string());
  EXPECT_EQ(ResolveMeshUri("file://" + (root / "second/pkg/meshes/part.stl").string(), urdf),
            (root / "second/pkg/meshes/part.stl").string());
  EXPECT_EQ(ResolveMeshUri("http://example.com/part.stl", urdf), std::nullopt);
}

TEST(MeshLibraryTest, PackageUrisResolveFromTheDescriptionsOwnLayoutAfterThePackagePath) {
  const fs::path ws = fs::path(TempPath("layout")).lexically_normal() / "ws/src";
  fs::remove_all(ws.parent_path());
  WriteTextFile(ws / "arm_description/meshes/link.stl", kTetrahedronStl);
  WriteTextFile(ws / "gripper_description/meshes/finger.stl", kTetrahedronStl);
  WriteTextFile(ws / "elsewhere/arm_description/meshes/link.stl", kTetrahedronStl);
  const std::string urdf = (ws / "arm_description/urdf/robots/arm.urdf").string();
  NoPackagePath none;
  // the package folder above the URDF, and another package beside it in the workspace
  EXPECT_EQ(ResolveMeshUri("package://arm_description/meshes/link.stl", urdf),
            (ws / "arm_description/meshes/link.stl").string());
  EXPECT_EQ(ResolveMeshUri("package://gripper_description/meshes/finger.stl", urdf),
            (ws / "gripper_description/meshes/finger.stl").string());
  EXPECT_EQ(ResolveMeshUri("package://camera_description/meshes/c.stl", urdf), std::nullopt);
  // the package path, when set, comes first
  ScopedEnv lc3sim("LC3SIM_PACKAGE_PATH", (ws / "elsewhere").string());
  EXPECT_EQ(ResolveMeshUri("package://arm_description/meshes/link.stl", urdf),
            (ws / "elsewhere/arm_description/meshes/link.stl").string());
  const std::vector<std::string> folders =
      MeshSearchFolders("package://arm_description/meshes/link.stl", urdf);
  EXPECT_EQ(folders, (std::vector<std::string>{(ws / "elsewhere/arm_description").string(),
                                               (ws / "arm_description").string()}));
}

TEST(MeshLibraryTest, RelativeMeshesResolveBesideTheUrdfThenOnThePackagePath) {
  const fs::path root = fs::path(TempPath("relative_meshes")).lexically_normal();
  fs::remove_all(root);
  WriteTextFile(root / "robot/meshes/beside.stl", kTetrahedronStl);
  WriteTextFile(root / "packages/meshes/shared.stl", kTetrahedronStl);
  WriteTextFile(root / "packages/meshes/beside.stl", kTetrahedronStl);
  const std::string urdf = (root / "robot/robot.urdf").string();
  NoPackagePath none;
  ScopedEnv lc3sim("LC3SIM_PACKAGE_PATH", (root / "packages").string());
  // the URDF's own folder wins; then each folder of the package path
  EXPECT_EQ(ResolveMeshUri("meshes/beside.stl", urdf), (root / "robot/meshes/beside.stl").string());
  EXPECT_EQ(ResolveMeshUri("meshes/shared.stl", urdf),
            (root / "packages/meshes/shared.stl").string());
  EXPECT_EQ(ResolveMeshUri("meshes/nowhere.stl", urdf), std::nullopt);
  EXPECT_EQ(MeshSearchFolders("meshes/nowhere.stl", urdf),
            (std::vector<std::string>{(root / "robot").string(), (root / "packages").string()}));
  EXPECT_EQ(MeshSearchFolders("package://pkg/a.stl", urdf),
            (std::vector<std::string>{(root / "packages/pkg").string()}));
  EXPECT_TRUE(MeshSearchFolders("/abs/a.stl", urdf).empty());
}

TEST(MeshLibraryTest, NoticeOfAnUnresolvedMeshListsEveryFolderSearched) {
  const fs::path root = fs::path(TempPath("notice_meshes")).lexically_normal();
  fs::remove_all(root);
  fs::create_directories(root / "robot");
  const std::string urdf = (root / "robot/lost.urdf").string();
  const RobotModel robot = urdf::ParseUrdf(R"(<?xml version="1.0"?>
<robot name="lost">
  <link name="base">
    <visual><geometry><mesh filename="meshes/base.stl"/></geometry></visual>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
</robot>
)",
                                           urdf);
  NoPackagePath none;
  ScopedEnv lc3sim("LC3SIM_PACKAGE_PATH",
                   (root / "first").string() + ":" + (root / "second").string());
  ForgetMeshNoticesForTesting();
  testing::internal::CaptureStderr();
  MeshLibrary meshes;
  const RobotGeometry geometry = ResolveRobotGeometry(robot, meshes, GeometrySet::kVisual);
  testing::internal::GetCapturedStderr();
  EXPECT_EQ(geometry.unresolved_meshes, 1);
  const std::vector<std::string> notices = MeshNotices();
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_NE(notices[0].find("Searched for meshes/base.stl in: " + (root / "robot").string() + ", " +
                            (root / "first").string() + ", " + (root / "second").string() + "."),
            std::string::npos)
      << notices[0];
}

// With no package path and no description layout to find the package in, the notice says
// where it would have looked (it said "no package path set" only).
TEST(MeshLibraryTest, NoticeOfAnUnfoundPackageSaysWhereItWouldBe) {
  const fs::path root = fs::path(TempPath("notice_package")).lexically_normal();
  fs::remove_all(root);
  fs::create_directories(root / "robot");
  const RobotModel robot = urdf::ParseUrdf(R"(<?xml version="1.0"?>
<robot name="lost">
  <link name="base">
    <visual><geometry><mesh filename="package://lost_description/meshes/base.stl"/></geometry></visual>
  </link>
</robot>
)",
                                           (root / "robot/lost.urdf").string());
  NoPackagePath none;
  ForgetMeshNoticesForTesting();
  testing::internal::CaptureStderr();
  MeshLibrary meshes;
  ResolveRobotGeometry(robot, meshes, GeometrySet::kVisual);
  testing::internal::GetCapturedStderr();
  const std::vector<std::string> notices = MeshNotices();
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_NE(notices[0].find("in: no folder: no package path is set (LC3SIM_PACKAGE_PATH, "
                            "ROS_PACKAGE_PATH, AMENT_PREFIX_PATH), and no folder named "
                            "lost_description is above the URDF or beside a folder above it."),
            std::string::npos)
      << notices[0];
  EXPECT_NE(notices[0].find("Set LC3SIM_PACKAGE_PATH to the folder that holds lost_description."),
            std::string::npos)
      << notices[0];
}

TEST(MeshLibraryTest, ColladaKeepsItsZUpAxesAndAppliesItsUnit) {
  const fs::path path = TempPath("meshes/millimetre_triangle.dae");
  WriteTextFile(path, kMillimetreCollada);
  MeshLibrary library;
  std::string error;
  const auto mesh = library.Load(path.string(), &error);
  ASSERT_NE(mesh, nullptr) << error;
  EXPECT_EQ(mesh->triangle_count, 1);
  EXPECT_NEAR(mesh->bounds.max().x(), 0.1, 1e-6);  // 100 mm
  EXPECT_NEAR(mesh->bounds.max().z(), 0.2, 1e-6);  // 200 mm, still along z
  EXPECT_NEAR(mesh->bounds.max().y(), 0.0, 1e-6);
  EXPECT_NEAR(mesh->bounds.min().y(), 0.0, 1e-6);
}

TEST(MeshLibraryTest, LoadsEachFileOnceAndRemembersFailures) {
  const fs::path stl = TempPath("meshes/tetrahedron.stl");
  WriteTextFile(stl, kTetrahedronStl);
  const fs::path broken = TempPath("meshes/broken.stl");
  WriteTextFile(broken, "solid nothing useful\n");
  MeshLibrary library;
  const auto first = library.Load(stl.string());
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->triangle_count, 4);
  EXPECT_EQ(library.Load(stl.string()), first);
  std::string error;
  EXPECT_EQ(library.Load(broken.string(), &error), nullptr);
  EXPECT_FALSE(error.empty());
  EXPECT_EQ(library.Load(broken.string()), nullptr);
  const MeshLibraryStats stats = library.stats();
  EXPECT_EQ(stats.meshes_loaded, 1);
  EXPECT_EQ(stats.triangles_loaded, 4);
  EXPECT_EQ(stats.load_failures, 1);
}

// --- robot snapshots ------------------------------------------------------------------

// A description written for dynamics: links with inertials and no <visual> (the base may
// have one). When no moving link has a visual, each link without one is drawn by its
// collision geometry, else as a ball and a rod to each child joint; when a moving link
// has one, a link without is a frame or helper body and stays invisible.
constexpr const char* kLinksWithoutVisualsUrdf = R"(<?xml version="1.0"?>
<robot name="bare">
  <link name="base">%s</link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="upper">
    <inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0.2"/><geometry><box size="0.05 0.05 0.4"/></geometry></collision>
  </link>
  <joint name="j2" type="revolute"><parent link="upper"/><child link="fore"/>
    <origin xyz="0 0 0.4"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="fore">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>%s
  </link>
  <joint name="tool_fixed" type="fixed"><parent link="fore"/><child link="tool0"/><origin xyz="0 0 0.35"/></joint>
  <link name="tool0"/>
</robot>
)";
constexpr const char* kCylinderVisual =
    "<visual><geometry><cylinder radius=\"0.06\" length=\"0.1\"/></geometry></visual>";

RobotModel LinksWithoutVisuals(bool base_visual, bool forearm_visual) {
  char text[4096];
  std::snprintf(text, sizeof text, kLinksWithoutVisualsUrdf, base_visual ? kCylinderVisual : "",
                forearm_visual ? kCylinderVisual : "");
  return urdf::ParseUrdf(text, "bare.urdf");
}

TEST(MeshLibraryTest, WithoutVisualsOnMovingLinksLinksAreDrawnByCollisionGeometryOrAsSticks) {
  const RobotModel robot = LinksWithoutVisuals(/*base_visual=*/true, /*forearm_visual=*/false);
  MeshLibrary meshes;
  ForgetMeshNoticesForTesting();
  testing::internal::CaptureStderr();
  const RobotGeometry geometry = ResolveRobotGeometry(robot, meshes, GeometrySet::kVisual);
  testing::internal::GetCapturedStderr();
  ASSERT_EQ(MeshNotices().size(), 1u);
  EXPECT_EQ(MeshNotices()[0],
            "lc3sim: note: 3 links of robot 'bare' (bare.urdf) have no <visual>: drawing 1 with "
            "collision geometry and 2 as sticks.");
  const auto drawn = [&](const RobotGeometry& g, const char* name) {
    return g.links[static_cast<size_t>(robot.FindLink(name))];
  };
  ASSERT_EQ(drawn(geometry, "base").size(), 1u);  // its visual
  EXPECT_EQ(drawn(geometry, "base")[0].shape.geometry.type, kinematics::Geometry::Type::kCylinder);
  ASSERT_EQ(drawn(geometry, "upper").size(), 1u);  // its collision box
  EXPECT_EQ(drawn(geometry, "upper")[0].shape.geometry.type, kinematics::Geometry::Type::kBox);
  const auto fore = drawn(geometry, "fore");  // a ball, and a rod of 0.35 m to tool0's joint
  ASSERT_EQ(fore.size(), 2u);
  EXPECT_EQ(fore[0].shape.geometry.type, kinematics::Geometry::Type::kSphere);
  EXPECT_EQ(fore[1].shape.geometry.type, kinematics::Geometry::Type::kCylinder);
  EXPECT_NEAR(fore[1].shape.geometry.length, 0.35, 1e-12);
  EXPECT_EQ(drawn(geometry, "tool0").size(), 1u);  // a ball
  EXPECT_EQ(geometry.links_without_visual, 3);
  EXPECT_EQ(geometry.links_drawn_as_sticks, 2);

  // The collision set is drawn as written: nothing for links without <collision>.
  const RobotGeometry collision = ResolveRobotGeometry(robot, meshes, GeometrySet::kCollision);
  EXPECT_TRUE(drawn(collision, "fore").empty());
  EXPECT_EQ(collision.links_without_visual, 0);

  // A moving link with a visual: the others are frames or helpers, as the vendors' are.
  const RobotModel partial = LinksWithoutVisuals(/*base_visual=*/false, /*forearm_visual=*/true);
  const RobotGeometry as_written = ResolveRobotGeometry(partial, meshes, GeometrySet::kVisual);
  EXPECT_EQ(as_written.links_without_visual, 0);
  EXPECT_TRUE(drawn(as_written, "upper").empty());
  EXPECT_EQ(drawn(as_written, "fore").size(), 1u);
}

TEST(RendererTest, ARobotWithoutVisualsIsStillVisible) {
  const RobotModel robot = LinksWithoutVisuals(/*base_visual=*/false, /*forearm_visual=*/false);
  Renderer renderer(320, 180);
  const Image image = renderer.Render(
      RobotOnly(robot, PoseOf(robot, std::vector<double>{0.4, -0.6})), TestCamera());
  EXPECT_GT(FractionOfPixelsDifferentFrom(image, kWhite), 0.002);
}

TEST(RendererTest, Ur10AtABentPoseCoversAPlausibleFractionOfTheImage) {
  const RobotModel robot = LoadUrdf(BuiltInUr10());
  Renderer renderer(640, 360);
  const Image image = renderer.Render(RobotOnly(robot, PoseOf(robot, kBent)), TestCamera());
  WritePng(TempPath("ur10_bent.png"), image);
  ASSERT_EQ(image.width, 640);
  ASSERT_EQ(image.height, 360);
  const double covered = FractionOfPixelsDifferentFrom(image, kWhite);
  EXPECT_GT(covered, 0.02);
  EXPECT_LT(covered, 0.60);
  EXPECT_GT(renderer.stats().triangles_last_frame, 1000);
  std::printf("[ render ] 640 × 360, 2× supersampled: %.1f ms, robot covers %.1f %%\n",
              renderer.stats().last_render_ms, 100.0 * covered);
}

TEST(RendererTest, TwoPosesGiveClearlyDifferentImages) {
  const RobotModel robot = LoadUrdf(BuiltInUr10());
  Renderer renderer(320, 180);
  const Image bent = renderer.Render(RobotOnly(robot, PoseOf(robot, kBent)), TestCamera());
  const Image again = renderer.Render(RobotOnly(robot, PoseOf(robot, kBent)), TestCamera());
  const Image reaching = renderer.Render(RobotOnly(robot, PoseOf(robot, kReaching)), TestCamera());
  EXPECT_EQ(ImageDifference(bent, again), 0.0);  // deterministic
  EXPECT_GT(ImageDifference(bent, reaching), 2.0);
  int changed = 0;  // pixels where some channel moved by more than 40 of 255
  for (size_t i = 0; i < bent.rgba.size(); i += 4) {
    for (int c = 0; c < 3; ++c) {
      if (std::abs(int(bent.rgba[i + c]) - int(reaching.rgba[i + c])) > 40) {
        ++changed;
        break;
      }
    }
  }
  EXPECT_GT(changed, bent.width * bent.height / 25);
}

TEST(RendererTest, EdgesAreAntiAliased) {
  const RobotModel robot = LoadUrdf(BuiltInUr10());
  Renderer renderer(320, 180, 2);
  const Image image = renderer.Render(RobotOnly(robot, PoseOf(robot, kBent)), TestCamera());
  // Box-filtered edges leave pixels between background and surface; count grey levels.
  std::vector<bool> seen(256, false);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) seen[image.pixel(x, y)[1]] = true;
  }
  EXPECT_GT(std::count(seen.begin(), seen.end(), true), 100);
}

TEST(RendererTest, RejectsADrawingThatDoesNotMatchItsRobot) {
  const RobotModel robot = LoadUrdf(BuiltInUr10());
  EXPECT_THROW(DrawRobot(robot, Eigen::Isometry3d::Identity(), {0.0, 1.0}), std::invalid_argument);
  Scene scene = RobotOnly(robot, PoseOf(robot, kBent));
  scene.robots[0].X_WL.pop_back();
  Renderer renderer(64, 64, 1);
  try {
    renderer.Render(scene, TestCamera());
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("scene.robots[0].X_WL"), std::string::npos);
  }
  Camera camera = TestCamera();
  camera.up = camera.target - camera.eye;
  EXPECT_THROW(renderer.Render(Scene{}, camera), std::invalid_argument);
  EXPECT_THROW(Renderer(8, 8), std::invalid_argument);
}

// The full scene (ground, shadow, target frame, ghost trail, dotted path) at a small
// size against a committed image. LC3SIM_UPDATE_REFERENCE=1 rewrites the reference.
TEST(RendererTest, MatchesTheReferenceImage) {
  const RobotModel robot = LoadUrdf(BuiltInUr10());
  const Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  Scene scene;
  AddGhostTrail(scene, robot, X_WR,
                {PoseOf(robot, {0, -1.57, 0, -1.57, 0, 0}),
                 PoseOf(robot, {0.2, -1.3, 0.75, -1.4, -0.75, 0.15})});
  scene.robots.push_back(DrawRobot(robot, X_WR, PoseOf(robot, kBent)));
  FrameAxes target;
  target.X_WF.translation() = Eigen::Vector3d(0.75, 0.35, 0.55);
  target.length_m = 0.2;
  target.thickness_m = 0.015;
  scene.frames.push_back(target);
  Polyline path;
  path.dotted = true;
  path.points_W = {{0.45, -0.15, 1.2}, {0.6, 0.1, 0.9}, {0.75, 0.35, 0.55}};
  scene.polylines.push_back(path);
  Renderer renderer(320, 180);
  const Image image = renderer.Render(scene, renderer.FitCamera(scene, -55.0, 20.0));
  WritePng(TempPath("ur10_reference_scene.png"), image);

  const char* update = std::getenv("LC3SIM_UPDATE_REFERENCE");
  if (update != nullptr && std::string(update) == "1") {
    WritePng(ReferencePath(), image);
    GTEST_SKIP() << "rewrote " << ReferencePath();
  }
  ASSERT_TRUE(fs::exists(ReferencePath()))
      << ReferencePath() << " is missing; run with LC3SIM_UPDATE_REFERENCE=1 to create it";
  const Image reference = DecodePng(ReferencePath());
  const double difference = ImageDifference(image, reference);
  EXPECT_LE(difference, 3.0) << "render differs from " << ReferencePath() << "; see "
                             << TempPath("ur10_reference_scene.png")
                             << " (LC3SIM_UPDATE_REFERENCE=1 accepts it)";
  EXPECT_LT(fs::file_size(ReferencePath()), 30u * 1024u);
}

// --- vendor meshes and the fallback ---------------------------------------------------

TEST(VendorMeshTest, Ur10RendersItsRealMeshes) {
  LC3SIM_REQUIRE_SHARED();
  NoPackagePath none;
  ScopedEnv path("LC3SIM_PACKAGE_PATH", test::SharedDir() + "/robots/vendor");
  const RobotModel robot = LoadUrdf(test::VendorUr10Urdf());
  const size_t notices_before = NoticesMentioning(robot.name());
  Renderer renderer(640, 360);
  const Image image = renderer.Render(RobotOnly(robot, PoseOf(robot, kBent)), TestCamera());
  WritePng(TempPath("vendor_ur10.png"), image);
  const RenderStats stats = renderer.stats();
  EXPECT_EQ(stats.meshes.meshes_loaded, 7);  // base, shoulder, upper arm, forearm, wrists 1–3
  EXPECT_EQ(stats.meshes.load_failures, 0);
  EXPECT_GT(stats.meshes.triangles_loaded, 10000);
  EXPECT_EQ(NoticesMentioning(robot.name()), notices_before);
  const double covered = FractionOfPixelsDifferentFrom(image, kWhite);
  EXPECT_GT(covered, 0.02);
  EXPECT_LT(covered, 0.60);
}

TEST(VendorMeshTest, BaxterRendersItsRealMeshes) {
  LC3SIM_REQUIRE_SHARED();
  NoPackagePath none;
  ScopedEnv path("LC3SIM_PACKAGE_PATH", test::SharedDir() + "/robots/vendor");
  const RobotModel robot = LoadUrdf(test::VendorBaxterUrdf());
  const size_t notices_before = NoticesMentioning("'" + robot.name() + "'");
  Renderer renderer(640, 360);
  Scene scene;
  scene.ground.visible = false;
  scene.robots.push_back(DrawRobot(robot, Eigen::Isometry3d::Identity(),
                                   std::vector<double>(robot.joints().size(), 0.0)));
  const Image image = renderer.Render(scene, renderer.FitCamera(scene, -30.0, 15.0));
  WritePng(TempPath("vendor_baxter.png"), image);
  const RenderStats stats = renderer.stats();
  EXPECT_GE(stats.meshes.meshes_loaded, 10);
  EXPECT_EQ(stats.meshes.load_failures, 0);
  EXPECT_GT(stats.meshes.triangles_loaded, 100000);
  EXPECT_EQ(NoticesMentioning("'" + robot.name() + "'"), notices_before);
  EXPECT_GT(FractionOfPixelsDifferentFrom(image, kWhite), 0.02);
}

TEST(VendorMeshTest, WithoutPackagePathTheVendorsOwnLayoutResolvesTheirMeshes) {
  LC3SIM_REQUIRE_SHARED();
  NoPackagePath none;  // ur_description/urdf/ur10.urdf: the package is the URDF's grandparent
  for (const std::string& urdf : {test::VendorUr10Urdf(), test::VendorBaxterUrdf()}) {
    const RobotModel robot = LoadUrdf(urdf);
    const size_t notices_before = NoticesMentioning("'" + robot.name() + "'");
    Renderer renderer(320, 180);
    renderer.Render(RobotOnly(robot, std::vector<double>(robot.joints().size(), 0.0)),
                    TestCamera());
    EXPECT_GT(renderer.stats().meshes.meshes_loaded, 0) << urdf;
    EXPECT_EQ(renderer.stats().meshes.load_failures, 0) << urdf;
    EXPECT_EQ(NoticesMentioning("'" + robot.name() + "'"), notices_before) << urdf;
  }
}

TEST(VendorMeshTest, WithoutPackagePathUr10DrawsCollisionGeometryAndSaysSoOnce) {
  LC3SIM_REQUIRE_SHARED();
  NoPackagePath none;
  ForgetMeshNoticesForTesting();
  // away from its package folder, which would otherwise resolve its package:// meshes
  const fs::path alone = fs::path(TempPath("ur10_alone")) / "ur10.urdf";
  fs::create_directories(alone.parent_path());
  fs::copy_file(test::VendorUr10Urdf(), alone, fs::copy_options::overwrite_existing);
  const RobotModel robot = LoadUrdf(alone.string());
  testing::internal::CaptureStderr();
  Image image;
  for (int renderer_index = 0; renderer_index < 2; ++renderer_index) {
    Renderer renderer(320, 180);
    for (int frame = 0; frame < 2; ++frame) {
      image = renderer.Render(RobotOnly(robot, PoseOf(robot, kBent)), TestCamera());
    }
    EXPECT_EQ(renderer.stats().meshes.meshes_loaded, 0);
  }
  const std::string printed = testing::internal::GetCapturedStderr();
  WritePng(TempPath("vendor_ur10_unresolved.png"), image);

  const std::vector<std::string> notices = MeshNotices();
  ASSERT_EQ(notices.size(), 1u);
  const std::string& notice = notices[0];
  EXPECT_EQ(printed, notice + "\n");
  EXPECT_EQ(notice.rfind("lc3sim: note: 7 visual meshes of robot 'ur10' could not be resolved", 0),
            0u)
      << notice;
  EXPECT_NE(notice.find("package://ur_description/meshes/ur10/visual/"), std::string::npos);
  // The collision meshes are package:// URIs too, so the notice says sticks instead.
  EXPECT_NE(notice.find("no usable collision geometry either: drawing those links as sticks"),
            std::string::npos);
  EXPECT_NE(notice.find("Set LC3SIM_PACKAGE_PATH to the folder that holds ur_description."),
            std::string::npos);
  EXPECT_GT(FractionOfPixelsDifferentFrom(image, kWhite), 0.01);
}

// --- composition, plots, charts -------------------------------------------------------

TEST(ComposeTest, SideBySidePanelsAreBothNonEmpty) {
  const RobotModel robot = LoadUrdf(BuiltInUr10());
  Renderer renderer(320, 240);
  std::vector<Panel> panels;
  panels.push_back(
      {renderer.Render(RobotOnly(robot, PoseOf(robot, kBent)), TestCamera()), "LC³   t = 0.10 s"});
  panels.push_back({renderer.Render(RobotOnly(robot, PoseOf(robot, kReaching)), TestCamera()),
                    "DLS   t = 0.10 s"});
  CompositionLayout layout;
  layout.title = "UR10";
  const Image figure = ComposePanels(panels, layout);
  WritePng(TempPath("composition.png"), figure);
  EXPECT_GE(figure.width, 2 * 320);
  EXPECT_GT(figure.height, 240);
  EXPECT_GT(CoveredFractionOfColumns(figure, 0, figure.width / 2), 0.02);
  EXPECT_GT(CoveredFractionOfColumns(figure, figure.width / 2, figure.width), 0.02);
  EXPECT_THROW(ComposePanels({}), std::invalid_argument);
}

TEST(PlotTest, NiceTicksAreRoundAndCoverTheRange) {
  EXPECT_EQ(NiceTicks(0.0, 3.0, 7), (std::vector<double>{0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0}));
  const std::vector<double> ticks = NiceTicks(-2.7, 3.1, 6);
  EXPECT_EQ(ticks, (std::vector<double>{-2.0, -1.0, 0.0, 1.0, 2.0, 3.0}));
  EXPECT_EQ(NiceTicks(0.0, 0.012, 5), (std::vector<double>{0.0, 0.0025, 0.005, 0.0075, 0.01}));
  EXPECT_EQ(NiceTicks(1.0, 1.0).size(), 1u);
}

LinePlot JointPlot(const std::string& title, const std::string& y_label, double peak) {
  LinePlot plot;
  plot.title = title;
  plot.x_label = "t [s]";
  plot.y_label = y_label;
  for (int j = 0; j < 6; ++j) {
    PlotSeries series;
    series.name = "joint_" + std::to_string(j + 1);
    for (int k = 0; k <= 500; ++k) {
      const double t = 0.004 * k;
      series.xs.push_back(t);
      series.ys.push_back(peak * (j - 2.5) / 2.5 * std::exp(-3.0 * t));
    }
    plot.series.push_back(series);
  }
  plot.limits = {{2.0, "q̇_{max}"}, {-2.0, "q̇_{min}"}};
  return plot;
}

TEST(PlotTest, PlotGridHasAxesTextAndLines) {
  const std::vector<LinePlot> panels = {JointPlot("(a) DLS: q_{a}", "q_{a} [rad]", 1.0),
                                        JointPlot("(b) LC³: q_{a}", "q_{a} [rad]", 1.0),
                                        JointPlot("(c) DLS: q̇_{u}", "q̇_{u} [rad/s]", 3.0),
                                        JointPlot("(d) LC³: q̇_{u}", "q̇_{u} [rad/s]", 1.5)};
  const Image image = RenderPlotGrid(2, 2, panels, 1600, 1000, "UR10: servo to a point");
  WritePng(TempPath("plot_grid.png"), image);
  EXPECT_EQ(image.width, 1600);
  EXPECT_EQ(image.height, 1000);
  const double dark = DarkFraction(image);
  EXPECT_GT(dark, 0.005);  // frames, ticks, labels, titles
  EXPECT_LT(dark, 0.20);
  EXPECT_GT(FractionOfPixelsDifferentFrom(image, kWhite), 0.03);  // plus coloured lines

  LinePlot bad = panels[0];
  bad.series[2].ys.pop_back();
  try {
    RenderLinePlot(bad, 400, 300);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("series[2] ('joint_3')"), std::string::npos);
  }
}

// The shared legend lists every named series once across the panels, not only the first
// panel's: a row of the chain's error above a row of its joints names both.
TEST(PlotTest, TheSharedLegendNamesTheSeriesOfEveryPanel) {
  auto panel = [](const std::string& name, int colour) {
    LinePlot plot;
    PlotSeries series;
    series.name = name;
    series.colour = PaletteColour(colour);
    series.xs = {0.0, 1.0, 2.0};
    series.ys = {0.0, 1.0, 0.5};
    plot.series.push_back(series);
    return plot;
  };
  const std::vector<LinePlot> named = {panel("position error", 0), panel("joint_1", 1)};
  std::vector<LinePlot> unnamed = named;
  unnamed[1].series[0].name = "";
  const Image both = RenderPlotGrid(2, 1, named, 800, 600, "", true);
  const Image first_only = RenderPlotGrid(2, 1, unnamed, 800, 600, "", true);
  EXPECT_NE(both.rgba, first_only.rgba) << "the second panel's name is not in the legend";
  // a name the first panel has already listed is not listed twice
  const std::vector<LinePlot> repeated = {panel("joint_1", 1), panel("joint_1", 1)};
  std::vector<LinePlot> once = repeated;
  once[1].series[0].name = "";
  EXPECT_EQ(RenderPlotGrid(2, 1, repeated, 800, 600, "", true).rgba,
            RenderPlotGrid(2, 1, once, 800, 600, "", true).rgba);
}

// Pixels within 30 (of 255) per channel of `colour`.
size_t PixelsOfColour(const Image& image, const Colour& colour) {
  size_t count = 0;
  for (size_t i = 0; i < image.rgba.size(); i += 4) {
    if (std::abs(image.rgba[i] - 255.0 * colour.r) <= 30.0 &&
        std::abs(image.rgba[i + 1] - 255.0 * colour.g) <= 30.0 &&
        std::abs(image.rgba[i + 2] - 255.0 * colour.b) <= 30.0)
      ++count;
  }
  return count;
}

// A finite value between two non-finite neighbours (the red team's noise figure: paper
// LC³ converged at one noise level only) is a line of no length; it is drawn as a dot, so
// every finite value appears. A value with a finite neighbour stays a line, no dot.
TEST(PlotTest, AnIsolatedFinitePointIsDrawnAsADot) {
  const double nan = std::nan("");
  const Colour green{0.0, 0.8, 0.0, 1.0};
  LinePlot plot;
  plot.legend = LegendPlacement::kNone;
  plot.series.push_back(PlotSeries{"other", {0, 1, 2, 3}, {0, 5, 1, 4}, PaletteColour(0)});
  plot.series.push_back(PlotSeries{"isolated", {0, 1, 2, 3}, {nan, 2.0, nan, nan}, green});
  const size_t dot = PixelsOfColour(RenderLinePlot(plot, 400, 300), green);
  EXPECT_GT(dot, 20u);
  plot.series[1].ys = {nan, nan, nan, nan};
  EXPECT_EQ(PixelsOfColour(RenderLinePlot(plot, 400, 300), green), 0u);
  // a single sample is isolated too; two neighbours draw their line and no dot
  plot.series[1].xs = {1.5};
  plot.series[1].ys = {2.0};
  EXPECT_GT(PixelsOfColour(RenderLinePlot(plot, 400, 300), green), 20u);
  plot.series[1].xs = {1.0, 1.01};
  plot.series[1].ys = {2.0, 2.0};
  EXPECT_LT(PixelsOfColour(RenderLinePlot(plot, 400, 300), green), dot / 2);
}

// A title too long for its room keeps its start (a single-run plot's only mention of the
// run id) and is cut at its end with "…", after shrinking at most to 0.8 of its size: a
// centred title lost both ends, and a panel title shrank until unreadable.
TEST(PlotTest, ALongTitleKeepsItsStartAndIsCutAtItsEnd) {
  std::string tail;
  for (int i = 0; i < 40; ++i) tail += " joint positions";
  const std::vector<LinePlot> panel = {JointPlot("(a) q", "q_{a} [rad]", 1.0)};
  // the figure's title: its first characters are drawn
  EXPECT_NE(RenderPlotGrid(1, 1, panel, 800, 600, "A" + tail).rgba,
            RenderPlotGrid(1, 1, panel, 800, 600, "B" + tail).rgba);
  // a panel's title: the end is cut, so titles differing only there look alike
  LinePlot a = panel[0], b = panel[0];
  a.title = "run" + tail + " end A";
  b.title = "run" + tail + " end B";
  EXPECT_EQ(RenderLinePlot(a, 800, 600).rgba, RenderLinePlot(b, 800, 600).rgba);
  a.title = "A" + tail;
  b.title = "B" + tail;
  EXPECT_NE(RenderLinePlot(a, 800, 600).rgba, RenderLinePlot(b, 800, 600).rgba);
  // a title that fits is drawn whole, its end too
  a.title = "short A";
  b.title = "short B";
  EXPECT_NE(RenderLinePlot(a, 800, 600).rgba, RenderLinePlot(b, 800, 600).rgba);
}

TEST(PlotTest, BarChartHasBarsAndValueLabels) {
  BarChart chart;
  chart.title = "Time per control step, normalised to DLS-LU";
  chart.y_label = "time / DLS-LU";
  chart.categories = {"UR10", "Baxter arm"};
  chart.series = {{"DLS-LU", {1.0, 1.0}, std::nullopt, {}},
                  {"DLS-SVD", {5.5, 6.0}, std::nullopt, {}},
                  {"LC³-LU", {23.0, 25.0}, std::nullopt, {}},
                  {"LC³-SVD", {27.0, 29.5}, std::nullopt, {}}};
  chart.reference_line = 1.0;
  chart.reference_label = "DLS-LU = 1";
  chart.value_format = "%.1f×";
  const Image image = RenderBarChart(chart, 1200, 700);
  WritePng(TempPath("bar_chart.png"), image);
  EXPECT_GT(DarkFraction(image), 0.002);
  EXPECT_GT(FractionOfPixelsDifferentFrom(image, kWhite), 0.10);  // the bars

  const Image shorthand =
      RenderBarChart("t", {"UR10"}, {{"DLS-LU", {1.0}, std::nullopt, {}}}, "ratio");
  EXPECT_EQ(shorthand.width, 1200);
  chart.series[1].values.pop_back();
  EXPECT_THROW(RenderBarChart(chart), std::invalid_argument);
}

}  // namespace
}  // namespace lc3sim::render
