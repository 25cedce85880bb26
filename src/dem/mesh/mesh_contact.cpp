// Sphere-mesh contacts: candidates per triangle, then the resolution rule of the header
// (outside test, normal-cone test, dominance, one contact per flat patch).
#include "dem/mesh/mesh_contact.h"

#include <algorithm>
#include <cmath>

#include "dem/mesh/closest_point.h"

namespace tilth::dem {
namespace {

constexpr std::uint8_t kPending = 0;
constexpr std::uint8_t kAccepted = 1;
constexpr std::uint8_t kRejected = 2;
// Relative slack of the normal-cone test: covers round-off when a sphere sits exactly
// above a shared edge or vertex of a plane (|d.t| ~ 1e-16 |d|), far below any real offset.
constexpr double kConeTol = 1e-9;

using Candidate = MeshQueryScratch::Candidate;

bool is_accepted(const std::vector<Candidate>& cands, std::uint32_t feature) {
  for (const Candidate& c : cands)
    if (c.feature == feature) return c.state == kAccepted;
  return false;
}

// d in the normal cone: no direction t into the surface from the feature points towards
// the sphere centre.
bool in_normal_cone(const Vec3& d, std::span<const Vec3> dirs) {
  const double slack = kConeTol * d.norm();
  for (const Vec3& t : dirs)
    if (d.dot(t) > slack) return false;
  return true;
}

// Whether the sphere touched face t's flat patch in the last step (`held` sorted).
bool is_held(const TriangleMesh& mesh, std::uint32_t t, std::span<const std::uint32_t> held) {
  if (held.empty()) return false;
  const std::uint32_t patch = mesh.triangle_patch(t);
  return patch != TriangleMesh::kNone &&
         std::binary_search(held.begin(), held.end(), feature_key(FeatureKind::kPatch, patch));
}

}  // namespace

std::size_t sphere_mesh_contacts(const TriangleMesh& mesh, const Vec3& centre, double radius,
                                 double skin, MeshQueryScratch& scratch, std::span<MeshContact> out,
                                 std::span<const std::uint32_t> held) {
  const MeshGrid& grid = mesh.grid();
  const double reach = radius + skin;
  std::size_t n = grid.query(centre, reach, scratch.tris);
  if (n > scratch.tris.size()) {
    scratch.tris.resize(2 * n);
    n = grid.query(centre, reach, scratch.tris);
  }
  return sphere_mesh_contacts(mesh, centre, radius, skin,
                              std::span<const std::uint32_t>(scratch.tris.data(), n), scratch, out,
                              held);
}

std::size_t sphere_mesh_contacts(const TriangleMesh& mesh, const Vec3& centre, double radius,
                                 double skin, std::span<const std::uint32_t> candidate_tris,
                                 MeshQueryScratch& scratch, std::span<MeshContact> out,
                                 std::span<const std::uint32_t> held) {
  const double reach = radius + skin;
  const double reach2 = reach * reach;
  const auto nt = static_cast<std::uint32_t>(mesh.num_triangles());
  const auto ne = static_cast<std::uint32_t>(mesh.num_edges());
  std::vector<Candidate>& cands = scratch.candidates;
  cands.clear();
  scratch.behind_a_face = false;

  // 1. Candidates: closest feature of each triangle within reach, one per mesh feature.
  for (std::uint32_t t : candidate_tris) {
    if (!mesh.active(t)) continue;
    const auto& f = mesh.triangle(t);
    const Vec3& a = mesh.vertex(f[0]);
    const Vec3& n = mesh.normal(t);
    const double s = (centre - a).dot(n);
    if (s >= reach || s <= -reach) continue;
    const TriClosest tc =
        closest_point_on_triangle(centre, a, mesh.vertex(f[1]), mesh.vertex(f[2]));
    Candidate c{tc.point, 0.0, 0, t, kPending};
    // A held face (header) is kept while the centre is less than R behind it and over the
    // closed triangle (its projection on an edge or vertex too: the patch's seams).
    const bool behind = !(s > 0.0) && s > -radius &&
                        (tc.region == TriRegion::kFace ||
                         (tc.point - (centre - s * n)).squaredNorm() <= 1e-24 * radius * radius);
    scratch.behind_a_face = scratch.behind_a_face || behind;
    const bool held_face = behind && is_held(mesh, t, held);
    if (tc.region == TriRegion::kFace || held_face) {
      // 2. Outside test for faces; the plane distance is exact for a face interior.
      if (!(s > 0.0) && !held_face) continue;
      c.point = centre - s * n;
      c.dist2 = s * s;
      c.feature = t;
    } else {
      c.dist2 = (centre - tc.point).squaredNorm();
      const int r = static_cast<int>(tc.region);
      if (r <= static_cast<int>(TriRegion::kEdge2))
        c.feature = nt + mesh.triangle_edges(t)[static_cast<std::size_t>(r - 1)];
      else
        c.feature = nt + ne + f[static_cast<std::size_t>(r - 4)];
    }
    if (c.dist2 >= reach2) continue;
    bool seen = false;
    for (Candidate& o : cands)
      if (o.feature == c.feature) {
        seen = true;
        break;
      }
    if (!seen) cands.push_back(c);
  }

  // Faces are contacts (they passed the outside test).
  for (Candidate& c : cands)
    if (c.feature < nt) c.state = kAccepted;
  // Edges: outside, normal cone, not dominated by one of their faces; concave never.
  for (Candidate& c : cands) {
    if (c.feature < nt || c.feature >= nt + ne) continue;
    const std::uint32_t e = c.feature - nt;
    const TriangleMesh::Edge& edge = mesh.edge(e);
    const Vec3 d = centre - c.point;
    bool ok = edge.kind != EdgeKind::kConcave && d.dot(edge.pseudo_normal) > 0.0 &&
              in_normal_cone(d, mesh.edge_face_dirs(e));
    for (std::uint32_t face : mesh.edge_faces(e)) ok = ok && !is_accepted(cands, face);
    c.state = ok ? kAccepted : kRejected;
  }
  // Vertices: outside, normal cone, not dominated by a face or edge around them.
  for (Candidate& c : cands) {
    if (c.feature < nt + ne) continue;
    const std::uint32_t v = c.feature - nt - ne;
    const Vec3 d = centre - c.point;
    bool ok =
        d.dot(mesh.vertex_pseudo_normal(v)) > 0.0 && in_normal_cone(d, mesh.vertex_edge_dirs(v));
    for (std::uint32_t face : mesh.vertex_faces(v)) ok = ok && !is_accepted(cands, face);
    for (std::uint32_t e : mesh.vertex_edges(v)) ok = ok && !is_accepted(cands, nt + e);
    c.state = ok ? kAccepted : kRejected;
  }

  // Keys, and the plane's distance and normal for contacts on a flat patch.
  std::size_t count = 0;
  auto emit = [&](const MeshContact& m) {
    // 5. One contact per flat patch: the deepest (ties: the one found first in key order).
    for (std::size_t i = 0; i < std::min(count, out.size()); ++i)
      if (out[i].feature == m.feature) {
        if (m.overlap > out[i].overlap) out[i] = m;
        return;
      }
    if (count < out.size()) out[count] = m;
    ++count;
  };
  for (const Candidate& c : cands) {
    if (c.state != kAccepted) continue;
    MeshContact m{c.point, Vec3::Zero(), 0.0, Vec3::Zero(), 0, c.triangle};
    std::uint32_t patch = TriangleMesh::kNone;
    if (c.feature < nt) {
      patch = mesh.triangle_patch(c.feature);
    } else if (c.feature < nt + ne) {
      patch = mesh.edge(c.feature - nt).patch;
    } else {
      patch = mesh.vertex_patch(c.feature - nt - ne);
    }
    if (patch != TriangleMesh::kNone) {
      // On a flat patch the contact is the plane's: normal and distance of the face it
      // was found on (exact for faces; equal to round-off for edges and vertices).
      const Vec3& n = mesh.normal(c.triangle);
      const double s = (centre - mesh.vertex(mesh.triangle(c.triangle)[0])).dot(n);
      // A face behind its plane got here only as a held face (step 2: the same s).
      if (!(s > 0.0) && c.feature >= nt) continue;
      m.point = centre - s * n;
      m.normal = n;
      m.overlap = radius - s;
      m.feature = feature_key(FeatureKind::kPatch, patch);
    } else {
      const Vec3 d = centre - c.point;
      const double dist = std::sqrt(c.dist2);
      if (!(dist > 1e-12 * radius)) continue;
      m.normal = d / dist;
      m.overlap = radius - dist;
      m.feature = c.feature < nt + ne ? feature_key(FeatureKind::kEdge, c.feature - nt)
                                      : feature_key(FeatureKind::kVertex, c.feature - nt - ne);
    }
    if (m.overlap <= -skin) continue;
    emit(m);
  }
  // Deterministic order, whatever order the broad phase gave.
  const std::size_t written = std::min(count, out.size());
  std::sort(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(written),
            [](const MeshContact& x, const MeshContact& y) { return x.feature < y.feature; });
  return count;
}

}  // namespace tilth::dem
