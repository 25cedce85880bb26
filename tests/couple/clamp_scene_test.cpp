// bed.clamps from a scene (couple/clamps.h): a small bonded straw on the three-point rig with
// both ends clamped to the loading nose, the nose moved by its drive: the held rings move
// exactly with the nose, the clamps' reaction is what the nose's drive carries beyond its
// own load, and a clamp that holds nothing, holds a clump or names no link is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/error.h"
#include "couple/bed_source.h"
#include "couple/simulation.h"
#include "support/scene_fixture.h"

namespace tilth {
namespace {

// The small beam's rings lie 2 mm apart from x = -40 to 40 mm; each clamp holds the two
// outermost rings (12 spheres) of one end.
std::string clamps(const std::string& link) {
  const std::string l = link.empty() ? "" : ", link: " + link;
  return fmt::format(
      "{{left: {{region: {{lo: [-41 mm, -5 mm, -2 mm], hi: [-37 mm, 5 mm, 9 mm]}}{0}}}, "
      "right: {{region: {{lo: [37 mm, -5 mm, -2 mm], hi: [41 mm, 5 mm, 9 mm]}}{0}}}}}",
      l);
}

// The nose driven down at 20 mm/s for 4 ms (0.08 mm: it stays clear of the straw, 0.1 mm
// below it at the start; its joint's limit keeps it from rising), Bullet every DEM step (so
// each of its steps sees the reaction of the step just taken), with or without the clamps.
model::Model nose_lift(bool clamped) {
  std::vector<scene::Override> o = {{"nose_speed", "20 mm/s"},
                                    {"time.end", "4 ms"},
                                    {"time.coupling", "1"},
                                    {"output.log_every", "0.5 ms"}};
  if (clamped) o.push_back({"bed.clamps", clamps("nose")});
  return testing::compile_m3_small_beam(o);
}

std::size_t column(const std::vector<std::string>& cols, const std::string& name) {
  for (std::size_t i = 0; i < cols.size(); ++i)
    if (cols[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

struct Lift {
  std::vector<std::vector<double>> rows;
  std::vector<std::string> cols;
  std::vector<double> z0, z1;  // held spheres' z at the start and the end (clamped runs)
  double nose0 = 0.0, nose1 = 0.0;
  std::size_t held = 0;
};

Lift run_lift(bool clamped) {
  model::Model m = nose_lift(clamped);
  couple::BedReport report;
  auto bed = couple::prepare_bed(*m.bed, report);
  couple::Simulation sim(m, "", std::move(bed));
  Lift out;
  out.cols = sim.columns();
  sim.on_row = [&](const std::vector<double>& row) { out.rows.push_back(row); };
  auto held_z = [&](std::vector<double>& z) {
    for (std::size_t c = 0; c < sim.clamps()->count(); ++c)
      for (std::uint32_t id : sim.clamps()->clamp(c).ids())
        for (std::size_t i = 0; i < sim.bed().n; ++i)
          if (sim.bed().id[i] == id) z.push_back(sim.bed().z[i]);
  };
  const int nose = m.machine.find_joint("nose");
  out.nose0 = sim.machine().joint_position(nose);
  if (clamped) {
    for (std::size_t c = 0; c < sim.clamps()->count(); ++c)
      out.held += sim.clamps()->clamp(c).size();
    held_z(out.z0);
  }
  sim.advance(m.scene.time.end);
  out.nose1 = sim.machine().joint_position(nose);
  if (clamped) held_z(out.z1);
  return out;
}

TEST(ClampScene, EndsHeldByTheNoseMoveWithItAndItsDriveCarriesTheStraw) {
  const Lift held = run_lift(true), free = run_lift(false);
  ASSERT_EQ(held.held, 24u) << "two rings of 6 at each end";
  // The nose's joint runs downward: its position is its travel down.
  const double travel = held.nose1 - held.nose0;
  EXPECT_NEAR(travel, 0.08e-3, 0.008e-3) << "20 mm/s for 4 ms";
  ASSERT_EQ(held.z1.size(), held.z0.size());
  for (std::size_t k = 0; k < held.z0.size(); ++k)
    EXPECT_NEAR(held.z1[k] - held.z0[k], -travel, 1e-9) << "held sphere " << k;
  // Row by row, the drive's extra effort is the clamps' pull on the nose. The drive holds the
  // speed along the joint's axis (-z): effort + F_ext . axis + weight . axis = 0, so a pull
  // fz (down, along the axis: F_ext . axis = -fz) changes the effort by fz.
  const std::size_t fz_l = column(held.cols, "clamp.left.fz");
  const std::size_t fz_r = column(held.cols, "clamp.right.fz");
  const std::size_t drive = column(held.cols, "nose.force");
  ASSERT_EQ(held.rows.size(), free.rows.size());
  double largest = 0.0, worst = 0.0;
  for (std::size_t r = 1; r < held.rows.size(); ++r) {
    const double pull = held.rows[r][fz_l] + held.rows[r][fz_r];
    const double extra = held.rows[r][drive] - free.rows[r][drive];
    EXPECT_NEAR(extra, pull, 1e-6 * std::abs(held.rows[r][drive]) + 1e-9)
        << "t = " << held.rows[r][0];
    largest = std::max(largest, std::abs(pull));
    worst = std::max(worst, std::abs(extra - pull));
  }
  // The ends pressed down past the supports (30 mm in from them) bend the straw over them:
  // its pull on the clamps is upward, many times its 2.4 mN weight.
  EXPECT_GT(largest, 0.01) << "a pull large enough to see in the drive";
  std::printf("clamped straw: largest pull %.4e N, largest drive mismatch %.3e N\n", largest,
              worst);
}

TEST(ClampScene, RefusedWhenItHoldsNothingOrNamesNoLink) {
  auto message = [](const std::vector<scene::Override>& o) -> std::string {
    try {
      model::Model m = testing::compile_m3_small_beam(o);
      couple::BedReport report;
      auto bed = couple::prepare_bed(*m.bed, report);
      couple::Simulation sim(m, "", std::move(bed));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message({{"bed.clamps",
                      "{c: {region: {lo: [1 mm, 1 mm, 20 mm], hi: [2 mm, 2 mm, "
                      "21 mm]}}}"}})
                .find("would hold nothing"),
            std::string::npos);
  EXPECT_NE(message({{"bed.clamps", clamps("no_such_link")}}).find("no_such_link"),
            std::string::npos);
  EXPECT_NE(message({{"bed.clamps",
                      "{c: {region: {lo: [1 mm, 1 mm, 1 mm], hi: [0 mm, 2 mm, "
                      "2 mm]}}}"}})
                .find("above lo"),
            std::string::npos);
}

}  // namespace
}  // namespace tilth
