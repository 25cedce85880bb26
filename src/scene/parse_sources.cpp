// bed.sources, machine.nozzles and machine.valves of a scene -> SourceSpec, NozzleSpec,
// ValveSetSpec.
#include "scene/parse_sources.h"

#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/error.h"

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
  // 0 switches the source off (a scene parameter can: M4's factories when the wheel is fed
  // from its duct alone).
  if (r.has("rate")) s.rate = r.quantity("rate", dim::kFrequency, Range::non_negative());
  if (r.has("mass_rate"))
    s.mass_rate = r.quantity("mass_rate", dim::kMassFlow, Range::non_negative());
  s.start = r.quantity_or("start", dim::kTime, 0.0, Range::non_negative());
  if (r.has("duration")) s.duration = r.quantity("duration", dim::kTime, Range::positive());
  s.velocity = r.vec3_or("velocity", dim::kVelocity, Vec3::Zero());
  s.seed = static_cast<std::uint64_t>(r.integer_or("seed", 1, 0, 2147483647));
  s.centres_only = r.choice("place", {"whole", "centres"}, "whole") == "centres";
  if (s.centres_only && s.templ.empty())
    r.fail("place", "place: centres is for clumps (a template:); spheres lie wholly inside");
  s.link = r.string_or("link", "");  // "": fixed in space
  s.link_where = r.where("link");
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
  if (r.has("window") && r.has("valve"))
    r.fail("valve", "give a window or a valve (machine.valves), not both");
  if (r.has("valve")) {
    n.valve = r.string("valve");
    n.valve_where = r.where("valve");
  }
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

ValveSetSpec read_valve_set(const std::string& name, Reader r) {
  ValveSetSpec s;
  s.name = name;
  s.where = r.where();
  auto enc = r.map("encoder");
  s.joint = enc.string("joint");
  s.joint_where = enc.where("joint");
  if (!enc.has("counts")) enc.fail("counts", "missing: the encoder's counts per turn");
  s.counts = enc.integer_or("counts", 0, 2, 1000000);
  enc.finish();
  if (!r.has("windows")) r.fail("windows", "missing: each valve's window in encoder counts");
  const SourceLocation windows_where = r.where("windows");
  for (auto& [valve, w] : r.named_maps("windows")) {
    ValveSpec v{valve, w.where(), 0, 0};
    for (const char* key : {"from", "to"})
      if (!w.has(key)) w.fail(key, "missing: the window's encoder counts are [from, to)");
    v.from = w.integer_or("from", 0, 0, s.counts);
    v.to = w.integer_or("to", 0, 0, s.counts);
    if (v.from % s.counts == v.to % s.counts)
      w.fail("to",
             "the window is empty or the whole turn (from = to modulo counts); a valve "
             "always open needs no window");
    w.finish();
    s.valves.push_back(v);
  }
  r.finish();
  if (s.valves.empty()) throw InputError(windows_where, "no valve in the set");
  // Why: SPEC M1's valves take turns; a count in no window shuts every nozzle of the set,
  // one in two windows opens two valves at once.
  std::vector<int> cover(static_cast<std::size_t>(s.counts), 0);
  std::vector<std::string> first(static_cast<std::size_t>(s.counts));
  for (const ValveSpec& v : s.valves)
    for (int c = v.from; c % s.counts != v.to % s.counts; ++c) {
      const auto k = static_cast<std::size_t>(c % s.counts);
      if (cover[k]++ == 1)
        throw InputError(
            v.where,
            fmt::format("machine.valves.{}: the windows do not tile the turn: "
                        "count {} ({:.4g} deg) is in the windows of '{}' "
                        "and '{}'",
                        name, k, 360.0 * static_cast<double>(k) / s.counts, first[k], v.name));
      first[k] = v.name;
    }
  for (std::size_t k = 0; k < cover.size(); ++k)
    if (cover[k] == 0) {
      std::size_t end = k;
      while (end + 1 < cover.size() && cover[end + 1] == 0) ++end;
      throw InputError(
          windows_where,
          fmt::format("machine.valves.{}: the windows do not tile the turn of {} counts: "
                      "counts {} .. {} ({:.4g} .. {:.4g} deg) are in no window, "
                      "where every valve of the set would be shut",
                      name, s.counts, k, end, 360.0 * static_cast<double>(k) / s.counts,
                      360.0 * static_cast<double>(end + 1) / s.counts));
    }
  return s;
}

}  // namespace tilth::scene
