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

#include "app/progress.h"
#include "app/summary.h"
#include "app/version.h"
#include "core/byte_io.h"
#include "couple/bed_source.h"
#include "couple/checkpoint.h"
#include "couple/log_columns.h"
#include "couple/mixing_metric.h"
#include "couple/mixing_views.h"
#include "couple/simulation.h"
#include "couple/throwing_metric.h"
#include "dem/bed/bed.h"
#include "dem/bonds/bond_timestep.h"
#include "dem/step.h"
#include "model/model.h"
#include "report/run_report.h"
#include "scene/spec.h"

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
  scene::Document doc = scene::Document::load(opt.scene, overrides);
  model::Model m = model::compile(scene::parse_scene(doc));
  couple::check_steady_signals(m);
  return m;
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
               src.rate > 0.0 ? fmt::format("{:g} per s", src.rate)
                              : fmt::format("{:g} kg/s", src.mass_rate),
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

// output.report: a report that cannot be written is said, not a failed run (the results
// are all there).
void write_report_of(const std::string& out) {
  try {
    report::write_run_report(out);
  } catch (const std::exception& e) {
    std::cerr << fmt::format("tilth: warning: report.html not written: {}\n", e.what());
  }
}

// A run about to step: fresh (bed prepared or loaded) or resumed from a checkpoint.
struct StartedRun {
  fs::path out;
  std::unique_ptr<couple::Simulation> sim;
  couple::CheckpointInfo info;  // for the Checkpointer
  double wall_before = 0.0;     // s of stepping in the runs this one continues
};

StartedRun start_fresh(const model::Model& m, Summary& summary, fs::path out) {
  StartedRun r;
  r.out = std::move(out);
  r.info.version = kVersion;
  r.info.fingerprint = couple::scene_fingerprint(m);
  try {
    std::unique_ptr<dem::State> bed;
    if (m.bed) {
      couple::BedReport report;
      bool tty = isatty(STDERR_FILENO) != 0;
      bed = couple::obtain_bed(*m.bed, false, report, [tty](const std::string& line) {
        if (tty) fmt::print(stderr, "{}\n", line);
      });
      summary.set_bed(report);
      r.info.has_bed_report = true;
      r.info.bed = report;
    }
    r.sim = std::make_unique<couple::Simulation>(m, r.out.string(), std::move(bed));
  } catch (const std::exception& e) {
    // E.g. no OpenGL context for the frames, or a bed that cannot settle: say so there too.
    summary.write("failed", e.what());
    throw;
  }
  return r;
}

// --resume OUT: the latest checkpoint that reads back whole, refused when the scene (or
// tilth) changed since, with what changed.
StartedRun start_resumed(const RunOptions& opt, const model::Model& m, const couple::Checkpoint& ck,
                         Summary& summary) {
  StartedRun r;
  r.out = opt.resume;
  r.info = ck.info;
  r.wall_before = ck.info.wall_s;
  if (ck.info.has_bed_report) summary.set_bed(ck.info.bed);
  summary.set_resumed(ck.path, ck.info.time);
  summary.write("running");
  ByteReader in(ck.payload, ck.path, "checkpoint");
  in.seek(ck.state_at);
  r.sim = std::make_unique<couple::Simulation>(m, r.out.string(), in);
  if (!in.at_end()) in.fail("holds more state than this scene reads");
  r.sim->add_wall_by_part(ck.info.wall_by_part);
  std::cerr << fmt::format("tilth: resuming {} from {} (t = {:g} s, step {})\n", m.scene.name,
                           ck.path, ck.info.time, ck.info.steps);
  return r;
}

// Refuses a checkpoint made by another tilth or from a scene that differs (exit 2).
void check_resumable(const RunOptions& opt, const model::Model& m, const couple::Checkpoint& ck) {
  if (ck.info.version != kVersion)
    throw InputError({ck.path}, fmt::format("this checkpoint was written by tilth {}, this is "
                                            "tilth {}: a resume is bit for bit only with the "
                                            "same build; run the scene again",
                                            ck.info.version, kVersion));
  const std::vector<std::string> changes =
      couple::fingerprint_changes(ck.info.fingerprint, couple::scene_fingerprint(m));
  if (changes.empty()) return;
  std::string list;
  for (std::size_t i = 0; i < changes.size() && i < 20; ++i) list += "\n  " + changes[i];
  if (changes.size() > 20) list += fmt::format("\n  ... and {} more", changes.size() - 20);
  throw InputError({opt.scene},
                   fmt::format("the scene differs from the run in {} ({} change{}):{}\nresume "
                               "with the scene and --set values it was started with (only "
                               "--end and output.checkpoint_every may change), or start a new "
                               "run",
                               opt.resume, changes.size(), changes.size() == 1 ? "" : "s", list));
}

// The mixing index of the bed at the run's end (scene metrics.mixing_index): summary.json's
// metrics, DIR/mixing_index_cells.csv and a top view per space (a failed picture is said,
// the figures are kept).
void write_mixing_index(const model::Model& m, const couple::Simulation& sim, const fs::path& out,
                        post::Json& metrics) {
  const couple::MixingResult r = couple::mixing_index_of(m, sim.bed(), sim.surface0());
  couple::add_mixing_metrics(r, metrics);
  couple::write_mixing_cells(r, (out / "mixing_index_cells.csv").string());
  if (!m.scene.metrics.mixing_index->images) return;
  try {
    couple::write_mixing_views(r, sim.bed(), (out / "mixing_index").string());
  } catch (const render::RenderError& e) {
    std::cerr << "tilth: warning: the mixing index's top views were not drawn: " << e.what()
              << "\n";
  }
}

// SPEC M4's throwing width and uniformity (scene metrics.throwing): summary.json's metrics,
// the bins and every landed piece as CSV, and the stretch from above (a failed picture is
// said, the figures are kept).
void write_throwing(const model::Model& m, const couple::Simulation& sim, const fs::path& out,
                    post::Json& metrics) {
  const couple::ThrowingResult r = couple::throwing_of(m, *sim.landing(), sim.bed());
  couple::add_throwing_metrics(r, metrics);
  couple::write_throwing_csv(m, r, out.string());
  if (!m.scene.metrics.throwing->image) return;
  try {
    couple::write_throwing_view(m, r, (out / "throwing.png").string());
  } catch (const std::exception& e) {
    std::cerr << "tilth: warning: the throwing view was not drawn: " << e.what() << "\n";
  }
}

}  // namespace

int run_command(const RunOptions& opt) {
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  model::Model m = load(opt);
  fs::path out = opt.resume.empty()
                     ? (opt.out.empty() ? fs::path("out") / m.scene.name : fs::path(opt.out))
                     : fs::path(opt.resume);
  if (!opt.resume.empty() && !opt.out.empty() && fs::path(opt.out) != out)
    throw InputError({"--out " + opt.out, 0, 0},
                     "--resume continues in its own folder; leave --out out");
  std::optional<couple::Checkpoint> checkpoint;
  if (!opt.resume.empty()) {
    std::vector<std::string> skipped;
    checkpoint = couple::read_latest_checkpoint(opt.resume, skipped);
    for (const std::string& s : skipped)
      std::cerr << fmt::format("tilth: warning: skipped a checkpoint that does not read back: {}\n",
                               s);
    check_resumable(opt, m, *checkpoint);
    if (checkpoint->info.time + 0.5 * m.base_dt() >= m.scene.time.end) {
      std::cerr << fmt::format(
          "tilth: the run in {} is complete (t = {:g} s, time.end {:g} s): nothing to "
          "resume; --end T continues it to T\n",
          opt.resume, checkpoint->info.time, m.scene.time.end);
      return kExitOk;
    }
  } else {
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec)
      throw InputError({"--out " + out.string(), 0, 0},
                       fmt::format("cannot create folder: {}", ec.message()));
  }

  Summary summary(m, (out / "summary.json").string());
  StartedRun run;
  if (checkpoint) {
    run = start_resumed(opt, m, *checkpoint, summary);
    checkpoint.reset();  // its payload is in the simulation now
  } else {
    summary.write("running");
    couple::remove_checkpoints(out.string());
    run = start_fresh(m, summary, out);
  }
  couple::Simulation& sim = *run.sim;
  Progress progress(m.scene.time.end, isatty(STDERR_FILENO) != 0);
  sim.on_row = [&](const std::vector<double>& row) { progress.update(row[0]); };
  auto t0 = Clock::now();
  const double wall_before = run.wall_before;
  auto wall_now = [&] { return wall_before + seconds_since(t0); };
  couple::Checkpointer checkpoints(m, out.string(), run.info);
  sim.on_boundary = [&] { checkpoints.maybe_write(sim, wall_now()); };
  StopOnSignals stop_on_signals;
  sim.stop_requested = [] { return g_stop_signal != 0; };
  try {
    sim.advance(m.scene.time.end);
  } catch (const std::exception& e) {
    progress.finish();
    summary.set_run(sim, wall_now());
    summary.write("failed", e.what());
    // DESIGN: a numerical failure leaves a last snapshot for inspection (tilth render).
    // (not when the disk is full: it would fail the same way)
    if (!dynamic_cast<const OutputError*>(&e))
      if (std::string snap = sim.write_snapshot("failure"); !snap.empty())
        std::cerr << fmt::format("tilth: the bed at the failure is in {}\n", snap);
    if (m.scene.output.report) write_report_of(out.string());
    std::cerr << fmt::format("tilth: outputs so far are in {}/\n", out.string());
    throw;
  }
  progress.finish();
  // The end state, checkpointed (a stop, or a run to go on with --end) when it can be.
  bool final_written = false;
  std::optional<std::uint64_t> hash;  // none: the run ended inside a coupling interval
  if (sim.at_boundary()) {
    if (sim.interrupted() ? m.scene.output.checkpoint_every != 0.0
                          : checkpoints.final_due(sim, wall_now())) {
      checkpoints.write(sim, wall_now());
      final_written = true;
      hash = checkpoints.last_hash();
    } else {
      hash = couple::state_hash(sim);
    }
  }
  summary.set_checkpoint(checkpoints.last_path(), hash, checkpoints.written(),
                         checkpoints.write_seconds());
  summary.set_run(sim, wall_now());
  if (sim.interrupted()) {
    // Everything so far is kept: log rows, frames, series; the summary says where it stopped.
    const int sig = g_stop_signal;
    const char* name = sig == SIGINT ? "SIGINT" : "SIGTERM";
    summary.write("interrupted", fmt::format("stopped by {} at t = {:g} s of {:g} s", name,
                                             sim.time(), m.scene.time.end));
    if (m.scene.output.report) write_report_of(out.string());
    std::cerr << fmt::format("tilth: stopped by {} at t = {:g} s; outputs so far are in {}/\n",
                             name, sim.time(), out.string());
    if (final_written)
      std::cerr << fmt::format("tilth: continue with: tilth run {} --resume {}\n", opt.scene,
                               out.string());
    return 128 + sig;
  }
  if (m.scene.metrics.mixing_index || m.scene.metrics.throwing) {
    post::Json metrics = post::Json::object();
    if (m.scene.metrics.mixing_index) write_mixing_index(m, sim, out, metrics);
    if (m.scene.metrics.throwing && sim.landing()) write_throwing(m, sim, out, metrics);
    summary.set_metrics(metrics);
  }
  summary.write("complete");
  if (m.scene.output.report) write_report_of(out.string());
  for (const std::string& w : summary.warnings()) std::cerr << "tilth: warning: " << w << "\n";
  std::string frames =
      sim.frames_written() ? fmt::format(", frames/ with {} images", sim.frames_written()) : "";
  if (sim.paraview_written())
    frames += fmt::format(", paraview/ with {} entries", sim.paraview_written());
  if (m.scene.output.report) frames += ", report.html";
  fmt::print(
      "tilth {}: {} simulated {:g} s in {} steps; outputs in {}/ (log.csv, summary.json{})\n",
      kVersion, m.scene.name, sim.time(), sim.steps(), out.string(), frames);
  return kExitOk;
}

}  // namespace tilth::app
