// The photograph's index against the simulation's, without field photos (issue 15): a
// settled bed whose soil is wetted in a pattern is drawn as a camera would see the frame
// laid on it (wet particles dye blue, dry soil brown), from straight above and obliquely
// under two lighting levels. A photo sees only the surface, so its index is compared with
// the index of the particles visible from above in the same sub-cells; the 100 mm volume
// index of the same bed is printed beside them (the difference a field-versus-simulation
// comparison carries).
#include <cmath>
#include <cstdio>
#include <memory>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "couple/bed_source.h"
#include "couple/mixing_metric.h"
#include "couple/mixing_views.h"
#include "dem/liquid/liquid.h"
#include "photo/photo_index.h"
#include "render/camera.h"
#include "support/scene_fixture.h"

namespace tilth {
namespace {

using testing::TempDir;

// A 0.62 x 0.2 m bin, 0.15 m of 10 mm soil; one sampling space of SPEC's 1475 : 340 shape
// (0.59 x 0.136 m) and 20 x 5 cells, the 100 mm layer.
std::string bed_scene() {
  return std::string(R"(tilth: 1
time: {end: 0.1 s}
)") + testing::m1_wet_bed_head() +
         R"(  bin: {size: [0.62 m, 0.2 m, 0.3 m], material: steel}
  fill: {material: soil, radius: 10 mm, height: 0.19 m, settle: {max_time: 0.6 s}}
  liquid: {material: liquid}
metrics:
  mixing_index:
    length: 590 mm
    width: 136 mm
    depth: 100 mm
    materials: [soil]
    spaces:
      frame: {x: 0.31 m, y: 0.1 m}
)";
}

cv::Mat to_bgr(const render::Image& img) {
  cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<std::uint8_t*>(img.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

// Pixel of world point p in a width x height image of camera `cam` (row 0 at the top).
photo::Point project(const render::Camera& cam, const Vec3& p, int width, int height) {
  const double aspect = static_cast<double>(width) / height;
  const Eigen::Vector4d clip = render::projection_matrix(cam, aspect, 0.01, 20.0) *
                               render::view_matrix(cam) * p.homogeneous();
  const double nx = clip.x() / clip.w(), ny = clip.y() / clip.w();
  return {(nx + 1.0) * 0.5 * width - 0.5, (1.0 - ny) * 0.5 * height - 0.5};
}

struct Photo {
  double index = 0.0;
  double wet_share = 0.0;
};

// Renders the space as `o` says, marks the wet particles' pixels as a person would (a
// render of the same view with wet white and the rest black, eroded to the particles'
// insides), and runs the photo pipeline with the frame's corners on the start surface.
Photo photograph(const couple::MixingSpaceResult& space, double surface, const dem::State& bed,
                 const std::vector<metrics::ParticleType>& types, couple::SpaceViewOptions o,
                 render::Renderer& renderer) {
  couple::SpaceViewArrays arrays;
  render::Frame f = couple::space_view(space, surface, bed, types, o, arrays);
  const render::Image img = renderer.render(f);
  for (std::size_t i = 0; i < arrays.rgb.size(); ++i)
    arrays.rgb[i] =
        arrays.rgb[i].b > arrays.rgb[i].r ? render::Rgb8{255, 255, 255} : render::Rgb8{0, 0, 0};
  f.background = {0, 0, 0};
  f.spheres[0].rgb = arrays.rgb;
  cv::Mat marks;
  cv::cvtColor(to_bgr(renderer.render(f)), marks, cv::COLOR_BGR2GRAY);
  cv::threshold(marks, marks, 40, 255, cv::THRESH_BINARY);
  cv::erode(marks, marks, cv::Mat::ones(7, 7, CV_8U));
  const metrics::SamplingSpace& s = space.space;
  photo::Corners c;
  const Vec3 corner[4] = {{s.lo.x(), s.hi.y(), surface},
                          {s.hi.x(), s.hi.y(), surface},
                          {s.hi.x(), s.lo.y(), surface},
                          {s.lo.x(), s.lo.y(), surface}};
  for (std::size_t k = 0; k < 4; ++k) c[k] = project(f.camera, corner[k], o.width, o.height);
  EXPECT_EQ(photo::corners_problem(c, o.width, o.height), "");
  const photo::Grid grid;
  const cv::Mat frame = photo::rectify(to_bgr(img), c, grid);
  const photo::ColourRanges r =
      photo::ranges_from_marks(frame, photo::rectify(marks, c, grid, cv::INTER_NEAREST));
  const metrics::MixingIndex mi =
      metrics::mixing_index(photo::count_pixels(photo::wet_pixels(frame, r), grid));
  return {mi.index, mi.wet / (mi.wet + mi.dry)};
}

TEST(PhotoRender, PhotoIndexMatchesTheSurfaceIndexOfTheSameBed) {
  TempDir dir;
  const model::Model m = testing::compile_scene(dir.write("bed.yaml", bed_scene()));
  couple::BedReport report;
  std::unique_ptr<dem::State> bed = couple::prepare_bed(*m.bed, report);
  const double surface = couple::surface_height(*bed);
  // Wet in a pattern: a wavy band across the frame and scattered particles (a hash of the
  // id, one in five), as a shovel leaves streaks of sprayed soil among dry clods.
  const double c0 = m.bed->dem->spec().liquid->initial_content;
  dem::init_liquid(*m.bed->dem, *bed);
  for (std::size_t i = 0; i < bed->n; ++i) {
    const double band = 0.22 + 0.05 * std::sin(bed->y[i] * 60.0);
    const bool scattered = (bed->id[i] * 2654435761u) % 5 == 0;
    if ((bed->x[i] > band && bed->x[i] < band + 0.14) || scattered)
      bed->liquid[i] = 2.0 * c0 * bed->mass[i];
  }
  const couple::MixingResult volume = couple::mixing_index_of(m, *bed, surface);
  const couple::MixingSpaceResult& space = volume.spaces[0];
  const auto& types = volume.types;

  // The surface index: the same cells, only the particles seen from straight above; the
  // run's metrics compute it alike (summary.json mixing_index_surface).
  const metrics::MixingIndex surface_index = couple::surface_index_of(space.space, *bed, types);
  EXPECT_EQ(surface_index.index, space.surface.index);

  render::Renderer renderer;
  couple::SpaceViewOptions top;
  top.grid = false;
  top.whole_bed = true;
  const Photo straight = photograph(space, surface, *bed, types, top, renderer);
  couple::SpaceViewOptions oblique = top;
  oblique.oblique = true;
  oblique.width = 1920;
  oblique.height = 1080;
  const Vec3 centre(0.5 * (space.space.lo.x() + space.space.hi.x()),
                    0.5 * (space.space.lo.y() + space.space.hi.y()), surface);
  oblique.eye = centre + Vec3(-0.15, -0.45, 0.55);
  oblique.fov_deg = 45.0;
  const Photo bright = photograph(space, surface, *bed, types, oblique, renderer);
  oblique.brightness = 0.55;
  const Photo dim = photograph(space, surface, *bed, types, oblique, renderer);

  std::printf(
      "surface index %.4f (%g of %zu particles seen); volume index (100 mm) %.4f; photo index: "
      "top-down %.4f, oblique %.4f, oblique dim %.4f\n",
      surface_index.index, surface_index.wet + surface_index.dry, bed->n, space.index.index,
      straight.index, bright.index, dim.index);
  // Measured: surface 0.4394, photo top-down 0.4365, oblique 0.4164 and 0.4168 (dim); the
  // 100 mm volume index 0.4332. The oblique camera sees the spheres' sides, and higher
  // spheres hide part of the ones behind them: that is its 0.02 of difference.
  EXPECT_NEAR(straight.index, surface_index.index, 0.01);
  EXPECT_NEAR(bright.index, surface_index.index, 0.03);
  EXPECT_NEAR(dim.index, surface_index.index, 0.03);
}

}  // namespace
}  // namespace tilth
