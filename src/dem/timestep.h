// Time-step estimates (Rayleigh and Hertz), `dt: auto`, and the refusal of a dt above the
// stable range (tilth::InputError carrying the numbers). Used by `tilth check`.
#pragma once

#include <span>
#include <string>

#include "dem/model.h"
#include "dem/state.h"

namespace tilth::dem {

// A particle kind of the scene: material and its smallest radius.
struct ParticleKind {
  int material = 0;
  double radius = 0.0;  // m
};

// Rayleigh time of a sphere (Ning 1995; EDEM): T_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766).
double rayleigh_time(const Material& m, double radius);

// Hertz contact duration of an elastic impact at speed v (Johnson 1985, sec. 11.4):
//   t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5); peak overlap d_max = (15 m* v^2 / (16 E*
//   R*^1/2))^(2/5).
double hertz_contact_time(double e_star, double r_star, double m_star, double v);
double hertz_peak_overlap(double e_star, double r_star, double m_star, double v);

// The overlap the bed's own weight gives the contact of particles a and b (indices): the
// weight of a column of such spheres from the pair up to the bed's top on that one Hertz
// contact, delta = (3 F / (4 E* sqrt(R*)))^(2/3). A column overestimates the load of one
// contact in a packing: an upper estimate, used to tell a bed too soft for its weight.
struct WeightOverlap {
  double column = 0.0;    // spheres above the pair
  double weight = 0.0;    // N, their weight
  double e_star = 0.0;    // Pa, the pair's contact modulus
  double fraction = 0.0;  // -, delta / (R_a + R_b)
};
WeightOverlap weight_overlap(const Model& model, const State& s, std::size_t a, std::size_t b);

// Fraction of the smallest Rayleigh time that `dt: auto` picks.
inline constexpr double kAutoDtFraction = 0.2;
// A dt above min(kRayleighLimit T_R, kHertzLimit t_c) is refused (times Model dt_safety).
inline constexpr double kRayleighLimit = 0.5;
inline constexpr double kHertzLimit = 0.2;

struct StepEstimate {
  double rayleigh_time = 0.0;    // s, smallest over the particle kinds
  double hertz_time = 0.0;       // s, shortest Hertz contact among kinds and plane walls
  double speed = 0.0;            // m/s, impact speed the Hertz estimate assumed
  double auto_dt = 0.0;          // s, kAutoDtFraction * rayleigh_time
  double stable_dt = 0.0;        // s, largest dt accepted
  std::string describe() const;  // one line with all the numbers
};

// v_char <= 0 picks sqrt(2 |g| H) + 1 m/s with H the domain height.
StepEstimate estimate_time_step(const Model& model, std::span<const ParticleKind> kinds,
                                double v_char = 0.0);
// Kinds taken from the particles present (each material with its smallest radius).
StepEstimate estimate_time_step(const Model& model, const State& state, double v_char = 0.0);
// Throws tilth::InputError when dt > model.spec().dt_safety * stable_dt, with the numbers.
void check_time_step(const Model& model, std::span<const ParticleKind> kinds, double v_char = 0.0);

}  // namespace tilth::dem
