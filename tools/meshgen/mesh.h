// Closed triangle meshes for the generated machine parts: convex prisms along y,
// binary STL output, closedness checks and mass properties (divergence theorem).
#pragma once

#include <array>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "core/vec.h"

namespace tilth::meshgen {

inline constexpr double kPi = std::numbers::pi;
// Where the rigs' meshes go, relative to the repository root (bending and test rigs).
inline const std::string kRigMeshDir = "meshes/rigs/";

// A point in the x-z plane (the mechanism plane); y is the extrusion axis.
struct Pt2 {
  double x;
  double z;
};

// A triangle soup made of closed shells; every shell is a closed, outward-oriented surface.
struct TriMesh {
  std::vector<Vec3> vertices;                 // any unit (mm in STL files), position (nv)
  std::vector<std::array<int, 3>> triangles;  // vertex indices, counter-clockwise seen from outside
  std::vector<int> shell_of_triangle;         // shell index of each triangle (nt)
  int shells = 0;
};

// Mass properties of a solid of uniform density, about its centre of mass.
struct MassProps {
  double volume = 0.0;      // m^3 (or the mesh unit cubed)
  double mass = 0.0;        // kg (volume * density)
  Vec3 com = Vec3::Zero();  // centre of mass
  Mat3 inertia =
      Mat3::Zero();  // inertia tensor about com, link axes (entries -int(x y) off-diagonal)
};

// Adds the prism of a convex polygon (x, z; counter-clockwise with x right and z up)
// extruded from y0 to y1 (y0 < y1) as one closed shell.
void add_prism_y(TriMesh& mesh, const std::vector<Pt2>& polygon, double y0, double y1);
// The same prism as a cavity: a closed shell with inward-facing triangles (normals point
// into the hole, away from the material), to be placed strictly inside another shell.
void add_cavity_prism_y(TriMesh& mesh, const std::vector<Pt2>& polygon, double y0, double y1);

// Axis-aligned box [x0, x1] x [y0, y1] x [z0, z1] as one closed shell.
void add_box(TriMesh& mesh, double x0, double x1, double y0, double y1, double z0, double z1);

// A closed shell swept through `stations`: each a convex section's corners in order round
// it (the same number and order at every station); quads between consecutive stations and
// the two end sections as caps, turned outward whatever the order's handedness.
void add_swept_section(TriMesh& mesh, const std::vector<std::vector<Vec3>>& stations);

// A screw flight about the y axis (SPEC M4's conveyor): the rectangle r_in .. r_out by
// `thickness` along y, swept along a helix of `pitch` (y advance per turn, > 0: right-handed
// about +y) for `turns` from angle `phase` (rad, from +x towards +z) at y = y_start, as one
// closed shell with end caps; `segments_per_turn` chords per turn.
void add_helical_flight(TriMesh& mesh, double r_in, double r_out, double thickness, double pitch,
                        double turns, double phase, double y_start, int segments_per_turn);

// Appends mesh `part` moved by `offset` (the mesh unit) to `into`, keeping its shells.
void append_mesh(TriMesh& into, const TriMesh& part, const Vec3& offset = Vec3::Zero());

// Polygon helpers, all counter-clockwise (x right, z up).
std::vector<Pt2> regular_polygon(Pt2 centre, double radius, int segments);
// Rectangle of half-widths hu (along u) and hn (along n = u rotated +90 deg) about a centre.
std::vector<Pt2> oriented_rect(Pt2 centre, Pt2 u, double hu, double hn);
// Convex "stadium": two half-discs of radius r at p (start) and q (end) joined by tangents;
// square_end replaces the half-disc at q by a square end.
std::vector<Pt2> stadium(Pt2 p, Pt2 q, double r, int segments_per_half, bool square_end);

// Mass properties by Eberly, "Polyhedral Mass Properties (Revisited)" (2002), which
// integrates 1, x, y, z, x^2, ..., zx over the solid with the divergence theorem;
// vertices are multiplied by `scale` first (e.g. 0.001 for mm -> m).
MassProps mass_properties(const TriMesh& mesh, double density, double scale);

// True when every shell is closed and consistently oriented: after merging identical
// vertices, each directed edge appears exactly once and its reverse exactly once.
bool shells_closed(const TriMesh& mesh, std::string* why);

// Weaker check for a read-back STL (shells unknown): after merging identical vertices,
// every edge is used as often in one direction as in the other (a closed 2-cycle, which
// is what the divergence theorem needs).
bool edges_balanced(const TriMesh& mesh, std::string* why);

// Binary STL (little-endian, float32 vertices in the mesh unit, facet normals from the
// vertex order, fixed 80-byte header) as a byte string.
std::string stl_bytes(const TriMesh& mesh, const std::string& header);

// Reads back a binary STL (for tests): one shell per file, vertices as written.
TriMesh read_stl(const std::string& bytes);

}  // namespace tilth::meshgen
