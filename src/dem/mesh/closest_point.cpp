// Closest point on a triangle by Voronoi regions (Ericson 2005, sec. 5.1.5).
#include "dem/mesh/closest_point.h"

namespace tilth::dem {
namespace {

// Closest point on segment p0-p1 to p, as the parameter in [0, 1].
double segment_param(const Vec3& p, const Vec3& p0, const Vec3& p1) {
  const Vec3 e = p1 - p0;
  const double ee = e.squaredNorm();
  if (ee <= 0.0) return 0.0;
  const double u = (p - p0).dot(e) / ee;
  return u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
}

// Fallback for zero-area triangles: best of the three edges, as edge or vertex.
TriClosest degenerate_closest(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3* v[3] = {&a, &b, &c};
  TriClosest best{a, TriRegion::kVertex0};
  double best_d2 = (p - a).squaredNorm();
  for (int i = 0; i < 3; ++i) {
    const Vec3& p0 = *v[i];
    const Vec3& p1 = *v[(i + 1) % 3];
    const double u = segment_param(p, p0, p1);
    const Vec3 q = p0 + u * (p1 - p0);
    const double d2 = (p - q).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      TriRegion r = static_cast<TriRegion>(static_cast<int>(TriRegion::kEdge0) + i);
      if (u <= 0.0) r = static_cast<TriRegion>(static_cast<int>(TriRegion::kVertex0) + i);
      if (u >= 1.0) r = static_cast<TriRegion>(static_cast<int>(TriRegion::kVertex0) + (i + 1) % 3);
      best = {q, r};
    }
  }
  return best;
}

}  // namespace

TriClosest closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, TriRegion::kVertex0};

  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, TriRegion::kVertex1};

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return {a + v * ab, TriRegion::kEdge0};
  }

  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, TriRegion::kVertex2};

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return {a + w * ac, TriRegion::kEdge2};
  }

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + w * (c - b), TriRegion::kEdge1};
  }

  const double sum = va + vb + vc;
  if (!(sum > 0.0)) return degenerate_closest(p, a, b, c);
  const double v = vb / sum;
  const double w = vc / sum;
  return {a + v * ab + w * ac, TriRegion::kFace};
}

}  // namespace tilth::dem
