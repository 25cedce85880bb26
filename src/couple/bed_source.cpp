#include "couple/bed_source.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "dem/bed/bed.h"
#include "dem/timestep.h"
#include "post/json.h"

namespace tilth::couple {

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) return {};
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

double surface_height(const dem::State& s) {
  // Why free spheres only: straw lying on the soil or standing in it is not its surface.
  std::vector<double> top;
  top.reserve(s.n);
  for (std::size_t i = 0; i < s.n; ++i)
    if (!s.is_member(i)) top.push_back(s.z[i] + s.radius[i]);
  if (top.empty())
    for (std::size_t i = 0; i < s.n; ++i) top.push_back(s.z[i] + s.radius[i]);
  if (top.empty()) return 0.0;
  // Why the 99th percentile: a few particles resting on top must not set the surface.
  const std::size_t k = top.size() - 1 - top.size() / 100;
  std::nth_element(top.begin(), top.begin() + static_cast<long>(k), top.end());
  return top[k];
}

namespace {

void measure(const model::BedModel& bed, const dem::State& s, BedReport& r) {
  r.particles = s.n;
  r.surface = surface_height(s);
  r.bytes = s.bytes();
  const scene::BedSpec& b = bed.spec;
  double cube = b.fill ? b.fill->cube : 0.3;
  // The cubes tile the filled area (the fill region when there is one) up to the surface.
  Vec3 lo = b.fill && b.fill->region ? (*b.fill->region)[0] : b.bin_lo;
  Vec3 hi = b.fill && b.fill->region ? (*b.fill->region)[1] : b.bin_hi;
  dem::Box region{Vec3(lo.x(), lo.y(), b.bin_lo.z()), Vec3(hi.x(), hi.y(), r.surface)};
  dem::DensityCubes d = dem::bulk_density_cubes(s, region, cube);
  r.cubes = d.values.size();
  r.bulk_density = d.mean;
  r.bulk_density_min = d.min;
  r.bulk_density_max = d.max;
  r.bulk_density_cubes = d.values;
  r.clumps = s.clumps.size();
  r.clump_mass = 0.0;
  for (double m : s.clumps.mass) r.clump_mass += m;
  // The first free sphere gives the (adjusted) particle density.
  std::size_t first = 0;
  while (first < s.n && s.is_member(first)) ++first;
  if (first < s.n)
    r.particle_density =
        s.mass[first] / (4.0 / 3.0 * 3.14159265358979323846 * std::pow(s.radius[first], 3));
}

}  // namespace

namespace {

// A tube (bed.tube) is made where the scene puts it and not settled: it is to be bonded as
// it is, its rest shape the straight tube (docs/bonds.md).
std::unique_ptr<dem::State> make_tube(const model::BedModel& bed, BedReport& r,
                                      const std::function<void(const std::string&)>& progress) {
  auto t0 = std::chrono::steady_clock::now();
  auto state = std::make_unique<dem::State>();
  const scene::TubeSpec& spec = *bed.spec.tube;
  for (int k = 0; k < spec.copies; ++k) {
    dem::TubeFill tf = model::tube_fill(bed);
    tf.centre += (k - 0.5 * (spec.copies - 1)) * spec.spacing;
    dem::fill_tube(*state, tf);
  }
  const dem::TubeFill tf = model::tube_fill(bed);
  if (progress)
    progress(
        fmt::format("bed: {} tube{} of {} spheres ({} rings of {}; pitch {:.4g} mm, chord "
                    "{:.4g} mm)",
                    spec.copies, spec.copies > 1 ? "s" : "", tf.count(), tf.rings, tf.per_ring,
                    tf.pitch() * 1e3, tf.chord() * 1e3));
  r.settled = true;
  measure(bed, *state, r);
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return state;
}

}  // namespace

std::unique_ptr<dem::State> prepare_bed(const model::BedModel& bed, BedReport& r,
                                        const std::function<void(const std::string&)>& progress) {
  if (bed.spec.tube) return make_tube(bed, r, progress);
  // Streams alone: the run starts with nothing in the bin.
  if (!bed.spec.fill) {
    r.settled = true;
    if (progress) progress("bed: empty at the start (its sources fill it)");
    return std::make_unique<dem::State>();
  }
  auto t0 = std::chrono::steady_clock::now();
  const scene::BedSpec& b = bed.spec;
  const scene::FillSpec& f = *b.fill;
  // Settling moves no liquid (the run gives the solids their content): the dry model
  // keeps the fused fast step.
  dem::ModelSpec dry = bed.dem->spec();
  dry.liquid.reset();
  // Nor air: a settling bed moves at mm/s, where drag is under 1e-6 of the weight.
  dry.drag.reset();
  dry.dt = bed.prepare_dt;  // bed.prepare_dt, or the run's dt
  const dem::Model model(dry);
  auto state = std::make_unique<dem::State>();
  const dem::LatticeFill lf = model::lattice_fill(bed);
  dem::fill_lattice(*state, lf);
  if (progress) progress(fmt::format("bed: {} spheres on a lattice; settling", state->n));
  const auto max_steps = static_cast<std::uint64_t>(std::ceil(f.settle_time / model.dt()));
  // Each settling adds its steps to the simulated time and its checks to the curve.
  auto settle = [&]() {
    constexpr std::uint64_t kCheckEvery = 100;
    std::vector<double> ke;
    dem::SettleResult res =
        dem::settle(model, *state, f.settle_energy, max_steps, kCheckEvery, &ke);
    for (std::size_t k = 0; k < ke.size(); ++k) {
      const auto steps = std::min<std::uint64_t>((k + 1) * kCheckEvery, res.steps);
      r.settle_t.push_back(r.settle_time + static_cast<double>(steps) * model.dt());
      r.settle_ke.push_back(ke[k]);
    }
    r.settle_time += static_cast<double>(res.steps) * model.dt();
    return res;
  };
  dem::SettleResult sr = settle();
  if (f.bulk_density) {
    // SPEC M1: the bulk density is reached by adjusting the particle density, checked in
    // cubes; the bed then settles again under its new weight.
    BedReport first;
    measure(bed, *state, first);
    if (first.bulk_density <= 0.0)
      throw InputError(b.where,
                       fmt::format("bed.fill.cube ({:g} m) does not fit in the settled bed "
                                   "({:g} m deep): no cube to measure the bulk density in",
                                   f.cube, first.surface - b.bin_lo.z()));
    double rho = dem::adjusted_particle_density(lf.density, first.bulk_density, *f.bulk_density);
    dem::set_particle_density(*state, rho);
    if (progress)
      progress(fmt::format("bed: bulk density {:.1f} kg/m^3, particle density set to {:.1f} kg/m^3",
                           first.bulk_density, rho));
    dem::SettleResult again = settle();
    sr.settled = again.settled;
    sr.kinetic_energy = again.kinetic_energy;
  }
  if (!bed.strews.empty()) {
    // Clumps are laid on the settled (and adjusted) soil, then settle with it; standing
    // stubble comes last and is not settled (it would fall: bonds are to hold it).
    const auto upright = dem::StrewFill::Orientation::kUpright;
    // Strew k of the scene (bed.strew, same order); a failure points at its entry.
    auto strew = [&](std::size_t k, double surface) {
      try {
        r.clump_area += dem::strew_clumps(model, *state, bed.strews[k], surface).area;
      } catch (const InputError& e) {
        throw InputError(b.strew[k].where, e.message());
      }
    };
    const double surface = surface_height(*state);
    for (std::size_t k = 0; k < bed.strews.size(); ++k)
      if (bed.strews[k].orientation != upright) strew(k, surface);
    if (progress)
      progress(fmt::format("bed: {} clumps strewn on {:.4g} m^2; settling", state->clumps.size(),
                           r.clump_area));
    dem::SettleResult again = settle();
    sr.settled = again.settled;
    sr.kinetic_energy = again.kinetic_energy;
    for (std::size_t k = 0; k < bed.strews.size(); ++k)
      if (bed.strews[k].orientation == upright) strew(k, surface_height(*state));
  }
  r.settled = sr.settled;
  r.kinetic_energy = sr.kinetic_energy;
  measure(bed, *state, r);
  // The run starts its clock at zero on the settled bed.
  state->time = 0.0;
  state->steps = 0;
  // Particles lost while settling belong to the preparation, not to the run.
  r.removed_while_preparing = state->removed;
  state->removed = 0;
  state->removed_mass = 0.0;
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return state;
}

bool saved_bed_usable(const model::BedModel& bed) {
  const std::string& file = bed.spec.file;
  std::error_code ec;  // an unreadable or over-long name is no usable file
  if (file.empty() || !std::filesystem::exists(file, ec)) return false;
  return !(bed.spec.fill || bed.spec.tube) || read_text(file + ".recipe") == bed.recipe;
}

void throw_no_bed_file(const model::BedModel& bed) {
  throw InputError(
      bed.spec.file_where,
      fmt::format("bed file '{}' does not exist, and without a bed.fill (or tube) there is "
                  "no recipe to make it",
                  bed.spec.file));
}

void check_loaded_time_step(const model::BedModel& bed, const dem::State& state) {
  if (state.n == 0) return;
  const dem::StepEstimate e = dem::estimate_time_step(*bed.dem, state);
  const double dt = bed.dem->dt();
  if (dt > bed.dem->spec().dt_safety * e.stable_dt)
    throw InputError(bed.spec.dt ? bed.spec.dt_where : bed.spec.file_where,
                     fmt::format("bed.dt = {:g} s is above the stable limit {:g} s of the "
                                 "particles in '{}' ({})",
                                 dt, e.stable_dt, bed.spec.file, e.describe()));
}

void check_loaded_clumps(const model::BedModel& bed, const dem::State& state) {
  const auto& templates = bed.dem->templates();
  for (std::size_t c = 0; c < state.clumps.size(); ++c) {
    const std::size_t k = state.clumps.templ[c];
    if (k >= templates.size() || templates[k].offset.size() != state.clumps.members[c])
      throw InputError(
          bed.spec.file_where,
          fmt::format("bed file '{}' holds clumps of template #{} with {} spheres, "
                      "which bed.templates does not define ({} templates); give the "
                      "templates the bed was made with, or prepare it again",
                      bed.spec.file, k + 1, state.clumps.members[c], templates.size()));
  }
}

std::unique_ptr<dem::State> obtain_bed(const model::BedModel& bed, bool force, BedReport& r,
                                       const std::function<void(const std::string&)>& progress) {
  const std::string& file = bed.spec.file;
  const std::string recipe_file = file + ".recipe";
  std::error_code ec;
  if (!force && !file.empty() && std::filesystem::exists(file, ec)) {
    // A bed without a fill is whatever the file holds; one with a fill must match its recipe.
    if (saved_bed_usable(bed)) {
      auto t0 = std::chrono::steady_clock::now();
      auto state = std::make_unique<dem::State>(dem::load_bed(file));
      check_loaded_time_step(bed, *state);
      check_loaded_clumps(bed, *state);
      r.reused = true;
      measure(bed, *state, r);
      r.settled = true;
      r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (progress) progress(fmt::format("bed: {} particles from {}", state->n, file));
      return state;
    }
    if (progress) progress(fmt::format("bed: {} was made by another recipe; preparing anew", file));
  }
  // Without fill or tube: a bed of streams starts empty; a named file had to exist.
  if (!bed.spec.fill && !bed.spec.tube && !file.empty()) throw_no_bed_file(bed);
  auto state = prepare_bed(bed, r, progress);
  if (!file.empty()) {
    std::filesystem::path dir = std::filesystem::path(file).parent_path();
    if (!dir.empty()) std::filesystem::create_directories(dir);
    // The recipe goes last: a run killed while saving leaves no recipe, so no reuse.
    std::filesystem::remove(recipe_file);
    dem::save_bed(*state, file);
    post::write_atomically(recipe_file, bed.recipe);
    if (progress) progress(fmt::format("bed: saved to {}", file));
    // The run goes on from the file, not from the state in memory: the file keeps no contact
    // history (it is rebuilt from contact), so only this way does the first run, which
    // prepared the bed, give the same result as every later run that loads it.
    state = std::make_unique<dem::State>(dem::load_bed(file));
  }
  return state;
}

}  // namespace tilth::couple
