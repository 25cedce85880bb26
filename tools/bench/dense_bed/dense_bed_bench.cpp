// Dense-bed benchmark, tilth's side: the shared jittered lattice in the 1.4 x 1.4 m bin,
// M1 soil-soil parameters, settle N steps, time M steps; prints particle-steps per second
// and bytes per particle. A plain timed program (whole-run timing, not a micro-kernel).
//   dense_bed_bench [--settle N] [--timed M] [--threads T] [--skin S_IN_RADII]
//                   [--save-bed FILE] [--load-bed FILE]   (reuse a settled bed: no settling)
#include <omp.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>

#include "common/dense_bed_lattice.h"
#include "dem/bed.h"
#include "dem/model.h"
#include "dem/state.h"
#include "dem/step.h"

using namespace tilth;

int main(int argc, char** argv) {
  const bench::DenseBedParams p;
  int settle = p.settle_steps, timed = p.timed_steps, threads = 2;
  double skin_radii = 0.2;  // Verlet skin in radii (0.15 .. 0.5 measured within 3 %)
  std::string save_path, load_path;
  for (int a = 1; a + 1 < argc; a += 2) {
    if (!std::strcmp(argv[a], "--settle"))
      settle = std::atoi(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--timed"))
      timed = std::atoi(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--threads"))
      threads = std::atoi(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--skin"))
      skin_radii = std::atof(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--save-bed"))
      save_path = argv[a + 1];
    else if (!std::strcmp(argv[a], "--load-bed"))
      load_path = argv[a + 1];
    else {
      std::fprintf(stderr, "unknown option %s\n", argv[a]);
      return 2;
    }
  }
  omp_set_num_threads(threads);

  dem::ModelSpec spec;
  spec.materials.push_back({"soil", p.density, p.shear_modulus, p.poisson});
  spec.pairs.push_back({0, 0, {p.restitution, p.friction, p.rolling_friction}});
  spec.gravity = Vec3(0, 0, -p.gravity);
  spec.dt = p.dt;
  spec.domain = {Vec3(0, 0, 0), Vec3(p.box_x, p.box_y, p.box_z)};
  dem::add_box_walls(spec, spec.domain, 0, false);
  spec.rolling = dem::RollingModel::kConstantTorque;
  spec.skin = skin_radii * p.radius;
  const dem::Model model(spec);

  dem::State s;
  if (!load_path.empty()) {
    s = dem::load_bed(load_path);
    settle = 0;
  } else {
    const auto pos = bench::dense_bed_positions(p);
    s.reserve(pos.size());
    for (const auto& q : pos) s.add_sphere(Vec3(q[0], q[1], q[2]), p.radius, p.density, 0);
  }

  auto now = [] { return std::chrono::steady_clock::now(); };
  const auto t0 = now();
  dem::advance(model, s, static_cast<std::uint64_t>(settle));
  const auto t1 = now();
  if (!save_path.empty()) dem::save_bed(s, save_path);
  const std::uint64_t builds0 = s.nl.builds;
  const std::clock_t c1 = std::clock();
  dem::advance(model, s, static_cast<std::uint64_t>(timed));
  const std::clock_t c2 = std::clock();
  const auto t2 = now();
  const double cpu_s = static_cast<double>(c2 - c1) / CLOCKS_PER_SEC;
  const double settle_s = std::chrono::duration<double>(t1 - t0).count();
  const double timed_s = std::chrono::duration<double>(t2 - t1).count();
  const double rate = static_cast<double>(s.n) * timed / timed_s;
  std::size_t contacts = 0;
  for (std::size_t k = 0; k < s.nl.pairs; ++k)
    contacts += (s.nl.sx[k] != 0.0 || s.nl.sy[k] != 0.0 || s.nl.sz[k] != 0.0);
  double zmax = 0.0;
  for (std::size_t i = 0; i < s.n; ++i) zmax = std::max(zmax, s.z[i] + s.radius[i]);
  std::printf("tilth dense bed: %zu particles, %d threads, skin %.3g r\n", s.n, threads,
              skin_radii);
  std::printf("settle: %d steps in %.2f s; timed: %d steps in %.3f s (%llu rebuilds)\n", settle,
              settle_s, timed, timed_s, static_cast<unsigned long long>(s.nl.builds - builds0));
  std::printf("particle-steps/s: %.4g (wall clock)\n", rate);
  std::printf("CPU time of the timed steps: %.3f s (all threads; %.4g particle-steps per CPU-s)\n",
              cpu_s, static_cast<double>(s.n) * timed / cpu_s);
  std::printf("bytes/particle: %.1f\n", static_cast<double>(s.bytes()) / static_cast<double>(s.n));
  std::printf(
      "pairs in list/particle: %.2f, sliding-history contacts/particle: %.2f, "
      "bed top %.4f m, kinetic energy %.4g J, removed %llu\n",
      static_cast<double>(s.nl.pairs) / static_cast<double>(s.n),
      static_cast<double>(contacts) / static_cast<double>(s.n), zmax, s.kinetic_energy(),
      static_cast<unsigned long long>(s.removed));
  // FNV-1a over the bytes of positions and velocities: equal when two builds give bitwise
  // the same trajectory (checks that an optimisation kept the physics).
  std::uint64_t hash = 1469598103934665603ULL;
  for (const auto* v : {&s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz, &s.wx, &s.wy, &s.wz})
    for (double d : *v) {
      unsigned char bytes[sizeof d];
      std::memcpy(bytes, &d, sizeof d);
      for (unsigned char c : bytes) hash = (hash ^ c) * 1099511628211ULL;
    }
  std::printf("bed top %.9f m, kinetic energy %.9g J, state hash %016llx\n", zmax,
              s.kinetic_energy(), static_cast<unsigned long long>(hash));
  const double full = 613552.0 * 80000.0 / rate;
  std::printf("projected M1 bin (613,552 x 80,000 steps): %.0f s (%.2f h)\n", full, full / 3600);
  return 0;
}
