// output.regions (couple/region_mass.h): the mass whose centres lie in a box, the box fixed in
// space or carried by a link; from a scene, the log's region.NAME.mass column.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "couple/bed_source.h"
#include "couple/region_mass.h"
#include "couple/simulation.h"
#include "support/scene_fixture.h"

namespace tilth {
namespace {

dem::State three_particles() {
  dem::State s;
  const double xs[] = {0.0, 1.0, 2.0}, masses[] = {1.0, 2.0, 4.0};
  s.n = 3;
  for (std::size_t i = 0; i < 3; ++i) {
    s.x.push_back(xs[i]);
    s.y.push_back(0.0);
    s.z.push_back(0.0);
    s.mass.push_back(masses[i]);
  }
  return s;
}

TEST(RegionMass, CountsTheCentresInsideTheBoxInItsOwnFrame) {
  const dem::State s = three_particles();
  const dem::Box box{Vec3(-0.5, -0.5, -0.5), Vec3(1.5, 0.5, 0.5)};
  EXPECT_DOUBLE_EQ(couple::mass_in_box(s, Iso3::Identity(), box), 3.0);
  // A frame turned a quarter about z and moved to x = 2: the world's x axis is the box's -y,
  // so in it the particles sit at y = 2, 1, 0; the same box (|y| <= 0.5 there) holds only
  // the third one.
  Iso3 frame = Iso3::Identity();
  frame.translate(Vec3(2.0, 0.0, 0.0));
  frame.rotate(Eigen::AngleAxisd(0.5 * M_PI, Vec3::UnitZ()));
  EXPECT_DOUBLE_EQ(couple::mass_in_box(s, frame.inverse(), box), 4.0);
  const dem::Box long_y{Vec3(-0.5, -0.5, -0.5), Vec3(0.5, 2.5, 0.5)};
  EXPECT_DOUBLE_EQ(couple::mass_in_box(s, frame.inverse(), long_y), 7.0);
}

// The M3 small beam (82 mm along x, 6.9 mm across, on the supports) and its loading nose:
// one box about the whole beam fixed in space, the same box carried by the nose (its
// coordinates then in the nose's frame).
TEST(RegionMass, SceneLogsTheMassInAFixedAndInACarriedBox) {
  const std::string box = "box: {lo: [-45 mm, -5 mm, -1 mm], hi: [45 mm, 5 mm, 8 mm]}";
  model::Model m = testing::compile_m3_small_beam(
      {{"time.end", "0.2 ms"},
       {"output.regions", "{beam: {" + box + "}, on_nose: {" + box + ", link: nose}}"}});
  couple::BedReport report;
  auto bed = couple::prepare_bed(*m.bed, report);
  couple::Simulation sim(m, "", std::move(bed));
  std::vector<std::vector<double>> rows;
  sim.on_row = [&](const std::vector<double>& row) { rows.push_back(row); };
  sim.advance(m.scene.time.end);
  const std::vector<std::string> cols = sim.columns();
  std::size_t beam = 0, on_nose = 0;
  for (std::size_t c = 0; c < cols.size(); ++c) {
    if (cols[c] == "region.beam.mass") beam = c;
    if (cols[c] == "region.on_nose.mass") on_nose = c;
  }
  ASSERT_GT(beam, 0u);
  ASSERT_GT(on_nose, 0u);
  ASSERT_FALSE(rows.empty());
  const dem::State& s = sim.bed();
  double total = 0.0, under_nose = 0.0;
  const mbd::LinkState nose = sim.machine().link_state(m.machine.find_link("nose"));
  ASSERT_TRUE(nose.pose.linear().isIdentity(1e-12)) << "the nose's frame is only moved";
  const Vec3 o = nose.pose.translation();
  ASSERT_GT(std::abs(o.z()), 1e-3) << "a frame away from the world's, or the test shows nothing";
  for (std::size_t i = 0; i < s.n; ++i) {
    total += s.mass[i];
    const Vec3 p = Vec3(s.x[i], s.y[i], s.z[i]) - o;
    if (std::abs(p.x()) <= 0.045 && std::abs(p.y()) <= 0.005 && p.z() >= -0.001 && p.z() <= 0.008)
      under_nose += s.mass[i];
  }
  EXPECT_DOUBLE_EQ(rows.back()[beam], total) << "the whole beam is in the fixed box";
  EXPECT_DOUBLE_EQ(rows.back()[on_nose], under_nose) << "the box moved with the nose";
  EXPECT_LT(rows.back()[on_nose], total);
}

TEST(RegionMass, RefusedWithAnUnknownLinkOrAnEmptyBox) {
  auto message = [](const std::vector<scene::Override>& o) -> std::string {
    try {
      testing::compile_m3_small_beam(o);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message({{"output.regions",
                      "{r: {box: {lo: [0, 0, 0], hi: [1 mm, 1 mm, 1 mm]}, link: no_such_link}}"}})
                .find("no_such_link"),
            std::string::npos);
  EXPECT_NE(message({{"output.regions", "{r: {box: {lo: [0, 0, 0], hi: [1 mm, 0, 1 mm]}}}"}})
                .find("must be above lo"),
            std::string::npos);
}

}  // namespace
}  // namespace tilth
