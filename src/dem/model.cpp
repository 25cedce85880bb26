// Validation of a ModelSpec and the derived per-pair constants (physics.md).
#include "dem/model.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "core/error.h"

namespace tilth::dem {

namespace {

[[noreturn]] void bad(const std::string& message) { throw InputError({}, message); }

}  // namespace

double damping_beta(double restitution) {
  const double l = std::log(restitution);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

void add_box_walls(ModelSpec& spec, const Box& box, int material, bool lid) {
  const Vec3& lo = box.lo;
  const Vec3& hi = box.hi;
  spec.planes.push_back({"floor", lo, Vec3::UnitZ(), material});
  spec.planes.push_back({"wall_x_lo", lo, Vec3::UnitX(), material});
  spec.planes.push_back({"wall_x_hi", hi, -Vec3::UnitX(), material});
  spec.planes.push_back({"wall_y_lo", lo, Vec3::UnitY(), material});
  spec.planes.push_back({"wall_y_hi", hi, -Vec3::UnitY(), material});
  if (lid) spec.planes.push_back({"lid", hi, -Vec3::UnitZ(), material});
}

Model::Model(ModelSpec spec) : spec_(std::move(spec)) {
  const std::size_t nm = spec_.materials.size();
  if (nm == 0) bad("dem: at least one material is needed");
  if (nm > 65535) bad("dem: too many materials");
  for (const Material& m : spec_.materials) {
    if (!(m.density > 0.0) || !(m.shear_modulus > 0.0))
      bad(fmt::format("dem: material '{}' needs density > 0 and shear modulus > 0", m.name));
    if (!(m.poisson > -1.0 && m.poisson <= 0.5))
      bad(fmt::format("dem: material '{}': Poisson's ratio {} outside (-1, 0.5]", m.name,
                      m.poisson));
  }
  if (!(spec_.dt > 0.0)) bad("dem: time step dt must be > 0");
  const Box& d = spec_.domain;
  if (!(d.hi.x() > d.lo.x() && d.hi.y() > d.lo.y() && d.hi.z() > d.lo.z()))
    bad("dem: domain box must have hi > lo on every axis");
  for (PlaneWall& p : spec_.planes) {
    const double len = p.normal.norm();
    if (!(len > 0.0)) bad(fmt::format("dem: plane wall '{}' has a zero normal", p.name));
    p.normal /= len;
    if (p.material < 0 || static_cast<std::size_t>(p.material) >= nm)
      bad(fmt::format("dem: plane wall '{}' has no valid material", p.name));
    if (spec_.periodic_y && std::abs(p.normal.y()) > 1e-12)
      bad(fmt::format("dem: plane wall '{}' faces y, across which the domain is periodic", p.name));
  }
  keep_box_ = d;
  if (spec_.periodic_y) {
    const double len = d.hi.y() - d.lo.y();
    periodic_ = Periodic{true, d.lo.y(), len, 1.0 / len, 0.5 * len};
    keep_box_.lo.y() = -std::numeric_limits<double>::infinity();
    keep_box_.hi.y() = std::numeric_limits<double>::infinity();
  }

  pairs_.assign(nm * nm, PairConstants{});
  std::vector<char> given(nm * nm, 0);
  for (const PairEntry& e : spec_.pairs) {
    if (e.a < 0 || e.b < 0 || static_cast<std::size_t>(e.a) >= nm ||
        static_cast<std::size_t>(e.b) >= nm)
      bad("dem: pair table refers to an unknown material");
    const PairParams& p = e.params;
    const std::string label = spec_.materials[static_cast<std::size_t>(e.a)].name + "-" +
                              spec_.materials[static_cast<std::size_t>(e.b)].name;
    if (!(p.restitution > 0.0 && p.restitution <= 1.0))
      bad(fmt::format("dem: pair {}: restitution {} outside (0, 1]", label, p.restitution));
    if (!(p.friction >= 0.0) || !(p.rolling_friction >= 0.0))
      bad(fmt::format("dem: pair {}: friction coefficients must be >= 0", label));
    const Material& ma = spec_.materials[static_cast<std::size_t>(e.a)];
    const Material& mb = spec_.materials[static_cast<std::size_t>(e.b)];
    const double ea = ma.youngs_modulus();
    const double eb = mb.youngs_modulus();
    PairConstants c;
    // Hertz (Johnson 1985, eq. 4.22): 1/E* = (1-nu_a^2)/E_a + (1-nu_b^2)/E_b.
    c.e_star = 1.0 / ((1.0 - ma.poisson * ma.poisson) / ea + (1.0 - mb.poisson * mb.poisson) / eb);
    // Mindlin (LIGGGHTS hertz/mindlin): 1/G* = 2(2-nu_a)(1+nu_a)/E_a + 2(2-nu_b)(1+nu_b)/E_b.
    c.g_star = 1.0 / (2.0 * (2.0 - ma.poisson) * (1.0 + ma.poisson) / ea +
                      2.0 * (2.0 - mb.poisson) * (1.0 + mb.poisson) / eb);
    c.beta = damping_beta(p.restitution);
    c.damp = -2.0 * std::sqrt(5.0 / 6.0) * c.beta;
    c.t_damp_ratio = std::sqrt(4.0 * c.g_star / c.e_star);
    c.friction = p.friction;
    c.rolling_friction = p.rolling_friction;
    const std::size_t ab = static_cast<std::size_t>(e.a) * nm + static_cast<std::size_t>(e.b);
    const std::size_t ba = static_cast<std::size_t>(e.b) * nm + static_cast<std::size_t>(e.a);
    if (given[ab]) bad(fmt::format("dem: pair {} given twice", label));
    given[ab] = given[ba] = 1;
    pairs_[ab] = pairs_[ba] = c;
  }
  for (std::size_t a = 0; a < nm; ++a)
    for (std::size_t b = a; b < nm; ++b)
      if (!given[a * nm + b])
        bad(fmt::format("dem: no pair parameters for {}-{}", spec_.materials[a].name,
                        spec_.materials[b].name));

  max_speed_ = spec_.max_speed;
  if (!(max_speed_ > 0.0)) {
    const double h = d.hi.z() - d.lo.z();
    max_speed_ =
        std::max(10.0 * std::sqrt(2.0 * spec_.gravity.norm() * h) + 10.0, 3.0 * spec_.source_speed);
  }
  if (!(spec_.max_overlap_fraction > 0.0)) bad("dem: max_overlap_fraction must be > 0");
  if (spec_.skin < 0.0) bad("dem: skin must be >= 0");
  if (const auto& l = spec_.liquid) {
    if (l->material < 0 || static_cast<std::size_t>(l->material) >= nm)
      bad("dem: the liquid has no valid material");
    if (!(l->absorption_time > 0.0) || !(l->conduction_time > 0.0))
      bad("dem: liquid absorption and conduction times must be > 0");
    if (!(l->min_gradient >= 0.0 && l->min_volume_fraction > 0.0 && l->min_volume_fraction < 1.0))
      bad("dem: liquid min_gradient must be >= 0 and min_volume_fraction in (0, 1)");
    if (!(l->initial_content >= 0.0 && l->initial_content <= l->saturation && l->saturation < 1.0))
      bad("dem: liquid contents need 0 <= initial_content <= saturation < 1");
  }
  if (spec_.templates.size() > 65535) bad("dem: too many clump templates");
  for (const ClumpTemplate& t : spec_.templates) {
    if (t.material < 0 || static_cast<std::size_t>(t.material) >= nm)
      bad(fmt::format("dem: clump template '{}' has no valid material", t.name));
    if (t.offset.empty() || t.offset.size() > 65535)
      bad(fmt::format("dem: clump template '{}' needs 1 to 65535 spheres", t.name));
  }
  if (const auto& air = spec_.drag) {
    if (!(air->air_density > 0.0)) bad("dem: drag needs an air density > 0");
    if (air->coefficient.size() != nm) bad("dem: drag needs one coefficient per material");
    for (double c : air->coefficient)
      if (!(c >= 0.0 && std::isfinite(c))) bad("dem: drag coefficients must be finite and >= 0");
    // A template of a material without drag needs no shape (and may be of any form).
    for (const ClumpTemplate& t : spec_.templates)
      drag_shapes_.push_back(air->coefficient[static_cast<std::size_t>(t.material)] > 0.0
                                 ? drag_shape(t)
                                 : DragShape{});
  }
}

int Model::material_index(const std::string& name) const {
  for (std::size_t i = 0; i < spec_.materials.size(); ++i)
    if (spec_.materials[i].name == name) return static_cast<int>(i);
  return -1;
}

int Model::template_index(const std::string& name) const {
  for (std::size_t i = 0; i < spec_.templates.size(); ++i)
    if (spec_.templates[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace tilth::dem
