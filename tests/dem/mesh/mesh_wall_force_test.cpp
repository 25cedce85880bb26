// Mesh walls in the DEM step: an impact on a triangulated plane (at a vertex, on an edge)
// gives the same force history as on the analytic plane; a moving mesh's velocity enters
// the contact; the mesh's wrench balances the particle's weight.
#include <omp.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "dem/bed/bed.h"
#include "dem/mesh/mesh_walls.h"
#include "dem/model.h"
#include "dem/state.h"
#include "dem/step.h"
#include "mesh/mesh_fixtures.h"
#include "test_scene.h"

namespace tilth::dem {
namespace {

// Square [-a, a]^2 in z = 0 as n x n cells split along alternating diagonals, normal +z.
std::shared_ptr<const TriangleMesh> plane_mesh(int n, double a) {
  std::vector<double> v;
  std::vector<std::uint32_t> t;
  const double h = 2 * a / n;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) v.insert(v.end(), {-a + i * h, -a + j * h, 0.0});
  auto id = [n](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto p = id(i, j), q = id(i + 1, j), r = id(i + 1, j + 1), s = id(i, j + 1);
      if ((i + j) % 2 == 0)
        t.insert(t.end(), {p, q, r, p, r, s});
      else
        t.insert(t.end(), {p, q, s, q, r, s});
    }
  return std::make_shared<const TriangleMesh>(v, t);
}

constexpr double kR = 0.01;

// Oblique impact (vx, vz) aimed at (x_hit, y_hit) on z = 0; returns (fx, fz) per step.
std::vector<double> impact(bool mesh, double x_hit, double y_hit, double vx) {
  ModelSpec spec = test::one_material(1.0e6, 0.38, 2300, 0.5, 0.4, 0.1, 2e-5);
  if (!mesh) spec.planes.push_back({"floor", Vec3::Zero(), Vec3::UnitZ(), 0});
  Model model(spec);
  State s;
  const double vz = -0.5, z0 = kR + 1e-4;
  const double t_hit = 1e-4 / 0.5;
  s.add_sphere(Vec3(x_hit - vx * t_hit, y_hit, z0), kR, 2300, 0, Vec3(vx, 0, vz), Vec3(0, 0, 20));
  MeshWalls walls;
  if (mesh) walls.add(plane_mesh(8, 0.2), 0);
  std::vector<double> out;
  for (int k = 0; k < 600; ++k) {
    step(model, s, mesh ? &walls : nullptr);
    out.push_back(s.fx[0]);
    out.push_back(s.fz[0]);
    out.push_back(s.ty[0]);
  }
  return out;
}

double max_abs(const std::vector<double>& a) {
  double m = 0;
  for (double x : a) m = std::max(m, std::fabs(x));
  return m;
}

// A sphere of the soft test material driven into a floor at `speed`: the deepest d / R it
// reaches (2000 steps of 2 us), whether it was thrown back, and the error if the run stopped.
struct DeepImpact {
  double deepest = 0.0;
  bool thrown_back = false;
  std::string error;
  std::uint64_t held_steps = 0;
  double held_deepest = 0.0;
};

DeepImpact deep_impact(bool mesh, double speed) {
  ModelSpec spec = test::one_material(1.0e6, 0.38, 2300, 0.5, 0.4, 0.1, 2e-6);
  spec.max_overlap_fraction = 1.0;
  spec.max_speed = 100.0;
  if (!mesh) spec.planes.push_back({"floor", Vec3::Zero(), Vec3::UnitZ(), 0});
  Model model(spec);
  State s;
  s.add_sphere(Vec3(0.01, 0.02, kR + 1e-4), kR, 2300, 0, Vec3(0, 0, -speed));
  MeshWalls walls;
  if (mesh) walls.add(plane_mesh(8, 0.2), 0, Vec3::Zero(), "the test floor");
  DeepImpact r;
  try {
    for (int k = 0; k < 2000; ++k) {
      step(model, s, mesh ? &walls : nullptr);
      r.deepest = std::max(r.deepest, 2.0 * s.max_overlap_fraction);
    }
    r.thrown_back = s.vz[0] > 0.0 && s.z[0] > 0.0;
  } catch (const NumericalError& e) {
    r.error = e.what();
  }
  if (mesh) {
    r.held_steps = walls.bodies[0].held_steps;
    r.held_deepest = walls.bodies[0].held_deepest;
  }
  return r;
}

// How deep a sphere of the soft test material gets into a floor at 25 m/s: 1.3 R. Its
// centre crosses the face; the mesh holds it there (mesh_contact.h "Held patches": the face
// it touched stays a contact while the centre is less than R behind it), so it feels the
// analytic plane's force all the way and is thrown back the same.
TEST(DemMeshWall, AMeshFaceHoldsASpherePastItsCentreAsTheAnalyticPlaneDoes) {
  const DeepImpact plane = deep_impact(false, 25.0), mesh = deep_impact(true, 25.0);
  std::printf("25 m/s: deepest d/R plane %.6f, mesh %.6f (held %llu steps, deepest %.6f)\n",
              plane.deepest, mesh.deepest, static_cast<unsigned long long>(mesh.held_steps),
              mesh.held_deepest);
  ASSERT_TRUE(plane.error.empty()) << plane.error;
  ASSERT_TRUE(mesh.error.empty()) << mesh.error;
  EXPECT_GT(plane.deepest, 1.2) << "the sphere sinks past its radius";
  EXPECT_NEAR(mesh.deepest, plane.deepest, 1e-9 * plane.deepest);
  EXPECT_TRUE(plane.thrown_back);
  EXPECT_TRUE(mesh.thrown_back) << "held, not passed through";
  EXPECT_GT(mesh.held_steps, 0u);
  EXPECT_NEAR(mesh.held_deepest, mesh.deepest, 1e-9);
}

// At 45 m/s the same sphere would reach about 2.1 R: past 1.8 R (0.9 of its diameter) the
// step stops with a diagnosis instead of letting the held sphere reach R behind the face,
// where the hold ends and it would pass through. The analytic plane lets it through (bound 1).
TEST(DemMeshWall, SphereAboutToPassThroughAMeshFaceStopsTheRun) {
  const DeepImpact mesh = deep_impact(true, 45.0);
  std::printf("45 m/s: mesh stopped after d/R %.4f: %s\n", mesh.deepest, mesh.error.c_str());
  ASSERT_FALSE(mesh.error.empty()) << "went through the mesh, deepest d/R " << mesh.deepest;
  // The message names the particle (id, material, kind, radius), the part and the point.
  EXPECT_NE(mesh.error.find("particle 0 (m, sphere, radius 10 mm)"), std::string::npos)
      << mesh.error;
  EXPECT_NE(mesh.error.find("of its radius into the test floor"), std::string::npos) << mesh.error;
  EXPECT_NE(mesh.error.find("contact point (0.01, 0.02, "), std::string::npos) << mesh.error;
  EXPECT_NE(mesh.error.find("the part holds a sphere pushed past its surface"), std::string::npos)
      << mesh.error;
  EXPECT_LE(mesh.deepest, 1.8);
  EXPECT_GT(mesh.deepest, 1.6);
}

// A sphere driven at 25 m/s onto a convex edge of a box (the line x = 0.1, z = 0 of the
// block [-0.1, 0.1] x [-0.1, 0.1] x [-0.2, 0]), along the edge's bisector: its centre
// crosses the edge into the block; the edge it touched holds it by the faces around it
// (the top and the side), which push it back out, and it leaves on the side it came from.
TEST(DemMeshWall, AnEdgeHoldsASphereDrivenOverItByTheFacesAroundIt) {
  ModelSpec spec = test::one_material(1.0e6, 0.38, 2300, 0.5, 0.4, 0.1, 2e-6);
  spec.max_speed = 100.0;
  Model model(spec);
  State s;
  const Vec3 out = Vec3(1, 0, 1).normalized();  // the edge's bisector
  const Vec3 edge(0.1, 0.02, 0.0);
  s.add_sphere(edge + (kR + 1e-4) * out, kR, 2300, 0, -25.0 * out);
  MeshWalls walls;
  const test::MeshArrays block = test::box(Vec3(-0.1, -0.1, -0.2), Vec3(0.1, 0.1, 0.0), false);
  walls.add(std::make_shared<const TriangleMesh>(block.v, block.t), 0, Vec3::Zero(), "the block");
  double deepest = 0.0, closest = 1.0;
  for (int k = 0; k < 2000; ++k) {
    ASSERT_NO_THROW(step(model, s, &walls)) << "at step " << k;
    deepest = std::max(deepest, 2.0 * s.max_overlap_fraction);
    closest = std::min(closest, (Vec3(s.x[0], s.y[0], s.z[0]) - edge).dot(out));
  }
  std::printf(
      "edge at 25 m/s: deepest d/R %.4f, centre %.3g mm past the edge line, "
      "held %llu steps\n",
      deepest, -1e3 * closest, static_cast<unsigned long long>(walls.bodies[0].held_steps));
  EXPECT_LT(closest, 0.0) << "the centre crossed the edge";
  EXPECT_GT(walls.bodies[0].held_steps, 0u);
  EXPECT_GT((Vec3(s.vx[0], s.vy[0], s.vz[0])).dot(out), 0.0) << "thrown back out";
  EXPECT_GT((Vec3(s.x[0], s.y[0], s.z[0]) - edge).dot(out), kR) << "on the side it came from";
}

TEST(DemMeshWall, TriangulatedPlaneFeelsLikeAnalyticPlane) {
  // Cells of 0.05 m: (0, 0) is a vertex with 8 faces, (0.025, 0) the middle of an edge,
  // (0.05, 0.05) the end of a diagonal.
  const double hits[3][2] = {{0.0, 0.0}, {0.025, 0.0}, {0.05, 0.05}};
  for (const auto& h : hits) {
    const std::vector<double> a = impact(false, h[0], h[1], 0.3);
    const std::vector<double> m = impact(true, h[0], h[1], 0.3);
    ASSERT_EQ(a.size(), m.size());
    double diff = 0;
    for (std::size_t k = 0; k < a.size(); ++k) diff = std::max(diff, std::fabs(a[k] - m[k]));
    EXPECT_GT(max_abs(a), 0.1);  // there was an impact
    EXPECT_LT(diff / max_abs(a), 1e-9) << "hit at " << h[0] << ", " << h[1];
  }
}

TEST(DemMeshWall, MovingMeshVelocityEntersContact) {
  // Elastic, frictionless: a heavy wall moving up at V sends a resting sphere off at 2V.
  ModelSpec spec = test::one_material(1.0e6, 0.38, 2300, 1.0, 0.0, 0.0, 2e-5);
  spec.rolling = RollingModel::kNone;
  Model model(spec);
  State s;
  s.add_sphere(Vec3(0, 0, kR + 1e-4), kR, 2300, 0);
  MeshWalls walls;
  walls.add(plane_mesh(4, 0.2), 0);
  const double v_wall = 0.4;
  for (int k = 0; k < 2000; ++k) {
    const double t = s.time;
    walls.bodies[0].wall.set_motion(Iso3(Eigen::Translation3d(0, 0, v_wall * t)),
                                    Vec3(0, 0, v_wall), Vec3::Zero());
    step(model, s, &walls);
  }
  EXPECT_NEAR(s.vz[0] / (2 * v_wall), 1.0, 0.01);

  // The same through advance() with hooks (fused kicks): same result to round-off.
  State f;
  f.add_sphere(Vec3(0, 0, kR + 1e-4), kR, 2300, 0);
  MeshWalls fw;
  fw.add(plane_mesh(4, 0.2), 0);
  StepHooks hooks;
  hooks.before_forces = [&](std::uint64_t) {
    // Pose for the time of the force pass (f.time is already t + dt), as step() was given.
    const double t = f.time - model.dt();
    fw.bodies[0].wall.set_motion(Iso3(Eigen::Translation3d(0, 0, v_wall * t)), Vec3(0, 0, v_wall),
                                 Vec3::Zero());
  };
  advance(model, f, 2000, &fw, hooks);
  EXPECT_NEAR(f.vz[0], s.vz[0], 1e-9);
  EXPECT_NEAR(f.z[0], s.z[0], 1e-12);
}

TEST(DemMeshWall, WrenchBalancesRestingSphere) {
  ModelSpec spec = test::one_material(1.0e6, 0.38, 2300, 0.5, 0.4, 0.1, 2e-5);
  spec.gravity = Vec3(0, 0, -9.81);
  Model model(spec);
  State s;
  s.add_sphere(Vec3(0.03, -0.02, kR), kR, 2300, 0);
  MeshWalls walls;
  walls.add(plane_mesh(4, 0.2), 0);
  walls.bodies[0].torque_point = Vec3(0.1, 0.0, 0.0);
  advance(model, s, 20000, &walls);
  const Wrench& w = walls.bodies[0].wrench;
  const double weight = s.mass[0] * 9.81;
  EXPECT_NEAR(w.force.z() / -weight, 1.0, 1e-3);
  // Weight acts at (0.03, -0.02): torque about (0.1, 0, 0) of (0, 0, -W) at r = (-0.07, -0.02).
  EXPECT_NEAR(w.torque.x(), -0.02 * -weight, 1e-3 * weight * 0.02);
  EXPECT_NEAR(w.torque.y(), -0.07 * weight, 1e-3 * weight * 0.07);
  EXPECT_EQ(walls.bodies[0].contacts, 1u);
}

TEST(DemMeshWall, WrenchAndParticlesIndependentOfThreadCount) {
  ModelSpec spec = test::one_material(1.0e6, 0.38, 2300, 0.37, 0.44, 0.12, 1e-4);
  spec.gravity = Vec3(0, 0, -9.81);
  Model model(spec);
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    State s;
    LatticeFill fill;
    fill.region = {Vec3(-0.15, -0.15, 0.0), Vec3(0.15, 0.15, 0.08)};
    fill.radius = 0.008;
    fill.radius_spread = 0.1;
    fill_lattice(s, fill);
    MeshWalls walls;
    walls.add(plane_mesh(8, 0.2), 0);
    walls.bodies[0].torque_point = Vec3(0.05, 0.02, 0.0);
    for (int k = 0; k < 300; ++k) {
      // A slowly rising and turning floor, so the wall velocity enters too.
      const double t = s.time + model.dt();
      Iso3 pose = Iso3::Identity();
      pose.rotate(Eigen::AngleAxisd(0.2 * t, Vec3::UnitZ()));
      pose.pretranslate(Vec3(0, 0, 0.01 * t));
      walls.bodies[0].wall.set_motion(pose, Vec3(0, 0, 0.01), Vec3(0, 0, 0.2));
      step(model, s, &walls);
    }
    return std::make_pair(s, walls.bodies[0].wrench);
  };
  const auto [a, wa] = run(1);
  const auto [b, wb] = run(2);
  omp_set_num_threads(2);
  ASSERT_EQ(a.n, b.n);
  EXPECT_GT(std::fabs(wa.force.z()), 1.0);  // the bed rests on the mesh
  EXPECT_EQ(wa.force.z(), wb.force.z());
  EXPECT_EQ(wa.torque.x(), wb.torque.x());
  EXPECT_EQ(wa.torque.z(), wb.torque.z());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.n; ++i) differ += a.z[i] != b.z[i] || a.wx[i] != b.wx[i];
  EXPECT_EQ(differ, 0u);
}

}  // namespace
}  // namespace tilth::dem
