#include "couple/mixing_views.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

namespace tilth::couple {

namespace {

render::Rgb8 scaled(render::Rgb8 c, double k) {
  auto f = [k](std::uint8_t v) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(v * k), 0L, 255L));
  };
  return {f(c.r), f(c.g), f(c.b)};
}

}  // namespace

render::Frame space_view(const MixingSpaceResult& space, double surface, const dem::State& bed,
                         const std::vector<metrics::ParticleType>& types, const SpaceViewOptions& o,
                         SpaceViewArrays& a) {
  const metrics::SamplingSpace& s = space.space;
  a = {};
  for (std::size_t i = 0; i < bed.n; ++i) {
    if (!o.whole_bed && (types[i] == metrics::ParticleType::kIgnored ||
                         s.cell_of(bed.x[i], bed.y[i], bed.z[i]) < 0))
      continue;
    a.x.push_back(bed.x[i]);
    a.y.push_back(bed.y[i]);
    a.z.push_back(bed.z[i]);
    a.r.push_back(bed.radius[i]);
    const render::Rgb8 c = types[i] == metrics::ParticleType::kWet   ? kDyeBlue
                           : types[i] == metrics::ParticleType::kDry ? kSoilBrown
                                                                     : kNotCounted;
    a.rgb.push_back(scaled(c, o.brightness));
  }
  render::Frame f;
  f.width = o.width;
  f.height = o.height;
  f.background = scaled({60, 60, 60}, o.brightness);
  render::SphereSet set;
  set.x = a.x;
  set.y = a.y;
  set.z = a.z;
  set.radius = a.r;
  set.rgb = a.rgb;
  f.spheres.push_back(set);
  const Vec3 centre(0.5 * (s.lo.x() + s.hi.x()), 0.5 * (s.lo.y() + s.hi.y()), surface);
  if (o.oblique) {
    f.camera.eye = o.eye;
    f.camera.target = centre;
    f.camera.up = Vec3::UnitZ();
    f.camera.fov_y_deg = o.fov_deg;
  } else {
    // Straight down, x to the right and y up in the image: the space fills the frame when
    // the image has the space's aspect.
    f.camera.orthographic = true;
    f.camera.eye = centre + Vec3(0, 0, 5.0);
    f.camera.target = centre;
    f.camera.up = Vec3::UnitY();
    f.camera.ortho_height = s.hi.y() - s.lo.y();
  }
  if (o.grid) {
    const double dx = (s.hi.x() - s.lo.x()) / s.cells_x, dy = (s.hi.y() - s.lo.y()) / s.cells_y;
    for (int iy = 0; iy < s.cells_y; ++iy)
      for (int ix = 0; ix < s.cells_x; ++ix) {
        render::BoxOutline b;
        b.lo = Vec3(s.lo.x() + ix * dx, s.lo.y() + iy * dy, surface + 0.05);
        b.hi = Vec3(s.lo.x() + (ix + 1) * dx, s.lo.y() + (iy + 1) * dy, surface + 0.05);
        b.colour = {240, 240, 240};
        f.boxes.push_back(b);
      }
  }
  f.overlay.text = o.text;
  f.overlay.colour_bar = false;
  return f;
}

void write_mixing_views(const MixingResult& r, const dem::State& bed, const std::string& folder) {
  std::filesystem::create_directories(folder);
  render::Renderer renderer;
  for (const MixingSpaceResult& s : r.spaces) {
    SpaceViewOptions o;
    // 1 px per mm, at most 2000 px and at least 600 px along travel (room for the text);
    // the image has the space's aspect.
    const double len = s.space.hi.x() - s.space.lo.x(), wid = s.space.hi.y() - s.space.lo.y();
    const double px_per_m = std::max(600.0 / len, std::min(1000.0, 2000.0 / len));
    o.width = std::max(64, static_cast<int>(std::lround(len * px_per_m)));
    o.height = std::max(32, static_cast<int>(std::lround(wid * px_per_m)));
    o.text = std::isnan(s.index.index)
                 ? fmt::format("{}: no particles in the layer", s.space.name)
                 : fmt::format("{}: I = {:.3f} ({:g} wet, {:g} dry)", s.space.name, s.index.index,
                               s.index.wet, s.index.dry);
    SpaceViewArrays arrays;
    const render::Frame f = space_view(s, r.top, bed, r.types, o, arrays);
    renderer.render_png(f, std::filesystem::path(folder) / (s.space.name + ".png"));
  }
}

}  // namespace tilth::couple
