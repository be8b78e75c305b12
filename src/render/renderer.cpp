// The OSMesa renderer. Legacy fixed-function OpenGL is enough here (per-vertex lighting,
// vertex buffers, stencil) and runs on Mesa's llvmpipe everywhere without shaders.
// Anti-aliasing: the scene is drawn at `supersampling` × the output size and box-filtered
// down while the rows are flipped (OSMesa's buffer is bottom-up).
#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
// osmesa.h pulls in GL/gl.h; glext.h gives the buffer-object prototypes libOSMesa exports.
#include <GL/glext.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "lc3sim/render/renderer.h"
#include "scene_geometry.h"
#include "tessellation.h"

namespace lc3sim::render {
namespace {

// Lights are fixed to the camera so every view is lit alike: a key light from the upper
// left, behind the viewer, and a weaker fill from the right. Directions point towards
// the light, in eye coordinates (x right, y up, z towards the viewer).
const Eigen::Vector3d kKeyLightDirection_E = Eigen::Vector3d(-0.45, 0.65, 0.62).normalized();
const Eigen::Vector3d kFillLightDirection_E = Eigen::Vector3d(0.75, -0.05, 0.66).normalized();
constexpr float kAmbient = 0.30f;
constexpr float kKeyDiffuse = 0.72f;
constexpr float kFillDiffuse = 0.30f;
constexpr float kSpecular = 0.28f;
constexpr float kShininess = 40.0f;
constexpr double kShadowOpacity = 0.20;

struct GpuMesh {
  GLuint vertices = 0;
  GLuint normals = 0;
  GLuint indices = 0;
  GLsizei index_count = 0;
};

Eigen::Matrix4d LookAt(const Camera& camera) {
  const Eigen::Vector3d forward = (camera.target - camera.eye).normalized();
  const Eigen::Vector3d right = forward.cross(camera.up).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
  V.block<1, 3>(0, 0) = right.transpose();
  V.block<1, 3>(1, 0) = up.transpose();
  V.block<1, 3>(2, 0) = -forward.transpose();
  V(0, 3) = -right.dot(camera.eye);
  V(1, 3) = -up.dot(camera.eye);
  V(2, 3) = forward.dot(camera.eye);
  return V;
}

// Projects onto the plane z = h along the world direction `towards_light` (w = 0).
Eigen::Matrix4d PlanarShadow(double h, const Eigen::Vector3d& towards_light) {
  const Eigen::Vector4d plane(0.0, 0.0, 1.0, -h);
  const Eigen::Vector4d light(towards_light.x(), towards_light.y(), towards_light.z(), 0.0);
  return plane.dot(light) * Eigen::Matrix4d::Identity() - light * plane.transpose();
}

void ValidateCamera(const Camera& camera) {
  const Eigen::Vector3d forward = camera.target - camera.eye;
  if (!(forward.norm() > 1e-9) || !camera.eye.allFinite() || !camera.target.allFinite()) {
    throw std::invalid_argument("camera: eye and target must be distinct finite points");
  }
  if (!(forward.normalized().cross(camera.up).norm() > 1e-6)) {
    throw std::invalid_argument("camera.up: must not be parallel to the viewing direction");
  }
  if (!(camera.vertical_fov_deg > 0.0 && camera.vertical_fov_deg < 180.0)) {
    throw std::invalid_argument("camera.vertical_fov_deg: must be in (0, 180), got " +
                                std::to_string(camera.vertical_fov_deg));
  }
}

// What the clip planes must enclose: the scene's parts and, when drawn, the ground disc.
Eigen::AlignedBox3d BoundsWithGround(const Eigen::AlignedBox3d& items_bounds_W, bool ground_visible,
                                     const PlacedGround& ground) {
  Eigen::AlignedBox3d bounds = items_bounds_W;
  if (ground_visible) {
    const Eigen::Vector2d c = ground.centre_xy;
    const double r = ground.radius_m;
    bounds.extend(Eigen::Vector3d(c.x() - r, c.y() - r, ground.height_m));
    bounds.extend(Eigen::Vector3d(c.x() + r, c.y() + r, ground.height_m));
  }
  return bounds;
}

struct ClipPlanes {
  double near_m = 0.0;  // [m] in front of the eye
  double far_m = 0.0;   // [m]
};

// Clip planes that hug `bounds_W` as seen through the view matrix V, so the 24 bits of
// depth go where the geometry is.
ClipPlanes FitClipPlanes(const Eigen::AlignedBox3d& bounds_W, const Eigen::Matrix4d& V) {
  double nearest = 1e9, farthest = 0.0;
  if (!bounds_W.isEmpty()) {
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d p_W =
          bounds_W.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner));
      const double depth = -(V.topLeftCorner<3, 3>() * p_W + V.topRightCorner<3, 1>()).z();
      nearest = std::min(nearest, depth);
      farthest = std::max(farthest, depth);
    }
  }
  ClipPlanes planes;
  planes.far_m = std::max(farthest * 1.05, 1.0);
  planes.near_m = std::max({0.9 * nearest, planes.far_m * 1e-4, 0.005});
  return planes;
}

// The light that casts the ground shadows, towards the light in world: mostly overhead,
// on the key light's side, so shadows stay short.
Eigen::Vector3d ShadowLightDirection(const Eigen::Matrix4d& V) {
  const Eigen::Matrix3d R_WE = V.topLeftCorner<3, 3>().transpose();
  Eigen::Vector3d towards_light_W = R_WE * kKeyLightDirection_E;
  towards_light_W.z() = 0.0;
  return 0.35 * towards_light_W + Eigen::Vector3d::UnitZ();
}

}  // namespace

struct Renderer::Impl {
  int width = 0;
  int height = 0;
  int supersampling = 1;
  int buffer_width = 0;
  int buffer_height = 0;
  OSMesaContext context = nullptr;
  std::vector<uint8_t> buffer;
  std::shared_ptr<MeshLibrary> meshes;
  MeshPart cylinder = MakeUnitCylinder(64);
  MeshPart sphere = MakeUnitSphere(48, 24);
  MeshPart box = MakeUnitBox();
  std::unordered_map<const MeshPart*, GpuMesh> gpu_meshes;
  RenderStats stats;
  int64_t triangles = 0;

  void MakeCurrent() {
    if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, buffer_width, buffer_height)) {
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
  }

  const GpuMesh& Gpu(const MeshPart& part) {
    auto found = gpu_meshes.find(&part);
    if (found != gpu_meshes.end()) return found->second;
    GpuMesh gpu;
    glGenBuffers(1, &gpu.vertices);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.vertices);
    glBufferData(GL_ARRAY_BUFFER, part.positions.size() * sizeof(float), part.positions.data(),
                 GL_STATIC_DRAW);
    glGenBuffers(1, &gpu.normals);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.normals);
    glBufferData(GL_ARRAY_BUFFER, part.normals.size() * sizeof(float), part.normals.data(),
                 GL_STATIC_DRAW);
    glGenBuffers(1, &gpu.indices);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.indices);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, part.indices.size() * sizeof(uint32_t),
                 part.indices.data(), GL_STATIC_DRAW);
    gpu.index_count = static_cast<GLsizei>(part.indices.size());
    return gpu_meshes.emplace(&part, gpu).first->second;
  }

  void DrawPart(const MeshPart& part) {
    const GpuMesh& gpu = Gpu(part);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.vertices);
    glVertexPointer(3, GL_FLOAT, 0, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.normals);
    glNormalPointer(GL_FLOAT, 0, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.indices);
    glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
    triangles += gpu.index_count / 3;
  }

  // Draws items under the current modelview; `with_colour` false leaves glColor alone.
  void DrawItems(const std::vector<DrawItem>& items, bool with_colour) {
    for (const DrawItem& item : items) {
      glPushMatrix();
      glMultMatrixd(item.X_WG.data());
      if (with_colour) {
        glColor4d(item.colour.r, item.colour.g, item.colour.b, item.colour.a);
      }
      DrawPart(*item.part);
      glPopMatrix();
    }
  }

  void SetUpLights() {
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const GLfloat ambient[4] = {kAmbient, kAmbient, kAmbient, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);  // meshes are not always closed
    const GLfloat black[4] = {0, 0, 0, 1};
    const GLfloat key[4] = {kKeyDiffuse, kKeyDiffuse, kKeyDiffuse, 1};
    const GLfloat fill[4] = {kFillDiffuse, kFillDiffuse, kFillDiffuse, 1};
    const GLfloat specular[4] = {kSpecular, kSpecular, kSpecular, 1};
    const GLfloat key_position[4] = {float(kKeyLightDirection_E.x()),
                                     float(kKeyLightDirection_E.y()),
                                     float(kKeyLightDirection_E.z()), 0.0f};
    const GLfloat fill_position[4] = {float(kFillLightDirection_E.x()),
                                      float(kFillLightDirection_E.y()),
                                      float(kFillLightDirection_E.z()), 0.0f};
    glLightfv(GL_LIGHT0, GL_AMBIENT, black);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, key);
    glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
    glLightfv(GL_LIGHT0, GL_POSITION, key_position);
    glLightfv(GL_LIGHT1, GL_AMBIENT, black);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, fill);
    glLightfv(GL_LIGHT1, GL_SPECULAR, black);
    glLightfv(GL_LIGHT1, GL_POSITION, fill_position);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    const GLfloat material_specular[4] = {1, 1, 1, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, material_specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, kShininess);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_NORMALIZE);  // shapes are unit primitives scaled per shape
    glShadeModel(GL_SMOOTH);
  }

  void DrawGround(const PlacedGround& ground, const Ground& style, const Colour& background) {
    // The inner disc is solid and marks the stencil (shadows land only there); the outer
    // ring fades into the background so the ground has no hard edge.
    const int kSegments = 96;
    const double inner = 0.6 * ground.radius_m, outer = ground.radius_m;
    const double h = ground.height_m;
    const Eigen::Vector2d c = ground.centre_xy;
    const Ground& g = style;
    auto lerp = [](const Colour& a, const Colour& b, double t) {
      return Colour{a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t, 1.0};
    };
    auto fade = [&](double r) { return std::clamp((r - inner) / (outer - inner), 0.0, 1.0); };
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColor4d(g.colour.r, g.colour.g, g.colour.b, 1.0);
    glBegin(GL_TRIANGLE_FAN);
    glVertex3d(c.x(), c.y(), h);
    for (int i = 0; i <= kSegments; ++i) {
      const double a = 2.0 * M_PI * i / kSegments;
      glVertex3d(c.x() + inner * std::cos(a), c.y() + inner * std::sin(a), h);
    }
    glEnd();
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= kSegments; ++i) {
      const double a = 2.0 * M_PI * i / kSegments;
      glColor4d(g.colour.r, g.colour.g, g.colour.b, 1.0);
      glVertex3d(c.x() + inner * std::cos(a), c.y() + inner * std::sin(a), h);
      glColor4d(background.r, background.g, background.b, 1.0);
      glVertex3d(c.x() + outer * std::cos(a), c.y() + outer * std::sin(a), h);
    }
    glEnd();
    glDisable(GL_STENCIL_TEST);

    if (g.grid_spacing_m > 0.0) {
      glLineWidth(static_cast<float>(1.2 * supersampling));
      const int lines = static_cast<int>(std::floor(outer / g.grid_spacing_m));
      const int kPieces = 24;  // per line, so the colour can fade with the radius
      glBegin(GL_LINES);
      for (int axis = 0; axis < 2; ++axis) {
        for (int k = -lines; k <= lines; ++k) {
          const double offset = k * g.grid_spacing_m;
          const double half = std::sqrt(std::max(0.0, outer * outer - offset * offset));
          for (int p = 0; p < kPieces; ++p) {
            for (int end = 0; end < 2; ++end) {
              const double s = -half + 2.0 * half * (p + end) / kPieces;
              const double r = std::hypot(offset, s);
              const Colour colour = lerp(g.line_colour, background, fade(r));
              glColor4d(colour.r, colour.g, colour.b, 1.0);
              if (axis == 0)
                glVertex3d(c.x() + offset, c.y() + s, h);
              else
                glVertex3d(c.x() + s, c.y() + offset, h);
            }
          }
        }
      }
      glEnd();
    }
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
  }

  void DrawShadows(const std::vector<std::vector<DrawItem>>& robots, const PlacedGround& ground,
                   const Eigen::Vector3d& towards_light_W) {
    // Each ground pixel is darkened once however many surfaces project onto it: the
    // stencil goes from 1 (ground) to 2 on the first hit.
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glColor4d(0.0, 0.0, 0.0, kShadowOpacity);
    glPushMatrix();
    const Eigen::Matrix4d S = PlanarShadow(ground.height_m, towards_light_W);
    glMultMatrixd(S.data());
    for (const auto& items : robots) DrawItems(items, false);
    glPopMatrix();
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
  }

  void DrawPolylines(const std::vector<Polyline>& polylines) {
    glDisable(GL_LIGHTING);
    glEnable(GL_BLEND);
    glDepthMask(GL_FALSE);
    for (const Polyline& line : polylines) {
      if (line.points_W.size() < 2) continue;
      const float line_width = static_cast<float>(std::max(1.0, line.width_px * supersampling));
      glLineWidth(line_width);
      if (line.dotted) {
        glEnable(GL_LINE_STIPPLE);
        glLineStipple(std::max(1, static_cast<int>(std::lround(line_width))), 0x3333);
      }
      glColor4d(line.colour.r, line.colour.g, line.colour.b, line.colour.a);
      glBegin(GL_LINE_STRIP);
      for (const Eigen::Vector3d& p : line.points_W) glVertex3d(p.x(), p.y(), p.z());
      glEnd();
      glDisable(GL_LINE_STIPPLE);
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glEnable(GL_LIGHTING);
  }

  // Ghosts show only their front-most surface: a depth-only pass, then colour where the
  // depth matches, so a ghost's own hidden links do not show through it.
  void DrawGhost(const std::vector<DrawItem>& items) {
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    DrawItems(items, false);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_BLEND);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    DrawItems(items, true);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glDisable(GL_BLEND);
  }

  // Clears the buffers and sets the camera's projection and view and the state every
  // pass relies on (vertex arrays, depth test, blending).
  void BeginFrame(const Colour& background, const Eigen::Matrix4d& V, const ClipPlanes& clip,
                  double vertical_fov_deg) {
    const double aspect = static_cast<double>(width) / height;
    const double top = clip.near_m * std::tan(0.5 * vertical_fov_deg * M_PI / 180.0);
    glViewport(0, 0, buffer_width, buffer_height);
    glClearColor(static_cast<float>(background.r), static_cast<float>(background.g),
                 static_cast<float>(background.b), static_cast<float>(background.a));
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-top * aspect, top * aspect, -top, top, clip.near_m, clip.far_m);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(V.data());
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  }

  // Translucent things blend correctly only when the farther ones are drawn first.
  void DrawGhostsFarToNear(const std::vector<SceneItems::Ghost>& ghosts_in_scene,
                           const Eigen::Vector3d& eye_W) {
    std::vector<std::pair<double, const std::vector<DrawItem>*>> ghosts;
    for (const SceneItems::Ghost& ghost : ghosts_in_scene) {
      ghosts.emplace_back((ghost.centre_W - eye_W).norm(), &ghost.items);
    }
    std::sort(ghosts.begin(), ghosts.end(),
              [](const auto& a, const auto& b) { return a.first > b.first; });
    for (const auto& [distance, ghost] : ghosts) DrawGhost(*ghost);
  }

  // Leaves no client state or buffer bound and waits until the frame is in the buffer.
  void EndFrame() {
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glFinish();
  }

  Image Downsample() const {
    Image image;
    image.width = width;
    image.height = height;
    image.rgba.resize(static_cast<size_t>(width) * height * 4);
    const int s = supersampling;
    const int samples = s * s;
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        int sum[4] = {0, 0, 0, 0};
        for (int dy = 0; dy < s; ++dy) {
          // OSMesa row 0 is the bottom of the picture.
          const int row = buffer_height - 1 - (y * s + dy);
          const uint8_t* p = &buffer[(static_cast<size_t>(row) * buffer_width + x * s) * 4];
          for (int dx = 0; dx < s; ++dx, p += 4) {
            sum[0] += p[0];
            sum[1] += p[1];
            sum[2] += p[2];
            sum[3] += p[3];
          }
        }
        uint8_t* out = image.pixel(x, y);
        for (int c = 0; c < 4; ++c) out[c] = static_cast<uint8_t>((sum[c] + samples / 2) / samples);
      }
    }
    return image;
  }
};

Renderer::Renderer(int width, int height, int supersampling, std::shared_ptr<MeshLibrary> meshes)
    : impl_(std::make_unique<Impl>()) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192) {
    throw std::invalid_argument("Renderer: image size must be 16–8192 px each, got " +
                                std::to_string(width) + " × " + std::to_string(height));
  }
  if (supersampling < 1 || supersampling > 4) {
    throw std::invalid_argument("Renderer: supersampling must be 1–4, got " +
                                std::to_string(supersampling));
  }
  Impl& d = *impl_;
  d.width = width;
  d.height = height;
  d.supersampling = supersampling;
  d.buffer_width = width * supersampling;
  d.buffer_height = height * supersampling;
  d.buffer.resize(static_cast<size_t>(d.buffer_width) * d.buffer_height * 4);
  d.meshes = meshes ? std::move(meshes) : std::make_shared<MeshLibrary>();
  // 24-bit depth for precision over a whole robot cell; 8-bit stencil for shadows.
  d.context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (d.context == nullptr) throw std::runtime_error("OSMesaCreateContextExt failed");
  d.MakeCurrent();
  GLint max_viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_viewport);
  if (d.buffer_width > max_viewport[0] || d.buffer_height > max_viewport[1]) {
    OSMesaDestroyContext(d.context);
    throw std::invalid_argument("Renderer: " + std::to_string(d.buffer_width) + " × " +
                                std::to_string(d.buffer_height) +
                                " px (with supersampling) exceeds the OpenGL viewport limit");
  }
  d.SetUpLights();
}

Renderer::~Renderer() {
  if (impl_ && impl_->context != nullptr) OSMesaDestroyContext(impl_->context);
}

int Renderer::width() const { return impl_->width; }
int Renderer::height() const { return impl_->height; }
int Renderer::supersampling() const { return impl_->supersampling; }
MeshLibrary& Renderer::meshes() { return *impl_->meshes; }

RenderStats Renderer::stats() const {
  RenderStats stats = impl_->stats;
  stats.meshes = impl_->meshes->stats();
  return stats;
}

Camera Renderer::FitCamera(const Scene& scene, double azimuth_deg, double elevation_deg,
                           double vertical_fov_deg) {
  Impl& d = *impl_;
  const PrimitiveParts parts{&d.cylinder, &d.sphere, &d.box};
  const SceneItems items = BuildSceneItems(scene, *d.meshes, parts);
  return FitCameraToPoints(items.outline_W, azimuth_deg, elevation_deg, vertical_fov_deg,
                           static_cast<double>(d.width) / d.height);
}

Image Renderer::Render(const Scene& scene, const Camera& camera) {
  ValidateCamera(camera);
  const auto start = std::chrono::steady_clock::now();
  Impl& d = *impl_;
  d.MakeCurrent();
  d.triangles = 0;
  const PrimitiveParts parts{&d.cylinder, &d.sphere, &d.box};
  const SceneItems items = BuildSceneItems(scene, *d.meshes, parts);
  const Eigen::Matrix4d V = LookAt(camera);
  const PlacedGround ground = PlaceGround(scene, items.robot_bounds);
  const ClipPlanes clip =
      FitClipPlanes(BoundsWithGround(items.bounds, scene.ground.visible, ground), V);
  d.BeginFrame(scene.background, V, clip, camera.vertical_fov_deg);

  // ground, then shadows on it, then solid things, lines and ghosts far to near
  if (scene.ground.visible && camera.eye.z() > ground.height_m) {
    d.DrawGround(ground, scene.ground, scene.background);
    if (scene.ground.shadows) d.DrawShadows(items.opaque_robots, ground, ShadowLightDirection(V));
  }
  glEnable(GL_LIGHTING);
  for (const auto& robot : items.opaque_robots) d.DrawItems(robot, true);
  d.DrawItems(items.opaque_extras, true);
  d.DrawPolylines(scene.polylines);
  d.DrawGhostsFarToNear(items.ghosts, camera.eye);
  d.EndFrame();

  Image image = d.Downsample();
  d.stats.frames_rendered += 1;
  d.stats.triangles_last_frame = d.triangles;
  d.stats.last_render_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return image;
}

}  // namespace lc3sim::render
