// Strewing clumps on a bed periodic in y (dem/bed/strew.h, dem/periodic.h): clumps lie across
// the seam too, and none overlaps another through the seam; on a walled bed every clump stays
// inside the region.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include <gtest/gtest.h>

#include "dem/bed/strew.h"
#include "dem/clumps/clump_template.h"
#include "dem/model.h"
#include "dem/state.h"
#include "test_scene.h"

namespace tilth::dem {
namespace {

struct Strewn {
  std::size_t clumps = 0, across = 0, near_seam = 0;
  double worst_overlap = 0.0;  // m, deepest overlap of two members of different clumps
};

// SPEC M2's lying straw (11 spheres of 6 mm, 132 mm) at 1 kg/m^2 over 0.5 x 0.25 m: about 50
// pieces, of which half have their centres within a half-length of the y edges.
Strewn strew_straw(bool periodic) {
  ModelSpec spec = test::one_material(1.0e6, 0.4, 241, 0.3, 0.3, 0.0, 1e-5);
  spec.domain = {Vec3(0, 0, -0.1), Vec3(0.5, 0.25, 1.0)};
  spec.periodic_y = periodic;
  spec.templates.push_back(make_line_template("straw", 11, 0.006, 0.132, 241, 0));
  const Model m(spec);
  State s;
  StrewFill f;
  f.templ = 0;
  f.mass_per_area = 1.0;
  f.region = {Vec3(0, 0, 0), Vec3(0.5, 0.25, 0)};
  f.seed = 5;
  strew_clumps(m, s, f, 0.0);
  Strewn out;
  out.clumps = s.clumps.size();
  const double e = m.templates()[0].extent;
  for (std::size_t c = 0; c < s.clumps.size(); ++c) {
    const double y = s.clumps.x[c].y();
    out.near_seam += (y < e || y > 0.25 - e) ? 1 : 0;
  }
  std::vector<std::uint8_t> crosses(s.clumps.next_id, 0);
  for (std::size_t i = 0; i < s.n; ++i)
    if (s.y[i] < 0.0 || s.y[i] >= 0.25) crosses[s.body[i]] = 1;
  for (std::uint8_t c : crosses) out.across += c;
  for (std::size_t i = 0; i < s.n; ++i)
    for (std::size_t j = i + 1; j < s.n; ++j) {
      if (s.body[i] == s.body[j]) continue;
      double dy = s.y[j] - s.y[i];
      if (periodic) dy -= 0.25 * std::nearbyint(dy / 0.25);
      const double dx = s.x[j] - s.x[i], dz = s.z[j] - s.z[i];
      const double ov = s.radius[i] + s.radius[j] - std::sqrt(dx * dx + dy * dy + dz * dz);
      out.worst_overlap = std::max(out.worst_overlap, ov);
    }
  return out;
}

TEST(DemStrew, OnAPeriodicBedClumpsLieAcrossTheSeamWithoutOverlappingThroughIt) {
  const Strewn p = strew_straw(true);
  const Strewn w = strew_straw(false);
  EXPECT_EQ(p.clumps, w.clumps);  // the same mass per area
  EXPECT_GT(p.clumps, 40u);
  EXPECT_GT(p.across, 4u);      // lying across the seam
  EXPECT_GT(p.near_seam, 12u);  // centres within a half-length of it
  EXPECT_LE(p.worst_overlap, 1e-12);
  // Walled: every clump inside the region, none near its sides.
  EXPECT_EQ(w.across, 0u);
  EXPECT_EQ(w.near_seam, 0u);
  EXPECT_LE(w.worst_overlap, 1e-12);
}

}  // namespace
}  // namespace tilth::dem
