// bed.tube and bed.bonds of a scene -> TubeSpec, BondsSpec.
#include "scene/parse_bonded.h"

#include <cmath>

#include <fmt/format.h>

namespace tilth::scene {

TubeSpec read_tube(Reader r) {
  TubeSpec t;
  t.where = r.where();
  t.material = r.string("material");
  t.material_where = r.where("material");
  t.radius = r.quantity("radius", dim::kLength, Range::positive());
  t.length = r.quantity("length", dim::kLength, Range::positive());
  t.outer_diameter = r.quantity("outer_diameter", dim::kLength, Range::positive());
  t.wall = r.quantity("wall", dim::kLength, Range::positive());
  for (const char* key : {"rings", "per_ring"})
    if (!r.has(key)) r.fail(key, "required value is missing");
  t.rings = r.integer_or("rings", 0, 2, 1000000);
  t.per_ring = r.integer_or("per_ring", 0, 3, 100000);
  t.axis = r.vec3_or("axis", dim::kNone, t.axis);
  if (t.axis.norm() < 1e-12) r.fail("axis", "must be non-zero");
  t.axis.normalize();
  t.centre = r.vec3("centre", dim::kLength);
  t.angle = r.quantity_or("angle", dim::kAngle, 0.0);
  t.copies = r.integer_or("copies", 1, 1, 1000);
  if (r.has("spacing")) {
    t.spacing_where = r.where("spacing");
    t.spacing = r.vec3("spacing", dim::kLength);
  } else if (t.copies > 1) {
    r.fail("copies", "copies side by side need a spacing: (their centres' step)");
  }
  r.finish();
  // Copies closer than the tube's spheres span across it would lie inside each other.
  const double across = t.outer_diameter - t.wall + 2.0 * t.radius;
  if (t.copies > 1 && t.spacing.norm() < across)
    r.fail("spacing", fmt::format("copies {:g} m apart overlap: the tube's spheres span {:g} m "
                                  "across it",
                                  t.spacing.norm(), across));
  if (t.wall > 0.5 * t.outer_diameter)
    r.fail("wall", fmt::format("a wall of {:g} m is thicker than the tube's radius {:g} m", t.wall,
                               0.5 * t.outer_diameter));
  if (t.length <= 2.0 * t.radius) r.fail("length", "must be longer than one sphere (2 x radius)");
  return t;
}

BondsSpec read_bonds(Reader r) {
  BondsSpec b;
  b.where = r.where();
  b.material = r.string("material");
  b.material_where = r.where("material");
  if (r.has("cross")) {
    b.cross = r.string("cross");
    b.cross_where = r.where("cross");
  }
  b.normal_stiffness = r.quantity("normal_stiffness", dim::kStiffnessPerArea, Range::positive());
  b.shear_stiffness = r.quantity("shear_stiffness", dim::kStiffnessPerArea, Range::positive());
  b.radius = r.quantity("radius", dim::kLength, Range::positive());
  b.normal_strength = r.quantity("normal_strength", dim::kPressure, Range::positive());
  b.shear_strength = r.quantity("shear_strength", dim::kPressure, Range::positive());
  b.damping = r.quantity_or("damping", dim::kNone, b.damping, Range::between(0.0, 10.0));
  b.torsion_factor =
      r.quantity_or("torsion_factor", dim::kNone, b.torsion_factor, Range::between(0.0, 10.0));
  // Exactly one reach: a surface gap, or EDEM's contact radius (centres closer than 2 rc).
  const bool gap = r.has("max_gap"), rc = r.has("contact_radius");
  if (gap && rc) r.fail("contact_radius", "give either max_gap or contact_radius, not both");
  if (!gap && !rc) r.fail("max_gap", "required value is missing (or give contact_radius)");
  if (gap) b.max_gap = r.quantity("max_gap", dim::kLength, Range::non_negative());
  if (rc) b.contact_radius = r.quantity("contact_radius", dim::kLength, Range::positive());
  b.at = r.quantity_or("at", dim::kTime, b.at, Range::non_negative());
  r.finish();
  return b;
}

}  // namespace tilth::scene
