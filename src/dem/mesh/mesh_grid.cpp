// Uniform grid over a mesh's triangles (CSR cells), with duplicate-free sphere queries.
#include "dem/mesh/mesh_grid.h"

#include <algorithm>
#include <cmath>

namespace tilth::dem {
namespace {

int cell_count(double extent, double h) {
  return std::max(1, static_cast<int>(std::ceil(extent / h)));
}

}  // namespace

MeshGrid::MeshGrid(std::span<const Vec3> vertices,
                   std::span<const std::array<std::uint32_t, 3>> tris,
                   std::span<const std::uint8_t> active, double cell_size) {
  const std::size_t nt = tris.size();
  bool any = false;
  std::vector<double> mid_extent;
  std::size_t n_active = 0;
  lo_ = Vec3::Constant(0.0);
  hi_ = Vec3::Constant(0.0);
  for (std::size_t t = 0; t < nt; ++t) {
    if (!active[t]) continue;
    Vec3 tlo = vertices[tris[t][0]];
    Vec3 thi = tlo;
    for (int k = 1; k < 3; ++k) {
      tlo = tlo.cwiseMin(vertices[tris[t][k]]);
      thi = thi.cwiseMax(vertices[tris[t][k]]);
    }
    if (!any) {
      lo_ = tlo;
      hi_ = thi;
      any = true;
    } else {
      lo_ = lo_.cwiseMin(tlo);
      hi_ = hi_.cwiseMax(thi);
    }
    // A triangle's middle extent: its width for a long strip (a trough's facet, 2 m by
    // 15 mm), where its longest would make cells that hold the whole trough.
    Vec3 e = thi - tlo;
    std::sort(e.data(), e.data() + 3);
    mid_extent.push_back(e[1]);
    ++n_active;
  }
  tri_lo_cell_.assign(nt, {0, 0, 0});
  if (!any) {
    nx_ = ny_ = nz_ = 0;
    cell_start_.assign(1, 0);
    return;
  }
  const Vec3 ext = hi_ - lo_;
  double h = cell_size;
  if (!(h > 0.0)) {
    const auto mid = mid_extent.begin() + static_cast<std::ptrdiff_t>(mid_extent.size() / 2);
    std::nth_element(mid_extent.begin(), mid, mid_extent.end());
    h = *mid;
  }
  if (!(h > 0.0)) h = std::max(ext.maxCoeff(), 1e-12);
  // Why the cap: a fine cell size on a large, coarse mesh would waste memory on empty cells.
  const double cap = static_cast<double>(std::max<std::size_t>(4096, 32 * n_active));
  for (;;) {
    const double cells = static_cast<double>(cell_count(ext.x(), h)) *
                         static_cast<double>(cell_count(ext.y(), h)) *
                         static_cast<double>(cell_count(ext.z(), h));
    if (cells <= cap) break;
    h *= 1.26;
  }
  h_ = h;
  inv_h_ = 1.0 / h;
  nx_ = cell_count(ext.x(), h);
  ny_ = cell_count(ext.y(), h);
  nz_ = cell_count(ext.z(), h);
  const std::array<int, 3> n = {nx_, ny_, nz_};

  auto cell_of = [&](const Vec3& p, int d) {
    const int i = static_cast<int>(std::floor((p[d] - lo_[d]) * inv_h_));
    return std::clamp(i, 0, n[static_cast<std::size_t>(d)] - 1);
  };
  std::vector<std::array<std::int32_t, 3>> tri_hi(nt, {0, 0, 0});
  for (std::size_t t = 0; t < nt; ++t) {
    if (!active[t]) continue;
    Vec3 tlo = vertices[tris[t][0]];
    Vec3 thi = tlo;
    for (int k = 1; k < 3; ++k) {
      tlo = tlo.cwiseMin(vertices[tris[t][k]]);
      thi = thi.cwiseMax(vertices[tris[t][k]]);
    }
    for (int d = 0; d < 3; ++d) {
      tri_lo_cell_[t][static_cast<std::size_t>(d)] = cell_of(tlo, d);
      tri_hi[t][static_cast<std::size_t>(d)] = cell_of(thi, d);
    }
  }
  const std::size_t ncells =
      static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) * static_cast<std::size_t>(nz_);
  cell_start_.assign(ncells + 1, 0);
  auto linear = [&](int i, int j, int k) {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(nx_) *
               (static_cast<std::size_t>(j) +
                static_cast<std::size_t>(ny_) * static_cast<std::size_t>(k));
  };
  // Two passes (count, fill) give the CSR layout without per-cell vectors.
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<std::uint32_t> fill;
    if (pass == 1) {
      for (std::size_t c = 0; c < ncells; ++c) cell_start_[c + 1] += cell_start_[c];
      cell_tris_.assign(cell_start_[ncells], 0);
      fill.assign(cell_start_.begin(), cell_start_.end() - 1);
    }
    for (std::size_t t = 0; t < nt; ++t) {
      if (!active[t]) continue;
      const auto& a = tri_lo_cell_[t];
      const auto& b = tri_hi[t];
      for (int k = a[2]; k <= b[2]; ++k)
        for (int j = a[1]; j <= b[1]; ++j)
          for (int i = a[0]; i <= b[0]; ++i) {
            const std::size_t c = linear(i, j, k);
            if (pass == 0)
              ++cell_start_[c + 1];
            else
              cell_tris_[fill[c]++] = static_cast<std::uint32_t>(t);
          }
    }
  }
}

std::size_t MeshGrid::query(const Vec3& centre, double radius, std::span<std::uint32_t> out) const {
  if (nx_ == 0) return 0;
  const Vec3 qlo = centre.array() - radius;
  const Vec3 qhi = centre.array() + radius;
  if ((qhi.array() < lo_.array()).any() || (qlo.array() > hi_.array()).any()) return 0;
  const std::array<int, 3> n = {nx_, ny_, nz_};
  int lo[3], hi[3];
  for (int d = 0; d < 3; ++d) {
    const int m = n[static_cast<std::size_t>(d)] - 1;
    lo[d] = std::clamp(static_cast<int>(std::floor((qlo[d] - lo_[d]) * inv_h_)), 0, m);
    hi[d] = std::clamp(static_cast<int>(std::floor((qhi[d] - lo_[d]) * inv_h_)), 0, m);
  }
  std::size_t count = 0;
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) {
        const std::size_t c = static_cast<std::size_t>(i) +
                              static_cast<std::size_t>(nx_) *
                                  (static_cast<std::size_t>(j) +
                                   static_cast<std::size_t>(ny_) * static_cast<std::size_t>(k));
        for (std::uint32_t e = cell_start_[c]; e < cell_start_[c + 1]; ++e) {
          const std::uint32_t t = cell_tris_[e];
          const auto& tl = tri_lo_cell_[t];
          // Why: report a triangle only from the first cell shared by its box and the query
          // box, so it appears once without a per-query mark array.
          if (i != std::max(lo[0], tl[0]) || j != std::max(lo[1], tl[1]) ||
              k != std::max(lo[2], tl[2]))
            continue;
          if (count < out.size()) out[count] = t;
          ++count;
        }
      }
  return count;
}

}  // namespace tilth::dem
