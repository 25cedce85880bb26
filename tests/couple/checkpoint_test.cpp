// The scene fingerprint a resume is checked against: every setting after --set, less
// time.end and output.checkpoint_every; the changes between two are named one per line.
#include "couple/checkpoint.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "support/scene_fixture.h"

namespace tilth {
namespace {

using testing::TempDir;

const char* kScene = R"(tilth: 1
params:
  height: 0.6 m
time: {end: 2 s, mbd_dt: 1 ms}
machine:
  urdf: MODELS/m1_tossing/m1_unit.urdf
  position: [0, 0, $height]
  drives:
    crank: {joint: crank, speed: 180 rpm, max_torque: 5000 N*m}
  loops:
    C: {link_a: coupler, point_a: [0.314 m, 0, 0], link_b: rocker, point_b: [0.314 m, 0, 0]}
  hitch: {speed: 0.83 m/s, vertical: held}
output: {log_every: 10 ms}
)";

std::vector<std::string> fingerprint(const TempDir& dir,
                                     const std::vector<scene::Override>& overrides) {
  std::string text = kScene;
  text.replace(text.find("MODELS"), 6, testing::source_dir() + "/models");
  return couple::scene_fingerprint(testing::compile_scene(dir.write("s.yaml", text), overrides));
}

TEST(Checkpoint, FingerprintHoldsTheSettingsButNotTheEndOrTheCheckpointInterval) {
  TempDir dir;
  const std::vector<std::string> a = fingerprint(dir, {});
  EXPECT_NE(std::find(a.begin(), a.end(), "params.height = 0.6 m"), a.end());
  EXPECT_NE(std::find(a.begin(), a.end(), "machine.position[2] = $height"), a.end());
  EXPECT_EQ(
      std::count_if(a.begin(), a.end(),
                    [](const std::string& l) { return l.rfind("machine URDF = fnv1a", 0) == 0; }),
      1);
  EXPECT_TRUE(couple::fingerprint_changes(
                  a, fingerprint(dir, {{"time.end", "5 s"}, {"output.checkpoint_every", "1 s"}}))
                  .empty());
  const std::vector<std::string> changes = couple::fingerprint_changes(
      a, fingerprint(dir, {{"height", "0.5 m"}, {"time.mbd_dt", "0.5 ms"}}));
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes[0], "params.height: 0.6 m -> 0.5 m");
  EXPECT_EQ(changes[1], "time.mbd_dt: 1 ms -> 0.5 ms");
}

TEST(Checkpoint, ChangesNameWhatWasAddedAndRemoved) {
  const std::vector<std::string> changes =
      couple::fingerprint_changes({"a = 1", "b = 2"}, {"b = 2", "c = 3"});
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes[0], "removed: a (was 1)");
  EXPECT_EQ(changes[1], "added: c = 3");
}

}  // namespace
}  // namespace tilth
