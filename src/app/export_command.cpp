// tilth export BED.tbed|OUT: a saved bed as a ParaView file, or a run's bed snapshots
// (OUT/snapshots/*.tbed) as a ParaView time series, without running anything again.
#include <algorithm>
#include <filesystem>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "app/commands.h"
#include "core/error.h"
#include "couple/paraview_probe.h"
#include "dem/bed/bed.h"

namespace fs = std::filesystem;

namespace tilth::app {

namespace {

// Names by index from the run's summary.json (bed.material_names, bed.clump_templates);
// without one, "material k" and "template k" as far as the bed uses them.
couple::ParticleFieldSet field_names(const fs::path& summary, const dem::State& bed) {
  couple::ParticleFieldSet f;
  if (fs::exists(summary)) {
    try {
      const YAML::Node s = YAML::LoadFile(summary.string());  // JSON is YAML
      for (const auto& n : s["bed"]["material_names"])
        f.material_names.push_back(n.as<std::string>());
      for (const auto& n : s["bed"]["clump_templates"])
        f.template_names.push_back(n.as<std::string>());
    } catch (const YAML::Exception& e) {
      throw InputError({summary.string(), 0, 0}, fmt::format("cannot read it: {}", e.what()));
    }
  }
  int materials = 0;
  for (std::size_t i = 0; i < bed.n; ++i)
    materials = std::max(materials, static_cast<int>(bed.material[i]) + 1);
  for (int m = static_cast<int>(f.material_names.size()); m < materials; ++m)
    f.material_names.push_back(fmt::format("material {}", m));
  for (std::size_t t = f.template_names.size(); t < couple::clump_template_count(bed); ++t)
    f.template_names.push_back(fmt::format("template {}", t));
  f.liquid = bed.n > 0 && bed.liquid.size() == bed.n;
  return f;
}

}  // namespace

int export_command(const ExportOptions& opt) {
  const fs::path in(opt.input);
  if (fs::is_regular_file(in)) {
    dem::State bed = dem::load_bed(in.string());
    const fs::path out =
        opt.output.empty() ? fs::path(in).replace_extension(".vtp") : fs::path(opt.output);
    couple::StartLayers layers;
    layers.remember(bed);  // the saved bed is its own start
    post::write_vtp(out.string(),
                    couple::particle_polydata(bed, field_names({}, bed), layers, nullptr));
    fmt::print("tilth export: {} particles from {} -> {}\n", bed.n, in.string(), out.string());
    return kExitOk;
  }
  if (!fs::is_directory(in)) throw InputError({opt.input, 0, 0}, "no such bed file or run folder");
  std::vector<fs::path> snaps;
  if (fs::is_directory(in / "snapshots"))
    for (const auto& e : fs::directory_iterator(in / "snapshots"))
      if (e.path().extension() == ".tbed" && e.path().stem() != "failure")
        snaps.push_back(e.path());
  std::sort(snaps.begin(), snaps.end());
  if (snaps.empty())
    throw InputError({opt.input, 0, 0},
                     "this run folder has no bed snapshots (snapshots/*.tbed): run the scene with "
                     "output.snapshots.every, or with output.paraview.every for the series and "
                     "the machine directly");
  const fs::path out = opt.output.empty() ? in / "paraview_snapshots" : fs::path(opt.output);
  fs::create_directories(out);
  post::PvdCollection pvd((out / "particles.pvd").string());
  couple::StartLayers layers;
  couple::ParticleFieldSet fields;
  std::size_t last_n = 0;
  for (std::size_t k = 0; k < snaps.size(); ++k) {
    dem::State bed = dem::load_bed(snaps[k].string());
    if (k == 0) fields = field_names(in / "summary.json", bed);
    layers.remember(bed);  // the first snapshot is the start the layers count from
    const std::string name = fmt::format("particles_{:06d}.vtp", k);
    post::write_vtp((out / name).string(), couple::particle_polydata(bed, fields, layers, nullptr));
    pvd.add(bed.time, name);
    last_n = bed.n;
  }
  fmt::print("tilth export: {} snapshots of {} -> {}/particles.pvd ({} particles in the last)\n",
             snaps.size(), in.string(), out.string(), last_n);
  return kExitOk;
}

}  // namespace tilth::app
