#include "tessellation.h"

#include <cmath>

namespace lc3sim::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

uint32_t AddVertex(MeshPart& part, double x, double y, double z, double nx, double ny, double nz) {
  const uint32_t index = static_cast<uint32_t>(part.positions.size() / 3);
  part.positions.insert(part.positions.end(),
                        {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)});
  part.normals.insert(part.normals.end(),
                      {static_cast<float>(nx), static_cast<float>(ny), static_cast<float>(nz)});
  return index;
}

void AddTriangle(MeshPart& part, uint32_t a, uint32_t b, uint32_t c) {
  part.indices.insert(part.indices.end(), {a, b, c});
}

}  // namespace

MeshPart MakeUnitCylinder(int segments) {
  MeshPart part;
  // side: two rings with radial normals (counter-clockwise seen from outside)
  const uint32_t side = 0;
  for (int i = 0; i <= segments; ++i) {
    const double angle = 2.0 * kPi * i / segments;
    const double c = std::cos(angle), s = std::sin(angle);
    AddVertex(part, c, s, -0.5, c, s, 0.0);
    AddVertex(part, c, s, 0.5, c, s, 0.0);
  }
  for (int i = 0; i < segments; ++i) {
    const uint32_t bottom = side + 2 * i, top = bottom + 1, next_bottom = bottom + 2,
                   next_top = bottom + 3;
    AddTriangle(part, bottom, next_bottom, next_top);
    AddTriangle(part, bottom, next_top, top);
  }
  // caps: a fan each, with the axial normal so the rim edge stays sharp
  for (const double z : {-0.5, 0.5}) {
    const double nz = z > 0 ? 1.0 : -1.0;
    const uint32_t centre = AddVertex(part, 0, 0, z, 0, 0, nz);
    for (int i = 0; i <= segments; ++i) {
      const double angle = 2.0 * kPi * i / segments;
      AddVertex(part, std::cos(angle), std::sin(angle), z, 0, 0, nz);
    }
    for (int i = 0; i < segments; ++i) {
      const uint32_t a = centre + 1 + i, b = centre + 2 + i;
      if (nz > 0)
        AddTriangle(part, centre, a, b);
      else
        AddTriangle(part, centre, b, a);
    }
  }
  return part;
}

MeshPart MakeUnitSphere(int slices, int stacks) {
  MeshPart part;
  for (int j = 0; j <= stacks; ++j) {
    const double polar = kPi * j / stacks;  // 0 at +z
    for (int i = 0; i <= slices; ++i) {
      const double azimuth = 2.0 * kPi * i / slices;
      const double x = std::sin(polar) * std::cos(azimuth);
      const double y = std::sin(polar) * std::sin(azimuth);
      const double z = std::cos(polar);
      AddVertex(part, x, y, z, x, y, z);
    }
  }
  const uint32_t row = static_cast<uint32_t>(slices + 1);
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      const uint32_t a = j * row + i, b = a + 1, c = a + row, d = c + 1;
      if (j != 0) AddTriangle(part, a, c, b);
      if (j != stacks - 1) AddTriangle(part, b, c, d);
    }
  }
  return part;
}

MeshPart MakeUnitBox() {
  MeshPart part;
  // each face: normal n and two in-plane axes u, v with u × v = n
  const double faces[6][9] = {{1, 0, 0, 0, 1, 0, 0, 0, 1}, {-1, 0, 0, 0, 0, 1, 0, 1, 0},
                              {0, 1, 0, 0, 0, 1, 1, 0, 0}, {0, -1, 0, 1, 0, 0, 0, 0, 1},
                              {0, 0, 1, 1, 0, 0, 0, 1, 0}, {0, 0, -1, 0, 1, 0, 1, 0, 0}};
  for (const auto& f : faces) {
    const uint32_t first = static_cast<uint32_t>(part.positions.size() / 3);
    for (const auto& [su, sv] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      AddVertex(part, 0.5 * (f[0] + su * f[3] + sv * f[6]), 0.5 * (f[1] + su * f[4] + sv * f[7]),
                0.5 * (f[2] + su * f[5] + sv * f[8]), f[0], f[1], f[2]);
    }
    AddTriangle(part, first, first + 1, first + 2);
    AddTriangle(part, first, first + 2, first + 3);
  }
  return part;
}

}  // namespace lc3sim::render
