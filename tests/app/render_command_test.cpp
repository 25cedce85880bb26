// tilth render on a saved bed file, through the real binary with DISPLAY unset.
#include <gtest/gtest.h>

#include <array>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "dem/bed/bed.h"
#include "render/image.h"
#include "support/scene_fixture.h"

namespace tilth {
namespace {

int run(const std::string& args) {
  std::string cmd = "env -u DISPLAY " + std::string(TILTH_BIN) + " " + args + " > /dev/null 2>&1";
  int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const std::uint8_t* pixel(const render::Image& img, int x, int y) {
  return &img.rgb[static_cast<std::size_t>(3 * (y * img.width + x))];
}

TEST(RenderCommand, DrawsASavedBedAndCutsItWithASlab) {
  testing::TempDir dir;
  dem::State s;
  s.add_sphere(Vec3(0.0, 0.0, 0.1), 0.05, 2300.0, 0);
  std::string bed = (dir.path() / "one.tbed").string();
  dem::save_bed(s, bed);
  std::string png = (dir.path() / "one.png").string();
  ASSERT_EQ(run("render " + bed + " -o " + png + " --width 200 --height 120 --camera side"), 0);
  render::Image img = render::read_png(png);
  EXPECT_EQ(img.width, 200);
  EXPECT_EQ(img.height, 120);
  // Copies: `img` is read again below, which frees the pixels these would point into.
  const std::array<std::uint8_t, 3> corner{pixel(img, 199, 60)[0], pixel(img, 199, 60)[1],
                                           pixel(img, 199, 60)[2]};
  const std::uint8_t* centre = pixel(img, 100, 60);
  // The framing puts the sphere in the middle: its pixel differs from the background.
  EXPECT_GT(std::abs(centre[0] - corner[0]) + std::abs(centre[1] - corner[1]) +
                std::abs(centre[2] - corner[2]),
            60);
  // A slab that leaves the sphere out shows the background where it was.
  ASSERT_EQ(run("render " + bed + " -o " + png +
                " --width 200 --height 120 --camera side --slab 0,1,0,0.5,0.6"),
            0);
  img = render::read_png(png);
  const std::uint8_t* empty = pixel(img, 100, 60);
  EXPECT_EQ(empty[0], corner[0]);
  EXPECT_EQ(empty[1], corner[1]);
  EXPECT_EQ(empty[2], corner[2]);
  // Bad options are bad input.
  EXPECT_EQ(run("render " + bed + " --slab 0,0,0,1,2"), 2);
  EXPECT_EQ(run("render " + bed + " --color liquid"), 2);  // this file holds no liquid
  EXPECT_EQ(run("render " + (dir.path() / "missing.tbed").string()), 2);
}

// Colour by liquid content (dry dark, saturated bright on viridis): two spheres side by side,
// the wetter one drawn brighter.
TEST(RenderCommand, ColoursABedFileByLiquidContent) {
  testing::TempDir dir;
  dem::State s;
  s.add_sphere(Vec3(-0.06, 0.0, 0.1), 0.05, 2300.0, 0);
  s.add_sphere(Vec3(0.06, 0.0, 0.1), 0.05, 2300.0, 0);
  s.liquid = {0.0 * s.mass[0], 0.28 * s.mass[1]};
  s.liquid_initial = s.liquid;
  std::string bed = (dir.path() / "wet.tbed").string();
  dem::save_bed(s, bed);
  std::string png = (dir.path() / "wet.png").string();
  ASSERT_EQ(run("render " + bed + " -o " + png + " --width 240 --height 120 --camera side " +
                "--color liquid"),
            0);
  render::Image img = render::read_png(png);
  auto brightness = [&](int x) {
    const std::uint8_t* p = pixel(img, x, 60);
    return p[0] + p[1] + p[2];
  };
  // Side camera looks along +y: x to the right.
  EXPECT_GT(brightness(180), brightness(60) + 150);
}

// --start takes the start layers from another bed (a run's first): two spheres side by side
// at the end, one of which started 120 mm lower, are drawn in two layers' colours; without
// --start the file's own heights put both in one layer.
TEST(RenderCommand, StartLayersComeFromTheBedGivenWithStart) {
  testing::TempDir dir;
  dem::State start, end;
  start.add_sphere(Vec3(-0.06, 0.0, 0.22), 0.05, 2300.0, 0);
  start.add_sphere(Vec3(0.06, 0.0, 0.10), 0.05, 2300.0, 0);
  end.add_sphere(Vec3(-0.06, 0.0, 0.10), 0.05, 2300.0, 0);
  end.add_sphere(Vec3(0.06, 0.0, 0.10), 0.05, 2300.0, 0);
  const std::string s0 = (dir.path() / "start.tbed").string();
  const std::string s1 = (dir.path() / "end.tbed").string();
  dem::save_bed(start, s0);
  dem::save_bed(end, s1);
  const std::string png = (dir.path() / "layers.png").string();
  const std::string common = " -o " + png + " --width 240 --height 120 --camera side --color layer";
  auto differ = [&]() {
    render::Image img = render::read_png(png);
    const std::uint8_t *a = pixel(img, 60, 60), *b = pixel(img, 180, 60);
    return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
  };
  ASSERT_EQ(run("render " + s1 + common + " --start " + s0), 0);
  EXPECT_GT(differ(), 60);  // layer 0 and 100-150 mm
  ASSERT_EQ(run("render " + s1 + common), 0);
  EXPECT_LT(differ(), 20);  // one colour (the light falls a little differently on each)
  EXPECT_EQ(run("render " + s1 + " --start " + s0), 2);  // --start needs --color layer
}

}  // namespace
}  // namespace tilth
