#include "couple/throwing_metric.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "render/image.h"

namespace tilth::couple {

namespace {

double distance_of(const scene::ThrowingSpec& t, const LandedPiece& p) {
  return (p.y - t.origin_y) * t.direction;
}

bool in_stretch(const scene::ThrowingSpec& t, const LandedPiece& p) {
  return p.x >= t.along_from && p.x < t.along_from + t.along_length;
}

}  // namespace

ThrowingResult throwing_of(const model::Model& m, const Landing& landing, const dem::State& bed) {
  const scene::ThrowingSpec& t = *m.scene.metrics.throwing;
  ThrowingResult r;
  r.landed = landing.landed_now(bed);
  std::vector<double> distance, along, mass;
  // The record's pieces left the bed; those after them lie in it, at rest now.
  const std::size_t recorded = landing.landed().size();
  double landed_in_bed = 0.0;
  for (std::size_t k = 0; k < r.landed.size(); ++k) {
    const LandedPiece& p = r.landed[k];
    if (k >= recorded) landed_in_bed += p.mass;
    if (!in_stretch(t, p)) {
      r.outside += p.mass;
      continue;
    }
    r.in_stretch += p.mass;
    distance.push_back(distance_of(t, p));
    along.push_back(p.x);
    mass.push_back(p.mass);
  }
  r.width = metrics::throwing_width(distance, mass, t.bin_width, t.bins, t.share);
  r.uniformity = metrics::throwing_uniformity(
      metrics::bins_along(along, mass, t.along_from, t.along_length / t.along_bins, t.along_bins));
  r.not_landed = landing.mass_in_bed(bed) - landed_in_bed;
  r.left_domain = bed.removed_mass;
  return r;
}

void add_throwing_metrics(const ThrowingResult& r, post::Json& metrics) {
  metrics["throwing_width_m"] = r.width.width;
  metrics["throwing_uniformity"] = r.uniformity.percent / 100.0;
  post::Json width_bins = post::Json::array();
  for (double v : r.width.bin_mass) width_bins.push_back(v);
  metrics["throwing_width_bins_kg"] = width_bins;
  post::Json along_bins = post::Json::array();
  for (double v : r.uniformity.bin_mass) along_bins.push_back(v);
  metrics["throwing_uniformity_bins_kg"] = along_bins;
  metrics["throwing_thrown_kg"] = r.width.thrown;
  metrics["throwing_beyond_bins_kg"] = r.width.beyond;
  metrics["throwing_short_of_origin_kg"] = r.width.short_of_origin;
  metrics["landed_in_stretch_kg"] = r.in_stretch;
  metrics["landed_outside_stretch_kg"] = r.outside;
  metrics["landed_pieces"] = static_cast<long>(r.landed.size());
  metrics["not_landed_kg"] = r.not_landed;
  metrics["left_domain_kg"] = r.left_domain;
}

void write_throwing_csv(const model::Model& m, const ThrowingResult& r, const std::string& dir) {
  const scene::ThrowingSpec& t = *m.scene.metrics.throwing;
  std::string w = "bin,from_m,to_m,mass_kg,cumulative_fraction\n";
  double sum = 0.0;
  for (std::size_t i = 0; i < r.width.bin_mass.size(); ++i) {
    sum += r.width.bin_mass[i];
    const double frac = r.width.thrown > 0.0 ? sum / r.width.thrown : std::nan("");
    const auto k = static_cast<double>(i);
    w += fmt::format("{},{:.4f},{:.4f},{:.9g},{:.6f}\n", i, k * t.bin_width, (k + 1) * t.bin_width,
                     r.width.bin_mass[i], frac);
  }
  post::write_atomically(dir + "/throwing_width_bins.csv", w);
  std::string u = "bin,x_from_m,x_to_m,mass_kg\n";
  const double len = t.along_length / t.along_bins;
  for (std::size_t i = 0; i < r.uniformity.bin_mass.size(); ++i) {
    const auto k = static_cast<double>(i);
    u += fmt::format("{},{:.4f},{:.4f},{:.9g}\n", i, t.along_from + k * len,
                     t.along_from + (k + 1) * len, r.uniformity.bin_mass[i]);
  }
  post::write_atomically(dir + "/throwing_uniformity_bins.csv", u);
  std::string l = "t_s,x_m,y_m,distance_m,mass_kg,in_stretch\n";
  for (const LandedPiece& p : r.landed)
    l += fmt::format("{:.5f},{:.5f},{:.5f},{:.5f},{:.9g},{}\n", p.t, p.x, p.y, distance_of(t, p),
                     p.mass, in_stretch(t, p) ? 1 : 0);
  post::write_atomically(dir + "/landed.csv", l);
}

void write_throwing_view(const model::Model& m, const ThrowingResult& r, const std::string& path) {
  const scene::ThrowingSpec& t = *m.scene.metrics.throwing;
  const int nx = std::max(1, static_cast<int>(std::lround(t.along_length / t.bin_width)));
  const int ny = t.bins;
  std::vector<double> cell(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), 0.0);
  for (const LandedPiece& p : r.landed) {
    if (!in_stretch(t, p)) continue;
    const double d = distance_of(t, p);
    const auto ix = static_cast<int>(std::floor((p.x - t.along_from) / t.bin_width));
    const auto iy = static_cast<int>(std::floor(d / t.bin_width));
    if (ix < 0 || ix >= nx || iy < 0 || iy >= ny) continue;
    cell[static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx) +
         static_cast<std::size_t>(ix)] += p.mass;
  }
  const double top = std::max(1e-12, *std::max_element(cell.begin(), cell.end()));
  const int px = 4;  // pixels per cell
  const int text_h = render::text_height(2) + 8;
  render::Image img(nx * px, ny * px + text_h, {255, 255, 255});
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      const double v = cell[static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx) +
                            static_cast<std::size_t>(ix)];
      const render::Rgb8 c = v > 0.0 ? render::map_colour(render::ColourMap::viridis, v, 0.0, top)
                                     : render::Rgb8{235, 228, 210};
      render::fill_rect(img, ix * px, text_h + iy * px, px, px, c);
    }
  render::draw_text(img, 4, 4,
                    fmt::format("landed stalk, x {:g}..{:g} m (right: travel), throw downwards; "
                                "width {:.3f} m, uniformity {:.1f} %, top cell {:.1f} g",
                                t.along_from, t.along_from + t.along_length, r.width.width,
                                r.uniformity.percent, top * 1e3),
                    {0, 0, 0}, 2);
  render::write_png(img, path);
}

}  // namespace tilth::couple
