#include "model/bed_model.h"

#include <cmath>

#include <fmt/format.h>

#include "dem/bed/bed.h"

namespace tilth::model {

namespace {

int material_or_fail(const scene::BedSpec& b, const std::string& name,
                     const SourceLocation& where) {
  for (std::size_t i = 0; i < b.materials.size(); ++i)
    if (b.materials[i].name == name) return static_cast<int>(i);
  std::string names;
  for (const auto& m : b.materials) names += (names.empty() ? "" : ", ") + m.name;
  throw InputError(where, fmt::format("material '{}' is not in bed.materials ({})", name, names));
}

// bed.density_scale s: every mass the bed section gives (densities, bulk density, strewn
// mass) times s, so the scene makes the same particles, s times heavier.
void scale_density(scene::BedSpec& b, std::size_t nozzles) {
  const double s = b.density_scale;
  if (!b.fill && !b.tube)
    throw InputError(b.density_scale_where,
                     "bed.density_scale scales the particles the scene makes: it needs bed.fill "
                     "or bed.tube (a bed file alone keeps its masses)");
  if (!b.sources.empty() || nozzles > 0)
    throw InputError(b.density_scale_where,
                     "bed.density_scale is for quasi-static loading: particles thrown in by "
                     "sources or nozzles would fly under gravity / density_scale");
  for (scene::MaterialSpec& m : b.materials) m.density *= s;
  if (b.fill) {
    if (b.fill->bulk_density) *b.fill->bulk_density *= s;
    // Why: the scaled bed settles the same way, sqrt(s) times slower.
    b.fill->settle_time *= std::sqrt(s);
  }
  for (scene::StrewSpec& st : b.strew) st.mass_per_area *= s;
}

}  // namespace

dem::LatticeFill lattice_fill(const BedModel& bm) {
  const scene::BedSpec& b = bm.spec;
  const int material = bm.fill_material;
  const scene::FillSpec& f = *b.fill;
  dem::LatticeFill lf;
  lf.region.lo = f.region ? (*f.region)[0] : b.bin_lo;
  lf.region.hi =
      f.region ? (*f.region)[1] : Vec3(b.bin_hi.x(), b.bin_hi.y(), b.bin_lo.z() + f.height);
  lf.radius = f.radius;
  lf.radius_spread = f.radius_spread;
  lf.pitch_factor = f.pitch_factor;
  lf.jitter = f.jitter;
  lf.density = b.materials[material].density;
  lf.material = material;
  lf.seed = f.seed;
  return lf;
}

dem::TubeFill tube_fill(const BedModel& bm) {
  const scene::TubeSpec& t = *bm.spec.tube;
  dem::TubeFill tf;
  tf.centre = t.centre;
  tf.axis = t.axis;
  tf.sphere_radius = t.radius;
  tf.ring_radius = 0.5 * (t.outer_diameter - t.wall);
  tf.length = t.length;
  tf.rings = t.rings;
  tf.per_ring = t.per_ring;
  tf.angle = t.angle;
  tf.material = bm.fill_material;
  tf.density = bm.spec.materials[static_cast<std::size_t>(bm.fill_material)].density;
  return tf;
}

BedModel compile_bed(const scene::BedSpec& spec, const Vec3& gravity,
                     std::span<const scene::NozzleSpec> nozzles) {
  BedModel bm;
  bm.spec = spec;
  if (spec.density_scale != 1.0) scale_density(bm.spec, nozzles.size());
  const scene::BedSpec& b = bm.spec;
  dem::ModelSpec ms;
  for (const scene::MaterialSpec& m : b.materials)
    ms.materials.push_back({m.name, m.density, m.shear_modulus, m.poisson});
  const int wall = material_or_fail(b, b.wall_material, b.wall_where);
  if (b.fill) bm.fill_material = material_or_fail(b, b.fill->material, b.fill->material_where);
  if (b.tube) {
    bm.fill_material = material_or_fail(b, b.tube->material, b.tube->material_where);
    if (bm.fill_material == wall)
      throw InputError(b.tube->material_where,
                       fmt::format("'{}' is the bin's material: the tube is made of particles",
                                   b.tube->material));
    // Copies bonded to each other would be one straw: the gap between them must exceed the
    // bonds' reach (a contact radius reaches 2 R_c - 2 r between centres' surfaces).
    const scene::TubeSpec& t = *b.tube;
    if (t.copies > 1 && b.bonds) {
      const double gap = t.spacing.norm() - (t.outer_diameter - t.wall + 2.0 * t.radius);
      const double reach =
          b.bonds->max_gap >= 0.0 ? b.bonds->max_gap : 2.0 * (b.bonds->contact_radius - t.radius);
      if (gap <= reach)
        throw InputError(t.spacing_where,
                         fmt::format("the tube's copies are {:g} m apart at their surfaces, within "
                                     "the bonds' reach of {:g} m: they would be bonded into one",
                                     gap, reach));
    }
  }

  // Pairs: each unordered pair once; pairs no particle can take part in (wall-wall) may be
  // left out and get a neutral entry, every other missing pair is an error.
  const int nm = static_cast<int>(b.materials.size());
  std::vector<const scene::PairSpec*> table(static_cast<std::size_t>(nm * nm), nullptr);
  for (const scene::PairSpec& p : b.pairs) {
    int a = material_or_fail(b, p.a, p.where), c = material_or_fail(b, p.b, p.where);
    auto& slot = table[static_cast<std::size_t>(std::min(a, c) * nm + std::max(a, c))];
    if (slot) throw InputError(p.where, fmt::format("pair {}-{} is given twice", p.a, p.b));
    slot = &p;
    ms.pairs.push_back({a, c, {p.restitution, p.friction, p.rolling_friction}});
  }
  std::vector<bool> in_particles(static_cast<std::size_t>(nm), false);
  if (bm.fill_material >= 0) {
    in_particles[static_cast<std::size_t>(bm.fill_material)] = true;
  } else if (!b.file.empty()) {
    // A bed from a file may hold any material but the walls': every such pair is needed.
    for (int a = 0; a < nm; ++a) in_particles[static_cast<std::size_t>(a)] = a != wall;
  }
  if (const auto& l = b.liquid) {
    const int lm = material_or_fail(b, l->material, l->material_where);
    if (lm == wall || lm == bm.fill_material)
      throw InputError(l->material_where,
                       fmt::format("the liquid '{}' must be a material of its own, not the {}",
                                   l->material, lm == wall ? "bin's" : "fill's"));
    in_particles[static_cast<std::size_t>(lm)] = true;
    dem::LiquidSpec ls;
    ls.material = lm;
    ls.absorption_time = l->absorption_time;
    ls.conduction_time = l->conduction_time;
    ls.min_gradient = l->min_gradient;
    ls.initial_content = l->initial_content;
    ls.min_volume_fraction = l->min_volume_fraction;
    ls.saturation = l->saturation;
    ms.liquid = ls;
  }
  if (const auto& d = b.drag) {
    dem::DragSpec ds;
    ds.air_density = d->air_density;
    ds.coefficient.assign(static_cast<std::size_t>(nm), 0.0);
    // One entry per material: the scene refuses a key given twice.
    for (const scene::AirDragSpec::Coefficient& c : d->coefficients) {
      const int mi = material_or_fail(b, c.material, c.where);
      if (mi == wall)
        throw InputError(c.where, fmt::format("'{}' is the bin's material: the air acts on "
                                              "particles, not on the bin",
                                              c.material));
      ds.coefficient[static_cast<std::size_t>(mi)] = c.value;
    }
    ms.drag = ds;
  }
  // Sources make particles of the bed: their materials need pairs, their sizes a stable
  // step, their speeds room under the blow-up bound.
  double fastest = 0.0;
  std::vector<dem::ParticleKind> source_kinds;  // templates (strewn in the preparation too)
  std::vector<dem::ParticleKind> run_kinds;     // streams' and nozzles' spheres: the run only
  auto source_material = [&](const std::string& name, const SourceLocation& where) {
    const int mi = material_or_fail(b, name, where);
    if (mi == wall)
      throw InputError(where, fmt::format("'{}' is the bin's material: a source makes particles, "
                                          "not walls",
                                          name));
    in_particles[static_cast<std::size_t>(mi)] = true;
    return mi;
  };
  // Clump templates: their members are particles of the bed (pairs, stable step).
  for (const scene::TemplateSpec& t : b.templates) {
    const int mi = source_material(t.material, t.material_where);
    const double rho = b.materials[static_cast<std::size_t>(mi)].density;
    try {
      ms.templates.push_back(
          dem::make_line_template(t.name, t.spheres, t.radius, t.length, rho, mi));
    } catch (const InputError& e) {
      throw InputError(t.where, e.message());
    }
    source_kinds.push_back({mi, t.radius});
  }
  auto template_index = [&](const std::string& name) {
    for (std::size_t k = 0; k < b.templates.size(); ++k)
      if (b.templates[k].name == name) return static_cast<int>(k);
    return -1;
  };
  for (const scene::SourceSpec& src : b.sources) {
    dem::StreamSpec st;
    if (!src.templ.empty()) {
      st.templ = template_index(src.templ);
      if (st.templ < 0)
        throw InputError(src.templ_where,
                         fmt::format("no template '{}' in bed.templates", src.templ));
      const dem::ClumpTemplate& t = ms.templates[static_cast<std::size_t>(st.templ)];
      if (!src.centres_only && ((src.region[1] - src.region[0]).array() < 2.0 * t.extent).any())
        throw InputError(src.where, fmt::format("the region must be larger than one '{}' clump "
                                                "({:g} m across) in x, y and z, or give "
                                                "place: centres",
                                                t.name, 2.0 * t.extent));
      st.material = t.material;
    } else {
      st.material = source_material(src.material, src.material_where);
    }
    st.size = {src.radius, src.radius_sd};
    st.region = {src.region[0], src.region[1]};
    st.rate = src.rate;
    st.mass_rate = src.mass_rate;
    st.start = src.start;
    st.duration = src.duration;
    st.velocity = src.velocity;
    st.centres_only = src.centres_only;
    st.seed = src.seed;
    bm.streams.push_back(st);
    // (A template's spheres are among the kinds already.)
    if (st.templ < 0) run_kinds.push_back({st.material, src.radius - 3.0 * src.radius_sd});
    fastest = std::max(fastest, src.velocity.norm());
  }
  for (const scene::StrewSpec& st : b.strew) {
    dem::StrewFill sf;
    sf.templ = template_index(st.templ);  // known: the parser checked it
    sf.mass_per_area = st.mass_per_area;
    const auto& fr = b.fill->region;
    sf.region = st.region ? dem::Box{(*st.region)[0], (*st.region)[1]}
                : fr      ? dem::Box{(*fr)[0], (*fr)[1]}
                          : dem::Box{b.bin_lo, b.bin_hi};
    if ((sf.region.lo.head<2>().array() < b.bin_lo.head<2>().array()).any() ||
        (sf.region.hi.head<2>().array() > b.bin_hi.head<2>().array()).any())
      throw InputError(st.where, "bed.strew: the region must lie inside the bin");
    sf.orientation = st.orientation == "lying"     ? dem::StrewFill::Orientation::kLying
                     : st.orientation == "upright" ? dem::StrewFill::Orientation::kUpright
                                                   : dem::StrewFill::Orientation::kRandom;
    sf.seed = st.seed;
    bm.strews.push_back(sf);
  }
  for (const scene::NozzleSpec& nz : nozzles) {
    const int mi = source_material(nz.material, nz.material_where);
    // A droplet of the liquid shrinks to min_volume_fraction of its volume before it is spent.
    const double shrink = b.liquid && b.liquid->material == nz.material
                              ? std::cbrt(b.liquid->min_volume_fraction)
                              : 1.0;
    run_kinds.push_back({mi, shrink * (nz.radius - 3.0 * nz.radius_sd)});
    fastest = std::max(fastest, nz.speed);
  }
  if (const auto& bs = b.bonds) {
    BondModel bond;
    bond.material = material_or_fail(b, bs->material, bs->material_where);
    if (!in_particles[static_cast<std::size_t>(bond.material)] || bond.material == wall)
      throw InputError(bs->material_where,
                       fmt::format("bed.bonds joins particles of '{}', but no particle of the bed "
                                   "is made of it (the fill, tube or a source makes particles)",
                                   bs->material));
    if (!bs->cross.empty()) {
      bond.cross = material_or_fail(b, bs->cross, bs->cross_where);
      if (!in_particles[static_cast<std::size_t>(bond.cross)] || bond.cross == wall ||
          bond.cross == bond.material)
        throw InputError(bs->cross_where,
                         fmt::format("bed.bonds.cross: '{}' must be another material of the "
                                     "bed's particles",
                                     bs->cross));
    }
    bond.params.normal_stiffness = bs->normal_stiffness;
    bond.params.shear_stiffness = bs->shear_stiffness;
    bond.params.normal_strength = bs->normal_strength;
    bond.params.shear_strength = bs->shear_strength;
    bond.params.radius = bs->radius;
    bond.params.damping = bs->damping;
    bond.params.torsion_factor = bs->torsion_factor;
    bond.reach = bs->contact_radius > 0 ? dem::BondReach::contact_radius(bs->contact_radius)
                                        : dem::BondReach::gap(bs->max_gap);
    bond.at = bs->at;
    bm.bonds = bond;
  }
  for (int a = 0; a < nm; ++a)
    for (int c = a; c < nm; ++c) {
      if (table[static_cast<std::size_t>(a * nm + c)]) continue;
      if (in_particles[static_cast<std::size_t>(a)] || in_particles[static_cast<std::size_t>(c)])
        throw InputError(
            b.where,
            fmt::format("bed.pairs: pair {}-{} is missing (particles of '{}' can touch '{}')",
                        b.materials[a].name, b.materials[c].name,
                        in_particles[static_cast<std::size_t>(a)] ? b.materials[a].name
                                                                  : b.materials[c].name,
                        in_particles[static_cast<std::size_t>(a)] ? b.materials[c].name
                                                                  : b.materials[a].name));
      ms.pairs.push_back({a, c, {}});
    }

  // Why over s: the particles' weights stay as they are (docs/decisions.md).
  ms.gravity = gravity / b.density_scale;
  ms.max_overlap_fraction = b.max_overlap;
  ms.skin = b.skin;
  ms.max_speed = b.max_speed;
  ms.rolling = b.rolling == "none"   ? dem::RollingModel::kNone
               : b.rolling == "edem" ? dem::RollingModel::kEdem
                                     : dem::RollingModel::kConstantTorque;
  double fill_top =
      b.fill ? (b.fill->region ? (*b.fill->region)[1].z() : b.bin_lo.z() + b.fill->height)
             : b.bin_hi.z();
  if (b.tube)
    fill_top = b.tube->centre.z() + 0.5 * (b.tube->copies - 1) * std::abs(b.tube->spacing.z()) +
               0.5 * b.tube->length * std::abs(b.tube->axis.z()) + 0.5 * b.tube->outer_diameter;
  // Why the margins: particles thrown above the bin or past its ends are lost, not tracked.
  ms.domain.lo = b.bin_lo - Vec3(0.0, 0.0, 0.05);
  ms.domain.hi = Vec3(b.bin_hi.x(), b.bin_hi.y(), std::max(b.bin_hi.z(), fill_top) + 1.0);
  dem::Box bin{b.bin_lo, Vec3(b.bin_hi.x(), b.bin_hi.y(), ms.domain.hi.z())};
  // A fixed stream must make its particles inside the domain (carried ones: couple/sources).
  for (const scene::SourceSpec& src : b.sources)
    if (src.link.empty() && !ms.domain.contains(dem::Box{src.region[0], src.region[1]}))
      throw InputError(src.where,
                       fmt::format("stream '{}': its region is not inside the bed's domain "
                                   "[{:g}, {:g}, {:g}] .. [{:g}, {:g}, {:g}] m (the bin, 1 m "
                                   "above it)",
                                   src.name, ms.domain.lo.x(), ms.domain.lo.y(), ms.domain.lo.z(),
                                   ms.domain.hi.x(), ms.domain.hi.y(), ms.domain.hi.z()));
  if (b.floor_only) {
    ms.planes.push_back({"floor", bin.lo, Vec3::UnitZ(), wall});
  } else if (b.periodic_y) {
    ms.periodic_y = true;
    ms.planes.push_back({"floor", bin.lo, Vec3::UnitZ(), wall});
    ms.planes.push_back({"wall_x_lo", bin.lo, Vec3::UnitX(), wall});
    ms.planes.push_back({"wall_x_hi", bin.hi, -Vec3::UnitX(), wall});
  } else {
    dem::add_box_walls(ms, bin, wall, false);
  }

  if (b.fill) {
    bm.kinds.push_back({bm.fill_material, b.fill->radius * (1.0 - b.fill->radius_spread)});
    bm.fill_count = dem::lattice_count(lattice_fill(bm));
  }
  if (b.tube) {
    bm.kinds.push_back({bm.fill_material, b.tube->radius});
    bm.fill_count = tube_fill(bm).count() * static_cast<std::size_t>(b.tube->copies);
  }
  bm.kinds.insert(bm.kinds.end(), source_kinds.begin(), source_kinds.end());
  // What the preparation makes (fill, tube, strewn templates): its step limit, for prepare_dt.
  const std::vector<dem::ParticleKind> prepared_kinds = bm.kinds;
  bm.kinds.insert(bm.kinds.end(), run_kinds.begin(), run_kinds.end());
  // The blow-up speed bound must leave room for what the sources throw in (dem::Model).
  ms.source_speed = fastest;
  // dt: given, or a fraction of the Rayleigh time of the softest smallest particle.
  ms.dt = b.dt.value_or(1.0);
  dem::StepEstimate prepare_step;
  {
    dem::Model probe(ms);
    bm.step = dem::estimate_time_step(probe, bm.kinds);
    if (!prepared_kinds.empty()) prepare_step = dem::estimate_time_step(probe, prepared_kinds);
  }
  bm.dt_auto = !b.dt;
  if (bm.dt_auto) {
    if (bm.kinds.empty())
      throw InputError(b.dt_where,
                       fmt::format("dt: {} needs the particle sizes: give bed.fill, "
                                   "or a dt",
                                   b.dt_rayleigh ? "a fraction of the Rayleigh time" : "auto"));
    ms.dt = b.dt_rayleigh ? *b.dt_rayleigh * bm.step.rayleigh_time : bm.step.auto_dt;
    if (ms.dt > ms.dt_safety * bm.step.stable_dt)
      throw InputError(b.dt_where,
                       fmt::format("bed.dt = {:g} Rayleigh times = {:g} s is above the stable "
                                   "limit {:g} s ({})",
                                   *b.dt_rayleigh, ms.dt, bm.step.stable_dt, bm.step.describe()));
  } else if (!bm.kinds.empty() && ms.dt > ms.dt_safety * bm.step.stable_dt) {
    throw InputError(b.dt_where,
                     fmt::format("bed.dt = {:g} s is above the stable limit {:g} s ({})", ms.dt,
                                 bm.step.stable_dt, bm.step.describe()));
  }
  bm.dem = std::make_shared<const dem::Model>(ms);
  bm.prepare_dt = b.prepare_dt.value_or(ms.dt);
  // Why the preparation's own limit: streams and nozzles do not run while a bed is prepared,
  // so their small particles do not bound prepare_dt.
  if (b.prepare_dt && !prepared_kinds.empty() &&
      bm.prepare_dt > ms.dt_safety * prepare_step.stable_dt)
    throw InputError(b.prepare_dt_where,
                     fmt::format("bed.prepare_dt = {:g} s is above the stable limit {:g} s ({})",
                                 bm.prepare_dt, prepare_step.stable_dt, prepare_step.describe()));

  // The recipe: everything that decides the settled bed, in a stable text form.
  std::string r =
      fmt::format("tilth bed recipe 1\ngravity {:.17g} {:.17g} {:.17g}\ndt {:.17g}\nrolling {}\n",
                  gravity.x(), gravity.y(), gravity.z(), bm.prepare_dt, b.rolling);
  if (b.density_scale != 1.0) r += fmt::format("density_scale {:.17g}\n", b.density_scale);
  for (const auto& m : b.materials)
    r += fmt::format("material {} {:.17g} {:.17g} {:.17g}\n", m.name, m.density, m.shear_modulus,
                     m.poisson);
  for (const auto& p : b.pairs)
    r += fmt::format("pair {}-{} {:.17g} {:.17g} {:.17g}\n", p.a, p.b, p.restitution, p.friction,
                     p.rolling_friction);
  r += fmt::format("bin {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {}\n", b.bin_lo.x(),
                   b.bin_lo.y(), b.bin_lo.z(), b.bin_hi.x(), b.bin_hi.y(), b.bin_hi.z(),
                   b.wall_material);
  if (b.fill) {
    const scene::FillSpec& f = *b.fill;
    if (f.region)
      r += fmt::format("region {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n",
                       (*f.region)[0].x(), (*f.region)[0].y(), (*f.region)[0].z(),
                       (*f.region)[1].x(), (*f.region)[1].y(), (*f.region)[1].z());
    r += fmt::format(
        "fill {} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {} {:.17g} {:.17g} {:.17g} {}\n",
        f.material, f.radius, f.radius_spread, f.height, f.pitch_factor, f.jitter,
        f.bulk_density ? fmt::format("{:.17g}", *f.bulk_density) : "none", f.cube, f.settle_energy,
        f.settle_time, f.seed);
  }
  if (b.tube) {
    const scene::TubeSpec& t = *b.tube;
    r += fmt::format(
        "tube {} {:.17g} {:.17g} {:.17g} {:.17g} {} {} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} "
        "{:.17g} {:.17g}\n",
        t.material, t.radius, t.length, t.outer_diameter, t.wall, t.rings, t.per_ring, t.axis.x(),
        t.axis.y(), t.axis.z(), t.centre.x(), t.centre.y(), t.centre.z(), t.angle);
    if (t.copies > 1)
      r += fmt::format("tube copies {} {:.17g} {:.17g} {:.17g}\n", t.copies, t.spacing.x(),
                       t.spacing.y(), t.spacing.z());
  }
  for (const scene::TemplateSpec& t : b.templates)
    r += fmt::format("template {} {} {} {:.17g} {:.17g}\n", t.name, t.material, t.spheres, t.radius,
                     t.length);
  for (const scene::StrewSpec& st : b.strew) {
    r += fmt::format("strew {} {} {:.17g} {} {}", st.name, st.templ, st.mass_per_area,
                     st.orientation, st.seed);
    if (st.region)
      r += fmt::format(" {:.17g} {:.17g} {:.17g} {:.17g}", (*st.region)[0].x(), (*st.region)[0].y(),
                       (*st.region)[1].x(), (*st.region)[1].y());
    r += "\n";
  }
  bm.recipe = r;
  return bm;
}

}  // namespace tilth::model
