// Small meshes built in code for the mesh-wall tests: triangulated planes, a fan around
// one vertex, boxes with outward (solid) or inward (container) normals.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <vector>

#include "dem/mesh/triangle_mesh.h"

namespace tilth::dem::test {

struct MeshArrays {
  std::vector<double> v;         // x,y,z per vertex
  std::vector<std::uint32_t> t;  // 3 indices per face
  std::uint32_t add(double x, double y, double z) {
    v.push_back(x);
    v.push_back(y);
    v.push_back(z);
    return static_cast<std::uint32_t>(v.size() / 3 - 1);
  }
  void tri(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    t.push_back(a);
    t.push_back(b);
    t.push_back(c);
  }
  TriangleMesh build(const MeshBuildOptions& o = {}) const { return TriangleMesh(v, t, o); }
};

// n x n squares of side h in z = 0 from (0,0), each split in two; the diagonal alternates
// so that vertices have 4 or 8 faces around them. Normals +z.
inline MeshArrays plane_grid(int n, double h) {
  MeshArrays m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.add(i * h, j * h, 0.0);
  auto id = [n](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((i + j) % 2 == 0) {
        m.tri(a, b, c);
        m.tri(a, c, d);
      } else {
        m.tri(a, b, d);
        m.tri(b, c, d);
      }
    }
  return m;
}

// A fan of 7 triangles around (0,0,0) in z = 0 with uneven angles, rim radius r.
inline MeshArrays plane_fan(double r) {
  MeshArrays m;
  const std::uint32_t centre = m.add(0.0, 0.0, 0.0);
  const double w[7] = {1.0, 0.6, 1.3, 0.8, 1.1, 0.7, 1.5};
  std::vector<std::uint32_t> rim;
  double angle = 0.3;
  for (double wi : w) {
    rim.push_back(m.add(r * std::cos(angle), r * std::sin(angle), 0.0));
    angle += 2.0 * std::numbers::pi * wi / 7.0;
  }
  for (std::size_t i = 0; i < 7; ++i) m.tri(centre, rim[i], rim[(i + 1) % 7]);
  return m;
}

// Axis-aligned box [lo, hi], 12 triangles, unwelded (3 own vertices per face, as an STL
// file gives them). inward = true: normals point into the box (a container).
inline MeshArrays box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, bool inward) {
  MeshArrays m;
  auto corner = [&](int c) {
    return Eigen::Vector3d((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(),
                           (c & 4) ? hi.z() : lo.z());
  };
  // Faces as corner quads, counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    const int tris[2][3] = {{q[0], q[1], q[2]}, {q[0], q[2], q[3]}};
    for (const auto& tr : tris) {
      std::uint32_t ids[3];
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d p = corner(tr[k]);
        ids[k] = m.add(p.x(), p.y(), p.z());
      }
      if (inward)
        m.tri(ids[0], ids[2], ids[1]);
      else
        m.tri(ids[0], ids[1], ids[2]);
    }
  }
  return m;
}

}  // namespace tilth::dem::test
