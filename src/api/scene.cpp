// tilth::Scene (include/tilth/scene.h): loading, checking and compiling a scene as the
// program does, its bed, and the simulations made from it.
#include <filesystem>

#include "api/compile_scene.h"
#include "api/impl.h"
#include "core/error.h"
#include "couple/bed_source.h"
#include "couple/log_columns.h"
#include "scene/document.h"

namespace tilth {

model::Model api::compile_scene(const std::string& path,
                                const std::vector<scene::Override>& overrides) {
  scene::Document doc = scene::Document::load(path, overrides);
  model::Model m = model::compile(scene::parse_scene(doc));
  couple::check_signal_names(m);
  return m;
}

Scene::Scene(const std::string& path, const Settings& settings) {
  std::vector<scene::Override> overrides;
  for (const auto& [key, value] : settings) overrides.push_back({key, value});
  auto impl = std::make_shared<Impl>();
  impl->model = api::compile_scene(path, overrides);
  impl_ = std::move(impl);
}

Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

const std::string& Scene::name() const { return impl_->model.scene.name; }
const std::string& Scene::path() const { return impl_->model.scene.file; }
double Scene::end_time() const { return impl_->model.scene.time.end; }
double Scene::time_step() const { return impl_->model.base_dt(); }
long Scene::steps() const { return impl_->model.base_steps(); }
bool Scene::has_machine() const { return impl_->model.has_machine(); }
bool Scene::has_bed() const { return impl_->model.bed.has_value(); }

std::vector<Parameter> Scene::parameters() const {
  std::vector<Parameter> out;
  for (const scene::Param& p : impl_->model.scene.params)
    out.push_back({p.name, p.text, p.overridden});
  return out;
}

std::vector<std::string> Scene::joints() const {
  std::vector<std::string> out;
  for (const model::Joint& j : impl_->model.machine.joints) out.push_back(j.name);
  return out;
}

std::vector<std::string> Scene::drives() const {
  std::vector<std::string> out;
  for (const model::Drive& d : impl_->model.drives) out.push_back(d.name);
  return out;
}

std::vector<std::string> Scene::materials() const {
  std::vector<std::string> out;
  if (impl_->model.bed)
    for (const auto& m : impl_->model.bed->dem->materials()) out.push_back(m.name);
  return out;
}

BedInfo Scene::prepare_bed(bool force) const {
  const model::Model& m = impl_->model;
  if (!m.bed || !(m.bed->spec.fill || m.bed->spec.tube))
    throw InputError({m.scene.file, 0, 0},
                     "preparing a bed needs a scene with bed.fill or bed.tube");
  couple::BedReport report;
  couple::obtain_bed(*m.bed, force, report);
  BedInfo info;
  info.particles = report.particles;
  info.reused = report.reused;
  info.surface = report.surface;
  info.bulk_density = report.bulk_density;
  info.wall_time = report.wall_time;
  info.settled = report.reused || report.settled;
  info.file = m.bed->spec.file;
  return info;
}

Simulation Scene::simulation(const SimulationOptions& options) const {
  auto impl = std::make_unique<Simulation::Impl>();
  impl->scene = impl_;
  impl->start(options);
  return Simulation(std::move(impl));
}

}  // namespace tilth
