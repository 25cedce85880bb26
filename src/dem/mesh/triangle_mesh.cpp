// Building a TriangleMesh: welding, face normals, edge and vertex adjacency, flat patches.
#include "dem/mesh/triangle_mesh.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace tilth::dem {
namespace {

std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

// Unit vector from the edge p-q into the face, in the face plane (o: opposite vertex).
Vec3 into_face(const Vec3& p, const Vec3& q, const Vec3& o) {
  const Vec3 e = (q - p).normalized();
  Vec3 t = (o - p) - (o - p).dot(e) * e;
  return t.normalized();
}

}  // namespace

TriangleMesh::TriangleMesh(std::span<const double> vertices,
                           std::span<const std::uint32_t> triangles,
                           const MeshBuildOptions& options)
    : options_(options) {
  if (vertices.size() % 3 != 0 || triangles.size() % 3 != 0)
    throw std::invalid_argument("TriangleMesh: array sizes must be multiples of 3");
  const std::size_t nv = vertices.size() / 3;
  for (std::uint32_t idx : triangles)
    if (idx >= nv)
      throw std::invalid_argument("TriangleMesh: vertex index " + std::to_string(idx) +
                                  " out of range (" + std::to_string(nv) + " vertices)");
  num_input_vertices_ = nv;
  weld(vertices, triangles);
  build_faces();
  build_edges();
  build_patches();
  build_vertices();
  grid_ = MeshGrid(vertices_, tris_, tri_active_, options_.cell_size);
}

void TriangleMesh::weld(std::span<const double> in, std::span<const std::uint32_t> triangles) {
  const std::size_t nv = in.size() / 3;
  std::vector<std::uint32_t> remap(nv, kNone);
  auto pos = [&](std::size_t i) { return Vec3(in[3 * i], in[3 * i + 1], in[3 * i + 2]); };
  const double tol = options_.weld_tolerance;
  if (tol > 0.0) {
    // Hash of tolerance-sized cells; a vertex joins an earlier one within tol in the 27
    // cells around it, so the result follows the input order.
    auto key = [](std::int64_t i, std::int64_t j, std::int64_t k) {
      return static_cast<std::uint64_t>((i * 73856093) ^ (j * 19349663) ^ (k * 83492791));
    };
    std::unordered_multimap<std::uint64_t, std::uint32_t> cells;
    for (std::size_t i = 0; i < nv; ++i) {
      const Vec3 p = pos(i);
      const auto ci = static_cast<std::int64_t>(std::floor(p.x() / tol));
      const auto cj = static_cast<std::int64_t>(std::floor(p.y() / tol));
      const auto ck = static_cast<std::int64_t>(std::floor(p.z() / tol));
      std::uint32_t found = kNone;
      for (std::int64_t dk = -1; dk <= 1 && found == kNone; ++dk)
        for (std::int64_t dj = -1; dj <= 1 && found == kNone; ++dj)
          for (std::int64_t di = -1; di <= 1 && found == kNone; ++di) {
            auto range = cells.equal_range(key(ci + di, cj + dj, ck + dk));
            for (auto it = range.first; it != range.second; ++it)
              if ((vertices_[it->second] - p).norm() <= tol) {
                found = it->second;
                break;
              }
          }
      if (found == kNone) {
        found = static_cast<std::uint32_t>(vertices_.size());
        vertices_.push_back(p);
        cells.emplace(key(ci, cj, ck), found);
      }
      remap[i] = found;
    }
  } else {
    std::vector<std::uint32_t> order(nv);
    std::iota(order.begin(), order.end(), 0u);
    auto less = [&](std::uint32_t a, std::uint32_t b) {
      for (int d = 0; d < 3; ++d) {
        if (in[3 * a + d] < in[3 * b + d]) return true;
        if (in[3 * a + d] > in[3 * b + d]) return false;
      }
      return a < b;
    };
    std::sort(order.begin(), order.end(), less);
    // group representative: first input index of each run of equal positions
    std::vector<std::uint32_t> rep(nv);
    for (std::size_t r = 0; r < nv; ++r) {
      const std::uint32_t i = order[r];
      if (r > 0 && pos(order[r - 1]) == pos(i))
        rep[i] = rep[order[r - 1]];
      else
        rep[i] = i;
    }
    for (std::size_t i = 0; i < nv; ++i) {
      if (remap[rep[i]] == kNone) {
        remap[rep[i]] = static_cast<std::uint32_t>(vertices_.size());
        vertices_.push_back(pos(rep[i]));
      }
      remap[i] = remap[rep[i]];
    }
  }
  const std::size_t nt = triangles.size() / 3;
  tris_.resize(nt);
  for (std::size_t t = 0; t < nt; ++t)
    for (std::size_t k = 0; k < 3; ++k) tris_[t][k] = remap[triangles[3 * t + k]];
}

void TriangleMesh::build_faces() {
  const std::size_t nt = tris_.size();
  tri_normal_.assign(nt, Vec3::Zero());
  tri_active_.assign(nt, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& f = tris_[t];
    if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0]) {
      ++num_degenerate_;
      continue;
    }
    const Vec3 cr = (vertices_[f[1]] - vertices_[f[0]]).cross(vertices_[f[2]] - vertices_[f[0]]);
    const double area = 0.5 * cr.norm();
    if (!(area > options_.min_area)) {
      ++num_degenerate_;
      continue;
    }
    tri_normal_[t] = cr / cr.norm();
    tri_active_[t] = 1;
  }
}

void TriangleMesh::build_edges() {
  const std::size_t nt = tris_.size();
  struct HalfEdge {
    std::uint32_t v0, v1;  // sorted
    std::uint32_t tri;
    std::uint32_t local;
  };
  std::vector<HalfEdge> half;
  half.reserve(3 * nt);
  for (std::size_t t = 0; t < nt; ++t) {
    if (!tri_active_[t]) continue;
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t a = tris_[t][k];
      const std::uint32_t b = tris_[t][(k + 1) % 3];
      half.push_back({std::min(a, b), std::max(a, b), static_cast<std::uint32_t>(t), k});
    }
  }
  std::sort(half.begin(), half.end(), [](const HalfEdge& x, const HalfEdge& y) {
    if (x.v0 != y.v0) return x.v0 < y.v0;
    if (x.v1 != y.v1) return x.v1 < y.v1;
    return x.tri < y.tri;
  });
  tri_edges_.assign(nt, {kNone, kNone, kNone});
  edge_face_start_.assign(1, 0);
  const double cos_flat = std::cos(options_.flat_angle);
  for (std::size_t r = 0; r < half.size();) {
    std::size_t s = r;
    while (s < half.size() && half[s].v0 == half[r].v0 && half[s].v1 == half[r].v1) ++s;
    const auto e = static_cast<std::uint32_t>(edges_.size());
    Edge edge{half[r].v0, half[r].v1, EdgeKind::kBoundary, kNone, Vec3::Zero()};
    Vec3 nsum = Vec3::Zero();
    Vec3 tsum = Vec3::Zero();
    for (std::size_t h = r; h < s; ++h) {
      const std::uint32_t t = half[h].tri;
      const std::uint32_t k = half[h].local;
      tri_edges_[t][k] = e;
      const Vec3& p = vertices_[tris_[t][k]];
      const Vec3& q = vertices_[tris_[t][(k + 1) % 3]];
      const Vec3& o = vertices_[tris_[t][(k + 2) % 3]];
      edge_faces_.push_back(t);
      edge_face_dirs_.push_back(into_face(p, q, o));
      nsum += tri_normal_[t];
      tsum += edge_face_dirs_.back();
    }
    const std::size_t nf = s - r;
    if (nf == 2) {
      const std::size_t b = edge_face_start_.back();
      const std::uint32_t t1 = edge_faces_[b], t2 = edge_faces_[b + 1];
      const Vec3& n1 = tri_normal_[t1];
      const Vec3& n2 = tri_normal_[t2];
      // Consistent winding: the two faces run along the edge in opposite directions.
      const bool fwd1 = tris_[t1][half[r].local] == edge.v0;
      const bool fwd2 = tris_[t2][half[r + 1].local] == edge.v0;
      if (fwd1 == fwd2) ++num_misoriented_;
      if (n1.dot(n2) >= cos_flat)
        edge.kind = EdgeKind::kFlat;
      else if (n1.dot(edge_face_dirs_[b + 1]) < 0.0)
        edge.kind = EdgeKind::kConvex;
      else
        edge.kind = EdgeKind::kConcave;
    } else if (nf > 2) {
      edge.kind = EdgeKind::kNonManifold;
    }
    // Why the fallback: a knife edge (two opposite faces) has no normal sum; point away
    // from the faces instead.
    edge.pseudo_normal = nsum.norm() > 1e-12 ? Vec3(nsum.normalized()) : Vec3(-tsum.normalized());
    edges_.push_back(edge);
    edge_face_start_.push_back(static_cast<std::uint32_t>(edge_faces_.size()));
    r = s;
  }
}

void TriangleMesh::build_patches() {
  const std::size_t nt = tris_.size();
  std::vector<std::uint32_t> parent(nt);
  std::iota(parent.begin(), parent.end(), 0u);
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    if (edges_[e].kind != EdgeKind::kFlat) continue;
    const std::uint32_t a = find_root(parent, edge_faces_[edge_face_start_[e]]);
    const std::uint32_t b = find_root(parent, edge_faces_[edge_face_start_[e] + 1]);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  tri_patch_.assign(nt, kNone);
  std::vector<std::uint32_t> root_patch(nt, kNone);
  for (std::size_t t = 0; t < nt; ++t) {
    if (!tri_active_[t]) continue;
    const std::uint32_t r = find_root(parent, static_cast<std::uint32_t>(t));
    if (root_patch[r] == kNone) root_patch[r] = static_cast<std::uint32_t>(num_patches_++);
    tri_patch_[t] = root_patch[r];
  }
  for (std::size_t e = 0; e < edges_.size(); ++e)
    if (edges_[e].kind == EdgeKind::kFlat)
      edges_[e].patch = tri_patch_[edge_faces_[edge_face_start_[e]]];
}

void TriangleMesh::build_vertices() {
  const std::size_t nv = vertices_.size();
  const std::size_t nt = tris_.size();
  // Faces per vertex (CSR), with angle-weighted normals.
  vertex_face_start_.assign(nv + 1, 0);
  vertex_normal_.assign(nv, Vec3::Zero());
  for (std::size_t t = 0; t < nt; ++t)
    if (tri_active_[t])
      for (std::uint32_t v : tris_[t]) ++vertex_face_start_[v + 1];
  for (std::size_t v = 0; v < nv; ++v) vertex_face_start_[v + 1] += vertex_face_start_[v];
  vertex_faces_.assign(vertex_face_start_[nv], 0);
  std::vector<std::uint32_t> fill(vertex_face_start_.begin(), vertex_face_start_.end() - 1);
  for (std::size_t t = 0; t < nt; ++t) {
    if (!tri_active_[t]) continue;
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t v = tris_[t][k];
      vertex_faces_[fill[v]++] = static_cast<std::uint32_t>(t);
      const Vec3 e1 = (vertices_[tris_[t][(k + 1) % 3]] - vertices_[v]).normalized();
      const Vec3 e2 = (vertices_[tris_[t][(k + 2) % 3]] - vertices_[v]).normalized();
      const double angle = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
      vertex_normal_[v] += angle * tri_normal_[t];
    }
  }
  for (auto& n : vertex_normal_)
    if (n.norm() > 0.0) n.normalize();
  // Edges per vertex (CSR) with the unit direction along each.
  vertex_edge_start_.assign(nv + 1, 0);
  for (const Edge& e : edges_) {
    ++vertex_edge_start_[e.v0 + 1];
    ++vertex_edge_start_[e.v1 + 1];
  }
  for (std::size_t v = 0; v < nv; ++v) vertex_edge_start_[v + 1] += vertex_edge_start_[v];
  vertex_edges_.assign(vertex_edge_start_[nv], 0);
  vertex_edge_dirs_.assign(vertex_edge_start_[nv], Vec3::Zero());
  fill.assign(vertex_edge_start_.begin(), vertex_edge_start_.end() - 1);
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    const Edge& ed = edges_[e];
    const Vec3 dir = (vertices_[ed.v1] - vertices_[ed.v0]).normalized();
    vertex_edges_[fill[ed.v0]] = static_cast<std::uint32_t>(e);
    vertex_edge_dirs_[fill[ed.v0]++] = dir;
    vertex_edges_[fill[ed.v1]] = static_cast<std::uint32_t>(e);
    vertex_edge_dirs_[fill[ed.v1]++] = -dir;
  }
  // A vertex inside a flat patch: every edge leaving it is flat.
  vertex_patch_.assign(nv, kNone);
  for (std::size_t v = 0; v < nv; ++v) {
    const auto ve = vertex_edges(static_cast<std::uint32_t>(v));
    if (ve.empty()) continue;
    bool flat = true;
    for (std::uint32_t e : ve) flat = flat && edges_[e].kind == EdgeKind::kFlat;
    if (flat) vertex_patch_[v] = edges_[ve[0]].patch;
  }
}

std::span<const std::uint32_t> TriangleMesh::edge_faces(std::uint32_t e) const {
  return {edge_faces_.data() + edge_face_start_[e], edge_face_start_[e + 1] - edge_face_start_[e]};
}
std::span<const Vec3> TriangleMesh::edge_face_dirs(std::uint32_t e) const {
  return {edge_face_dirs_.data() + edge_face_start_[e],
          edge_face_start_[e + 1] - edge_face_start_[e]};
}
std::span<const std::uint32_t> TriangleMesh::vertex_faces(std::uint32_t v) const {
  return {vertex_faces_.data() + vertex_face_start_[v],
          vertex_face_start_[v + 1] - vertex_face_start_[v]};
}
std::span<const Vec3> TriangleMesh::vertex_edge_dirs(std::uint32_t v) const {
  return {vertex_edge_dirs_.data() + vertex_edge_start_[v],
          vertex_edge_start_[v + 1] - vertex_edge_start_[v]};
}
std::span<const std::uint32_t> TriangleMesh::vertex_edges(std::uint32_t v) const {
  return {vertex_edges_.data() + vertex_edge_start_[v],
          vertex_edge_start_[v + 1] - vertex_edge_start_[v]};
}

}  // namespace tilth::dem
