#include "support/scene_fixture.h"

#include <fstream>
#include <random>

#include "scene/spec.h"

namespace tilth::testing {

const std::string kM1SoilAndSteel = R"(  materials:
    soil: {density: 2300 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.38}
    steel: {density: 7861 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}
  pairs:
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}
    soil-steel: {restitution: 0.25, friction: 0.81, rolling_friction: 0.22}
)";

std::string m1_wet_bed_head() {
  return R"(bed:
  dt: 2.5e-4 s
  max_overlap: 0.5
  materials:
    soil: {density: 2300 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.38}
    liquid: {density: 1000 kg/m^3, shear_modulus: 1.0e4 Pa, poisson: 0.5}
    steel: {density: 7861 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}
  pairs:
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}
    soil-steel: {restitution: 0.25, friction: 0.81, rolling_friction: 0.22}
    liquid-soil: {restitution: 0.01, friction: 0.01, rolling_friction: 0.01}
    liquid-liquid: {restitution: 0.01, friction: 0.01, rolling_friction: 0.01}
    liquid-steel: {restitution: 0.01, friction: 0.01, rolling_friction: 0.01}
)";
}

std::string m1_straw_bed_head() {
  return R"(bed:
  dt: 1.25e-4 s
  materials:
    soil: {density: 2300 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.38}
    straw: {density: 640 kg/m^3, shear_modulus: 5.0e6 Pa, poisson: 0.33}
    steel: {density: 7861 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}
  pairs:
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}
    straw-straw: {restitution: 0.22, friction: 0.64, rolling_friction: 0.37}
    soil-straw: {restitution: 0.31, friction: 0.50, rolling_friction: 0.29}
    soil-steel: {restitution: 0.25, friction: 0.81, rolling_friction: 0.22}
    straw-steel: {restitution: 0.24, friction: 0.56, rolling_friction: 0.23}
  templates:
    straw: {material: straw, spheres: 5, radius: 10 mm, length: 100 mm}
)";
}

TempDir::TempDir() {
  std::random_device rd;
  path_ = std::filesystem::temp_directory_path() /
          ("tilth_test_" + std::to_string(rd()) + std::to_string(rd()));
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string TempDir::write(const std::string& name, const std::string& text) const {
  std::filesystem::path p = path_ / name;
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << text;
  return p.string();
}

std::string source_dir() { return TILTH_SOURCE_DIR; }

model::Model compile_scene(const std::string& path, const std::vector<scene::Override>& overrides) {
  return model::compile(scene::load_scene(path, overrides));
}

model::Model compile_m3_small_beam(const std::vector<scene::Override>& more) {
  std::vector<scene::Override> o = {{"bed.tube.radius", "1 mm"},
                                    {"bed.tube.length", "82 mm"},
                                    {"bed.tube.outer_diameter", "6.9 mm"},
                                    {"bed.tube.wall", "2 mm"},
                                    {"bed.tube.rings", "41"},
                                    {"bed.tube.per_ring", "6"},
                                    {"straw_z", "3.455 mm"},
                                    {"bed.bonds.max_gap", "0.5 mm"},
                                    {"travel", "1.2 mm"}};
  o.insert(o.end(), more.begin(), more.end());
  return compile_scene(source_dir() + "/scenes/m3_straw_bending.yaml", o);
}

}  // namespace tilth::testing
