#include "couple/mixing_metric.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "metrics/surface_layer.h"

namespace tilth::couple {

std::vector<metrics::ParticleType> particle_types(const model::Model& model,
                                                  const dem::State& bed) {
  const scene::MixingIndexSpec& spec = *model.scene.metrics.mixing_index;
  const dem::Model& dm = *model.bed->dem;
  const dem::LiquidSpec& liquid = *dm.spec().liquid;
  // Materials counted: the listed ones, or every solid.
  std::vector<bool> counted(dm.materials().size(), spec.materials.empty());
  for (const auto& [name, where] : spec.materials)
    for (std::size_t k = 0; k < dm.materials().size(); ++k)
      if (dm.materials()[k].name == name) counted[k] = true;
  counted[static_cast<std::size_t>(liquid.material)] = false;
  const double wet_above = liquid.initial_content * (1.0 + kWetTolerance);
  std::vector<metrics::ParticleType> type(bed.n, metrics::ParticleType::kIgnored);
  for (std::size_t i = 0; i < bed.n; ++i) {
    if (!counted[static_cast<std::size_t>(bed.material[i])]) continue;
    const double content =
        bed.liquid.empty() ? liquid.initial_content : bed.liquid[i] / bed.mass[i];
    type[i] = content > wet_above ? metrics::ParticleType::kWet : metrics::ParticleType::kDry;
  }
  return type;
}

metrics::MixingIndex surface_index_of(const metrics::SamplingSpace& space, const dem::State& bed,
                                      const std::vector<metrics::ParticleType>& types) {
  std::vector<metrics::ParticleType> seen_types = types;
  const std::vector<bool> seen =
      metrics::visible_from_above(space, kSurfacePixel, bed.x, bed.y, bed.z, bed.radius, types);
  for (std::size_t i = 0; i < seen_types.size(); ++i)
    if (!seen[i]) seen_types[i] = metrics::ParticleType::kIgnored;
  return metrics::mixing_index(metrics::count_cells(space, bed.x, bed.y, bed.z, seen_types));
}

MixingResult mixing_index_of(const model::Model& model, const dem::State& bed, double surface0) {
  const scene::MixingIndexSpec& spec = *model.scene.metrics.mixing_index;
  MixingResult r;
  r.top = spec.top.value_or(surface0);
  r.types = particle_types(model, bed);
  std::vector<double> indices, surface_indices;
  for (const scene::MixingSpaceSpec& s : spec.spaces) {
    MixingSpaceResult out;
    out.space.name = s.name;
    out.space.lo = Vec3(s.x - 0.5 * spec.length, s.y - 0.5 * spec.width, r.top - spec.depth);
    // The cover layer has no upper bound: soil the machine lifted above the start surface
    // belongs to it.
    out.space.hi = Vec3(s.x + 0.5 * spec.length, s.y + 0.5 * spec.width,
                        std::numeric_limits<double>::infinity());
    out.space.cells_x = spec.cells_along;
    out.space.cells_y = spec.cells_across;
    out.counts = metrics::count_cells(out.space, bed.x, bed.y, bed.z, r.types);
    out.index = metrics::mixing_index(out.counts);
    out.surface = surface_index_of(out.space, bed, r.types);
    indices.push_back(out.index.index);
    surface_indices.push_back(out.surface.index);
    r.spaces.push_back(std::move(out));
  }
  r.spread = metrics::index_spread(indices);
  r.surface_spread = metrics::index_spread(surface_indices);
  return r;
}

void add_mixing_metrics(const MixingResult& r, post::Json& metrics) {
  metrics["mixing_index"] = r.spread.mean;
  post::Json by_space = post::Json::object();
  post::Json counts = post::Json::object();
  for (const MixingSpaceResult& s : r.spaces) {
    by_space[s.space.name] = s.index.index;
    post::Json c = post::Json::object();
    c["dry"] = s.index.dry;
    c["wet"] = s.index.wet;
    counts[s.space.name] = c;
  }
  metrics["mixing_index_spaces"] = by_space;
  metrics["mixing_index_cv"] = r.spread.cv;
  metrics["mixing_index_counts"] = counts;
  post::Json surface = post::Json::object();
  for (const MixingSpaceResult& s : r.spaces) surface[s.space.name] = s.surface.index;
  metrics["mixing_index_surface"] = r.surface_spread.mean;
  metrics["mixing_index_surface_spaces"] = surface;
}

void write_mixing_cells(const MixingResult& r, const std::string& path) {
  std::string text = "space,ix,iy,x_lo_m,x_hi_m,y_lo_m,y_hi_m,dry,wet,index\n";
  for (const MixingSpaceResult& s : r.spaces) {
    const double dx = (s.space.hi.x() - s.space.lo.x()) / s.space.cells_x;
    const double dy = (s.space.hi.y() - s.space.lo.y()) / s.space.cells_y;
    for (int iy = 0; iy < s.space.cells_y; ++iy)
      for (int ix = 0; ix < s.space.cells_x; ++ix) {
        const auto i = static_cast<std::size_t>(iy * s.space.cells_x + ix);
        const double v = s.index.cells[i];
        text +=
            fmt::format("{},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:g},{:g},{}\n", s.space.name, ix, iy,
                        s.space.lo.x() + ix * dx, s.space.lo.x() + (ix + 1) * dx,
                        s.space.lo.y() + iy * dy, s.space.lo.y() + (iy + 1) * dy, s.counts[i].dry,
                        s.counts[i].wet, std::isnan(v) ? std::string() : fmt::format("{:.9g}", v));
      }
  }
  post::write_atomically(path, text);
}

}  // namespace tilth::couple
