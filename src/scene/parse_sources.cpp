// bed.sources and machine.nozzles of a scene -> SourceSpec, NozzleSpec.
#include "scene/parse_sources.h"

#include <fmt/format.h>

namespace tilth::scene {

SourceSpec read_source(const std::string& name, Reader r) {
  SourceSpec s;
  s.name = name;
  s.where = r.where();
  if (r.has("template")) {
    // Clumps: the template brings material and size (the region is checked against it
    // when the bed is compiled).
    for (const char* key : {"material", "radius", "radius_sd"})
      if (r.has(key)) r.fail(key, "a stream of a template takes its material and size from it");
    s.templ = r.string("template");
    s.templ_where = r.where("template");
  } else {
    s.material = r.string("material");
    s.material_where = r.where("material");
    s.radius = r.quantity("radius", dim::kLength, Range::positive());
    s.radius_sd = r.quantity_or("radius_sd", dim::kLength, 0.0, Range::non_negative());
    if (3.0 * s.radius_sd >= s.radius)
      r.fail("radius_sd", "must be below a third of the radius (sizes are cut at 3 sd)");
  }
  Reader reg = r.map("region");
  s.region[0] = reg.vec3("lo", dim::kLength);
  s.region[1] = reg.vec3("hi", dim::kLength);
  if (((s.region[1] - s.region[0]).array() < 2.0 * (s.radius + 3.0 * s.radius_sd)).any())
    reg.fail("hi", "the region must be larger than the largest particle in x, y and z");
  reg.finish();
  if (r.has("rate") == r.has("mass_rate"))
    r.fail("rate", "give rate: (particles per second, e.g. 418 Hz) or mass_rate:, not both");
  if (r.has("rate")) s.rate = r.quantity("rate", dim::kFrequency, Range::positive());
  if (r.has("mass_rate")) s.mass_rate = r.quantity("mass_rate", dim::kMassFlow, Range::positive());
  s.start = r.quantity_or("start", dim::kTime, 0.0, Range::non_negative());
  if (r.has("duration")) s.duration = r.quantity("duration", dim::kTime, Range::positive());
  s.velocity = r.vec3_or("velocity", dim::kVelocity, Vec3::Zero());
  s.seed = static_cast<std::uint64_t>(r.integer_or("seed", 1, 0, 2147483647));
  r.finish();
  return s;
}

NozzleSpec read_nozzle(const std::string& name, Reader r) {
  NozzleSpec n;
  n.name = name;
  n.where = r.where();
  n.link = r.string("link");
  n.link_where = r.where("link");
  n.material = r.string("material");
  n.material_where = r.where("material");
  n.position = r.vec3("position", dim::kLength);
  n.direction = r.vec3_or("direction", dim::kNone, n.direction);
  if (n.direction.norm() < 1e-9) r.fail("direction", "must be non-zero");
  n.direction.normalize();
  n.pattern = r.choice("pattern", {"flat_fan", "cone"}, n.pattern);
  n.fan_axis = r.vec3_or("fan_axis", dim::kNone, n.fan_axis);
  if ((n.fan_axis - n.fan_axis.dot(n.direction) * n.direction).norm() < 1e-6 * n.fan_axis.norm())
    r.fail("fan_axis", "must not be parallel to the direction");
  n.angle = r.quantity_or("angle", dim::kAngle, n.angle, Range::between(0.0, 3.1));
  n.mass_rate = r.quantity("mass_rate", dim::kMassFlow, Range::positive());
  n.radius = r.quantity_or("radius", dim::kLength, n.radius, Range::positive());
  n.radius_sd = r.quantity_or("radius_sd", dim::kLength, 0.0, Range::non_negative());
  if (3.0 * n.radius_sd >= n.radius)
    r.fail("radius_sd", "must be below a third of the radius (sizes are cut at 3 sd)");
  n.speed = r.quantity("speed", dim::kVelocity, Range::non_negative());
  if (auto w = r.optional_map("window")) {
    n.window_joint = w->string("joint");
    n.window_where = w->where("joint");
    n.window_from = w->quantity("from", dim::kAngle);
    n.window_to = w->quantity("to", dim::kAngle);
    w->finish();
  }
  n.seed = static_cast<std::uint64_t>(r.integer_or("seed", 1, 0, 2147483647));
  r.finish();
  return n;
}

}  // namespace tilth::scene
