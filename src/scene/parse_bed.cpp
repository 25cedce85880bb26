// bed: section of a scene -> BedSpec (materials, pairs, bin, fill, bed file).
#include <filesystem>

#include <fmt/format.h>

#include "scene/parse_bed.h"
#include "scene/parse_bonded.h"
#include "scene/parse_clumps.h"
#include "scene/parse_sources.h"
#include "scene/spec.h"

namespace tilth::scene {

namespace {

MaterialSpec read_material(const std::string& name, Reader r) {
  MaterialSpec m;
  m.name = name;
  m.where = r.where();
  if (name.empty() || name.find('-') != std::string::npos)
    r.fail("", "material names must be non-empty and without '-' (pairs are written a-b)");
  m.density = r.quantity("density", dim::kDensity, Range::positive());
  m.shear_modulus = r.quantity("shear_modulus", dim::kPressure, Range::positive());
  m.poisson = r.quantity("poisson", dim::kNone, Range::between(0.0, 0.5));
  r.finish();
  return m;
}

PairSpec read_pair(const std::string& name, Reader r) {
  PairSpec p;
  p.where = r.where();
  std::size_t dash = name.find('-');
  if (dash == std::string::npos || dash == 0 || dash + 1 == name.size() ||
      name.find('-', dash + 1) != std::string::npos)
    r.fail("", fmt::format("'{}': a pair is named 'material-material', e.g. soil-steel", name));
  p.a = name.substr(0, dash);
  p.b = name.substr(dash + 1);
  // Restitution 0 would make beta = -1 (ln 0): the damping formula needs e > 0.
  p.restitution = r.quantity("restitution", dim::kNone, {0.0, 1.0, true});
  p.friction = r.quantity("friction", dim::kNone, Range::between(0.0, 10.0));
  p.rolling_friction =
      r.quantity_or("rolling_friction", dim::kNone, 0.0, Range::between(0.0, 10.0));
  r.finish();
  return p;
}

FillSpec read_fill(Reader r, double bin_height) {
  FillSpec f;
  f.material = r.string("material");
  f.material_where = r.where("material");
  f.radius = r.quantity("radius", dim::kLength, Range::positive());
  f.radius_spread =
      r.quantity_or("radius_spread", dim::kNone, f.radius_spread, Range::between(0.0, 0.5));
  if (r.has("region") && r.has("height")) r.fail("height", "give region: or height:, not both");
  f.height = r.quantity_or("height", dim::kLength, bin_height, Range::positive());
  if (auto reg = r.optional_map("region")) f.region = read_box(*reg);
  f.pitch_factor =
      r.quantity_or("pitch_factor", dim::kNone, f.pitch_factor, Range::between(2.0, 10.0));
  f.jitter = r.quantity_or("jitter", dim::kNone, f.jitter, Range::between(0.0, 0.2));
  if (2.0 * (1.0 + f.radius_spread) + 2.0 * f.jitter > f.pitch_factor * (1.0 + f.radius_spread))
    r.fail("jitter",
           "spheres would overlap on the lattice: lower jitter or radius_spread, or raise "
           "pitch_factor");
  if (r.has("bulk_density"))
    f.bulk_density = r.quantity("bulk_density", dim::kDensity, Range::positive());
  f.cube = r.quantity_or("cube", dim::kLength, f.cube, Range::positive());
  if (auto s = r.optional_map("settle")) {
    f.settle_energy =
        s->quantity_or("energy_per_particle", dim::kTorque, f.settle_energy, Range::positive());
    // max_time 0: no settling (the run itself starts from the loose lattice).
    f.settle_time = s->quantity_or("max_time", dim::kTime, f.settle_time, Range::non_negative());
    s->finish();
  }
  f.seed = static_cast<std::uint64_t>(r.integer_or("seed", 1, 0, 2147483647));
  r.finish();
  return f;
}

AirDragSpec read_drag(Reader r) {
  AirDragSpec d;
  d.where = r.where();
  d.air_density = r.quantity_or("air_density", dim::kDensity, d.air_density, Range::positive());
  for (auto& [name, mr] : r.named_maps("materials")) {
    d.coefficients.push_back(
        {name, mr.where(), mr.quantity("coefficient", dim::kNone, Range::between(1e-6, 100.0))});
    mr.finish();
  }
  if (d.coefficients.empty())
    r.fail("materials",
           "name the materials the air acts on, e.g. materials: {stalk: "
           "{coefficient: 0.36}}");
  r.finish();
  return d;
}

LiquidModelSpec read_liquid(Reader r) {
  LiquidModelSpec l;
  l.where = r.where();
  l.material = r.string("material");
  l.material_where = r.where("material");
  l.absorption_time =
      r.quantity_or("absorption_time", dim::kTime, l.absorption_time, Range::positive());
  l.conduction_time =
      r.quantity_or("conduction_time", dim::kTime, l.conduction_time, Range::positive());
  l.min_gradient =
      r.quantity_or("min_gradient", dim::kNone, l.min_gradient, Range::between(0.0, 1.0));
  l.saturation = r.quantity_or("saturation", dim::kNone, l.saturation, Range::between(0.0, 0.99));
  l.initial_content = r.quantity_or("initial_content", dim::kNone, l.initial_content,
                                    Range::between(0.0, l.saturation));
  l.min_volume_fraction = r.quantity_or("min_volume_fraction", dim::kNone, l.min_volume_fraction,
                                        Range::between(1e-6, 0.99));
  r.finish();
  return l;
}

ClampSpec read_clamp(const std::string& name, Reader r) {
  ClampSpec c;
  c.name = name;
  c.where = r.where();
  c.region = read_box(r.map("region"));
  c.region_where = r.where("region");
  c.link = r.string_or("link", "");  // "": fixed in space
  c.link_where = r.where("link");
  r.finish();
  return c;
}

}  // namespace

std::array<Vec3, 2> read_box(Reader r) {
  const Vec3 lo = r.vec3("lo", dim::kLength), hi = r.vec3("hi", dim::kLength);
  if ((hi.array() <= lo.array()).any()) r.fail("hi", "must be above lo in x, y and z");
  r.finish();
  return {lo, hi};
}

BedSpec read_bed(Reader r, const std::string& scene_folder) {
  BedSpec b;
  b.where = r.where();
  for (auto& [name, mr] : r.named_maps("materials")) b.materials.push_back(read_material(name, mr));
  if (b.materials.empty()) r.fail("materials", "a bed needs at least one material");
  for (auto& [name, pr] : r.named_maps("pairs")) b.pairs.push_back(read_pair(name, pr));
  b.rolling = r.choice("rolling", {"constant_torque", "edem", "none"}, b.rolling);
  if (r.has("prepare_dt")) {
    b.prepare_dt_where = r.where("prepare_dt");
    b.prepare_dt = r.quantity("prepare_dt", dim::kTime, Range::positive());
  }
  if (r.has("dt")) {
    b.dt_where = r.where("dt");
    const std::string text = r.string("dt");
    // "0.1 rayleigh": a fraction of the Rayleigh time of the smallest, softest particle.
    const std::string word = "rayleigh";
    if (text.size() > word.size() &&
        text.compare(text.size() - word.size(), word.size(), word) == 0) {
      char* end = nullptr;
      const std::string number = text.substr(0, text.size() - word.size());
      const double f = std::strtod(number.c_str(), &end);
      while (end && *end == ' ') ++end;
      if (end == number.c_str() || (end && *end != 0) || !(f > 0.0) || f > 1.0)
        r.fail("dt", fmt::format("'{}': expected a fraction of the Rayleigh time above 0 and "
                                 "at most 1, e.g. 0.2 rayleigh",
                                 text));
      b.dt_rayleigh = f;
    } else if (text != "auto") {
      b.dt = r.quantity("dt", dim::kTime, Range::positive());
    }
  }
  Reader bin = r.map("bin");
  b.bin_lo = bin.vec3_or("origin", dim::kLength, Vec3::Zero());
  Vec3 size = bin.vec3("size", dim::kLength);
  if ((size.array() <= 0.0).any()) bin.fail("size", "every edge of the bin must be positive");
  b.bin_hi = b.bin_lo + size;
  b.wall_material = bin.string("material");
  b.wall_where = bin.where("material");
  const SourceLocation size_where = bin.where("size");
  const std::string walls = bin.choice("walls", {"box", "floor", "periodic_y"}, "box");
  b.floor_only = walls == "floor";
  b.periodic_y = walls == "periodic_y";
  bin.finish();
  if (auto fr = r.optional_map("fill")) {
    b.fill = read_fill(*fr, size.z());
    if (b.fill->region) {
      const auto& reg = *b.fill->region;
      if ((reg[0].array() < b.bin_lo.array()).any() ||
          (reg[1].head<2>().array() > b.bin_hi.head<2>().array()).any())
        fr->fail("region", "the fill region must lie inside the bin");
    }
  }
  if (auto tr = r.optional_map("tube")) {
    if (b.fill) r.fail("tube", "give fill: (a lattice) or tube: (a tube of spheres), not both");
    b.tube = read_tube(*tr);
    const TubeSpec& t = *b.tube;
    // Every copy's centre (the outermost two decide).
    for (double k : {-0.5 * (t.copies - 1), 0.5 * (t.copies - 1)}) {
      const Vec3 c = t.centre + k * t.spacing;
      if ((c.array() < b.bin_lo.array()).any() ||
          (c.head<2>().array() > b.bin_hi.head<2>().array()).any())
        tr->fail(t.copies > 1 ? "spacing" : "centre",
                 t.copies > 1 ? "the outermost copies' centres must lie inside the bin"
                              : "the tube's centre must lie inside the bin");
    }
  }
  if (auto br = r.optional_map("bonds")) b.bonds = read_bonds(*br);
  if (auto lr = r.optional_map("liquid")) b.liquid = read_liquid(*lr);
  if (auto dr = r.optional_map("drag")) b.drag = read_drag(*dr);
  for (auto& [name, sr] : r.named_maps("sources")) b.sources.push_back(read_source(name, sr));
  for (auto& [name, cr] : r.named_maps("clamps")) {
    // Why refused: a clamp sets its particles where its body carries them, past the seam
    // or not; nothing wraps them (not yet needed by a scene).
    if (b.periodic_y)
      cr.fail("", "a clamp cannot hold particles in a bed periodic in y (bin.walls: periodic_y)");
    b.clamps.push_back(read_clamp(name, cr));
  }
  for (auto& [name, tr] : r.named_maps("templates")) b.templates.push_back(read_template(name, tr));
  for (auto& [name, sr] : r.named_maps("strew")) {
    b.strew.push_back(read_strew(name, sr));
    const StrewSpec& st = b.strew.back();
    bool known = false;
    for (const TemplateSpec& t : b.templates) known |= t.name == st.templ;
    if (!known) sr.fail("template", fmt::format("no template '{}' in bed.templates", st.templ));
    if (!b.fill) sr.fail("", "bed.strew lays clumps on a filled bed: it needs bed.fill");
  }
  b.max_overlap =
      r.quantity_or("max_overlap", dim::kNone, b.max_overlap, Range::between(0.01, 1.0));
  b.skin = r.quantity_or("skin", dim::kLength, b.skin, Range::positive());
  b.max_speed = r.quantity_or("max_speed", dim::kVelocity, b.max_speed, Range::positive());
  if (r.has("density_scale")) {
    b.density_scale_where = r.where("density_scale");
    b.density_scale = r.quantity("density_scale", dim::kNone, Range::positive());
  }
  if (r.has("coarse_grain")) {
    b.coarse_grain_where = r.where("coarse_grain");
    b.coarse_grain = r.quantity("coarse_grain", dim::kNone, Range::between(1.0, 10.0));
    const double a = b.coarse_grain;
    // The scaling keeps the stresses of a bed of spheres in Hertz-Mindlin contact; tilth has
    // no rule for the rest, so it refuses them rather than scale them wrongly.
    const char* why = b.tube                   ? "a tube (its spheres make the straw's wall)"
                      : b.bonds                ? "bonds (their stiffness per area and radius)"
                      : b.liquid               ? "a liquid (droplet sizes and contents)"
                      : !b.templates.empty()   ? "clumps (their shapes)"
                      : b.drag                 ? "air drag (its area per mass)"
                      : b.density_scale != 1.0 ? "density scaling"
                                               : nullptr;
    if (why && a != 1.0)
      r.fail("coarse_grain",
             fmt::format("coarse graining scales a bed of spheres; this bed has {}, for which "
                         "tilth has no scaling rule",
                         why));
    if (b.fill) {
      b.fill->radius *= a;
      // The settled bound is per particle: per unit mass it stays with alpha^3 more mass.
      b.fill->settle_energy *= a * a * a;
    }
    for (SourceSpec& s : b.sources) {
      s.radius *= a;
      s.radius_sd *= a;
    }
  }
  // The engine's neighbour grid needs three cells across a periodic width (dem/periodic.h):
  // said here with the bin's line, for the fill's spheres (sources and clumps are checked
  // when the run meets them).
  if (b.periodic_y && b.fill) {
    const double r_max = b.fill->radius * (1.0 + b.fill->radius_spread);
    const double r_min = b.fill->radius * (1.0 - b.fill->radius_spread);
    const double cell = 2.0 * r_max + (b.skin > 0.0 ? b.skin : 0.25 * r_min);
    if (b.bin_hi.y() - b.bin_lo.y() < 3.0 * cell)
      throw InputError(size_where,
                       fmt::format("bed.bin.size: a periodic bed {:g} m wide is less than three "
                                   "neighbour cells ({:g} m each: the largest sphere's "
                                   "diameter and the skin); make it at least {:g} m wide",
                                   b.bin_hi.y() - b.bin_lo.y(), cell, 3.0 * cell));
  }
  if (r.has("file")) {
    b.file_where = r.where("file");
    std::filesystem::path p(r.string("file"));
    if (p.is_relative()) p = std::filesystem::path(scene_folder) / p;
    b.file = p.lexically_normal().string();
  }
  r.finish();
  // A bed of streams alone starts empty (SPEC M4: the stalk comes from its factories).
  if (!b.fill && !b.tube && b.file.empty() && b.sources.empty())
    r.fail("fill",
           "a bed needs a fill: or a tube: (how to make it), a file: (a bed saved before), "
           "or sources: (it starts empty)");
  return b;
}

}  // namespace tilth::scene
