// Closest point on a triangle against an independent brute force (plane projection and
// the three segments), and the reported region against where the point lies.
#include <gtest/gtest.h>

#include <random>

#include "dem/mesh/closest_point.h"

namespace tilth::dem {
namespace {

Vec3 segment_closest(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 e = b - a;
  const double u = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return a + u * e;
}

// Brute force: the plane projection if it lies inside (barycentric >= 0), else the best
// point of the three edges.
Vec3 brute_closest(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  const Vec3 q = p - (p - a).dot(n) / n.squaredNorm() * n;
  const double area = n.norm();
  const double la = (b - q).cross(c - q).dot(n) / (area * area);
  const double lb = (c - q).cross(a - q).dot(n) / (area * area);
  const double lc = 1.0 - la - lb;
  if (la >= 0 && lb >= 0 && lc >= 0) return q;
  Vec3 best = segment_closest(p, a, b);
  for (const Vec3& s : {segment_closest(p, b, c), segment_closest(p, c, a)})
    if ((p - s).squaredNorm() < (p - best).squaredNorm()) best = s;
  return best;
}

TEST(ClosestPoint, MatchesBruteForceOnRandomTriangles) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto rv = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  double worst = 0.0;
  int counts[7] = {0, 0, 0, 0, 0, 0, 0};
  for (int it = 0; it < 20000; ++it) {
    const Vec3 a = rv(), b = rv(), c = rv();
    if ((b - a).cross(c - a).norm() < 1e-3) continue;
    const Vec3 p = 2.0 * rv();
    const TriClosest r = closest_point_on_triangle(p, a, b, c);
    const Vec3 q = brute_closest(p, a, b, c);
    worst = std::max(worst, (r.point - q).norm());
    ++counts[static_cast<int>(r.region)];
    // The region must describe the point: a vertex is that vertex, an edge point lies on
    // that edge's segment.
    const Vec3* v[3] = {&a, &b, &c};
    const int reg = static_cast<int>(r.region);
    if (reg >= 4) {
      EXPECT_LT((r.point - *v[reg - 4]).norm(), 1e-14);
    } else if (reg >= 1) {
      const Vec3& p0 = *v[reg - 1];
      const Vec3& p1 = *v[reg % 3];
      EXPECT_LT((segment_closest(r.point, p0, p1) - r.point).norm(), 1e-12);
    }
  }
  EXPECT_LT(worst, 1e-12);
  // every region was exercised
  for (int k = 0; k < 7; ++k) EXPECT_GT(counts[k], 100) << "region " << k;
}

TEST(ClosestPoint, FaceInteriorIsThePlaneProjection) {
  const Vec3 a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  const TriClosest r = closest_point_on_triangle(Vec3(0.5, 0.25, 0.7), a, b, c);
  EXPECT_EQ(r.region, TriRegion::kFace);
  EXPECT_NEAR((r.point - Vec3(0.5, 0.25, 0.0)).norm(), 0.0, 1e-15);
}

TEST(ClosestPoint, DegenerateTriangleFallsBackToEdges) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(2, 0, 0);  // collinear
  const TriClosest r = closest_point_on_triangle(Vec3(1.5, 1.0, 0.0), a, b, c);
  EXPECT_NEAR((r.point - Vec3(1.5, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NE(r.region, TriRegion::kFace);
}

}  // namespace
}  // namespace tilth::dem
