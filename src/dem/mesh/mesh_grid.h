// Broad phase for mesh walls: a uniform grid over a mesh's triangles in the mesh frame,
// built once; sphere queries are const, allocation-free and thread-safe.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec.h"

namespace tilth::dem {

class MeshGrid {
 public:
  MeshGrid() = default;

  // Bins every triangle whose `active` flag is set into the cells its bounding box overlaps.
  // cell_size <= 0 picks the median of the triangles' middle bounding-box extents (a long
  // strip counts by its width), enlarged so the grid stays small
  // (at most max(4096, 32 * triangles) cells).
  MeshGrid(std::span<const Vec3> vertices, std::span<const std::array<std::uint32_t, 3>> tris,
           std::span<const std::uint8_t> active, double cell_size);

  // Candidate triangles for a sphere (mesh frame; pass radius + skin): every triangle whose
  // cells overlap the sphere's bounding box, each once, in no particular order. Writes at
  // most out.size() indices and returns the number found; if that exceeds out.size(), grow
  // the buffer and query again.
  std::size_t query(const Vec3& centre, double radius, std::span<std::uint32_t> out) const;

  const Vec3& lo() const { return lo_; }   // m, grid (and mesh) bounding box, mesh frame
  const Vec3& hi() const { return hi_; }   // m
  double cell_size() const { return h_; }  // m
  std::array<int, 3> dims() const { return {nx_, ny_, nz_}; }
  std::size_t entries() const { return cell_tris_.size(); }  // triangle-cell pairs stored

 private:
  Vec3 lo_ = Vec3::Zero();
  Vec3 hi_ = Vec3::Zero();
  double h_ = 1.0;
  double inv_h_ = 1.0;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<std::uint32_t> cell_start_;                 // CSR offsets into cell_tris_ (cells + 1)
  std::vector<std::uint32_t> cell_tris_;                  // triangle ids per cell
  std::vector<std::array<std::int32_t, 3>> tri_lo_cell_;  // first cell of each triangle's box
};

}  // namespace tilth::dem
