// Sphere-mesh narrow phase: the distinct contacts of one sphere with one triangle mesh,
// resolved over faces, edges and vertices so that nothing is counted twice or missed.
//
// Resolution rule (mesh frame; c = sphere centre, R = radius, s = skin):
//  1. Candidates: for every triangle from the broad phase, the closest point q and the
//     feature it lies on (face interior, edge, vertex; Ericson 2005, sec. 5.1.5). Keep it
//     if |c - q| < R + s. Edges and vertices are mapped to their global (welded) ids, so
//     a feature seen from several triangles is one candidate.
//  2. Outside test (one-sided walls): with d = c - q, keep a face if d.n > 0, an edge if
//     d.N_e > 0 (N_e = sum of its face normals), a vertex if d.N_v > 0 (angle-weighted
//     pseudo-normal, Baerentzen and Aanaes 2005). Spheres behind a face get no contact,
//     except where the face's flat patch is `held` (below).
//  3. Local-closest test: an edge or vertex candidate is a contact only if q is a local
//     closest point of the whole surface, i.e. d lies in the feature's normal cone:
//     d.t <= tol |d| for every direction t from the feature into its faces (edges) or
//     along its edges (vertices), tol = 1e-9. Concave edges are never contacts (their
//     faces are). On a flat patch the cone is the single normal direction, so an edge or
//     vertex of a plane only counts when the sphere sits exactly above it.
//  4. Dominance: an edge is dropped if one of its faces is a contact; a vertex is dropped
//     if one of its faces or edges is.
//  5. Flat patches: faces joined by flat edges (normals within flat_angle) form a patch;
//     of the contacts on one patch (its faces, flat edges, interior vertices) only the
//     deepest is kept (ties: the first in candidate order), reported with the plane's
//     normal and distance, so a sphere on a triangulated plane feels one contact equal to
//     the analytic plane's wherever it sits (face interior, shared edge, shared vertex).
// Steps 3-5 overlap on purpose: 4 and 5 catch what round-off lets through 3.
// Consequences: a sphere at a convex edge or vertex gets one contact along c - q; in a
// concave corner, one contact per face (patch) it touches; never two on one plane.
// Normals: a face contact uses the face normal, edge and vertex contacts d / |d|.
// Held patches: a sphere pressed so hard into a part that its centre crosses a face would
// lose the contact there and pass through (a fast blade striking SPEC M2's soft soil and
// straw does it). So a face whose patch the sphere touched in the last step (its key in
// `held`, from the contact history) stays a contact while the centre is less than R
// behind it, with overlap R - s > R (s < 0 the signed distance) and the face's normal: the
// sphere is pushed back out the side it came from. Nothing changes for a sphere in front.
// (The caller, mesh_walls.cpp, also holds the patches around an edge or corner the sphere
// touched, so one driven over a blade's edge into the blade is pushed back out too.)
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec.h"
#include "dem/mesh/triangle_mesh.h"

namespace tilth::dem {

// Feature key: what a contact is on, stable for the life of the mesh, used to key the
// tangential history of a (particle, mesh) pair. Bits 31-30 give the kind, bits 29-0 the
// index. A contact on a flat patch is keyed by the patch (so a sphere sliding across a
// triangulated plane keeps one key, as on an analytic plane); convex, boundary or
// non-manifold edges by their edge id; vertices not inside a flat patch by vertex id.
enum class FeatureKind : std::uint32_t { kPatch = 0, kEdge = 1, kVertex = 2 };
constexpr std::uint32_t feature_key(FeatureKind kind, std::uint32_t index) {
  return (static_cast<std::uint32_t>(kind) << 30) | (index & 0x3fffffffu);
}
constexpr FeatureKind feature_kind(std::uint32_t key) {
  return static_cast<FeatureKind>(key >> 30);
}
constexpr std::uint32_t feature_index(std::uint32_t key) { return key & 0x3fffffffu; }

struct MeshContact {
  Vec3 point;              // m, closest point on the wall surface
  Vec3 normal;             // unit, from the wall towards the sphere centre
  double overlap;          // m, R - |c - point|: > 0 touching, in (-skin, 0] near
  Vec3 wall_velocity;      // m/s, velocity of the wall surface at `point` (0 in mesh frame)
  std::uint32_t feature;   // feature key (above)
  std::uint32_t triangle;  // one triangle the contact was found on (diagnostics)
};

// Per-thread buffers for queries; they grow when needed and are reused, so queries do
// not allocate once warm. One per thread; never shared between concurrent queries.
struct MeshQueryScratch {
  struct Candidate {
    Vec3 point;             // m, mesh frame
    double dist2;           // m^2, |c - point|^2
    std::uint32_t feature;  // 0..nt-1 face, then edges, then vertices (internal ids)
    std::uint32_t triangle;
    std::uint8_t state;  // internal
  };
  std::vector<std::uint32_t> tris;
  std::vector<Candidate> candidates;
  // Set by a query: the centre was less than R behind a face, over it (a held face would
  // have been a contact). Why: the caller looks up the held patches only then.
  bool behind_a_face = false;
  MeshQueryScratch() {
    tris.resize(256);
    candidates.reserve(64);
  }
};

// Contacts of the sphere (centre, radius) with `mesh`, everything in the mesh frame;
// contacts with overlap > -skin are reported (skin >= 0). Writes at most out.size()
// contacts, sorted by feature key, and returns how many there are (if more than
// out.size(), grow and call again: the count is then an upper bound). wall_velocity is
// set to zero. Const on the mesh: concurrent calls need one scratch each.
// `held`: the patch feature keys (FeatureKind::kPatch) the sphere was in contact with in the
// last step, sorted (the held patches above); empty: none.
std::size_t sphere_mesh_contacts(const TriangleMesh& mesh, const Vec3& centre, double radius,
                                 double skin, MeshQueryScratch& scratch, std::span<MeshContact> out,
                                 std::span<const std::uint32_t> held = {});

// Same, with the candidate triangles given (e.g. kept from a broad-phase query made
// with a larger skin at the last neighbour-list rebuild).
std::size_t sphere_mesh_contacts(const TriangleMesh& mesh, const Vec3& centre, double radius,
                                 double skin, std::span<const std::uint32_t> candidate_tris,
                                 MeshQueryScratch& scratch, std::span<MeshContact> out,
                                 std::span<const std::uint32_t> held = {});

}  // namespace tilth::dem
