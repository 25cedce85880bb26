// Closest point of a triangle to a point, with the feature (face, edge, vertex) it lies on.
// Pure geometry in one frame; the mesh contact resolution (mesh_contact.h) builds on it.
#pragma once

#include <cstdint>

#include "core/vec.h"

namespace tilth::dem {

// Where on triangle (a, b, c) the closest point lies. Edges are named by the local vertex
// they start from: kEdge0 = a-b, kEdge1 = b-c, kEdge2 = c-a; vertices kVertex0..2 = a, b, c.
enum class TriRegion : std::uint8_t {
  kFace,
  kEdge0,
  kEdge1,
  kEdge2,
  kVertex0,
  kVertex1,
  kVertex2,
};

struct TriClosest {
  Vec3 point;        // m, closest point on the triangle
  TriRegion region;  // feature the point lies on
};

// Closest point on triangle (a, b, c) to p, by Voronoi regions of the vertices, edges and
// face (Ericson, Real-Time Collision Detection, 2005, sec. 5.1.5). Degenerate (zero-area)
// triangles return a point on their longest edge or a vertex, never the face.
TriClosest closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace tilth::dem
