// Diagnoses of a DEM step that went wrong (step_failure.h).
#include "dem/step_failure.h"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "core/error.h"
#include "dem/id_map.h"
#include "dem/timestep.h"

namespace tilth::dem {
namespace {

// What a particle is, for messages: id, material, kind (sphere, clump member, liquid
// particle), radius and, with a liquid, its content.
std::string describe_particle(const Model& model, const State& s, std::size_t i) {
  const auto mat = static_cast<int>(s.material[i]);
  const bool droplet = model.spec().liquid && model.spec().liquid->material == mat;
  const char* kind = droplet ? "liquid particle" : s.is_member(i) ? "clump member" : "sphere";
  std::string d =
      fmt::format("particle {} ({}, {}, radius {:.4g} mm", s.id[i],
                  model.materials()[static_cast<std::size_t>(mat)].name, kind, 1e3 * s.radius[i]);
  if (s.liquid.size() == s.n && !droplet && std::isfinite(s.liquid[i]))
    d += fmt::format(", liquid content {:.4g} %", 100.0 * s.liquid[i] / s.mass[i]);
  return d + ")";
}

}  // namespace

[[noreturn]] void overlap_failure(const Model& model, const State& s, const PassResult& r,
                                  const MeshWalls* meshes) {
  // The deepest contact was recorded by the force pass (positions may have moved on since).
  const double max_ov = r.max_ov;
  const StepEstimate est = estimate_time_step(model, s);
  if (r.mesh.exceeded()) {
    const MeshOverlap& m = r.mesh;
    const std::string who =
        m.particle < s.n ? describe_particle(model, s, m.particle) : std::string("a particle");
    const std::string part = meshes && m.body < meshes->bodies.size()
                                 ? meshes->bodies[m.body].label
                                 : fmt::format("mesh {}", m.body);
    if (m.sweep / kMeshSweepLimit >= m.risk)
      throw NumericalError(
          s.time,
          fmt::format(
              "dem: the surface of {} moves {:.3g} of the radius of {} past it in one "
              "step (sliding at {:.3g} m/s, dt = {:.3g} s; limit {:.3g}) at t = "
              "{:.6g} s, contact point ({:.4g}, {:.4g}, {:.4g}) m: the contact cannot "
              "follow a part this fast and its forces are wrong (a 2000 r/min rotor sliding "
              "0.26 radius per step gave 15 % of its torque, docs/trade-off.md); reduce dt "
              "below {:.3g} s (at 0.022 radius per step that rotor's torque was within 2 "
              "%)",
              part, m.sweep, who, m.speed, model.dt(), kMeshSweepLimit, s.time, m.point.x(),
              m.point.y(), m.point.z(), kMeshSweepLimit * model.dt() / m.sweep));
    // Which limit: the overlap itself, or the overlap one step on at this approach speed.
    const std::string limit =
        m.fraction > kMeshOverlapLimit
            ? fmt::format("(limit {:.3g})", 2.0 * kMeshOverlapLimit)
            : fmt::format(
                  "and moves {:.3g} of its radius further per step at this speed, "
                  "which takes it past the limit within the next step",
                  2.0 * (m.ahead - m.fraction));
    const char* loss =
        "the part holds a sphere pushed past its surface until the centre is a radius behind "
        "the face (Hertz's force extrapolated); beyond that it passes through";
    throw NumericalError(
        s.time,
        fmt::format("dem: {} is {:.3g} of its radius into {} {} at t = {:.6g} s, contact "
                    "point ({:.4g}, {:.4g}, {:.4g}) m, approaching the part at {:.3g} m/s: {}; "
                    "likely cause: the particles pushed against the part are stronger "
                    "than their contact stiffness carries (stiff bonds or a soft shear "
                    "modulus), or a part or particle faster than dt allows (dt = {:.3g} s, "
                    "Rayleigh time {:.3g} s); raise the particles' shear modulus, reduce the "
                    "speed or dt",
                    who, 2.0 * m.fraction, part, limit, s.time, m.point.x(), m.point.y(),
                    m.point.z(), m.approach, loss, model.dt(), est.rayleigh_time));
  }
  const bool pair = r.worst.ov >= max_ov * 0.999 && r.worst.a != kNone && r.worst.b != kNone;
  if (pair) {
    // Whether the bed's own weight explains it; the estimate is an upper one, so only one
    // above half the bound is blamed on the weight. (Worst holds ids, not indices.)
    IdIndexMap index;
    index.refresh(s);
    const std::uint32_t a = index[r.worst.a], b = index[r.worst.b];
    const WeightOverlap w =
        a != kNone && b != kNone ? weight_overlap(model, s, a, b) : WeightOverlap{};
    if (w.fraction > 0.5 * model.spec().max_overlap_fraction)
      throw NumericalError(
          s.time,
          fmt::format("dem: overlap of {:.3g} of the radii sum (bound {:.3g}) between particles "
                      "{} and {} at t = {:.6g} s; likely cause: the bed's own weight: the "
                      "column of {:.0f} spheres above them weighs {:.3g} N, which presses one "
                      "Hertz contact of E* = {:.3g} Pa {:.3g} of the radii sum deep (an "
                      "estimate). The particles are too soft to carry the bed at this bound: "
                      "raise their shear modulus, make the bed shallower or allow deeper "
                      "overlaps (bed.max_overlap); a smaller dt will not help",
                      max_ov, model.spec().max_overlap_fraction, r.worst.a, r.worst.b, s.time,
                      w.column, w.weight, w.e_star, w.fraction));
  }
  throw NumericalError(
      s.time,
      fmt::format("dem: overlap of {:.3g} of the radii sum (bound {:.3g}){} at t = {:.6g} s; "
                  "likely cause: time step too large for the stiffness or a wall pushing "
                  "particles through each other (dt = {:.3g} s, Rayleigh time {:.3g} s, "
                  "Hertz contact time {:.3g} s); reduce dt or the wall speed",
                  max_ov, model.spec().max_overlap_fraction,
                  pair ? fmt::format(" between particles {} and {}", r.worst.a, r.worst.b)
                       : std::string(" at a wall"),
                  s.time, model.dt(), est.rayleigh_time, est.hertz_time));
}

[[noreturn]] void speed_failure(const Model& model, const State& s) {
  const double vmax2 = model.max_speed() * model.max_speed();
  for (std::size_t i = 0; i < s.n; ++i) {
    const double v2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i];
    const double w2 =
        (s.wx[i] * s.wx[i] + s.wy[i] * s.wy[i] + s.wz[i] * s.wz[i]) * s.radius[i] * s.radius[i];
    const bool nan = !std::isfinite(v2) || !std::isfinite(w2) || !std::isfinite(s.x[i]) ||
                     !std::isfinite(s.y[i]) || !std::isfinite(s.z[i]);
    if (nan || !(v2 <= vmax2 && w2 <= vmax2)) {
      throw NumericalError(
          s.time,
          fmt::format("dem: particle {} {} at t = {:.6g} s (position {:.4g} {:.4g} {:.4g} m, "
                      "speed {:.4g} m/s, surface spin speed {:.4g} m/s, bound {:.4g} m/s); "
                      "likely cause: {}",
                      s.id[i], nan ? "has a non-finite state (NaN)" : "moves far too fast", s.time,
                      s.x[i], s.y[i], s.z[i], std::sqrt(v2), std::sqrt(w2), model.max_speed(),
                      nan ? "an unstable time step (reduce dt) or invalid input"
                          : "the time step is too large for the contact stiffness (reduce "
                            "dt), or particles were created overlapping"));
    }
  }
  throw NumericalError(s.time, "dem: blow-up detected but no particle found");
}

}  // namespace tilth::dem
