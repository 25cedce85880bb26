#include "api/summary.h"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "api/version.h"
#include "dem/mesh/mesh_walls.h"
#include "post/steady.h"

namespace tilth::api {

namespace {

// The signals whose steadiness is checked by default: what a pass is averaged for, the
// drive efforts and the hitch forces. Why not every link's soil forces too: they sum to the
// hitch forces, and each signal checked is another 1 % chance of a false alarm.
bool is_effort(const std::string& c) {
  auto ends = [&](const char* s) {
    const std::string t(s);
    return c.size() >= t.size() && c.compare(c.size() - t.size(), t.size(), t) == 0;
  };
  return ends(".torque") || ends(".force") || c == "hitch.draft" || c == "hitch.vertical";
}

}  // namespace

Summary::Summary(const model::Model& m, std::string path) : path_(std::move(path)), model_(m) {
  json_ = post::Json::object();
  json_["tilth_version"] = kVersion;
  json_["scene"] = m.scene.file;
  json_["name"] = m.scene.name;
  json_["status"] = "running";
  stats_from_ = m.scene.output.stats_from;
  post::Json params = post::Json::object();
  for (const scene::Param& p : m.scene.params) {
    post::Json pj = post::Json::object();
    pj["value_si"] = p.value.value;
    pj["unit_si"] = p.value.dimension.str();
    pj["text"] = p.text;
    pj["overridden"] = p.overridden;
    params[p.name] = pj;
  }
  json_["params"] = params;
  json_["settings"] = post::yaml_to_json(m.scene.settings);
  if (m.has_machine()) {
    json_["machine"]["urdf"] = m.machine.urdf;
    json_["machine"]["mass_kg"] = m.machine.total_mass();
  }
  if (m.bed) {
    json_["time"]["dem_dt_s"] = m.bed->dem->dt();
    json_["time"]["dem_dt_auto"] = m.bed->dt_auto && !m.bed->spec.dt_rayleigh;
    if (m.bed->spec.dt_rayleigh)
      json_["time"]["dem_dt_rayleigh_fraction"] = *m.bed->spec.dt_rayleigh;
    json_["time"]["rayleigh_time_s"] = m.bed->step.rayleigh_time;
    json_["time"]["stable_dt_s"] = m.bed->step.stable_dt;
    json_["coarse_grain"] = m.bed->spec.coarse_grain;
  }
  if (m.has_machine()) json_["time"]["mbd_dt_s"] = m.scene.time.mbd_dt;
  json_["time"]["end_s"] = m.scene.time.end;
}

void Summary::set_run(const couple::Simulation& sim, double wall_seconds) {
  json_["run"]["steps"] = sim.steps();
  json_["run"]["simulated_s"] = sim.time();
  json_["run"]["wall_s"] = wall_seconds;
  // Where the stepping loop's wall time went; `other` is its rest (bed preparation and set-up
  // are before it: bed.wall_s).
  const couple::WallByPart& wall = sim.wall_by_part();
  post::Json parts = post::Json::object();
  const std::pair<const char*, double> part_list[] = {{"bed", wall.bed},
                                                      {"machine", wall.machine},
                                                      {"sources", wall.sources},
                                                      {"log", wall.log},
                                                      {"frames", wall.frames},
                                                      {"paraview", wall.paraview},
                                                      {"snapshots", wall.snapshots}};
  double counted = 0.0;
  for (const auto& [name, s] : part_list) {
    parts[name] = s;
    counted += s;
  }
  parts["other"] = std::max(0.0, wall_seconds - counted);
  json_["run"]["wall_by_part_s"] = parts;
  post::Json signals = post::Json::object();
  for (std::size_t i = 1; i < sim.columns().size(); ++i) {
    const couple::SignalStats& s = sim.stats()[i];
    post::Json sj = post::Json::object();
    sj["mean"] = s.mean();
    sj["min"] = s.min;
    sj["max"] = s.max;
    sj["max_at_s"] = s.max_at;
    sj["rms"] = s.rms();
    signals[sim.columns()[i]] = sj;
  }
  json_["signals"] = signals;
  json_["signals_from_s"] = stats_from_;
  json_["run"]["threads"] = omp_get_max_threads();
  set_steadiness(sim);
  warnings_ = model_.scene.warnings;
  warnings_.insert(warnings_.end(), changes_.begin(), changes_.end());
  if (const couple::WallClearance* wc = sim.wall_clearance()) {
    post::Json walls = post::Json::array();
    for (const couple::WallClearance::Record& r : wc->records()) {
      if (!std::isfinite(r.clearance)) continue;  // never in the soil during the window
      post::Json w = post::Json::object();
      w["link"] = r.link;
      w["wall"] = r.wall;
      w["clearance_m"] = r.clearance;
      w["at_s"] = r.at;
      w["depth_m"] = r.depth;
      w["margin_m"] = r.margin;
      w["inside_margin_from_s"] = r.first_inside >= 0.0 ? post::Json(r.first_inside) : post::Json();
      if (r.first_inside >= 0.0) {
        w["inside_clearance_m"] = r.inside_clearance;
        w["inside_depth_m"] = r.inside_depth;
        w["inside_margin_m"] = r.inside_margin;
      }
      walls.push_back(w);
    }
    json_["wall_clearance"] = walls;
    for (const std::string& w : wc->warnings()) warnings_.push_back(w);
  }
  for (const std::string& w : not_steady_) warnings_.push_back(w);
  if (sim.has_bed() && sim.walls()) {
    const dem::State& b = sim.bed();
    json_["run"]["max_mesh_sweep"] = b.max_mesh_sweep;
    if (b.max_mesh_sweep > dem::kMeshSweepWarn)
      warnings_.push_back(fmt::format(
          "a part's surface moved up to {:.3g} of a particle's radius past it in one step "
          "({:.3g} m/s at t = {:.4g} s, dt = {:g} s); above {:g} a contact's forces are "
          "measurably off (a 2000 r/min rotor's torque: -2 % at 0.022, -14 % at 0.045, -47 % "
          "at 0.09, docs/trade-off.md): check the result with a smaller dt (a tilth study of "
          "bed.dt)",
          b.max_mesh_sweep, b.max_mesh_sweep_speed, b.max_mesh_sweep_time, model_.bed->dem->dt(),
          dem::kMeshSweepWarn));
    // Contacts held past a part's face (dem/mesh/mesh_contact.h): the run went on where a
    // sphere would have passed through, with Hertz's force beyond the overlap it is made for.
    post::Json held = post::Json::object();
    for (const dem::MeshBody& body : sim.walls()->walls().bodies) {
      if (body.held_steps == 0) continue;
      held[body.label] = post::Json::object();
      held[body.label]["particle_steps"] = static_cast<double>(body.held_steps);
      held[body.label]["deepest_per_radius"] = body.held_deepest;
      held[body.label]["deepest_at_s"] = body.held_deepest_time;
      warnings_.push_back(fmt::format(
          "{}: {} particle-steps of contact were held past its faces (a sphere's centre "
          "behind the face it struck; deepest {:.3g} of the radius at t = {:.4g} s): there "
          "the sphere would have passed through the part, and the contact force is Hertz's "
          "extrapolated past an overlap of one radius (softer particles or a faster part "
          "than the contact law carries: docs/physics-mesh.md, \"Held faces\")",
          body.label, body.held_steps, body.held_deepest, body.held_deepest_time));
    }
    json_["run"]["mesh_held_past_face"] = held;
  }
  post::Json warnings = post::Json::array();
  for (const std::string& w : warnings_) warnings.push_back(w);
  json_["warnings"] = warnings;
}

void Summary::set_steadiness(const couple::Simulation& sim) {
  not_steady_.clear();
  const std::vector<std::string>& cols = sim.columns();
  const std::size_t nc = cols.size();
  const std::vector<double>& rows = sim.window_rows();
  const std::size_t nr = nc > 0 ? rows.size() / nc : 0;
  const int batches = model_.scene.output.steady_batches;
  const auto& chosen = model_.scene.output.steady_signals;
  std::vector<double> v(nr);
  for (std::size_t c = 1; c < nc; ++c) {
    for (std::size_t r = 0; r < nr; ++r) v[r] = rows[r * nc + c];
    const post::Steadiness s = post::steadiness(v, batches);
    post::Json sj = post::Json::object();
    sj["steady"] = s.known ? post::Json(s.steady) : post::Json();
    if (s.known) {
      post::Json means = post::Json::array(), errors = post::Json::array();
      means.push_back(s.mean1);
      means.push_back(s.mean2);
      errors.push_back(s.se1);
      errors.push_back(s.se2);
      sj["half_means"] = means;
      sj["half_errors"] = errors;
      sj["separation"] = s.separation();
      sj["batch_s"] = s.batch_rows * model_.scene.output.log_every;
    }
    json_["signals"][cols[c]]["steadiness"] = sj;
    bool checked = chosen ? std::any_of(chosen->begin(), chosen->end(),
                                        [&](const auto& e) { return e.first == cols[c]; })
                          : is_effort(cols[c]);
    if (checked && s.known && !s.steady)
      not_steady_.push_back(fmt::format(
          "{} is not steady over the statistics window (from {:g} s): the means of its two "
          "halves, {:.6g} and {:.6g}, differ by {:.1f} standard errors ({:.3g} and {:.3g}, batch "
          "means of {:g} s); its mean is not a steady value",
          cols[c], stats_from_, s.mean1, s.mean2, s.separation(), s.se1, s.se2,
          s.batch_rows * model_.scene.output.log_every));
  }
}

void Summary::set_bed(const couple::BedReport& r) {
  post::Json b = post::Json::object();
  b["source"] = r.reused ? "loaded" : "prepared";
  b["particles"] = static_cast<long>(r.particles);
  b["wall_s"] = r.wall_time;
  b["settle_simulated_s"] = r.settle_time;
  b["settled"] = r.settled;
  b["kinetic_energy_J"] = r.kinetic_energy;
  b["surface_m"] = r.surface;
  b["particle_density_kg_m3"] = r.particle_density;
  b["bulk_density_kg_m3"] = r.bulk_density;
  b["bulk_density_min_kg_m3"] = r.bulk_density_min;
  b["bulk_density_max_kg_m3"] = r.bulk_density_max;
  b["density_cubes"] = static_cast<long>(r.cubes);
  b["removed_while_preparing"] = static_cast<long>(r.removed_while_preparing);
  b["memory_bytes"] = static_cast<long>(r.bytes);
  post::Json cubes = post::Json::array();
  for (double v : r.bulk_density_cubes) cubes.push_back(v);
  b["bulk_density_cubes_kg_m3"] = cubes;
  if (!r.settle_t.empty()) {
    post::Json t = post::Json::array(), ke = post::Json::array();
    for (std::size_t k = 0; k < r.settle_t.size(); ++k) {
      t.push_back(r.settle_t[k]);
      ke.push_back(r.settle_ke[k]);
    }
    b["settle_curve"]["t_s"] = t;
    b["settle_curve"]["kinetic_energy_per_particle_J"] = ke;
  }
  // By index, as the particle files (snapshots, ParaView) number them.
  post::Json names = post::Json::array();
  for (const auto& m : model_.bed->dem->materials()) names.push_back(m.name);
  b["material_names"] = names;
  post::Json templates = post::Json::array();
  for (const auto& t : model_.bed->dem->templates()) templates.push_back(t.name);
  if (!model_.bed->dem->templates().empty()) b["clump_templates"] = templates;
  if (r.clumps > 0) {
    b["clumps"] = static_cast<long>(r.clumps);
    b["clump_mass_kg"] = r.clump_mass;
  }
  json_["bed"] = b;
}

void Summary::set_checkpoint(const std::string& path, std::optional<std::uint64_t> state_hash,
                             int written, double write_seconds) {
  // A string: JSON numbers lose 64-bit integers.
  json_["run"]["state_hash"] =
      state_hash ? post::Json(fmt::format("{:016x}", *state_hash)) : post::Json();
  json_["run"]["checkpoint"] = path.empty() ? post::Json() : post::Json(path);
  json_["run"]["checkpoints_written"] = written;
  json_["run"]["checkpoint_write_s"] = write_seconds;
}

void Summary::set_resumed(const std::string& path, double time) {
  post::Json r = post::Json::object();
  r["checkpoint"] = path;
  r["time_s"] = time;
  json_["run"]["resumed_from"] = r;
}

void Summary::add_warning(const std::string& w) {
  warnings_.push_back(w);
  json_["warnings"].push_back(w);
}

void Summary::mark_metrics_partial(double until, const std::string& why) {
  const double end = model_.scene.time.end;
  post::Json p = post::Json::object();
  p["until_s"] = until;
  p["end_s"] = end;
  p["why"] = why;
  json_["metrics_partial"] = p;
  const std::string w = fmt::format(
      "the metrics are of the run up to t = {:g} s of {:g} s, where it {}: what had landed or "
      "mixed by then, not the scene's result",
      until, end, why == "interrupted" ? "was interrupted" : why);
  warnings_.push_back(w);
  json_["warnings"].push_back(w);
}

void Summary::write(const std::string& status, const std::string& message) {
  json_["status"] = status;
  if (!message.empty()) json_["message"] = message;
  if (!path_.empty()) post::write_atomically(path_, json_.dump());
}

}  // namespace tilth::api
