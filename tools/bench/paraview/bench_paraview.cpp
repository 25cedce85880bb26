// Benchmark of output.paraview's particle file: a bed of n radius-10 mm spheres (20 mm
// lattice, 100 across, 20 deep, moving) with every field a bed with clumps and liquid has,
// built into a VtpPolyData and written (appended raw binary) to a folder on the disk that
// holds the outputs (argument 1, default /tmp), per iteration.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <string>

#include "couple/paraview_probe.h"

namespace {

using namespace tilth;

std::string g_folder = "/tmp";

const dem::State& bed(int n) {
  static std::map<int, dem::State> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  dem::State s;
  for (int i = 0; static_cast<int>(s.n) < n; ++i)
    for (int j = 0; j < 100 && static_cast<int>(s.n) < n; ++j)
      for (int k = 0; k < 20 && static_cast<int>(s.n) < n; ++k) {
        s.add_sphere(Vec3(0.02 * i, 0.02 * j, 0.02 * k), 0.01, 2300.0, 0);
        s.vx.back() = 0.001 * k;
      }
  s.liquid.assign(s.n, 0.0);
  return cache.emplace(n, std::move(s)).first->second;
}

void BM_ParticleFile(benchmark::State& st) {
  const dem::State& b = bed(static_cast<int>(st.range(0)));
  couple::ParticleFieldSet fields{{"soil", "steel"}, {}, false, true};
  couple::StartLayers layers;
  layers.remember(b);
  const std::string path = g_folder + "/bench_paraview_particles.vtp";
  for (auto _ : st) {
    post::VtpPolyData d = couple::particle_polydata(b, fields, layers, nullptr);
    post::write_vtp(path, d);
  }
  st.counters["MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  std::filesystem::remove(path);
}
BENCHMARK(BM_ParticleFile)
    ->Arg(100'000)
    ->Arg(600'000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (argc > 1) g_folder = argv[1];
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
