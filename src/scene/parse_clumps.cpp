// bed.templates and bed.strew of a scene -> TemplateSpec, StrewSpec.
#include "scene/parse_clumps.h"

#include <fmt/format.h>

namespace tilth::scene {

TemplateSpec read_template(const std::string& name, Reader r) {
  TemplateSpec t;
  t.name = name;
  t.where = r.where();
  t.material = r.string("material");
  t.material_where = r.where("material");
  if (!r.has("spheres")) r.fail("spheres", "required value is missing");
  t.spheres = r.integer_or("spheres", 0, 1, 1000);
  t.radius = r.quantity("radius", dim::kLength, Range::positive());
  t.length = r.quantity("length", dim::kLength, Range::positive());
  r.finish();
  if (t.length < 2.0 * t.radius * (1.0 - 1e-12))
    r.fail("length", fmt::format("{:g} m is shorter than one sphere's diameter {:g} m", t.length,
                                 2.0 * t.radius));
  if (t.spheres == 1 && t.length > 2.0 * t.radius * (1.0 + 1e-9))
    r.fail("length", fmt::format("one sphere is {:g} m long (its diameter)", 2.0 * t.radius));
  return t;
}

StrewSpec read_strew(const std::string& name, Reader r) {
  StrewSpec s;
  s.name = name;
  s.where = r.where();
  s.templ = r.string("template");
  s.templ_where = r.where("template");
  s.mass_per_area = r.quantity("mass_per_area", dim::kArealDensity, Range::positive());
  if (auto reg = r.optional_map("region")) {
    Vec3 lo = reg->vec3("lo", dim::kLength), hi = reg->vec3("hi", dim::kLength);
    if ((hi.head<2>().array() <= lo.head<2>().array()).any())
      reg->fail("hi", "must be beyond lo in x and y");
    reg->finish();
    s.region = std::array<Vec3, 2>{lo, hi};
  }
  s.orientation = r.choice("orientation", {"lying", "upright", "random"}, s.orientation);
  s.seed = static_cast<std::uint64_t>(r.integer_or("seed", 1, 0, 2147483647));
  r.finish();
  return s;
}

}  // namespace tilth::scene
