// A tine held at its working depth and pulled through a settled bed: the draft must not
// depend on the coupling interval k (Bullet every k DEM steps) while k is small (issue 4).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "couple/bed_source.h"
#include "couple/simulation.h"
#include "support/scene_fixture.h"

namespace tilth {
namespace {

using testing::TempDir;

// A 1.2 m strip of the M1 soil (no bulk-density adjustment) and the 100 mm tine of
// models/rigs/tine.urdf, held, entering the bin from outside at 1 m/s.
std::string tine_scene() {
  return fmt::format(R"(
time: {{end: 1.0 s, coupling: 1}}
bed:
  dt: 2.5e-4 s
{m1}  bin: {{size: [1.2 m, 0.4 m, 0.3 m], material: steel}}
  fill: {{material: soil, radius: 10 mm, height: 0.2 m, settle: {{max_time: 0.6 s}}}}
machine:
  urdf: {urdf}
  position: [-0.02 m, 0.2 m, 0.5 m]
  contacts: {{tine: {{material: steel}}}}
  hitch: {{speed: 1 m/s, vertical: held}}
output: {{log_every: 5 ms}}
)",
                     fmt::arg("m1", testing::kM1SoilAndSteel),
                     fmt::arg("urdf", testing::source_dir() + "/models/rigs/tine.urdf"));
}

struct Series {
  std::vector<double> t, draft;
  double mean() const {
    double s = 0.0;
    for (double d : draft) s += d;
    return s / static_cast<double>(draft.size());
  }
};

// Standard error of the mean of a correlated signal by batch means (Flyvbjerg & Petersen
// 1989): the residuals about a straight-line fit (the draft still grows slowly as the soil
// ahead of the tine builds up; the trend is the same for every k and must not count as
// noise) cut into batches longer than the correlation time; SEM = sd(batch means)/sqrt(n).
double batch_sem(const Series& s, std::size_t batch) {
  const std::size_t n = s.t.size();
  double tm = 0.0, dm = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    tm += s.t[i];
    dm += s.draft[i];
  }
  tm /= static_cast<double>(n);
  dm /= static_cast<double>(n);
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (s.t[i] - tm) * (s.draft[i] - dm);
    sxx += (s.t[i] - tm) * (s.t[i] - tm);
  }
  const double slope = sxy / sxx;
  std::vector<double> means;
  for (std::size_t b = 0; (b + 1) * batch <= n; ++b) {
    double m = 0.0;
    for (std::size_t i = b * batch; i < (b + 1) * batch; ++i)
      m += s.draft[i] - dm - slope * (s.t[i] - tm);
    means.push_back(m / static_cast<double>(batch));
  }
  double ss = 0.0;
  for (double m : means) ss += m * m;  // the residuals' batch means have mean zero
  const auto nb = static_cast<double>(means.size());
  return std::sqrt(ss / (nb - 1.0) / nb);
}

// The tine's motion is prescribed (held hitch at constant speed), so k only changes how
// often Bullet reads the soil (docs/physics-coupling.md); the means for k = 1 and 4 must
// agree within the statistical uncertainty of comparing two means of this signal (k = 2, once
// run here too, lies between them: its run was a third of the test's time).
TEST(TineCoupling, DraftDoesNotDependOnTheCouplingIntervalWhenItIsSmall) {
  TempDir dir;
  std::string path = dir.write("s.yaml", tine_scene());
  model::Model probe = testing::compile_scene(path);
  couple::BedReport report;
  auto settled = couple::prepare_bed(*probe.bed, report);
  const double surface = couple::surface_height(*settled);
  const double depth = 0.08;
  // Steady part: the tine 0.3 m into the bed (about four depths: the failure wedge is
  // formed) until 0.25 m before the far wall (the soil ahead does not reach the wall yet).
  const double t0 = 0.32, t1 = 0.97;
  std::vector<Series> runs;
  for (int k : {1, 4}) {
    model::Model m = testing::compile_scene(
        path, {{"time.coupling", std::to_string(k)},
               {"machine.position.2", fmt::format("{} m", surface - depth)}});
    couple::Simulation sim(m, "", std::make_unique<dem::State>(*settled));
    Series s;
    sim.on_row = [&](const std::vector<double>& row) {
      if (row[0] < t0 - 1e-9 || row[0] > t1 + 1e-9) return;
      s.t.push_back(row[0]);
      s.draft.push_back(sim.machine().hitch_draft());
    };
    sim.advance(t1);
    EXPECT_EQ(sim.bed().removed, 0u) << "k = " << k;
    runs.push_back(s);
  }
  // Batches of 10 rows (50 ms, 50 mm of travel, 2.5 particle diameters): the draft's
  // autocorrelation falls below 0.3 within 25 ms (measured on this bed).
  const double sem = batch_sem(runs[0], 10);
  // Two means, each with this standard error, differ by less than 3 sqrt(2) SEM unless k
  // changes the draft (3 standard errors of a difference: a false alarm 3 times in 1000).
  const double tol = 3.0 * std::sqrt(2.0) * sem;
  fmt::print(
      "tine at {:.0f} mm depth, surface {:.4f} m, {} particles; draft over {:.2f} .. {:.2f} s\n",
      depth * 1e3, surface, settled->n, t0, t1);
  for (std::size_t i = 0; i < runs.size(); ++i)
    fmt::print("k = {}: mean draft {:.2f} N ({} rows)\n", i == 0 ? 1 : 4, runs[i].mean(),
               runs[i].draft.size());
  fmt::print("k = 1: standard error of the mean {:.2f} N; tolerance 3 sqrt(2) SEM = {:.2f} N\n",
             sem, tol);
  ASSERT_GT(runs[0].mean(), 10.0 * sem) << "the tine must meet a measurable draft";
  for (std::size_t i = 1; i < runs.size(); ++i)
    EXPECT_NEAR(runs[i].mean(), runs[0].mean(), tol) << "k = 4";
}

}  // namespace
}  // namespace tilth
