// What coarse graining keeps of the angle of repose, on heaps large enough for the angle to
// be the bulk's: the lifted-tube heap of tests/dem/repose_test.cpp (M1 soil on a steel
// floor, dem/bed/repose.h) with the tube's width and fill height given, so that the same
// heap can be made of spheres of several sizes (docs/physics.md, "Coarse graining").
//   repose_scale RADIUS_MM HALF_WIDTH_M FILL_HEIGHT_M SEED [edem]
// Prints one JSON line: the sphere count, the angle, the rest reached, the wall time.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "dem/bed/repose.h"

int main(int argc, char** argv) {
  using namespace tilth;
  using namespace tilth::dem;
  if (argc < 5) {
    std::fprintf(stderr, "usage: repose_scale RADIUS_MM HALF_WIDTH_M FILL_HEIGHT_M SEED [edem]\n");
    return 2;
  }
  const double r = std::atof(argv[1]) * 1e-3;
  HeapSpec h;
  h.radius = r;
  h.half_width = std::atof(argv[2]);
  h.fill_height = std::atof(argv[3]);
  h.seed = std::strtoull(argv[4], nullptr, 10);
  h.model.rolling = argc > 5 && std::string(argv[5]) == "edem" ? RollingModel::kEdem
                                                               : RollingModel::kConstantTorque;
  h.model.materials.push_back({"soil", 2300, 1.0e6, 0.38});
  h.model.pairs.push_back({0, 0, {0.37, 0.44, 0.12}});
  // 0.2 T_R; T_R = 0.8026 ms for R = 5 mm and proportional to R.
  h.model.dt = 0.2 * 0.8026e-3 * (r / 0.005);
  h.model.domain = {Vec3(-1.5, -1.5, -0.01), Vec3(1.5, 1.5, 1.5)};
  h.model.materials.push_back({"steel", 7861, 7.9e10, 0.30});
  h.model.pairs.push_back({0, 1, {0.25, 0.81, 0.22}});
  h.model.pairs.push_back({1, 1, {0.5, 0.5, 0.0}});
  h.model.planes.push_back({"floor", Vec3::Zero(), Vec3::UnitZ(), 1});
  const auto t0 = std::chrono::steady_clock::now();
  const HeapResult res = measure_repose(h);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "{\"radius_mm\": %g, \"half_width_m\": %g, \"fill_height_m\": %g, \"seed\": %llu, "
      "\"spheres\": %zu, \"angle_deg\": %.3f, \"flank_rings\": %d, \"heap_radius_m\": %.4f, "
      "\"rested\": %s, \"ke_per_sphere_J\": %.3g, \"wall_s\": %.1f}\n",
      r * 1e3, h.half_width, h.fill_height, static_cast<unsigned long long>(h.seed), res.spheres,
      res.angle_deg, res.flank_rings, res.heap_radius, res.rested ? "true" : "false",
      res.kinetic_energy / static_cast<double>(res.spheres), wall);
  return 0;
}
