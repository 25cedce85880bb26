// Throughput of MeshWall::contacts for 100k spheres (r = 10 mm) against a tessellated
// ball of a few thousand triangles (every edge convex: the costly case), posed and moving.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include "dem/mesh/mesh_wall.h"

namespace {

using tilth::Vec3;
using namespace tilth::dem;

// UV sphere of radius r with nu x nv quads (two triangles each).
std::shared_ptr<const TriangleMesh> uv_ball(double r, int nu, int nv) {
  std::vector<double> v;
  std::vector<std::uint32_t> t;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double th = std::numbers::pi * j / nv, ph = 2 * std::numbers::pi * i / nu;
      v.push_back(r * std::sin(th) * std::cos(ph));
      v.push_back(r * std::sin(th) * std::sin(ph));
      v.push_back(r * std::cos(th));
    }
  auto id = [nu](int i, int j) { return static_cast<std::uint32_t>(j * nu + (i % nu)); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const std::uint32_t a = id(i, j), b = id(i, j + 1), c = id(i + 1, j + 1), d = id(i + 1, j);
      t.insert(t.end(), {a, b, c, a, c, d});
    }
  MeshBuildOptions o;
  o.weld_tolerance = 1e-9;  // poles
  return std::make_shared<const TriangleMesh>(v, t, o);
}

void BM_MeshContacts(benchmark::State& st) {
  auto mesh = uv_ball(0.2, static_cast<int>(st.range(0)), static_cast<int>(st.range(0)) / 2);
  MeshWall wall(mesh);
  tilth::Iso3 pose = tilth::Iso3::Identity();
  pose.linear() = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  pose.translation() = Vec3(0.1, 0.2, 0.3);
  wall.set_motion(pose, Vec3(0.83, 0, 0), Vec3(0, 18.85, 0));
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-0.25, 0.25);
  std::vector<Vec3> centres(100000);
  for (Vec3& c : centres) c = pose * Vec3(u(rng), u(rng), u(rng));
  MeshQueryScratch scratch;
  std::vector<MeshContact> out(16);
  std::size_t total = 0;
  for (auto _ : st) {
    for (const Vec3& c : centres) total += wall.contacts(c, 0.01, 0.0, scratch, out);
    benchmark::DoNotOptimize(total);
  }
  st.counters["triangles"] = static_cast<double>(mesh->num_triangles());
  st.counters["contacts_per_pass"] =
      static_cast<double>(total) / static_cast<double>(st.iterations());
  st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(centres.size()));
}
BENCHMARK(BM_MeshContacts)->Arg(32)->Arg(64)->Arg(96)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
