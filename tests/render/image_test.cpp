// Tests of the renderer's CPU parts: PNG round trip and atomic write, bitmap text,
// colour maps, camera presets.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <filesystem>

#include "render/camera.h"
#include "render/colour_map.h"
#include "render/font.h"
#include "render/image.h"

namespace tilth::render {
namespace {

std::filesystem::path temp_dir(const char* name) {
  auto dir = std::filesystem::temp_directory_path() /
             ("tilth_render_" + std::string(name) + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(Png, RoundTripKeepsSizeAndPixels) {
  Image img(37, 21, Rgb8{10, 20, 30});
  img.set(0, 0, Rgb8{255, 0, 0});    // top-left stays top-left
  img.set(36, 20, Rgb8{0, 255, 7});  // bottom-right
  img.set(5, 13, Rgb8{123, 45, 67});
  const auto dir = temp_dir("png");
  const auto path = dir / "a.png";
  write_png(img, path);
  const Image back = read_png(path);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 21);
  EXPECT_EQ(back.at(0, 0), (Rgb8{255, 0, 0}));
  EXPECT_EQ(back.at(36, 20), (Rgb8{0, 255, 7}));
  EXPECT_EQ(back.at(5, 13), (Rgb8{123, 45, 67}));
  EXPECT_EQ(back.at(20, 10), (Rgb8{10, 20, 30}));
  EXPECT_EQ(back.rgb, img.rgb);
  // Atomic write: only the final file is left, no temporary.
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(Png, UnwritablePathThrowsAndLeavesNothing) {
  Image img(4, 4);
  EXPECT_THROW(write_png(img, "/nonexistent_dir_tilth/x.png"), std::runtime_error);
  EXPECT_THROW(read_png("/nonexistent_dir_tilth/x.png"), std::runtime_error);
}

TEST(Png, ReadingAGarbageFileThrows) {
  const auto dir = temp_dir("garbage");
  const auto path = dir / "bad.png";
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    std::fputs("not a png at all", f);
    std::fclose(f);
  }
  EXPECT_THROW(read_png(path), std::runtime_error);
  std::filesystem::remove_all(dir);
}

TEST(Font, GlyphOneAtScaleTwoInksFortyPixels) {
  // '1' = rows 04 0C 04 04 04 04 0E: 10 font pixels, each a 2x2 block.
  Image img(20, 20, Rgb8{0, 0, 0});
  const int w = draw_text(img, 1, 1, "1", Rgb8{255, 255, 255}, 2);
  int ink = 0;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) ink += img.at(x, y).r == 255;
  EXPECT_EQ(ink, 40);
  EXPECT_EQ(w, 10);
  EXPECT_EQ(text_width("t = 1.250 s", 1), 11 * 6 - 1);
  // Every printable character has a glyph; only the space is empty.
  for (char c = 33; c < 127; ++c) {
    int bits = 0;
    for (auto row : glyph(c)) bits += __builtin_popcount(row);
    EXPECT_GT(bits, 0) << c;
  }
}

TEST(ColourMap, ViridisEndsAndCategoricalWraps) {
  // matplotlib viridis: 0 -> (68, 1, 84), 1 -> (253, 231, 37); the fit is within 4.
  const Rgb8 a = map_colour(ColourMap::viridis, 0.0, 0.0, 1.0);
  const Rgb8 b = map_colour(ColourMap::viridis, 1.0, 0.0, 1.0);
  EXPECT_NEAR(a.r, 68, 4);
  EXPECT_NEAR(a.g, 1, 4);
  EXPECT_NEAR(a.b, 84, 4);
  EXPECT_NEAR(b.r, 253, 4);
  EXPECT_NEAR(b.g, 231, 4);
  EXPECT_NEAR(b.b, 37, 4);
  // Clamped outside the range; middle (0.5) is matplotlib (33, 145, 140) within 4.
  EXPECT_EQ(map_colour(ColourMap::viridis, -5.0, 0.0, 1.0), a);
  const Rgb8 m = map_colour(ColourMap::viridis, 5.0, 0.0, 10.0);
  EXPECT_NEAR(m.r, 33, 4);
  EXPECT_NEAR(m.g, 145, 4);
  EXPECT_NEAR(m.b, 140, 4);
  EXPECT_EQ(map_colour(ColourMap::categorical, 3.2, 0, 0), categorical_colour(3));
  EXPECT_EQ(categorical_colour(12), categorical_colour(2));
  EXPECT_EQ(map_colour(ColourMap::grey, 1.0, 0.0, 2.0), (Rgb8{128, 128, 128}));
}

// Projects a world point to pixel coordinates (x right, y down) with the camera.
Eigen::Vector2d project(const Camera& cam, const Vec3& p, int w, int h) {
  const Eigen::Matrix4d m = projection_matrix(cam, double(w) / h, 0.01, 100.0) * view_matrix(cam);
  const Eigen::Vector4d c = m * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
  return {(c.x() / c.w() + 1.0) * 0.5 * w, (1.0 - c.y() / c.w()) * 0.5 * h};
}

TEST(Camera, PresetsFrameTheBoxTightly) {
  const Aabb bed{Vec3(0.0, -0.5, -0.3), Vec3(3.0, 0.5, 0.0)};
  for (auto preset : {CameraPreset::side, CameraPreset::top, CameraPreset::iso}) {
    const Camera cam = camera_preset(preset, bed, 16.0 / 9.0);
    double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
    for (int k = 0; k < 8; ++k) {
      const Vec3 c((k & 1) ? bed.hi.x() : bed.lo.x(), (k & 2) ? bed.hi.y() : bed.lo.y(),
                   (k & 4) ? bed.hi.z() : bed.lo.z());
      const auto px = project(cam, c, 1600, 900);
      min_x = std::min(min_x, px.x());
      max_x = std::max(max_x, px.x());
      min_y = std::min(min_y, px.y());
      max_y = std::max(max_y, px.y());
    }
    // Inside the image, and filling it in at least one direction to within 10 %.
    EXPECT_GE(min_x, 0.0);
    EXPECT_LE(max_x, 1600.0);
    EXPECT_GE(min_y, 0.0);
    EXPECT_LE(max_y, 900.0);
    // Some corner comes within 15 % of the image border (the fit is tight).
    const double reach = std::max({(800.0 - min_x) / 800.0, (max_x - 800.0) / 800.0,
                                   (450.0 - min_y) / 450.0, (max_y - 450.0) / 450.0});
    EXPECT_GT(reach, 0.85) << static_cast<int>(preset);
  }
  // Side: travel (+x) runs left to right, up (+z) is up in the image.
  const Camera side = camera_preset(CameraPreset::side, bed, 16.0 / 9.0);
  EXPECT_LT(project(side, Vec3(0, 0, 0), 1600, 900).x(),
            project(side, Vec3(3, 0, 0), 1600, 900).x());
  EXPECT_GT(project(side, Vec3(1, 0, -0.3), 1600, 900).y(),
            project(side, Vec3(1, 0, 0), 1600, 900).y());
  // Follow keeps the target at the image centre wherever it is.
  const Camera f = camera_preset(CameraPreset::follow, bed, 16.0 / 9.0, Vec3(2.0, 0.1, 0.2));
  const auto c = project(f, Vec3(2.0, 0.1, 0.2), 1600, 900);
  EXPECT_NEAR(c.x(), 800.0, 1e-6);
  EXPECT_NEAR(c.y(), 450.0, 1e-6);
  EXPECT_THROW(parse_camera_preset("diagonal"), std::invalid_argument);
  EXPECT_EQ(parse_camera_preset("iso"), CameraPreset::iso);
}

}  // namespace
}  // namespace tilth::render
