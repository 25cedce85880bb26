// Benchmark of the OSMesa renderer: a bed-like block of radius-10 mm spheres (20 mm jittered
// lattice, 100 across x 20 deep, length growing with the count), iso camera fitted to the
// 600k bed, coloured by starting depth layer; render plus PNG write per iteration.
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <filesystem>
#include <map>
#include <random>

#include "render/renderer.h"

namespace {

using namespace tilth::render;

struct Bed {
  std::vector<double> x, y, z;  // m, centres (n)
  std::vector<double> layer;    // starting depth layer 0..3 (n)
  std::vector<double> radius{0.010};
};

const Bed& bed(int n) {
  static std::map<int, Bed> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  Bed b;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> jitter(-0.002, 0.002);
  const int ny = 100, nz = 20;
  for (int i = 0; static_cast<int>(b.x.size()) < n; ++i)
    for (int j = 0; j < ny && static_cast<int>(b.x.size()) < n; ++j)
      for (int k = 0; k < nz && static_cast<int>(b.x.size()) < n; ++k) {
        b.x.push_back(0.02 * i + jitter(rng));
        b.y.push_back(0.02 * j - 1.0 + jitter(rng));
        b.z.push_back(-0.02 * k - 0.01 + jitter(rng));
        b.layer.push_back(static_cast<double>(k / 5));
      }
  return cache.emplace(n, std::move(b)).first->second;
}

Renderer& renderer() {
  static Renderer r;
  return r;
}

Frame bed_frame(int n, int w, int h) {
  const Bed& b = bed(n);
  Frame f;
  f.width = w;
  f.height = h;
  SphereSet s;
  s.x = b.x;
  s.y = b.y;
  s.z = b.z;
  s.radius = b.radius;
  s.scalar = b.layer;
  s.map = ColourMap::categorical;
  s.label = "start layer";
  s.category_names = {"0-100 mm", "100-200 mm", "200-300 mm", "300-400 mm"};
  f.spheres.push_back(s);
  BoxOutline bin;
  bin.lo = tilth::Vec3(-0.01, -1.01, -0.41);
  bin.hi = tilth::Vec3(6.01, 1.01, 0.1);
  f.boxes.push_back(bin);
  // Camera fitted to the 600k bed for every count, so the view stays the same.
  Frame full = f;
  const Bed& big = bed(600000);
  full.spheres[0].x = big.x;
  full.spheres[0].y = big.y;
  full.spheres[0].z = big.z;
  f.camera = camera_preset(CameraPreset::iso, content_bounds(full), double(w) / h);
  f.overlay.text = time_label(1.25);
  return f;
}

void run(benchmark::State& state, int n, int w, int h) {
  const Frame f = bed_frame(n, w, h);
  const auto path = std::filesystem::temp_directory_path() /
                    ("tilth_bench_render_" + std::to_string(::getpid()) + ".png");
  double prep = 0, gl = 0, img = 0;
  for (auto _ : state) {
    renderer().render_png(f, path);
    const RenderStats& st = renderer().last_stats();
    prep += st.prepare_s;
    gl += st.gl_s;
    img += st.image_s;
  }
  const double it = static_cast<double>(state.iterations());
  state.counters["prepare_ms"] = 1e3 * prep / it;
  state.counters["gl_ms"] = 1e3 * gl / it;
  state.counters["image_ms"] = 1e3 * img / it;
  state.counters["sprites"] = static_cast<double>(renderer().last_stats().sprites);
  state.counters["quads"] = static_cast<double>(renderer().last_stats().quads);
  state.counters["png_MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  std::filesystem::remove(path);
}

void BM_Bed600k_1080p(benchmark::State& state) { run(state, 600000, 1920, 1080); }
void BM_Particles_1080p(benchmark::State& state) {
  run(state, static_cast<int>(state.range(0)), 1920, 1080);
}
void BM_Pixels_600k(benchmark::State& state) {
  run(state, 600000, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
}

BENCHMARK(BM_Bed600k_1080p)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK(BM_Particles_1080p)
    ->Arg(100000)
    ->Arg(300000)
    ->Arg(600000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);
BENCHMARK(BM_Pixels_600k)
    ->Args({960, 540})
    ->Args({1920, 1080})
    ->Args({3840, 2160})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
