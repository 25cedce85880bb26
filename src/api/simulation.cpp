// tilth::Simulation (include/tilth/simulation.h): a run's life as `tilth run` has it
// (start fresh or from a checkpoint, step with checkpoints, end with the metrics and
// summary.json), and the views of the machine and the bed between steps.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <iostream>
#include <limits>

#include <fmt/format.h>

#include "api/impl.h"
#include "api/version.h"
#include "core/byte_io.h"
#include "core/error.h"
#include "couple/bed_source.h"
#include "couple/mixing_metric.h"
#include "couple/mixing_views.h"
#include "couple/seedbed_metric.h"
#include "couple/throwing_metric.h"
#include "render/render_error.h"
#include "report/run_report.h"

namespace tilth {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// output.report: a report that cannot be written is said, not a failed run (the results
// are all there).
void write_report_of(const fs::path& out) {
  try {
    report::write_run_report(out.string());
  } catch (const std::exception& e) {
    std::cerr << fmt::format("tilth: warning: report.html not written: {}\n", e.what());
  }
}

// Refuses a checkpoint made by another tilth or from a scene that differs (exit 2).
void check_resumable(const model::Model& m, const std::string& resume,
                     const couple::Checkpoint& ck) {
  if (ck.info.version != api::kVersion)
    throw InputError({ck.path}, fmt::format("this checkpoint was written by tilth {}, this is "
                                            "tilth {}: a resume is bit for bit only with the "
                                            "same build; run the scene again",
                                            ck.info.version, api::kVersion));
  const std::vector<std::string> changes =
      couple::fingerprint_changes(ck.info.fingerprint, couple::scene_fingerprint(m));
  if (changes.empty()) return;
  std::string list;
  for (std::size_t i = 0; i < changes.size() && i < 20; ++i) list += "\n  " + changes[i];
  if (changes.size() > 20) list += fmt::format("\n  ... and {} more", changes.size() - 20);
  throw InputError({m.scene.file},
                   fmt::format("the scene differs from the run in {} ({} change{}):{}\nresume "
                               "with the scene and --set values it was started with (only "
                               "--end and output.checkpoint_every may change), or start a new "
                               "run",
                               resume, changes.size(), changes.size() == 1 ? "" : "s", list));
}

// The mixing index of the bed at the run's end (scene metrics.mixing_index): summary.json's
// metrics and, with an output folder, DIR/mixing_index_cells.csv and a top view per space
// (a failed picture is said, the figures are kept).
void add_mixing_index(const model::Model& m, const couple::Simulation& sim, const fs::path& out,
                      post::Json& metrics) {
  const couple::MixingResult r = couple::mixing_index_of(m, sim.bed(), sim.surface0());
  couple::add_mixing_metrics(r, metrics);
  if (out.empty()) return;
  couple::write_mixing_cells(r, (out / "mixing_index_cells.csv").string());
  if (!m.scene.metrics.mixing_index->images) return;
  try {
    couple::write_mixing_views(r, sim.bed(), (out / "mixing_index").string());
  } catch (const render::RenderError& e) {
    std::cerr << "tilth: warning: the mixing index's top views were not drawn: " << e.what()
              << "\n";
  }
}

// SPEC M4's throwing width and uniformity (scene metrics.throwing): summary.json's metrics
// and, with an output folder, the bins and every landed piece as CSV and the stretch from
// above (a failed picture is said, the figures are kept).
void add_throwing(const model::Model& m, const couple::Simulation& sim, const fs::path& out,
                  post::Json& metrics) {
  const couple::ThrowingResult r = couple::throwing_of(m, *sim.landing(), sim.bed());
  couple::add_throwing_metrics(r, metrics);
  if (out.empty()) return;
  couple::write_throwing_csv(m, r, out.string());
  if (!m.scene.metrics.throwing->image) return;
  try {
    couple::write_throwing_view(m, r, (out / "throwing.png").string());
  } catch (const std::exception& e) {
    std::cerr << "tilth: warning: the throwing view was not drawn: " << e.what() << "\n";
  }
}

// SPEC M2's seedbed metrics (scene metrics.seedbed): summary.json's metrics and, with an
// output folder, the surface heights, the samples and the tillage depth points as CSV.
void add_seedbed(const model::Model& m, const couple::Simulation& sim, const fs::path& out,
                 post::Json& metrics, api::Summary& summary) {
  const couple::SeedbedResult r =
      couple::seedbed_of(m, *sim.seedbed_start(), sim.bed(), sim.bonds());
  couple::add_seedbed_metrics(r, metrics);
  for (const std::string& w : r.warnings) summary.add_warning(w);
  if (!out.empty()) couple::write_seedbed_csv(r, out.string());
}

// metrics.peaks: each signal's largest magnitude over the statistics' rows, and when.
void add_peaks(const model::Model& m, const couple::Simulation& sim, post::Json& metrics) {
  const std::vector<std::string>& cols = sim.columns();
  for (const scene::PeakSpec& p : m.scene.metrics.peaks) {
    const auto k =
        static_cast<std::size_t>(std::find(cols.begin(), cols.end(), p.signal) - cols.begin());
    const std::vector<double>& rows = sim.window_rows();
    double peak = 0.0, at = 0.0;
    for (std::size_t r = 0; r + cols.size() <= rows.size(); r += cols.size())
      if (std::abs(rows[r + k]) > std::abs(peak)) {
        peak = rows[r + k];
        at = rows[r];
      }
    metrics[p.name] = peak;  // signed: the signal's value at its largest magnitude
    metrics[p.name + "_at_s"] = at;
  }
}

// A scratch folder holding a run's checkpoints and log.csv, for a resume that must leave
// the run's own folder as it is (SimulationOptions::files = false).
fs::path look_copy(const std::string& run) {
  static std::atomic<int> counter{0};
  const fs::path dir = fs::temp_directory_path() /
                       fmt::format("tilth_look_{}_{}", static_cast<long>(getpid()), ++counter);
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir / "checkpoints", ec);
  if (!ec && fs::exists(fs::path(run) / "log.csv"))
    fs::copy_file(fs::path(run) / "log.csv", dir / "log.csv", ec);
  if (!ec && fs::is_directory(fs::path(run) / "checkpoints"))
    for (const auto& e : fs::directory_iterator(fs::path(run) / "checkpoints", ec))
      if (e.path().extension() == ".tck" && !ec)
        fs::copy_file(e.path(), dir / "checkpoints" / e.path().filename(), ec);
  if (ec)
    throw OutputError(dir.string(),
                      fmt::format("cannot copy the run in {} here: {}", run, ec.message()));
  return dir;
}

// Whether the scene asks for any metric (summary.json `metrics`).
bool wants_metrics(const scene::MetricsSpec& ms) {
  return ms.mixing_index || ms.throwing || ms.seedbed || !ms.peaks.empty();
}

}  // namespace

Simulation::Impl::~Impl() {
  if (scratch.empty()) return;
  sim.reset();  // closes log.csv before the folder goes
  std::error_code ec;
  fs::remove_all(scratch, ec);
}

void Simulation::Impl::start(const SimulationOptions& options) {
  const model::Model& m = model();
  info.version = api::kVersion;
  info.fingerprint = couple::scene_fingerprint(m);
  if (!options.resume.empty()) {
    if (!options.out.empty() && fs::path(options.out) != fs::path(options.resume))
      throw InputError({"--out " + options.out, 0, 0},
                       "--resume continues in its own folder; leave --out out");
    out = options.files ? fs::path(options.resume) : look_copy(options.resume);
    if (!options.files) scratch = out;
    std::vector<std::string> skipped;
    const couple::Checkpoint ck = couple::read_latest_checkpoint(out.string(), skipped);
    for (const std::string& s : skipped)
      std::cerr << fmt::format("tilth: warning: skipped a checkpoint that does not read back: {}\n",
                               s);
    check_resumable(m, options.resume, ck);
    complete_at_start = ck.info.time + 0.5 * m.base_dt() >= m.scene.time.end;
    summary = std::make_unique<api::Summary>(m, (out / "summary.json").string());
    start_resumed(ck, options.resume);
  } else {
    out = options.out;
    if (!out.empty()) {
      std::error_code ec;
      fs::create_directories(out, ec);
      if (ec)
        throw InputError({"--out " + out.string(), 0, 0},
                         fmt::format("cannot create folder: {}", ec.message()));
    }
    summary = std::make_unique<api::Summary>(m, out.empty() ? "" : (out / "summary.json").string());
    summary->write("running");
    if (!out.empty()) couple::remove_checkpoints(out.string());
    start_fresh();
  }
  out_text = out.string();
  if (complete_at_start) return;
  if (!out.empty()) checkpoints = std::make_unique<couple::Checkpointer>(m, out.string(), info);
  sim->on_boundary = [this] {
    if (checkpoints && !checkpoints_stopped) checkpoints->maybe_write(*sim, wall_now());
  };
  sim->stop_requested = [this] {
    if (!stop_check) return false;
    stop_reason = stop_check();
    return !stop_reason.empty();
  };
  sim->on_row = [this](const std::vector<double>& row) {
    if (progress) progress(row[0]);
  };
}

void Simulation::Impl::start_fresh() {
  const model::Model& m = model();
  try {
    std::unique_ptr<dem::State> bed;
    if (m.bed) {
      couple::BedReport report;
      const bool tty = isatty(STDERR_FILENO) != 0;
      bed = couple::obtain_bed(*m.bed, false, report, [tty](const std::string& line) {
        if (tty) fmt::print(stderr, "{}\n", line);
      });
      summary->set_bed(report);
      info.has_bed_report = true;
      info.bed = report;
    }
    sim = std::make_unique<couple::Simulation>(m, out.string(), std::move(bed));
  } catch (const std::exception& e) {
    // E.g. no OpenGL context for the frames, or a bed that cannot settle: say so there too.
    summary->write("failed", e.what());
    throw;
  }
}

// From the latest checkpoint that reads back whole (checked by the caller). A run that
// had reached its end is not read at all (nothing to step; its files stay as they are).
void Simulation::Impl::start_resumed(const couple::Checkpoint& ck, const std::string& run) {
  const model::Model& m = model();
  if (complete_at_start) {
    complete_time = ck.info.time;
    complete_steps = static_cast<long>(ck.info.steps);
    std::cerr << fmt::format(
        "tilth: the run in {} is complete (t = {:g} s, time.end {:g} s): nothing to resume; "
        "--end T continues it to T\n",
        run, ck.info.time, m.scene.time.end);
    return;
  }
  info = ck.info;
  wall = ck.info.wall_s;
  if (ck.info.has_bed_report) summary->set_bed(ck.info.bed);
  summary->set_resumed(ck.path, ck.info.time);
  summary->write("running");
  ByteReader in(ck.payload, ck.path, "checkpoint");
  in.seek(ck.state_at);
  sim = std::make_unique<couple::Simulation>(m, out.string(), in);
  if (!in.at_end()) in.fail("holds more state than this scene reads");
  sim->add_wall_by_part(ck.info.wall_by_part);
  std::cerr << fmt::format("tilth: resuming {} from {} (t = {:g} s, step {})\n", m.scene.name,
                           ck.path, ck.info.time, ck.info.steps);
}

// The running simulation; a complete run resumed has none (InputError saying so).
couple::Simulation& Simulation::Impl::running() const {
  if (!sim)
    throw InputError({out.string()},
                     "the run in this folder is complete: nothing was read from "
                     "its checkpoint (--end T continues it to T)");
  return *sim;
}

double Simulation::Impl::wall_now() const {
  return wall + (advancing ? seconds_since(advance_start) : 0.0);
}

// A change a resume could not repeat: said in summary.json, and no checkpoint from here on
// (those before it are removed: they would resume a run without the change).
void Simulation::Impl::record_change(const std::string& what) {
  summary->add_change(what + " (set from the API: checkpoints stopped)");
  if (checkpoints && !checkpoints_stopped && checkpoints->written() > 0)
    couple::remove_checkpoints(out.string());
  checkpoints_stopped = true;
}

std::vector<std::string> Simulation::Impl::finish() {
  const model::Model& m = model();
  if (complete_at_start) return {};
  // The end state, checkpointed (a stop, or a run to go on with --end) when it can be.
  std::optional<std::uint64_t> hash;  // none: the run ended inside a coupling interval
  if (sim->at_boundary()) {
    const bool due = checkpoints && !checkpoints_stopped &&
                     (sim->interrupted() ? m.scene.output.checkpoint_every != 0.0
                                         : checkpoints->final_due(*sim, wall));
    if (due) {
      checkpoints->write(*sim, wall);
      hash = checkpoints->last_hash();
    } else {
      hash = couple::state_hash(*sim);
    }
  }
  if (checkpoints)
    summary->set_checkpoint(checkpoints_stopped ? "" : checkpoints->last_path(), hash,
                            checkpoints->written(), checkpoints->write_seconds());
  else
    summary->set_checkpoint("", hash, 0, 0.0);
  summary->set_run(*sim, wall);
  if (sim->interrupted()) {
    // Everything so far is kept: log rows, frames, series, the metrics of what has happened;
    // the summary says where it stopped.
    add_partial_metrics("interrupted");
    summary->write("interrupted", fmt::format("{} at t = {:g} s of {:g} s", stop_reason,
                                              sim->time(), m.scene.time.end));
    if (m.scene.output.report && !out.empty()) write_report_of(out);
    return summary->warnings();
  }
  add_metrics();
  summary->write("complete");
  if (m.scene.output.report && !out.empty()) write_report_of(out);
  return summary->warnings();
}

void Simulation::Impl::add_metrics() {
  const model::Model& m = model();
  if (!wants_metrics(m.scene.metrics)) return;
  post::Json metrics = post::Json::object();
  if (m.scene.metrics.mixing_index) add_mixing_index(m, *sim, out, metrics);
  if (m.scene.metrics.throwing && sim->landing()) add_throwing(m, *sim, out, metrics);
  if (m.scene.metrics.seedbed && sim->seedbed_start()) add_seedbed(m, *sim, out, metrics, *summary);
  add_peaks(m, *sim, metrics);
  summary->set_metrics(metrics);
}

void Simulation::Impl::add_partial_metrics(const std::string& why) {
  if (!wants_metrics(model().scene.metrics)) return;
  // A non-finite state (the failure itself) has no metric: bins of a NaN place are undefined.
  if (sim->has_bed()) {
    const dem::State& b = sim->bed();
    for (std::size_t i = 0; i < b.n; ++i)
      if (!std::isfinite(b.x[i] + b.y[i] + b.z[i])) {
        std::cerr << "tilth: warning: no metrics of the run so far: the bed's state is not "
                     "finite\n";
        return;
      }
  }
  // A metric that cannot be had from the state at the stop must not hide why it stopped.
  try {
    add_metrics();
    summary->mark_metrics_partial(sim->time(), why);
  } catch (const std::exception& e) {
    std::cerr << fmt::format("tilth: warning: no metrics of the run so far: {}\n", e.what());
  }
}

Simulation::Simulation(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

void Simulation::advance(double until) {
  Impl& I = *impl_;
  if (I.complete_at_start) return;
  until = std::min(until, I.model().scene.time.end);
  I.advance_start = Clock::now();
  I.advancing = true;
  try {
    I.sim->advance(until);
  } catch (const std::exception& e) {
    I.wall = I.wall_now();
    I.advancing = false;
    I.summary->set_run(*I.sim, I.wall);
    // Not when the disk is full: the metrics' files would fail the same way.
    if (!dynamic_cast<const OutputError*>(&e)) I.add_partial_metrics("failed");
    I.summary->write("failed", e.what());
    if (!I.out.empty()) {
      // DESIGN: a numerical failure leaves a last snapshot for inspection (tilth render).
      // (not when the disk is full: it would fail the same way)
      if (!dynamic_cast<const OutputError*>(&e))
        if (std::string snap = I.sim->write_snapshot("failure"); !snap.empty())
          std::cerr << fmt::format("tilth: the bed at the failure is in {}\n", snap);
      if (I.model().scene.output.report) write_report_of(I.out);
      std::cerr << fmt::format("tilth: outputs so far are in {}/\n", I.out.string());
    }
    throw;
  }
  I.wall = I.wall_now();
  I.advancing = false;
}

double Simulation::time() const { return impl_->sim ? impl_->sim->time() : impl_->complete_time; }
long Simulation::steps() const { return impl_->sim ? impl_->sim->steps() : impl_->complete_steps; }
double Simulation::end_time() const { return impl_->model().scene.time.end; }
bool Simulation::interrupted() const { return impl_->running().interrupted(); }
bool Simulation::has_machine() const { return impl_->running().has_machine(); }
bool Simulation::has_bed() const { return impl_->running().has_bed(); }
int Simulation::frames_written() const { return impl_->running().frames_written(); }
int Simulation::paraview_written() const { return impl_->running().paraview_written(); }
bool Simulation::already_complete() const { return impl_->complete_at_start; }
const std::string& Simulation::out() const { return impl_->out_text; }
std::string Simulation::last_checkpoint() const {
  const Impl& I = *impl_;
  return I.checkpoints && !I.checkpoints_stopped ? I.checkpoints->last_path() : std::string();
}

Machine Simulation::machine() const {
  if (!has_machine())
    throw InputError({impl_->model().scene.file}, "the scene has no machine (machine:)");
  return Machine(this);
}

Bed Simulation::bed() const {
  if (!has_bed()) throw InputError({impl_->model().scene.file}, "the scene has no bed (bed:)");
  return Bed(this);
}

void Simulation::set_drive_speed(const std::string& drive, double speed) {
  Impl& I = *impl_;
  const model::Model& m = I.model();
  if (!std::isfinite(speed))
    throw InputError({"set_drive_speed", 0, 0},
                     fmt::format("drive '{}': speed {} is not finite", drive, speed));
  for (std::size_t d = 0; d < m.drives.size(); ++d) {
    if (m.drives[d].name != drive) continue;
    I.running().machine().set_drive_speed(static_cast<int>(d), speed);
    const bool angular = m.machine.joints[static_cast<std::size_t>(m.drives[d].joint)].is_angular();
    I.record_change(fmt::format("drive '{}' set to {:g} {} at t = {:g} s", drive, speed,
                                angular ? "rad/s" : "m/s", I.sim->time()));
    return;
  }
  std::string known;
  for (const model::Drive& d : m.drives) known += (known.empty() ? "" : ", ") + d.name;
  throw InputError({m.scene.file}, fmt::format("no drive '{}' in the scene (drives: {})", drive,
                                               known.empty() ? "none" : known));
}

void Simulation::add_source(const ParticleSource& s) {
  Impl& I = *impl_;
  const model::Model& m = I.model();
  const SourceLocation where{"add_source", 0, 0};
  if (!m.bed) throw InputError(where, "the scene has no bed to add particles to");
  const auto& mats = m.bed->dem->materials();
  int material = -1;
  for (std::size_t k = 0; k < mats.size(); ++k)
    if (mats[k].name == s.material) material = static_cast<int>(k);
  if (material < 0) throw InputError(where, fmt::format("no material '{}' in the bed", s.material));
  if (!(s.radius > 0.0) || !(s.radius_sd >= 0.0))
    throw InputError(where, "the radius must be above 0 m (and its spread 0 m or more)");
  if ((s.rate > 0.0) == (s.mass_rate > 0.0))
    throw InputError(where,
                     "give exactly one of rate (spheres per s) and mass_rate (kg/s) above 0");
  const dem::Box region{Vec3(s.lo[0], s.lo[1], s.lo[2]), Vec3(s.hi[0], s.hi[1], s.hi[2])};
  const dem::Box& domain = m.bed->dem->domain();
  if (!((region.hi - region.lo).array() > 2.0 * s.radius).all())
    throw InputError(where, fmt::format("the box must be wider than a sphere ({:g} m) along x, y "
                                        "and z",
                                        2.0 * s.radius));
  if (!domain.contains(region))
    throw InputError(where, fmt::format("the box is not inside the bed's domain [{:g}, {:g}, {:g}] "
                                        ".. [{:g}, {:g}, {:g}] m",
                                        domain.lo.x(), domain.lo.y(), domain.lo.z(), domain.hi.x(),
                                        domain.hi.y(), domain.hi.z()));
  dem::StreamSpec spec;
  spec.material = material;
  spec.size = {s.radius, s.radius_sd};
  spec.region = region;
  spec.rate = s.rate;
  spec.mass_rate = s.mass_rate;
  spec.start = I.running().time();
  spec.duration = s.duration > 0.0 ? s.duration : std::numeric_limits<double>::infinity();
  spec.velocity = Vec3(s.velocity[0], s.velocity[1], s.velocity[2]);
  spec.seed = s.seed;
  I.running().add_stream(spec);
  I.record_change(fmt::format(
      "a source of '{}' (r = {:g} mm, {}) added at t = {:g} s", s.material, s.radius * 1e3,
      s.rate > 0.0 ? fmt::format("{:g} per s", s.rate) : fmt::format("{:g} kg/s", s.mass_rate),
      I.running().time()));
}

void Simulation::set_stop_check(std::function<std::string()> check) {
  impl_->stop_check = std::move(check);
}
void Simulation::set_progress(std::function<void(double)> progress) {
  impl_->progress = std::move(progress);
}

std::string Simulation::summary() const {
  Impl& I = *impl_;
  if (!I.finished) I.summary->set_run(I.running(), I.wall_now());
  return I.summary->text();
}

std::vector<std::string> Simulation::finish() {
  Impl& I = *impl_;
  if (I.finished) throw InputError({I.model().scene.file}, "finish() was called already");
  I.finished = true;
  return I.finish();
}

// --- the machine ---------------------------------------------------------------------

namespace {

int link_index(const model::Model& m, const std::string& link) {
  for (std::size_t l = 0; l < m.machine.links.size(); ++l)
    if (m.machine.links[l].name == link) return static_cast<int>(l);
  throw InputError({m.scene.file}, fmt::format("no link '{}' in the machine", link));
}

}  // namespace

std::vector<std::string> Machine::joint_names() const {
  std::vector<std::string> out;
  for (const model::Joint& j : sim_->impl_->model().machine.joints) out.push_back(j.name);
  return out;
}

JointReading Machine::joint(const std::string& name) const {
  const model::Model& m = sim_->impl_->model();
  const mbd::Multibody& mb = sim_->impl_->sim->machine();
  for (std::size_t j = 0; j < m.machine.joints.size(); ++j) {
    if (m.machine.joints[j].name != name) continue;
    JointReading r;
    r.name = name;
    r.position = mb.joint_position(static_cast<int>(j));
    r.velocity = mb.joint_velocity(static_cast<int>(j));
    for (std::size_t d = 0; d < m.drives.size(); ++d)
      if (m.drives[d].joint == static_cast<int>(j)) {
        r.driven = true;
        r.torque = mb.drive_effort(static_cast<int>(d));
      }
    return r;
  }
  throw InputError({m.scene.file}, fmt::format("no joint '{}' in the machine", name));
}

double Machine::draft() const { return sim_->impl_->sim->machine().hitch_draft(); }
double Machine::vertical_force() const { return sim_->impl_->sim->machine().hitch_vertical(); }
double Machine::hitch_position() const { return sim_->impl_->sim->machine().hitch_position(); }

std::array<double, 3> Machine::link_position(const std::string& link) const {
  const int l = link_index(sim_->impl_->model(), link);
  const Vec3 p = sim_->impl_->sim->machine().link_state(l).pose.translation();
  return {p.x(), p.y(), p.z()};
}

std::array<double, 9> Machine::link_rotation(const std::string& link) const {
  const int l = link_index(sim_->impl_->model(), link);
  const Mat3 R = sim_->impl_->sim->machine().link_state(l).pose.linear();
  return {R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)};
}

// --- the bed -------------------------------------------------------------------------

namespace {

template <class T>
std::span<const T> view(const std::vector<T>& v, std::size_t n) {
  return {v.data(), std::min(n, v.size())};
}

}  // namespace

std::size_t Bed::size() const { return sim_->impl_->sim->bed().n; }
std::span<const double> Bed::x() const { return view(sim_->impl_->sim->bed().x, size()); }
std::span<const double> Bed::y() const { return view(sim_->impl_->sim->bed().y, size()); }
std::span<const double> Bed::z() const { return view(sim_->impl_->sim->bed().z, size()); }
std::span<const double> Bed::vx() const { return view(sim_->impl_->sim->bed().vx, size()); }
std::span<const double> Bed::vy() const { return view(sim_->impl_->sim->bed().vy, size()); }
std::span<const double> Bed::vz() const { return view(sim_->impl_->sim->bed().vz, size()); }
std::span<const double> Bed::radius() const { return view(sim_->impl_->sim->bed().radius, size()); }
std::span<const double> Bed::mass() const { return view(sim_->impl_->sim->bed().mass, size()); }
std::span<const std::uint16_t> Bed::material() const {
  return view(sim_->impl_->sim->bed().material, size());
}
std::span<const std::uint32_t> Bed::id() const { return view(sim_->impl_->sim->bed().id, size()); }
std::span<const double> Bed::liquid() const { return view(sim_->impl_->sim->bed().liquid, size()); }
std::size_t Bed::removed() const { return sim_->impl_->sim->bed().removed; }

std::vector<int> Bed::bond_counts() const {
  const dem::State& s = sim_->impl_->sim->bed();
  std::vector<int> count(s.n, 0);
  const dem::Bonds* bonds = sim_->impl_->sim->bonds();
  if (!bonds) return count;
  // Bonds name their particles by id; ids index a table of the current positions.
  std::vector<std::uint32_t> index(s.next_id, dem::kNone);
  for (std::size_t i = 0; i < s.n; ++i) index[s.id[i]] = static_cast<std::uint32_t>(i);
  for (std::size_t b = 0; b < bonds->size(); ++b)
    for (std::uint32_t id : {bonds->id_a[b], bonds->id_b[b]})
      if (id < index.size() && index[id] != dem::kNone) ++count[index[id]];
  return count;
}

}  // namespace tilth
