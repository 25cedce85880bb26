// M2's blade file: the committed one gives SPEC's blades (the same as the built-in default),
// and a blade rule with no solution is refused by the real tilth_meshgen at the key that
// causes it, `file:LINE:COL: error: ...`, exit 2, with nothing written (bad_input/).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "m2_blade_file.h"

namespace {

namespace fs = std::filesystem;
using namespace tilth::meshgen;

const std::string kDir = std::string(TILTH_SOURCE_DIR) + "/tools/meshgen";

void expect_same(const BladeShape& a, const BladeShape& b) {
  EXPECT_DOUBLE_EQ(a.rho_a, b.rho_a);
  EXPECT_DOUBLE_EQ(a.c, b.c);
  EXPECT_DOUBLE_EQ(a.rho_b, b.rho_b);
  EXPECT_DOUBLE_EQ(a.working_width, b.working_width);
}

TEST(M2BladeFile, TheCommittedFileGivesSpecsBlades) {
  const M2Layout lay = read_m2_blade_file(kDir + "/m2_blades.yaml");
  const M2Layout spec;
  expect_same(lay.blades.deep, spec.blades.deep);
  expect_same(lay.blades.shallow, spec.blades.shallow);
  expect_same(lay.blades.straight, spec.blades.straight);
  EXPECT_DOUBLE_EQ(lay.depth, spec.depth);
  // SPEC's published spirals: rho = 221.8 + 171.6 theta and 166.4 + 147.1 theta (mm), to
  // SPEC's one decimal (210 / tan 55 deg = 147.04: SPEC's tan 55 deg rounded).
  EXPECT_NEAR(lay.blades.deep.rho_a, 221.8, 0.05);
  EXPECT_NEAR(lay.blades.deep.c, 171.6, 0.05);
  EXPECT_NEAR(lay.blades.shallow.rho_a, 166.4, 0.05);
  EXPECT_NEAR(lay.blades.shallow.c, 147.1, 0.1);
}

struct Ran {
  int code = -1;
  std::string output;  // stdout and stderr
};

Ran meshgen(const std::string& args) {
  Ran r;
  FILE* p = popen((std::string(TILTH_MESHGEN_BIN) + " " + args + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) r.output += buf;
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

struct BadBlades {
  const char* file;
  const char* where;  // ":LINE:COL: error:"
  const char* says;
};

class M2BadBladeFile : public ::testing::TestWithParam<BadBlades> {};

TEST_P(M2BadBladeFile, IsRefusedAtItsKeyWithNothingWritten) {
  const BadBlades& c = GetParam();
  const fs::path out = fs::temp_directory_path() / ("tilth_meshgen_bad_" + std::string(c.file));
  fs::remove_all(out);
  const std::string file = kDir + "/tests/bad_input/" + c.file + ".yaml";
  const Ran r = meshgen("--m2-blades " + file + " --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(file + c.where), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(c.says), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "a refused blade file wrote " << out;
}

INSTANTIATE_TEST_SUITE_P(
    BadInput, M2BadBladeFile,
    ::testing::Values(
        BadBlades{"depth_larger_than_radius", ":4:10: error:", "55 mm above the axis"},
        BadBlades{"depth_buries_tube", ":4:10: error:", "65 mm below the axis, inside"},
        BadBlades{"pitch_longer_than_chord", ":9:10: error:", "not shorter than the cut's chord"},
        BadBlades{"straight_spiral_past_tip", ":15:17: error:", "must lie between the 75 mm tube"},
        BadBlades{"sliding_angle_right", ":16:18: error:", "between 0 and 90 deg"},
        BadBlades{"depth_not_a_length", ":4:10: error:", "length"},
        BadBlades{"misspelt_key", ":", "working_width"}),
    [](const auto& p) { return std::string(p.param.file); });

}  // namespace
