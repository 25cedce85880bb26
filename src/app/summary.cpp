#include "app/summary.h"

#include "app/version.h"

namespace tilth::app {

Summary::Summary(const model::Model& m, std::string path) : path_(std::move(path)) {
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
    json_["time"]["dem_dt_auto"] = m.bed->dt_auto;
    json_["time"]["rayleigh_time_s"] = m.bed->step.rayleigh_time;
    json_["time"]["stable_dt_s"] = m.bed->step.stable_dt;
  }
  if (m.has_machine()) json_["time"]["mbd_dt_s"] = m.scene.time.mbd_dt;
  json_["time"]["end_s"] = m.scene.time.end;
}

void Summary::set_run(const couple::Simulation& sim, double wall_seconds) {
  json_["run"]["steps"] = sim.steps();
  json_["run"]["simulated_s"] = sim.time();
  json_["run"]["wall_s"] = wall_seconds;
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
  if (r.clumps > 0) {
    b["clumps"] = static_cast<long>(r.clumps);
    b["clump_mass_kg"] = r.clump_mass;
  }
  json_["bed"] = b;
}

void Summary::write(const std::string& status, const std::string& message) {
  json_["status"] = status;
  if (!message.empty()) json_["message"] = message;
  post::write_atomically(path_, json_.dump());
}

}  // namespace tilth::app
