// A rigid triangle mesh in its own (link) frame with the adjacency the contact rule needs:
// face normals, welded vertices, edges with their faces and convexity, flat patches.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec.h"
#include "dem/mesh/mesh_grid.h"

namespace tilth::dem {

// Shape of the surface across an edge, seen from outside (normals point outwards).
enum class EdgeKind : std::uint8_t {
  kConvex,       // ridge: a sphere outside can touch the edge line itself
  kFlat,         // neighbours coplanar (within flat_angle): edge belongs to a flat patch
  kConcave,      // valley: spheres touch the faces, never the edge line
  kBoundary,     // one face only (open sheet)
  kNonManifold,  // three or more faces
};

struct MeshBuildOptions {
  double weld_tolerance = 0.0;  // m, vertices closer than this are merged (0: exact copies)
  double flat_angle = 1e-4;     // rad, neighbours whose normals differ less are coplanar
  double cell_size = 0.0;       // m, broad-phase cell (0: automatic from triangle size)
  double min_area = 0.0;        // m^2, triangles with less area are ignored (0: exact zero)
};

class TriangleMesh {
 public:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  // vertices: x,y,z per vertex (3 nv), m, mesh frame; triangles: 3 vertex indices per face
  // (3 nt), counter-clockwise seen from outside so that (b-a)x(c-a) points outwards.
  // Unwelded input (STL: three own vertices per face) is welded first. Throws
  // std::invalid_argument on an index out of range or sizes not a multiple of 3.
  TriangleMesh(std::span<const double> vertices, std::span<const std::uint32_t> triangles,
               const MeshBuildOptions& options = {});

  std::size_t num_vertices() const { return vertices_.size(); }
  std::size_t num_triangles() const { return tris_.size(); }
  std::size_t num_edges() const { return edges_.size(); }
  std::size_t num_patches() const { return num_patches_; }

  // Welded vertices and faces (indices into the welded vertices), mesh frame.
  const std::vector<Vec3>& vertices() const { return vertices_; }
  const std::vector<std::array<std::uint32_t, 3>>& triangles() const { return tris_; }
  const Vec3& vertex(std::uint32_t v) const { return vertices_[v]; }
  const std::array<std::uint32_t, 3>& triangle(std::uint32_t t) const { return tris_[t]; }

  // Unit outward normal of triangle t (zero for a degenerate, inactive one).
  const Vec3& normal(std::uint32_t t) const { return tri_normal_[t]; }
  bool active(std::uint32_t t) const { return tri_active_[t] != 0; }
  // Global edge ids of local edges 0 (a-b), 1 (b-c), 2 (c-a) of triangle t.
  const std::array<std::uint32_t, 3>& triangle_edges(std::uint32_t t) const {
    return tri_edges_[t];
  }
  // Flat patch of triangle t: faces joined through flat edges share one id.
  std::uint32_t triangle_patch(std::uint32_t t) const { return tri_patch_[t]; }

  struct Edge {
    std::uint32_t v0, v1;  // vertex ids, v0 < v1
    EdgeKind kind;
    std::uint32_t patch;  // flat patch id if kind == kFlat, else kNone
    Vec3 pseudo_normal;   // unit, normalised sum of the face normals
  };
  const Edge& edge(std::uint32_t e) const { return edges_[e]; }
  // Faces of edge e, and for each the unit direction from the edge into that face (in the
  // face plane, perpendicular to the edge), same order.
  std::span<const std::uint32_t> edge_faces(std::uint32_t e) const;
  std::span<const Vec3> edge_face_dirs(std::uint32_t e) const;

  // Faces around vertex v, and unit directions from v along each edge leaving it.
  std::span<const std::uint32_t> vertex_faces(std::uint32_t v) const;
  std::span<const Vec3> vertex_edge_dirs(std::uint32_t v) const;
  std::span<const std::uint32_t> vertex_edges(std::uint32_t v) const;
  // Angle-weighted pseudo-normal (Baerentzen and Aanaes 2005), unit.
  const Vec3& vertex_pseudo_normal(std::uint32_t v) const { return vertex_normal_[v]; }
  // Flat patch of vertex v if every face around it lies in one flat patch and every edge
  // leaving it is flat (an interior vertex of a plane), else kNone.
  std::uint32_t vertex_patch(std::uint32_t v) const { return vertex_patch_[v]; }

  const MeshGrid& grid() const { return grid_; }
  const MeshBuildOptions& options() const { return options_; }

  // Build statistics, for the log.
  std::size_t num_input_vertices() const { return num_input_vertices_; }
  std::size_t num_degenerate() const { return num_degenerate_; }
  // Edges whose two faces traverse them in the same direction (inconsistent winding).
  std::size_t num_misoriented_edges() const { return num_misoriented_; }

 private:
  void weld(std::span<const double> vertices, std::span<const std::uint32_t> triangles);
  void build_faces();
  void build_edges();
  void build_vertices();
  void build_patches();

  MeshBuildOptions options_;
  std::vector<Vec3> vertices_;                           // m, mesh frame (nv)
  std::vector<std::array<std::uint32_t, 3>> tris_;       // vertex ids (nt)
  std::vector<Vec3> tri_normal_;                         // unit outward normal (nt)
  std::vector<std::uint8_t> tri_active_;                 // 0 if degenerate (nt)
  std::vector<std::array<std::uint32_t, 3>> tri_edges_;  // global edge ids (nt)
  std::vector<std::uint32_t> tri_patch_;                 // flat patch id (nt)
  std::vector<Edge> edges_;                              // (ne)
  std::vector<std::uint32_t> edge_face_start_;           // CSR offsets (ne + 1)
  std::vector<std::uint32_t> edge_faces_;                // face ids
  std::vector<Vec3> edge_face_dirs_;                     // unit, edge into face
  std::vector<std::uint32_t> vertex_face_start_;         // CSR offsets (nv + 1)
  std::vector<std::uint32_t> vertex_faces_;              // face ids
  std::vector<std::uint32_t> vertex_edge_start_;         // CSR offsets (nv + 1)
  std::vector<std::uint32_t> vertex_edges_;              // edge ids
  std::vector<Vec3> vertex_edge_dirs_;                   // unit, from vertex along edge
  std::vector<Vec3> vertex_normal_;                      // unit pseudo-normal (nv)
  std::vector<std::uint32_t> vertex_patch_;              // (nv)
  std::size_t num_patches_ = 0;
  std::size_t num_input_vertices_ = 0;
  std::size_t num_degenerate_ = 0;
  std::size_t num_misoriented_ = 0;
  MeshGrid grid_;
};

}  // namespace tilth::dem
