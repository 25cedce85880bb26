// The contact resolution rule: one contact on a triangulated plane wherever the sphere
// sits (face, shared edge, shared vertex), one along c - q at convex edges and corners,
// one per face in a concave corner, none behind a face.
#include <gtest/gtest.h>

#include <array>
#include <random>
#include <vector>

#include "dem/mesh/mesh_contact.h"
#include "mesh_fixtures.h"

namespace tilth::dem {
namespace {

struct Query {
  std::size_t n;
  std::array<MeshContact, 16> c;
};

Query collide(const TriangleMesh& m, const Vec3& centre, double r, double skin = 0.0) {
  static thread_local MeshQueryScratch scratch;
  Query q{};
  q.n = sphere_mesh_contacts(m, centre, r, skin, scratch, q.c);
  return q;
}

// One contact equal to the plane z = 0's: normal +z, overlap r - z, point below the centre.
void expect_plane_contact(const TriangleMesh& m, const Vec3& centre, double r,
                          const std::string& where) {
  const Query q = collide(m, centre, r);
  ASSERT_EQ(q.n, 1u) << where << " at " << centre.transpose();
  const MeshContact& c = q.c[0];
  EXPECT_NEAR((c.normal - Vec3(0, 0, 1)).norm(), 0.0, 1e-12) << where;
  EXPECT_NEAR(c.overlap, r - centre.z(), 1e-12) << where;
  EXPECT_NEAR((c.point - Vec3(centre.x(), centre.y(), 0.0)).norm(), 0.0, 1e-12) << where;
  EXPECT_EQ(feature_kind(c.feature), FeatureKind::kPatch) << where;
}

TEST(MeshContact, TriangulatedPlaneGivesOneContactAnywhere) {
  const double h = 0.1;
  const TriangleMesh m = test::plane_grid(10, h).build();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int n_checked = 0;
  // Small spheres (touch one or two squares) and large ones (span many triangles).
  for (double r : {0.03, 0.25}) {
    const double z = 0.8 * r;
    for (int it = 0; it < 200; ++it) {  // face interiors
      expect_plane_contact(m, Vec3(0.3 + 0.4 * u(rng), 0.3 + 0.4 * u(rng), z), r, "face");
      ++n_checked;
    }
    for (int i = 3; i <= 7; ++i)
      for (int j = 3; j <= 7; ++j) {
        const double x = i * h, y = j * h;
        expect_plane_contact(m, Vec3(x, y, z), r, "vertex");                  // vertex
        expect_plane_contact(m, Vec3(x + 0.37 * h, y, z), r, "grid edge x");  // edge
        expect_plane_contact(m, Vec3(x, y + 0.61 * h, z), r, "grid edge y");  // edge
        const bool up = (i + j) % 2 == 0;                                     // diagonal
        expect_plane_contact(m, Vec3(x + 0.3 * h, up ? y + 0.3 * h : y + 0.7 * h, z), r,
                             "diagonal");
        n_checked += 4;
      }
  }
  EXPECT_EQ(n_checked, 600);
}

TEST(MeshContact, FanAroundVertexGivesOneContact) {
  const test::MeshArrays a = test::plane_fan(1.0);
  const TriangleMesh m = a.build();
  const double r = 0.05, z = 0.047;
  expect_plane_contact(m, Vec3(0, 0, z), r, "fan centre");
  // On each spoke (shared edge) and inside each blade, near the centre.
  for (std::size_t k = 1; k <= 7; ++k) {
    const Vec3 rim(a.v[3 * k], a.v[3 * k + 1], 0.0);
    const Vec3 next(a.v[3 * (k % 7 + 1)], a.v[3 * (k % 7 + 1) + 1], 0.0);
    for (double s : {0.01, 0.03, 0.2}) {
      const Vec3 p = s * rim;
      expect_plane_contact(m, Vec3(p.x(), p.y(), z), r, "spoke");
      const Vec3 q = s * (rim + next).normalized();
      expect_plane_contact(m, Vec3(q.x(), q.y(), z), r, "blade");
    }
  }
}

TEST(MeshContact, SphereSlidingOverPlaneKeepsItsKey) {
  const TriangleMesh m = test::plane_grid(10, 0.1).build();
  std::uint32_t key = 0;
  for (int i = 0; i <= 400; ++i) {
    const double s = i / 400.0;
    const Query q = collide(m, Vec3(0.2 + 0.6 * s, 0.2 + 0.6 * s * s, 0.009), 0.01);
    ASSERT_EQ(q.n, 1u);
    if (i == 0) key = q.c[0].feature;
    EXPECT_EQ(q.c[0].feature, key);
    EXPECT_NEAR(q.c[0].overlap, 0.001, 1e-15);
  }
}

TEST(MeshContact, ConvexEdgeGivesOneContactAlongTheLine) {
  const TriangleMesh m = test::box(Vec3(0, 0, 0), Vec3(1, 1, 1), false).build();
  const double r = 0.1, dist = 0.08;
  for (double deg : {1.0, 10.0, 30.0, 45.0, 60.0, 89.0}) {
    const double th = deg * std::numbers::pi / 180.0;
    const Vec3 dir(std::cos(th), 0.0, std::sin(th));
    // y = 0.95: 5 cm from the corner, so the faces and edges around it are within reach
    for (double y : {0.5, 0.3, 0.71, 0.95}) {
      const Vec3 edge_point(1.0, y, 1.0);
      const Query q = collide(m, edge_point + dist * dir, r);
      ASSERT_EQ(q.n, 1u) << deg << " " << y;
      EXPECT_NEAR((q.c[0].normal - dir).norm(), 0.0, 1e-12);
      EXPECT_NEAR(q.c[0].overlap, r - dist, 1e-12);
      EXPECT_NEAR((q.c[0].point - edge_point).norm(), 0.0, 1e-12);
      EXPECT_EQ(feature_kind(q.c[0].feature), FeatureKind::kEdge);
    }
  }
}

TEST(MeshContact, ConvexCornerGivesOneVertexContact) {
  const TriangleMesh m = test::box(Vec3(0, 0, 0), Vec3(1, 1, 1), false).build();
  const double r = 0.1;
  for (const Vec3& d : {Vec3(1, 1, 1), Vec3(1, 2, 3), Vec3(0.2, 1, 0.1)}) {
    const Vec3 dir = d.normalized();
    const Query q = collide(m, Vec3(1, 1, 1) + 0.07 * dir, r);
    ASSERT_EQ(q.n, 1u);
    EXPECT_NEAR((q.c[0].normal - dir).norm(), 0.0, 1e-12);
    EXPECT_NEAR(q.c[0].overlap, 0.03, 1e-12);
    EXPECT_EQ(feature_kind(q.c[0].feature), FeatureKind::kVertex);
  }
}

TEST(MeshContact, BoxFaceNearEdgeIsTheFaceOnly) {
  // Over the top face close to the edge x = 1: the face, not the edge, is the contact.
  const TriangleMesh m = test::box(Vec3(0, 0, 0), Vec3(1, 1, 1), false).build();
  const Query q = collide(m, Vec3(0.98, 0.5, 1.07), 0.1);
  ASSERT_EQ(q.n, 1u);
  EXPECT_NEAR((q.c[0].normal - Vec3(0, 0, 1)).norm(), 0.0, 1e-14);
  EXPECT_NEAR(q.c[0].overlap, 0.03, 1e-14);
}

TEST(MeshContact, ConcaveCornerGivesOneContactPerFace) {
  const TriangleMesh m = test::box(Vec3(0, 0, 0), Vec3(1, 1, 1), true).build();
  const double r = 0.06;
  const Vec3 c(0.04, 0.05, 0.045);
  const Query q = collide(m, c, r);
  ASSERT_EQ(q.n, 3u);
  double sum_overlap = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    const MeshContact& k = q.c[i];
    int axis = 0;
    k.normal.cwiseAbs().maxCoeff(&axis);
    EXPECT_NEAR((k.normal - Vec3::Unit(axis)).norm(), 0.0, 1e-14);
    EXPECT_NEAR(k.overlap, r - c[axis], 1e-14);
    sum_overlap += k.overlap;
  }
  EXPECT_NEAR(sum_overlap, 3 * r - c.sum(), 1e-14);  // 0.045
  // In the concave edge (floor and wall x = 0), two contacts.
  const Query e = collide(m, Vec3(0.05, 0.5, 0.04), r);
  EXPECT_EQ(e.n, 2u);
}

TEST(MeshContact, BehindAFaceAndBeyondReachGiveNothing) {
  const TriangleMesh m = test::box(Vec3(0, 0, 0), Vec3(1, 1, 1), false).build();
  EXPECT_EQ(collide(m, Vec3(0.5, 0.5, 0.97), 0.1).n, 0u);  // inside the solid
  EXPECT_EQ(collide(m, Vec3(0.5, 0.5, 1.11), 0.1).n, 0u);  // 1 cm above, no skin
  const Query s = collide(m, Vec3(0.5, 0.5, 1.11), 0.1, 0.02);
  ASSERT_EQ(s.n, 1u);  // within the skin: reported with negative overlap
  EXPECT_NEAR(s.c[0].overlap, -0.01, 1e-14);
}

// A face the sphere touched last step (its patch key held) stays a contact while the centre
// is less than R behind it: overlap R - s > R along the face's normal, pushing the sphere
// back out the side it came from; a face not held, or a centre R behind, gives nothing.
TEST(MeshContact, AHeldFaceKeepsASphereWhoseCentreCrossedIt) {
  const TriangleMesh m = test::box(Vec3(0, 0, 0), Vec3(1, 1, 1), false).build();
  const double r = 0.1;
  const Vec3 centre(0.5, 0.5, 0.97);  // 3 cm inside, under the top face z = 1
  // The top face's patch: the key of the contact a sphere just above it gets.
  const Query above = collide(m, Vec3(0.5, 0.5, 1.05), r);
  ASSERT_EQ(above.n, 1u);
  const std::uint32_t top = above.c[0].feature;
  ASSERT_EQ(feature_kind(top), FeatureKind::kPatch);
  EXPECT_EQ(collide(m, centre, r).n, 0u);  // not held: the contact is lost

  MeshQueryScratch scratch;
  std::vector<MeshContact> out(8);
  const std::vector<std::uint32_t> held{top};
  const std::size_t n = sphere_mesh_contacts(m, centre, r, 0.0, scratch, out, held);
  ASSERT_EQ(n, 1u);
  EXPECT_EQ(out[0].feature, top);
  EXPECT_NEAR(out[0].overlap, r + 0.03, 1e-14);
  EXPECT_NEAR((out[0].normal - Vec3::UnitZ()).norm(), 0.0, 1e-14);
  EXPECT_NEAR((out[0].point - Vec3(0.5, 0.5, 1.0)).norm(), 0.0, 1e-14);
  // A whole radius behind the face the hold ends.
  EXPECT_EQ(sphere_mesh_contacts(m, Vec3(0.5, 0.5, 0.899), r, 0.0, scratch, out, held), 0u);
}

TEST(MeshContact, EdgeToFaceTransitionIsContinuous) {
  // Rolling over a convex edge: overlap and normal change continuously from the top face
  // to the edge to the side face (no jump when the feature changes).
  const TriangleMesh m = test::box(Vec3(0, 0, 0), Vec3(1, 1, 1), false).build();
  const double r = 0.1, dist = 0.09;
  double worst_jump = 0.0;
  Vec3 prev_n = Vec3::Zero();
  for (int i = 0; i <= 200; ++i) {
    // path: along the top at height dist, around the edge on a circle, down the side
    const double s = -0.05 + 0.25 * i / 200.0;
    Vec3 c;
    if (s < 0)
      c = Vec3(1 + s, 0.4, 1 + dist);
    else if (s < dist * std::numbers::pi / 2)
      c = Vec3(1 + dist * std::sin(s / dist), 0.4, 1 + dist * std::cos(s / dist));
    else
      c = Vec3(1 + dist, 0.4, 1 - (s - dist * std::numbers::pi / 2));
    const Query q = collide(m, c, r);
    ASSERT_EQ(q.n, 1u) << s;
    EXPECT_NEAR(q.c[0].overlap, r - dist, 1e-12) << s;
    if (i > 0) worst_jump = std::max(worst_jump, (q.c[0].normal - prev_n).norm());
    prev_n = q.c[0].normal;
  }
  // step of the path: 0.25/200 = 1.25 mm at radius 9 cm -> normal change <= 0.014
  EXPECT_LT(worst_jump, 0.015);
}

}  // namespace
}  // namespace tilth::dem
