// dem::Model: everything a DEM run reads but never changes (materials, pair table with
// derived contact constants, gravity, dt, domain, plane walls). Built once from a
// ModelSpec; functions read `const Model&` and write `State&` (DESIGN.md, Model and state).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/vec.h"
#include "dem/clumps/clump_template.h"
#include "dem/drag/air_drag.h"
#include "dem/periodic.h"

namespace tilth::dem {

// Bulk elastic properties of one material (SPEC.md material tables).
struct Material {
  std::string name;
  double density = 0.0;                                                            // kg/m^3
  double shear_modulus = 0.0;                                                      // Pa, G
  double poisson = 0.0;                                                            // -, nu
  double youngs_modulus() const { return 2.0 * shear_modulus * (1.0 + poisson); }  // E = 2G(1+nu)
};

// Interaction of two materials as the reference studies give it (SPEC.md pair tables).
struct PairParams {
  double restitution = 0.5;       // -, e in (0, 1]
  double friction = 0.5;          // -, static/sliding friction mu
  double rolling_friction = 0.0;  // -, mu_r (dimensionless, times radius gives a lever)
};

// One row of the scene's pair table, by material index (order of a, b does not matter).
struct PairEntry {
  int a = 0;
  int b = 0;
  PairParams params;
};

// Per material pair, computed once (physics.md, "Derived constants").
struct PairConstants {
  double e_star = 0.0;            // Pa, 1/E* = (1-nu_a^2)/E_a + (1-nu_b^2)/E_b
  double g_star = 0.0;            // Pa, 1/G* = 2(2-nu_a)(1+nu_a)/E_a + 2(2-nu_b)(1+nu_b)/E_b
  double beta = 0.0;              // -, ln e / sqrt(ln^2 e + pi^2) (<= 0)
  double damp = 0.0;              // -, -2 sqrt(5/6) beta (>= 0); gamma = damp * sqrt(S m*)
  double friction = 0.0;          // -, mu
  double rolling_friction = 0.0;  // -, mu_r
  double t_damp_ratio = 0.0;      // -, gamma_t / gamma_n = sqrt(S_t / S_n) = sqrt(4 G*/E*)
};

// Infinite plane wall; particles live on the side the normal points to.
struct PlaneWall {
  std::string name;
  Vec3 point = Vec3::Zero();    // m, a point on the plane
  Vec3 normal = Vec3::UnitZ();  // -, unit normal into the domain
  int material = 0;             // index into Model::materials
};

// Axis-aligned box [lo, hi] (m).
struct Box {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();
  bool contains(double px, double py, double pz) const {
    return px >= lo.x() && px <= hi.x() && py >= lo.y() && py <= hi.y() && pz >= lo.z() &&
           pz <= hi.z();
  }
  // The whole of `inner` (its faces may touch this box's).
  bool contains(const Box& inner) const {
    return (inner.lo.array() >= lo.array()).all() && (inner.hi.array() <= hi.array()).all();
  }
};

// Which rolling-resistance law the run composes into its contact kernel.
enum class RollingModel : std::uint8_t {
  kNone,            // no rolling resistance
  kConstantTorque,  // LIGGGHTS cdt (type A on the relative spin): M_r = -mu_r R_i |F_n|
                    // w_rel/|w_rel|
  kEdem,            // EDEM standard: each particle's own spin, M_r,i = -mu_r R_i |F_n| w_i/|w_i|
};

// The liquid-transfer ("kneading") model of SPEC M1 (dem/liquid/liquid.h). Contents are mass
// fractions of the particle's total mass.
struct LiquidSpec {
  int material = -1;                  // index of the liquid's material; the others are solids
  double absorption_time = 1.0e-3;    // s, t_a
  double conduction_time = 29.89;     // s, t_c
  double min_gradient = 0.00666;      // -, no conduction below this content difference
  double initial_content = 0.0863;    // -, content of solids when made
  double min_volume_fraction = 0.05;  // -, a liquid particle below it is spent
  double saturation = 0.2860;         // -, no solid above it
};

// Plain inputs of a Model (what a scene file or a test states).
struct ModelSpec {
  std::vector<Material> materials;
  std::vector<PairEntry> pairs;          // every unordered material pair must appear once
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);  // m/s^2
  double dt = 0.0;                       // s, time step (see timestep.h for dt auto)
  Box domain;                            // m, particles leaving it are removed
  // The domain repeats along y (periodic.h): particles wrap instead of leaving in y, and no
  // plane wall may face y.
  bool periodic_y = false;
  std::vector<PlaneWall> planes;  // analytic walls
  RollingModel rolling = RollingModel::kConstantTorque;
  double skin = 0.0;  // m, Verlet skin; 0 picks 0.25 * smallest radius at the first rebuild
  // Blow-up bounds (step.h): overlap / (R_i + R_j) and speed above which the run stops.
  double max_overlap_fraction = 0.25;  // -, of the sum of radii
  double max_speed = 0.0;              // m/s; 0 picks 10 sqrt(2 |g| H) + 10 m/s, H = domain height
  // m/s, fastest particle a source makes: the automatic bound is at least three times it.
  double source_speed = 0.0;
  double dt_safety = 1.0;            // -, dt above dt_safety * stable limit is refused (timestep.h)
  std::optional<LiquidSpec> liquid;  // absent: no particle carries liquid
  std::vector<ClumpTemplate> templates;  // rigid clumps the run may make (clumps/clump_motion.h)
  std::optional<DragSpec> drag;          // absent: no air drag (drag/air_drag.h)
};

// Add the five walls of an open-topped bin (or six with a lid) as planes facing inward.
void add_box_walls(ModelSpec& spec, const Box& box, int material, bool lid);

class Model {
 public:
  // Validates the spec (throws tilth::InputError) and computes derived constants.
  explicit Model(ModelSpec spec);

  const ModelSpec& spec() const { return spec_; }
  const std::vector<Material>& materials() const { return spec_.materials; }
  int material_count() const { return static_cast<int>(spec_.materials.size()); }
  int material_index(const std::string& name) const;  // -1 when absent
  // Flat table lookup, row-major over (a, b); symmetric.
  const PairConstants& pair(int a, int b) const {
    return pairs_[static_cast<std::size_t>(a) * spec_.materials.size() +
                  static_cast<std::size_t>(b)];
  }
  const PairConstants* pair_table() const { return pairs_.data(); }
  const Vec3& gravity() const { return spec_.gravity; }
  double dt() const { return spec_.dt; }
  const Box& domain() const { return spec_.domain; }
  // The y period (off unless spec().periodic_y).
  const Periodic& periodic() const { return periodic_; }
  // The box a particle must stay in not to be removed: the domain, unbounded in y when it
  // is periodic.
  const Box& keep_box() const { return keep_box_; }
  const std::vector<PlaneWall>& planes() const { return spec_.planes; }
  RollingModel rolling() const { return spec_.rolling; }
  double max_speed() const { return max_speed_; }
  const std::vector<ClumpTemplate>& templates() const { return spec_.templates; }
  int template_index(const std::string& name) const;  // -1 when absent
  // With drag: each template's shape for it (drag/air_drag.h), by template index.
  const std::vector<DragShape>& drag_shapes() const { return drag_shapes_; }

 private:
  ModelSpec spec_;
  std::vector<PairConstants> pairs_;  // (materials^2), row-major
  double max_speed_ = 0.0;            // m/s
  std::vector<DragShape> drag_shapes_;
  Periodic periodic_;
  Box keep_box_;
};

// beta = ln e / sqrt(ln^2 e + pi^2) (Tsuji et al. 1992 as used by EDEM and LIGGGHTS).
double damping_beta(double restitution);

}  // namespace tilth::dem
