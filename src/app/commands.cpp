#include "app/commands.h"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "api/compile_scene.h"
#include "app/progress.h"
#include "core/byte_io.h"
#include "couple/bed_source.h"
#include "couple/simulation.h"
#include "dem/bed/bed.h"
#include "dem/bonds/bond_timestep.h"
#include "dem/step.h"
#include "model/model.h"
#include "scene/spec.h"
#include "tilth/tilth.h"

namespace tilth::app {

namespace fs = std::filesystem;

scene::Override parse_override(const std::string& text) {
  std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError({"--set " + text, 0, 0}, "expected KEY=VALUE, e.g. --set depth=50mm");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

model::Model load(const RunOptions& opt) {
  std::vector<scene::Override> overrides = opt.overrides;
  if (opt.end > 0) overrides.push_back({"time.end", fmt::format("{} s", opt.end)});
  return api::compile_scene(opt.scene, overrides);
}

const char* joint_type(const model::Joint& j) {
  switch (j.type) {
    case model::Joint::Type::kRevolute:
      return "revolute";
    case model::Joint::Type::kContinuous:
      return "continuous";
    case model::Joint::Type::kPrismatic:
      return "prismatic";
    case model::Joint::Type::kFixed:
      return "fixed";
  }
  return "?";
}

void print_machine(const model::Model& m) {
  const model::Machine& mc = m.machine;
  fmt::print("machine   {} from {}: {} links, {:.3f} kg\n", mc.name, mc.urdf, mc.links.size(),
             mc.total_mass());
  for (const model::Link& l : mc.links)
    fmt::print("  link    {:<16} {:9.4f} kg  {} collision shapes\n", l.name, l.mass,
               l.collision.size());
  for (const model::Joint& j : mc.joints)
    fmt::print("  joint   {:<16} {:<10} {} -> {}\n", j.name, joint_type(j), mc.links[j.parent].name,
               mc.links[j.child].name);
  for (const model::Drive& d : m.drives)
    fmt::print("  drive   {:<16} joint {} at {:g} {} (limit {:g} {}){}\n", d.name,
               mc.joints[d.joint].name, d.speed, mc.joints[d.joint].is_angular() ? "rad/s" : "m/s",
               d.max_effort, mc.joints[d.joint].is_angular() ? "N*m" : "N",
               d.shaft < 0 ? "" : ", on the shaft: held at its start angle + speed * t");
  for (const model::Shaft& s : m.shafts)
    fmt::print("  shaft   {:<16} {} joints in phase; their total torque logged as {}.torque\n",
               s.name, s.drives.size(), s.name);
  for (std::size_t i = 0; i < m.loops.size(); ++i) {
    const model::Loop& l = m.loops[i];
    fmt::print("  loop    {:<16} {} <-> {} (gap at start {:.3g} mm)\n", l.name,
               mc.links[l.a.link].name, mc.links[l.b.link].name, m.loop_gap0[i] * 1e3);
  }
  for (const model::CoupledLink& c : m.coupled)
    fmt::print("  contact {:<16} meshes touch the bed as '{}'\n", mc.links[c.link].name,
               m.bed->dem->materials()[static_cast<std::size_t>(c.material)].name);
  for (const model::NozzleModel& n : m.nozzles)
    fmt::print("  nozzle  {:<16} on '{}': {:g} kg/s of '{}' at {:g} m/s, {} {:g} deg, {}\n", n.name,
               mc.links[static_cast<std::size_t>(n.link)].name, n.spray.mass_rate,
               m.bed->dem->materials()[static_cast<std::size_t>(n.spray.material)].name,
               n.spray.speed, n.spray.pattern == dem::SprayPattern::kCone ? "cone" : "flat fan",
               n.spray.angle * 180.0 / std::numbers::pi,
               n.window_joint < 0 ? std::string("always open")
               : n.encoder_counts > 0
                   ? fmt::format("behind valve {}: open while the {}-count encoder on '{}' is in "
                                 "[{}, {}) ({:.4g} .. {:.4g} deg)",
                                 n.valve, n.encoder_counts,
                                 mc.joints[static_cast<std::size_t>(n.window_joint)].name,
                                 n.count_from, n.count_to, 360.0 * n.count_from / n.encoder_counts,
                                 360.0 * n.count_to / n.encoder_counts)
                   : fmt::format("open while '{}' is in [{:g}, {:g}) deg",
                                 mc.joints[static_cast<std::size_t>(n.window_joint)].name,
                                 n.window_from * 180.0 / std::numbers::pi,
                                 n.window_to * 180.0 / std::numbers::pi));
  const scene::HitchSpec& h = m.scene.machine->hitch;
  fmt::print("hitch     {:g} m/s along [{:g} {:g} {:g}], vertical {}\n", h.speed, h.direction.x(),
             h.direction.y(), h.direction.z(),
             h.vertical == scene::VerticalMode::kHeld
                 ? "held"
                 : fmt::format("floating under {:g} N down-force", h.down_force));
  fmt::print("ground    {}\n",
             m.scene.ground ? fmt::format("plane at z = {:g} m", m.scene.ground->height) : "none");
}

void print_bed(const model::BedModel& b) {
  const scene::BedSpec& s = b.spec;
  fmt::print("bed       bin {:g} x {:g} x {:g} m, {} of '{}'\n", s.bin_hi.x() - s.bin_lo.x(),
             s.bin_hi.y() - s.bin_lo.y(), s.bin_hi.z() - s.bin_lo.z(),
             s.floor_only ? "a floor (open sides)" : "walls", s.wall_material);
  for (const auto& mat : s.materials)
    fmt::print("  material {:<10} density {:g} kg/m^3, G {:g} Pa, nu {:g}\n", mat.name, mat.density,
               mat.shear_modulus, mat.poisson);
  if (s.fill)
    fmt::print("  fill    {} spheres of '{}', r = {:g} mm, {}{}\n", b.fill_count, s.fill->material,
               s.fill->radius * 1e3,
               s.fill->region ? fmt::format("in [{:g} {:g} {:g}] .. [{:g} {:g} {:g}] m",
                                            (*s.fill->region)[0].x(), (*s.fill->region)[0].y(),
                                            (*s.fill->region)[0].z(), (*s.fill->region)[1].x(),
                                            (*s.fill->region)[1].y(), (*s.fill->region)[1].z())
                              : fmt::format("lattice to {:g} m", s.fill->height),
               s.fill->bulk_density
                   ? fmt::format(", bulk density {:g} kg/m^3", *s.fill->bulk_density)
                   : "");
  if (const auto& l = s.liquid)
    fmt::print(
        "  liquid  '{}': t_a {:g} s, t_c {:g} s, min gradient {:g}, solids start at {:g}, "
        "saturation {:g}, droplets spent at {:g} of their volume\n",
        l->material, l->absorption_time, l->conduction_time, l->min_gradient, l->initial_content,
        l->saturation, l->min_volume_fraction);
  for (const scene::SourceSpec& src : s.sources)
    fmt::print("  source  {:<10} {}, {}, from {:g} s{}\n", src.name,
               src.templ.empty() ? fmt::format("'{}' r = {:g} mm (sd {:g} mm)", src.material,
                                               src.radius * 1e3, src.radius_sd * 1e3)
                                 : fmt::format("clumps '{}'", src.templ),
               src.rate > 0.0        ? fmt::format("{:g} per s", src.rate)
               : src.mass_rate > 0.0 ? fmt::format("{:g} kg/s", src.mass_rate)
                                     : std::string("off (rate 0)"),
               src.start, src.link.empty() ? "" : ", moving with link '" + src.link + "'");
  for (const dem::ClumpTemplate& t : b.dem->templates())
    fmt::print(
        "  clump   {:<10} {} spheres of '{}', r = {:g} mm, {:g} mm long: {:.4g} g, principal "
        "moments {:.3g} {:.3g} {:.3g} kg m^2{}\n",
        t.name, t.offset.size(), b.dem->materials()[static_cast<std::size_t>(t.material)].name,
        t.radius[0] * 1e3, 2.0 * t.extent * 1e3, t.mass * 1e3, t.inertia[0], t.inertia[1],
        t.inertia[2], t.overlapping ? " (spheres overlap: union integrated)" : "");
  for (const dem::StrewFill& sf : b.strews) {
    const dem::ClumpTemplate& t = b.dem->templates()[static_cast<std::size_t>(sf.templ)];
    const double area =
        (sf.region.hi.x() - sf.region.lo.x()) * (sf.region.hi.y() - sf.region.lo.y());
    fmt::print("  strew   '{}' at {:g} kg/m^2 on {:g} m^2: {} clumps, {}\n", t.name,
               sf.mass_per_area, area, std::llround(sf.mass_per_area * area / t.mass),
               sf.orientation == dem::StrewFill::Orientation::kLying ? "lying at random headings"
               : sf.orientation == dem::StrewFill::Orientation::kUpright ? "upright (not settled)"
                                                                         : "random orientations");
  }
  if (s.tube) {
    const dem::TubeFill t = model::tube_fill(b);
    fmt::print(
        "  tube    {} spheres of '{}', r = {:g} mm: {} rings of {}, {:g} mm long, centres on a "
        "circle of r {:g} mm; pitch along {:.4g} mm, chord around {:.4g} mm (gaps {:.3g} and "
        "{:.3g} mm)\n",
        b.fill_count, s.tube->material, t.sphere_radius * 1e3, t.rings, t.per_ring, t.length * 1e3,
        t.ring_radius * 1e3, t.pitch() * 1e3, t.chord() * 1e3,
        (t.pitch() - 2.0 * t.sphere_radius) * 1e3, (t.chord() - 2.0 * t.sphere_radius) * 1e3);
  }
  if (const auto& bo = b.bonds)
    fmt::print(
        "  bonds   '{}' pairs {} at t = {:g} s: k_n {:g}, k_t {:g} N/m^3, R_B {:g} mm, "
        "sigma_max {:g}, tau_max {:g} Pa, damping {:g}\n",
        s.materials[static_cast<std::size_t>(bo->material)].name,
        std::isinf(bo->reach.max_distance)
            ? fmt::format("closer than {:g} mm", bo->reach.max_gap * 1e3)
            : fmt::format("with centres closer than {:g} mm (contact radius {:g} mm)",
                          bo->reach.max_distance * 1e3, 0.5 * bo->reach.max_distance * 1e3),
        bo->at, bo->params.normal_stiffness, bo->params.shear_stiffness, bo->params.radius * 1e3,
        bo->params.normal_strength, bo->params.shear_strength, bo->params.damping);
  fmt::print("  file    {}\n", s.file.empty()
                                   ? "none (prepared every run)"
                                   : (fs::exists(s.file) ? s.file : s.file + " (not made yet)"));
  if (b.kinds.empty())
    fmt::print("  time step {:g} s, checked against the particles of the bed file when read\n",
               b.dem->dt());
  else {
    const std::string how = b.spec.dt_rayleigh ? fmt::format(" ({:g} T_R)", *b.spec.dt_rayleigh)
                            : b.dt_auto        ? std::string(" (auto)")
                                               : std::string();
    fmt::print("  time step {:g} s{}; {}\n", b.dem->dt(), how, b.step.describe());
  }
}

// Cost of the real run, measured on a short stretch of it (not guessed).
// The models the run composes, so a user sees that a scene carries only what it needs.
void print_models(const model::Model& m) {
  std::vector<std::string> on, off;
  auto put = [&](bool active, const std::string& what) { (active ? on : off).push_back(what); };
  if (m.bed) {
    const scene::BedSpec& b = m.bed->spec;
    put(true, "Hertz-Mindlin contacts");
    put(b.coarse_grain != 1.0, b.coarse_grain != 1.0
                                   ? fmt::format("coarse graining (spheres x {:g})", b.coarse_grain)
                                   : std::string("coarse graining"));
    put(b.rolling != "none", fmt::format("rolling friction ({})", b.rolling));
    put(m.bed->bonds.has_value(), "bonds");
    put(m.bed->dem->spec().liquid.has_value(), "liquid");
    put(b.drag.has_value(), "air drag");
    put(!m.bed->dem->templates().empty(), "clumps");
    put(!m.bed->streams.empty() || !m.nozzles.empty(), "particle sources");
    put(!m.coupled.empty(), m.coupled.empty()
                                ? std::string("mesh walls")
                                : fmt::format("mesh walls ({} contact links)", m.coupled.size()));
  }
  if (m.has_machine())
    put(!m.loops.empty(), m.loops.empty() ? std::string("loop closures")
                                          : fmt::format("loop closures ({})", m.loops.size()));
  std::string a, b;
  for (const std::string& s : on) a += (a.empty() ? "" : ", ") + s;
  for (const std::string& s : off) b += (b.empty() ? "" : ", ") + s;
  fmt::print("models    {}{}\n", a.empty() ? "the machine alone" : a,
             b.empty() ? "" : "; not in this run: " + b);
}

void print_cost(const model::Model& m, std::unique_ptr<dem::State> bed) {
  std::size_t bytes = bed ? bed->bytes() : 0;
  std::size_t particles = bed ? bed->n : 0;
  couple::Simulation sim(m, "", std::move(bed));
  print_models(m);
  const long probe = std::min(m.bed ? 20L : 200L, m.base_steps());
  auto t0 = Clock::now();
  sim.advance(static_cast<double>(probe) * m.base_dt());
  double per_step = seconds_since(t0) / static_cast<double>(std::max(1L, probe));
  if (sim.has_bed()) bytes = std::max(bytes, sim.bed().bytes());
  if (const couple::Clamps* c = sim.clamps())
    for (std::size_t i = 0; i < c->count(); ++i) {
      const int link = m.clamp_links[i];
      fmt::print("clamp     {} holds {} particles ({:.4g} g), {}\n", m.scene.bed->clamps[i].name,
                 c->clamp(i).size(), c->clamp(i).mass() * 1e3,
                 link < 0 ? std::string("fixed in space")
                          : fmt::format("on link '{}'",
                                        m.machine.links[static_cast<std::size_t>(link)].name));
    }
  if (const dem::Bonds* b = sim.bonds())
    fmt::print("bonds     {} formed ({:.1f} per particle), {:.1f} MB\n", b->size() + b->broken,
               2.0 * static_cast<double>(b->size() + b->broken) /
                   static_cast<double>(std::max<std::size_t>(1, particles)),
               static_cast<double>(b->bytes()) / 1e6);
  if (const dem::Bonds* b = sim.bonds()) {
    // The same estimate the run refuses a dt by (when the bonds form), at the probe's end.
    const dem::BondStepEstimate e = dem::estimate_bond_time_step(sim.bed(), *b);
    const double dt = m.bed->dem->dt();
    fmt::print(
        "  time step {:g} s: omega_max dt = {:.3g} (Verlet needs < 2, accepted <= {:.3g}); {}\n",
        dt, e.omega_max * dt, e.omega_max * m.bed->dem->spec().dt_safety * e.stable_dt,
        e.describe());
  } else if (m.bed && m.bed->bonds) {
    fmt::print("bonds     form at t = {:g} s, after the probe: their time step is checked then\n",
               m.bed->bonds->at);
  }
  fmt::print("time      end {:g} s: {} steps of {:g} s{}\n", m.scene.time.end, m.base_steps(),
             m.base_dt(),
             m.has_machine() && m.bed ? fmt::format(", Bullet every {} (mbd_dt {:g} s)",
                                                    m.scene.time.coupling, m.scene.time.mbd_dt)
                                      : "");
  if (particles) {
    const dem::State::Memory mem = sim.bed().memory();
    const double n = static_cast<double>(particles);
    const std::size_t bond_bytes = sim.bonds() ? sim.bonds()->bytes() : 0;
    fmt::print(
        "memory    {:.1f} MB for {} particles ({:.0f} B each: particles {:.0f}, neighbour "
        "lists {:.0f}, liquid {:.0f}, clumps {:.0f}, bonds {:.0f})\n",
        static_cast<double>(std::max(bytes, mem.total()) + bond_bytes) / 1e6, particles,
        static_cast<double>(std::max(bytes, mem.total()) + bond_bytes) / n,
        static_cast<double>(mem.particles) / n, static_cast<double>(mem.neighbours) / n,
        static_cast<double>(mem.liquid) / n, static_cast<double>(mem.clumps) / n,
        static_cast<double>(bond_bytes) / n);
  }
  fmt::print(
      "cost      {:.3g} ms per step (measured over {} steps on {} threads): about {:.1f} s for the "
      "run\n",
      per_step * 1e3, probe, omp_get_max_threads(), per_step * static_cast<double>(m.base_steps()));
}

void print_bed_report(const couple::BedReport& r) {
  fmt::print(
      "bed       {} {} particles in {:.1f} s; surface at {:.4f} m; bulk density {:.1f} kg/m^3 "
      "(cubes {}: {:.1f} .. {:.1f}); particle density {:.1f} kg/m^3{}\n",
      r.reused ? "loaded" : "prepared", r.particles, r.wall_time, r.surface, r.bulk_density,
      r.cubes, r.bulk_density_min, r.bulk_density_max, r.particle_density,
      r.reused ? ""
               : fmt::format("; settled {:.3g} s simulated, KE {:.3g} J{}", r.settle_time,
                             r.kinetic_energy, r.settled ? "" : " (NOT below the bound)"));
  if (r.clumps > 0)
    fmt::print("clumps    {} ({:.4g} kg{})\n", r.clumps, r.clump_mass,
               r.clump_area > 0.0 ? fmt::format(", {:.4g} kg/m^2 strewn on {:.4g} m^2",
                                                r.clump_mass / r.clump_area, r.clump_area)
                                  : std::string());
}

// What the run computes at its end (summary.json `metrics`).
void print_metrics(const scene::MetricsSpec& metrics) {
  if (!metrics.mixing_index) return;
  const scene::MixingIndexSpec& mi = *metrics.mixing_index;
  std::string counted = "every solid";
  if (!mi.materials.empty()) {
    counted.clear();
    for (const auto& [name, where] : mi.materials) counted += (counted.empty() ? "" : ", ") + name;
  }
  fmt::print(
      "metrics   mixing_index: {} space{} of {:g} x {:g} mm, {} x {} cells, the layer from "
      "{:g} mm below {} up; counts {}\n",
      mi.spaces.size(), mi.spaces.size() == 1 ? "" : "s", mi.length * 1e3, mi.width * 1e3,
      mi.cells_along, mi.cells_across, mi.depth * 1e3,
      mi.top ? fmt::format("z = {:g} m", *mi.top) : "the start surface", counted);
  for (const scene::MixingSpaceSpec& sp : mi.spaces)
    fmt::print("  space   {:<10} centred at x = {:g} m, y = {:g} m\n", sp.name, sp.x, sp.y);
}

}  // namespace

int check_command(const RunOptions& opt) {
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  model::Model m = load(opt);
  const scene::SceneSpec& s = m.scene;
  fmt::print("scene     {} ({})\n", s.name, s.file);
  for (const scene::Param& p : s.params)
    fmt::print("param     {} = {}{}\n", p.name, p.text,
               p.overridden ? "  (set on the command line)" : "");
  if (m.has_machine()) print_machine(m);
  std::unique_ptr<dem::State> bed;
  if (m.bed) {
    print_bed(*m.bed);
    // The cost is measured on the saved bed when it can be used, else on the unsettled fill.
    if (couple::saved_bed_usable(*m.bed)) {
      couple::BedReport report;
      bed = couple::obtain_bed(*m.bed, false, report);
      fmt::print("particles {} from the saved bed\n", bed->n);
    } else if (m.bed->spec.tube) {
      couple::BedReport report;
      bed = couple::prepare_bed(*m.bed, report);
      fmt::print("particles {} in the tube\n", bed->n);
    } else if (!m.bed->spec.fill && m.bed->spec.file.empty()) {
      bed = std::make_unique<dem::State>();
      fmt::print(
          "particles none at the start (the bed's sources fill it: the cost below is "
          "that of an empty bed)\n");
    } else if (!m.bed->spec.fill) {
      couple::throw_no_bed_file(*m.bed);
    } else {
      bed = std::make_unique<dem::State>();
      dem::fill_lattice(*bed, model::lattice_fill(*m.bed));
      fmt::print("particles {} (unsettled fill: the cost below is that of a loose bed)\n", bed->n);
    }
  } else {
    fmt::print("particles none (no bed in this scene)\n");
  }
  print_cost(m, std::move(bed));
  print_metrics(m.scene.metrics);
  fmt::print("ok\n");
  return kExitOk;
}

int prepare_command(const RunOptions& opt) {
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  model::Model m = load(opt);
  if (!m.bed || !(m.bed->spec.fill || m.bed->spec.tube))
    throw InputError({opt.scene, 0, 0}, "tilth prepare needs a scene with bed.fill or bed.tube");
  couple::BedReport report;
  auto progress = [](const std::string& line) { fmt::print(stderr, "{}\n", line); };
  auto bed = couple::obtain_bed(*m.bed, true, report, progress);
  print_bed_report(report);
  if (m.bed->spec.file.empty())
    fmt::print("note: the scene has no bed.file, so nothing was saved\n");
  return kExitOk;
}

namespace {

// The signal that asked the run to stop (SIGINT, SIGTERM), or 0.
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void request_stop(int signal) { g_stop_signal = signal; }

// SIGINT and SIGTERM end the run after the step in progress, with every output written;
// the previous handlers come back when the run is over.
class StopOnSignals {
 public:
  StopOnSignals() {
    g_stop_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = request_stop;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopOnSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

// The reason a signal gives for stopping, or "" to go on.
std::string stop_reason() {
  const int sig = g_stop_signal;
  if (sig == 0) return "";
  return fmt::format("stopped by {}", sig == SIGINT ? "SIGINT" : "SIGTERM");
}

}  // namespace

// On the public API (include/tilth): the program is its first user.
int run_command(const RunOptions& opt) {
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  Settings settings;
  for (const scene::Override& o : opt.overrides) settings.emplace_back(o.key, o.value);
  if (opt.end > 0) settings.emplace_back("time.end", fmt::format("{} s", opt.end));
  const Scene scene(opt.scene, settings);
  SimulationOptions so;
  so.resume = opt.resume;
  so.out =
      opt.out.empty() && opt.resume.empty() ? (fs::path("out") / scene.name()).string() : opt.out;
  Simulation sim = scene.simulation(so);
  if (sim.already_complete()) return kExitOk;
  Progress progress(scene.end_time(), isatty(STDERR_FILENO) != 0);
  sim.set_progress([&progress](double t) { progress.update(t); });
  StopOnSignals stop_on_signals;
  sim.set_stop_check(stop_reason);
  try {
    sim.advance(scene.end_time());
  } catch (const std::exception&) {
    progress.finish();
    throw;
  }
  progress.finish();
  const std::vector<std::string> warnings = sim.finish();
  if (sim.interrupted()) {
    // Everything so far is kept: log rows, frames, series; the summary says where it stopped.
    const int sig = g_stop_signal;
    std::cerr << fmt::format("tilth: {} at t = {:g} s; outputs so far are in {}/\n", stop_reason(),
                             sim.time(), sim.out());
    if (!sim.last_checkpoint().empty())
      std::cerr << fmt::format("tilth: continue with: tilth run {} --resume {}\n", opt.scene,
                               sim.out());
    return 128 + sig;
  }
  for (const std::string& w : warnings) std::cerr << "tilth: warning: " << w << "\n";
  std::string frames =
      sim.frames_written() ? fmt::format(", frames/ with {} images", sim.frames_written()) : "";
  if (sim.paraview_written())
    frames += fmt::format(", paraview/ with {} entries", sim.paraview_written());
  // A report of this run (written after summary.json), not one an earlier run left there.
  const fs::path report = fs::path(sim.out()) / "report.html",
                 json = fs::path(sim.out()) / "summary.json";
  std::error_code ec;
  if (fs::exists(report, ec) && fs::last_write_time(report, ec) >= fs::last_write_time(json, ec))
    frames += ", report.html";
  fmt::print(
      "tilth {}: {} simulated {:g} s in {} steps; outputs in {}/ (log.csv, summary.json{})\n",
      version(), scene.name(), sim.time(), sim.steps(), sim.out(), frames);
  return kExitOk;
}

}  // namespace tilth::app
