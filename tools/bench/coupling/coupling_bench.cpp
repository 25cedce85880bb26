// Cost of the coupling at k = 1 (issue 4): the tine of scenes/tine_draft.yaml pulled at
// 1 m/s into its settled bed, (a) coupled: Bullet machine, LinkWalls exchange every DEM step,
// logging as a run does; (b) the DEM alone with the same mesh wall moved by the same
// prescribed motion (no Bullet, no exchange, no log). Both from the same settled bed, the
// same 1200 DEM steps (0.3 s: the tine enters 0.25 m). The difference is the coupling's
// cost. Needs the scene's bed file (made on first use, ~30 s).
//   bench_coupling [--benchmark_repetitions=3]
#include <benchmark/benchmark.h>

#include <memory>

#include "couple/bed_source.h"
#include "couple/link_walls.h"
#include "couple/simulation.h"
#include "dem/step.h"
#include "mbd/multibody.h"
#include "model/model.h"
#include "scene/spec.h"

namespace {

using namespace tilth;

constexpr int kSteps = 1200;

struct Fixture {
  model::Model model;
  std::unique_ptr<dem::State> bed;
  Fixture()
      : model(model::compile(
            scene::load_scene(std::string(TILTH_SOURCE_DIR) + "/scenes/tine_draft.yaml"))) {
    couple::BedReport report;
    bed = couple::obtain_bed(*model.bed, false, report);
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_CoupledK1(benchmark::State& st) {
  Fixture& f = fixture();
  for (auto _ : st) {
    st.PauseTiming();
    couple::Simulation sim(f.model, "", std::make_unique<dem::State>(*f.bed));
    st.ResumeTiming();
    sim.advance(kSteps * f.model.bed->dem->dt());
    benchmark::DoNotOptimize(sim.steps());
  }
  st.counters["s_per_step"] = benchmark::Counter(
      kSteps, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_PrescribedWall(benchmark::State& st) {
  Fixture& f = fixture();
  const dem::Model& dem = *f.model.bed->dem;
  const double v = f.model.scene.machine->hitch.speed;
  for (auto _ : st) {
    st.PauseTiming();
    dem::State s(*f.bed);
    couple::LinkWalls lw(f.model);
    // Where the links start: from a machine that has not stepped.
    mbd::Multibody machine(f.model);
    std::vector<mbd::LinkState> start;
    for (std::size_t i = 0; i < lw.count(); ++i) start.push_back(machine.link_state(lw.link(i)));
    st.ResumeTiming();
    for (int k = 1; k <= kSteps; ++k) {
      for (std::size_t i = 0; i < lw.count(); ++i) {
        Iso3 pose = start[i].pose;
        pose.translation().x() += v * k * dem.dt();
        lw.walls().bodies[i].wall.set_motion(pose, Vec3(v, 0, 0), Vec3::Zero());
      }
      dem::step(dem, s, &lw.walls());
    }
    benchmark::DoNotOptimize(s.n);
  }
  st.counters["s_per_step"] = benchmark::Counter(
      kSteps, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_PrescribedWall)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_CoupledK1)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
