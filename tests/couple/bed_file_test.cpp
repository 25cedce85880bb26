// Beds read from files: a bed without a fill takes its particles from the file, so what the
// scene cannot know before reading it (the particle sizes) is checked when it is read.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "core/error.h"
#include "couple/bed_source.h"
#include "dem/step.h"
#include "support/scene_fixture.h"

namespace tilth {
namespace {

using testing::TempDir;

// A small steel bin of the M1 soil; `bed_extra` gives the fill and the file.
std::string bed_scene(const std::string& dt, const std::string& bed_extra) {
  return fmt::format(R"(tilth: 1
time: {{end: 0.01 s}}
bed:
  dt: {dt}
{m1}  bin: {{size: [0.02 m, 0.02 m, 0.02 m], material: steel}}
{extra}
)",
                     fmt::arg("m1", testing::kM1SoilAndSteel), fmt::arg("dt", dt),
                     fmt::arg("extra", bed_extra));
}

// 1 mm soil spheres have a Rayleigh time of 0.16 ms (SPEC M1 soil): 0.25 ms, fine for the
// 10 mm spheres of M1, is unstable for them and must be refused when the file is read.
TEST(BedFile, StepTooLongForTheFilesParticlesIsRefusedWhenRead) {
  TempDir dir;
  std::string maker = dir.write(
      "maker.yaml", bed_scene("2e-5 s",
                              "  fill: {material: soil, radius: 1 mm, height: 0.01 m, settle: "
                              "{max_time: 0 s}}\n  file: small.tbed"));
  model::Model made = testing::compile_scene(maker);
  couple::BedReport report;
  auto bed = couple::obtain_bed(*made.bed, false, report);
  ASSERT_GT(bed->n, 100u);

  std::string user = dir.write("user.yaml", bed_scene("2.5e-4 s", "  file: small.tbed"));
  model::Model m = testing::compile_scene(user);
  try {
    couple::obtain_bed(*m.bed, false, report);
    FAIL() << "a dt of 0.25 ms on 1 mm spheres must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("above the stable limit"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("small.tbed"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().line, 4);  // bed.dt
  }
  // The same file with a step inside the limit is read.
  model::Model ok = testing::compile_scene(user, {{"bed.dt", "2e-5 s"}});
  EXPECT_EQ(couple::obtain_bed(*ok.bed, false, report)->n, bed->n);
}

// The run that prepares and saves a bed starts from what the later runs load: after 200 steps
// both beds are bitwise the same (before, the first run kept the settling's contact history,
// which the file does not hold, and the tine's draft differed by 1.4 % between the two).
TEST(BedFile, FirstRunStartsFromTheSavedBedLikeEveryLaterRun) {
  TempDir dir;
  std::string scene = dir.write(
      "scene.yaml", bed_scene("2.5e-5 s",
                              "  fill: {material: soil, radius: 1 mm, height: 0.01 m, settle: "
                              "{max_time: 0.005 s}}\n  file: small.tbed"));
  model::Model m = testing::compile_scene(scene);
  couple::BedReport first_report, later_report;
  auto first = couple::obtain_bed(*m.bed, false, first_report);
  auto later = couple::obtain_bed(*m.bed, false, later_report);
  ASSERT_FALSE(first_report.reused);
  ASSERT_TRUE(later_report.reused);
  ASSERT_EQ(first->n, later->n);
  dem::advance(*m.bed->dem, *first, 200);
  dem::advance(*m.bed->dem, *later, 200);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < first->n; ++i)
    differ += first->x[i] != later->x[i] || first->vz[i] != later->vz[i] ? 1 : 0;
  EXPECT_EQ(differ, 0u) << "of " << first->n << " particles";
}

// bed.dt: F rayleigh is F times the Rayleigh time of the fill (auto is 0.2 of it).
TEST(BedFile, TimeStepAsAFractionOfTheRayleighTime) {
  TempDir dir;
  const std::string fill = "  fill: {material: soil, radius: 1 mm, height: 0.01 m}";
  model::Model tenth = testing::compile_scene(dir.write("a.yaml", bed_scene("0.1 rayleigh", fill)));
  model::Model autodt = testing::compile_scene(dir.write("b.yaml", bed_scene("auto", fill)));
  const double tr = tenth.bed->step.rayleigh_time;
  EXPECT_NEAR(tr, 1.6052e-4, 1e-7);  // SPEC M1 soil, 1 mm spheres
  EXPECT_DOUBLE_EQ(tenth.bed->dem->dt(), 0.1 * tr);
  EXPECT_DOUBLE_EQ(autodt.bed->dem->dt(), 0.2 * tr);
}

// bed.prepare_dt takes the step out of the recipe: runs at other steps share one bed.
TEST(BedFile, PrepareStepLetsRunsAtOtherStepsShareOneBed) {
  TempDir dir;
  const std::string fill = "  fill: {material: soil, radius: 1 mm, height: 0.01 m}";
  auto recipe = [&](const std::string& dt, const std::string& extra) {
    return testing::compile_scene(dir.write("r.yaml", bed_scene(dt, fill + extra))).bed->recipe;
  };
  EXPECT_NE(recipe("2e-5 s", ""), recipe("1e-5 s", ""));
  EXPECT_EQ(recipe("2e-5 s", "\n  prepare_dt: 2e-5 s"), recipe("1e-5 s", "\n  prepare_dt: 2e-5 s"));
  EXPECT_EQ(recipe("2e-5 s", ""), recipe("1e-5 s", "\n  prepare_dt: 2e-5 s"));
  model::Model m = testing::compile_scene(
      dir.write("p.yaml", bed_scene("1e-5 s", fill + "\n  prepare_dt: 2e-5 s")));
  EXPECT_EQ(m.bed->prepare_dt, 2e-5);
  EXPECT_EQ(m.bed->dem->dt(), 1e-5);
}

// A stream's particles are made in the run only: their smaller stable step bounds bed.dt, not
// the step the bed is prepared with (the fill's limit still does). 1 mm soil allows about
// 5e-5 s, the stream's 0.2 mm grit a fifth of it.
TEST(BedFile, PrepareStepIsBoundedByWhatThePreparationMakesNotByTheStreams) {
  TempDir dir;
  const std::string extra =
      "  fill: {material: soil, radius: 1 mm, height: 0.01 m}\n"
      "  sources:\n    grit: {material: soil, radius: 0.2 mm, rate: 10 Hz,\n"
      "           region: {lo: [0.005 m, 0.005 m, 0.012 m], hi: [0.015 m, 0.015 m, 0.018 m]}}\n";
  model::Model m = testing::compile_scene(
      dir.write("s.yaml", bed_scene("5e-6 s", extra + "  prepare_dt: 3e-5 s")));
  EXPECT_EQ(m.bed->prepare_dt, 3e-5);
  EXPECT_LT(m.bed->step.stable_dt, 3e-5);  // the run's limit: the grit's
  try {
    testing::compile_scene(
        dir.write("f.yaml", bed_scene("5e-6 s", extra + "  prepare_dt: 1e-4 s")));
    ADD_FAILURE() << "a prepare_dt above the fill's limit was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bed.prepare_dt = 0.0001 s is above the stable limit"),
              std::string::npos)
        << e.what();
  }
}

TEST(BedFile, MissingFileWithoutFillIsRefusedAtTheFileKey) {
  TempDir dir;
  std::string user = dir.write("user.yaml", bed_scene("2.5e-4 s", "  file: none.tbed"));
  model::Model m = testing::compile_scene(user);
  couple::BedReport report;
  try {
    couple::obtain_bed(*m.bed, false, report);
    FAIL() << "a missing bed file without a fill must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("does not exist"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().line, 12);  // bed.file
  }
}

}  // namespace
}  // namespace tilth
