#include "m2_blade_file.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "scene/document.h"
#include "scene/reader.h"

namespace tilth::meshgen {
namespace {

using scene::Range;
using scene::Reader;

constexpr double kMm = 1e-3;
constexpr double kDegree = std::numbers::pi / 180.0;

// tau_n in degrees: strictly between 0 and 90 (tan tau = rho / c: at 0 the spiral has no
// turn, at 90 deg its c is zero and the edge a circle).
double sliding_angle(Reader& r) {
  const double deg = r.quantity("sliding_angle", dim::kAngle) / kDegree;
  if (!(deg > 0.0 && deg < 90.0))
    r.fail("sliding_angle", fmt::format("the sliding angle must lie between 0 and 90 deg "
                                        "(c = rho_b / tan(tau_n)), not {:.4g} deg",
                                        deg));
  return deg;
}

// A blade's tip radius, which must reach past the tube it stands on.
double tip_radius(Reader& r, double tube_r) {
  const double R = r.quantity("radius", dim::kLength, Range::positive()) / kMm;
  if (R <= tube_r)
    r.fail("radius", fmt::format("the blade's radius {:.4g} mm does not reach past the "
                                 "{:.4g} mm tube it stands on",
                                 R, tube_r));
  return R;
}

// SPEC's rule for a curved blade (m2_rotor.h): rho_a = sqrt(R^2 + S^2 - 2 S sqrt(2 R b -
// b^2)), each condition refused at the key that breaks it. `depth` gets b (mm).
BladeShape curved(Reader r, double tube_r, double* depth = nullptr) {
  const double R = tip_radius(r, tube_r);
  const double S = r.quantity("pitch", dim::kLength, Range::positive()) / kMm;
  const double b = r.quantity("depth", dim::kLength, Range::positive()) / kMm;
  const double width = r.quantity("working_width", dim::kLength, Range::positive()) / kMm;
  const double tau = sliding_angle(r);
  r.finish();
  // Why R - tube: the soil surface lies R - b below the axis; above the tube's underside
  // the tube itself would plough (and at b >= R the axis is under the soil).
  if (b >= R - tube_r)
    r.fail("depth", fmt::format("tillage depth {:.4g} mm puts the soil surface {:.4g} mm {} the "
                                "axis, {} the {:.4g} mm tube: the rule needs b < R - {:.4g} mm "
                                "= {:.4g} mm",
                                b, std::abs(R - b), b >= R ? "above" : "below",
                                b >= R ? "over" : "inside", tube_r, tube_r, R - tube_r));
  // The half-chord where the tip circle meets the surface; the previous cut (S back) meets
  // it inside the tip circle only while S is shorter than the whole chord.
  const double half_chord = std::sqrt(2.0 * R * b - b * b);
  if (S >= 2.0 * half_chord)
    r.fail("pitch",
           fmt::format("cutting pitch {:.4g} mm is not shorter than the cut's chord "
                       "2 sqrt(2 R b - b^2) = {:.4g} mm at this depth: the previous "
                       "cut's track misses the surface inside the tip circle, so "
                       "rho_a = {:.4g} mm is not below the tip radius and there is "
                       "no spiral",
                       S, 2.0 * half_chord, std::sqrt(R * R + S * S - 2.0 * S * half_chord)));
  const BladeShape blade = curved_blade(R, S, b, width, tau);
  if (depth) *depth = b;
  if (blade.rho_a <= tube_r)
    r.fail("pitch", fmt::format("the spiral would start at rho_a = {:.4g} mm, inside the "
                                "{:.4g} mm tube",
                                blade.rho_a, tube_r));
  return blade;
}

// SPEC gives the straight blade's spiral by its two radii (130 -> 310 mm), not by S and b.
BladeShape straight(Reader r, double tube_r) {
  BladeShape blade = straight_blade();
  blade.rho_b = tip_radius(r, tube_r);
  blade.rho_a = r.quantity("spiral_start", dim::kLength, Range::positive()) / kMm;
  const double tau = sliding_angle(r);
  r.finish();
  if (blade.rho_a <= tube_r || blade.rho_a >= blade.rho_b)
    r.fail("spiral_start", fmt::format("the spiral's start {:.4g} mm must lie between the "
                                       "{:.4g} mm tube and the blade's {:.4g} mm radius",
                                       blade.rho_a, tube_r, blade.rho_b));
  blade.c = spiral_coefficient(blade.rho_b, tau);
  return blade;
}

}  // namespace

M2Layout read_m2_blade_file(const std::string& path) {
  const scene::Document doc = scene::Document::load(path, {});
  Reader root(doc);
  M2Layout lay;
  const double tube_r = 0.5 * lay.shaft_d;
  // The deep blades set the tillage depth: the soil surface is R - b below the axis.
  lay.blades.deep = curved(root.map("deep"), tube_r, &lay.depth);
  lay.blades.shallow = curved(root.map("shallow"), tube_r);
  lay.blades.straight = straight(root.map("straight"), tube_r);
  root.finish();
  return lay;
}

}  // namespace tilth::meshgen
