// Mesh building: welding of STL-style input, edges and their convexity, flat patches,
// pseudo-normals, and the broad-phase grid against a brute-force box overlap.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "dem/mesh/triangle_mesh.h"
#include "mesh_fixtures.h"

namespace tilth::dem {
namespace {

int count_kind(const TriangleMesh& m, EdgeKind k) {
  int n = 0;
  for (std::uint32_t e = 0; e < m.num_edges(); ++e) n += m.edge(e).kind == k;
  return n;
}

TEST(MeshTopology, BoxIsWeldedAndClassified) {
  const TriangleMesh m = test::box(Vec3(0, 0, 0), Vec3(1, 2, 3), false).build();
  EXPECT_EQ(m.num_input_vertices(), 36u);
  EXPECT_EQ(m.num_vertices(), 8u);
  EXPECT_EQ(m.num_triangles(), 12u);
  EXPECT_EQ(m.num_edges(), 18u);  // 12 box edges + 6 face diagonals
  EXPECT_EQ(count_kind(m, EdgeKind::kConvex), 12);
  EXPECT_EQ(count_kind(m, EdgeKind::kFlat), 6);
  EXPECT_EQ(m.num_patches(), 6u);
  EXPECT_EQ(m.num_misoriented_edges(), 0u);
  // Corner (1,2,3): three right angles of equal weight -> pseudo-normal (1,1,1)/sqrt 3.
  for (std::uint32_t v = 0; v < m.num_vertices(); ++v) {
    if ((m.vertex(v) - Vec3(1, 2, 3)).norm() > 0) continue;
    EXPECT_NEAR((m.vertex_pseudo_normal(v) - Vec3(1, 1, 1).normalized()).norm(), 0.0, 1e-14);
    EXPECT_EQ(m.vertex_patch(v), TriangleMesh::kNone);
  }
  for (std::uint32_t t = 0; t < 12; ++t) {
    // outward: the normal points away from the box centre
    const Vec3 c =
        (m.vertex(m.triangle(t)[0]) + m.vertex(m.triangle(t)[1]) + m.vertex(m.triangle(t)[2])) /
        3.0;
    EXPECT_GT(m.normal(t).dot(c - Vec3(0.5, 1, 1.5)), 0.0);
  }
}

TEST(MeshTopology, InwardBoxHasConcaveEdges) {
  const TriangleMesh m = test::box(Vec3(0, 0, 0), Vec3(1, 1, 1), true).build();
  EXPECT_EQ(count_kind(m, EdgeKind::kConcave), 12);
  EXPECT_EQ(count_kind(m, EdgeKind::kFlat), 6);
}

TEST(MeshTopology, PlaneGridIsOnePatchWithBoundary) {
  const TriangleMesh m = test::plane_grid(10, 0.1).build();
  EXPECT_EQ(m.num_vertices(), 121u);
  EXPECT_EQ(m.num_triangles(), 200u);
  EXPECT_EQ(m.num_patches(), 1u);
  EXPECT_EQ(count_kind(m, EdgeKind::kBoundary), 40);
  EXPECT_EQ(count_kind(m, EdgeKind::kFlat), 320 - 40);  // E = V + F - 1 = 320 edges
  int interior_flat_vertices = 0;
  for (std::uint32_t v = 0; v < m.num_vertices(); ++v)
    interior_flat_vertices += m.vertex_patch(v) == 0u;
  EXPECT_EQ(interior_flat_vertices, 81);
}

TEST(MeshTopology, WeldToleranceJoinsNearVertices) {
  test::MeshArrays a;
  a.tri(a.add(0, 0, 0), a.add(1, 0, 0), a.add(0, 1, 0));
  a.tri(a.add(1, 0, 1e-10), a.add(1, 1, 0), a.add(0, 1 + 1e-10, 0));
  MeshBuildOptions o;
  EXPECT_EQ(a.build(o).num_vertices(), 6u);
  o.weld_tolerance = 1e-8;
  const TriangleMesh m = a.build(o);
  EXPECT_EQ(m.num_vertices(), 4u);
  EXPECT_EQ(m.num_patches(), 1u);  // the 1e-10 kink is within flat_angle
}

TEST(MeshTopology, DegenerateTrianglesAreIgnored) {
  test::MeshArrays a;
  a.tri(a.add(0, 0, 0), a.add(1, 0, 0), a.add(0, 1, 0));
  a.tri(0, 1, 1);
  a.tri(a.add(0, 0, 1), a.add(1, 0, 1), a.add(2, 0, 1));
  const TriangleMesh m = a.build();
  EXPECT_EQ(m.num_degenerate(), 2u);
  EXPECT_FALSE(m.active(1));
  EXPECT_FALSE(m.active(2));
  EXPECT_EQ(m.num_edges(), 3u);
}

TEST(MeshTopology, GridQueryFindsEveryOverlappingTriangleOnce) {
  // A jittered plane plus a box: triangles of several sizes.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  test::MeshArrays a = test::plane_grid(20, 0.05);
  for (std::size_t i = 2; i < a.v.size(); i += 3) a.v[i] = 0.02 * u(rng);
  const test::MeshArrays b = test::box(Vec3(0.2, 0.3, 0.1), Vec3(0.6, 0.5, 0.4), false);
  const auto off = static_cast<std::uint32_t>(a.v.size() / 3);
  a.v.insert(a.v.end(), b.v.begin(), b.v.end());
  for (std::uint32_t idx : b.t) a.t.push_back(idx + off);
  const TriangleMesh m = a.build();
  std::vector<std::uint32_t> buf(4096);
  int checked = 0;
  for (int it = 0; it < 2000; ++it) {
    const Vec3 c(1.2 * u(rng) - 0.1, 1.2 * u(rng) - 0.1, 0.6 * u(rng) - 0.1);
    const double r = 0.005 + 0.08 * u(rng);
    const std::size_t n = m.grid().query(c, r, buf);
    ASSERT_LE(n, buf.size());
    std::vector<std::uint32_t> got(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n));
    std::sort(got.begin(), got.end());
    EXPECT_EQ(std::adjacent_find(got.begin(), got.end()), got.end()) << "duplicate";
    for (std::uint32_t t = 0; t < m.num_triangles(); ++t) {
      Vec3 lo = m.vertex(m.triangle(t)[0]), hi = lo;
      for (std::uint32_t v : m.triangle(t)) {
        lo = lo.cwiseMin(m.vertex(v));
        hi = hi.cwiseMax(m.vertex(v));
      }
      const bool overlap =
          ((c.array() + r) >= lo.array()).all() && ((c.array() - r) <= hi.array()).all();
      if (overlap) {
        EXPECT_TRUE(std::binary_search(got.begin(), got.end(), t)) << "missed " << t;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

}  // namespace
}  // namespace tilth::dem
