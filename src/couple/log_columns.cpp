// The log's columns from the model (log_columns.h); Simulation::sample() fills them in
// this order.
#include "couple/log_columns.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/error.h"
#include "couple/sources.h"

namespace tilth::couple {

std::vector<std::string> log_columns(const model::Model& model) {
  std::vector<std::string> c{"t"};
  const bool machine = model.has_machine();
  if (machine) {
    const model::Machine& mc = model.machine;
    for (const model::Joint& j : mc.joints) {
      if (!j.moves()) continue;
      c.push_back(j.name + ".angle");
      c.push_back(j.name + ".speed");
    }
    for (const model::Drive& d : model.drives)
      c.push_back(mc.joints[d.joint].name +
                  (mc.joints[d.joint].is_angular() ? ".torque" : ".force"));
    for (const model::Shaft& s : model.shafts) c.push_back(s.name + ".torque");
    for (const char* h :
         {"hitch.position", "hitch.speed", "hitch.height", "hitch.draft", "hitch.vertical"})
      c.emplace_back(h);
    for (const model::Loop& l : model.loops) c.push_back("loop." + l.name + ".gap");
    // The contact links' soil forces: only when they meet a bed (LinkWalls).
    if (model.bed)
      for (const model::CoupledLink& cl : model.coupled) {
        const std::string& name = mc.links[static_cast<std::size_t>(cl.link)].name;
        for (const char* f : {".soil_fx", ".soil_fy", ".soil_fz"}) c.push_back(name + f);
      }
    for (const scene::RollerSpec& r : model.scene.output.rollers)
      for (const char* f : {".slip", ".sinkage"}) c.push_back(r.link + f);
  }
  if (model.bed) {
    for (const char* b : {"bed.particles", "bed.removed", "bed.removed_mass", "bed.kinetic_energy",
                          "bed.max_overlap", "bed.max_speed"})
      c.emplace_back(b);
    if (model.bed->dem->spec().liquid)
      for (const char* l : {"bed.liquid_in_flight", "bed.liquid_absorbed", "bed.liquid_in_solids",
                            "bed.liquid_removed", "bed.liquid_on_parts", "bed.droplets_spent"})
        c.emplace_back(l);
    if (model.bed->bonds)
      for (const char* b : {"bed.bonds", "bed.bonds_broken"}) c.emplace_back(b);
    // The force the held particles put on each clamp (N, world): its reaction.
    for (const scene::ClampSpec& cl : model.scene.bed->clamps)
      for (const char* f : {".fx", ".fy", ".fz"}) c.push_back("clamp." + cl.name + f);
    for (const std::string& s : source_columns(model)) c.push_back(s);
    // metrics.throwing: the landed stalk taken out of the bed so far (couple/landing.h).
    if (model.scene.metrics.throwing)
      for (const char* l : {"landed.count", "landed.mass"}) c.emplace_back(l);
    for (const scene::RegionSpec& g : model.scene.output.regions)
      c.push_back("region." + g.name + ".mass");
  }
  return c;
}

namespace {

// A signal named in the scene (`what` says where) must be a column of the log, not "t".
void refuse_unknown_signal(const std::vector<std::string>& columns, const std::string& name,
                           const SourceLocation& where, const std::string& what) {
  if (name != "t" && std::find(columns.begin(), columns.end(), name) != columns.end()) return;
  std::string known;
  for (std::size_t k = 1; k < columns.size(); ++k) known += (k > 1 ? ", " : "") + columns[k];
  throw InputError(where, fmt::format("{}: '{}' is not a signal of this run's log; it has {}", what,
                                      name, known));
}

}  // namespace

void check_signal_names(const model::Model& model) {
  const std::vector<std::string> columns = log_columns(model);
  for (const scene::PeakSpec& p : model.scene.metrics.peaks)
    refuse_unknown_signal(columns, p.signal, p.signal_where, "metrics.peaks." + p.name);
  if (const auto& chosen = model.scene.output.steady_signals)
    for (const auto& [name, where] : *chosen)
      refuse_unknown_signal(columns, name, where, "output.steady.signals");
}

}  // namespace tilth::couple
