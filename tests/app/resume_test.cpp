// Checkpoints and --resume, on the real binary: a run stopped (at its --end, by SIGTERM, by
// SIGKILL at a random moment, by a full disk) and resumed ends with the state hash and the
// log.csv bytes of the run that went straight through. Scenes: the M1 unit (loops, motor,
// link walls in the soil, nozzles, liquid) on a small strip, a bed with streams of liquid
// droplets and straw clumps, and the bonded M3 beam, clamped at both ends, under its nose (coupling
// 20). Changed scenes, finished runs and damaged checkpoints are refused or skipped with a message.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include <yaml-cpp/yaml.h>

#include "support/scene_fixture.h"

namespace {

namespace fs = std::filesystem;
using tilth::testing::TempDir;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Ran {
  int code = -1;
  std::string err;
};

// Starts `tilth ARGS` with stdout and stderr to files in `dir`; returns its pid.
pid_t start(const std::vector<std::string>& args, const fs::path& dir) {
  const std::string err = (dir / "stderr").string();
  pid_t pid = fork();
  if (pid == 0) {
    freopen("/dev/null", "w", stdout);
    freopen(err.c_str(), "w", stderr);
    std::vector<char*> argv{const_cast<char*>(TILTH_BIN)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(TILTH_BIN, argv.data());
    _exit(127);
  }
  return pid;
}

Ran finish(pid_t pid, const fs::path& dir) {
  int status = 0;
  waitpid(pid, &status, 0);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status), slurp(dir / "stderr")};
}

Ran tilth(const std::vector<std::string>& args, const fs::path& dir) {
  return finish(start(args, dir), dir);
}

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::string state_hash(const fs::path& out) {
  return YAML::LoadFile((out / "summary.json").string())["run"]["state_hash"].as<std::string>();
}

// The two runs ended in the same state and wrote the same log, byte for byte.
void expect_same_run(const fs::path& straight, const fs::path& resumed) {
  EXPECT_EQ(state_hash(straight), state_hash(resumed));
  const std::string a = slurp(straight / "log.csv"), b = slurp(resumed / "log.csv");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "log.csv differs (" << a.size() << " and " << b.size() << " bytes)";
  const YAML::Node s = YAML::LoadFile((resumed / "summary.json").string());
  EXPECT_EQ(s["status"].as<std::string>(), "complete");
  EXPECT_TRUE(s["run"]["resumed_from"].IsMap());
}

void wait_for(const std::function<bool()>& ready, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!ready() && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
}

bool has_checkpoint(const fs::path& out) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out / "checkpoints", ec))
    if (e.path().extension() == ".tck") return true;
  return false;
}

// The M1 unit with its two nozzles on a 0.7 m strip with a 0.1 m deep bed (3,135 spheres):
// the shovel (50 mm deep here) is in the soil from 0.37 s; checkpoints every 50 ms.
class M1Unit : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    const fs::path d = dir_->path();
    args_ = {tilth::testing::source_dir() + "/scenes/m1_unit_spray.yaml", "--set",
             "bed.bin.size=[0.7 m, 0.4 m, 0.3 m]", "--set", "bed.fill.height=0.12 m", "--set",
             "bed.fill.cube=50 mm", "--set", "bed.file=" + (d / "wet.tbed").string(), "--set",
             "depth=50 mm", "--set", "output.checkpoint_every=50 ms",
             // The scene's mixing-index space, made to fit the small bin.
             "--set", "metrics.mixing_index.length=0.3 m", "--set",
             "metrics.mixing_index.spaces.centre.x=0.35 m", "--threads", "1"};
    ASSERT_EQ(tilth(std::vector<std::string>{"prepare"} + args_, d).code, 0);
    ASSERT_EQ(tilth(std::vector<std::string>{"run"} + args_ +
                        std::vector<std::string>{"--end", kEnd, "--out", (d / "straight").string()},
                    d)
                  .code,
              0);
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::vector<std::string> run(const std::string& out) {
    return std::vector<std::string>{"run"} + args_ + std::vector<std::string>{"--out", out};
  }
  static std::vector<std::string> resume(const std::string& out) {
    return std::vector<std::string>{"run"} + args_ +
           std::vector<std::string>{"--end", kEnd, "--resume", out};
  }
  static fs::path straight() { return dir_->path() / "straight"; }
  static constexpr const char* kEnd = "0.72";
  static TempDir* dir_;
  static std::vector<std::string> args_;
};
TempDir* M1Unit::dir_ = nullptr;
std::vector<std::string> M1Unit::args_;

TEST_F(M1Unit, StoppedAtItsEndAndResumedItIsBitForBitTheStraightRun) {
  TempDir dir;
  const std::string out = (dir.path() / "out").string();
  ASSERT_EQ(tilth(run(out) + std::vector<std::string>{"--end", "0.4"}, dir.path()).code, 0);
  const Ran r = tilth(resume(out), dir.path());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("resuming"), std::string::npos) << r.err;
  expect_same_run(straight(), out);
}

TEST_F(M1Unit, SigtermWritesACheckpointAndTheResumedRunMatches) {
  TempDir dir;
  const fs::path out = dir.path() / "out";
  const pid_t pid = start(run(out.string()) + std::vector<std::string>{"--end", kEnd}, dir.path());
  wait_for([&] { return has_checkpoint(out); }, 60.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGTERM);
  const Ran stopped = finish(pid, dir.path());
  ASSERT_EQ(stopped.code, 128 + SIGTERM) << stopped.err;
  EXPECT_NE(stopped.err.find("--resume"), std::string::npos) << stopped.err;
  const YAML::Node s = YAML::LoadFile((out / "summary.json").string());
  EXPECT_EQ(s["status"].as<std::string>(), "interrupted");
  EXPECT_TRUE(s["run"]["checkpoint"].IsScalar());
  const Ran r = tilth(resume(out.string()), dir.path());
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same_run(straight(), out);
}

// Killed at a moment drawn from the seed after the first checkpoint exists.
TEST_F(M1Unit, SigkillAtRandomMomentsThenResumeMatchesTheStraightRun) {
  for (unsigned seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    TempDir dir;
    const fs::path out = dir.path() / "out";
    std::mt19937 rng(seed);
    // Within the first 60 % of the straight run's stepping time, whatever the machine's speed.
    const double wall =
        YAML::LoadFile((straight() / "summary.json").string())["run"]["wall_s"].as<double>();
    const int delay_ms = std::uniform_int_distribution<int>(0, static_cast<int>(600.0 * wall))(rng);
    const pid_t pid =
        start(run(out.string()) + std::vector<std::string>{"--end", kEnd}, dir.path());
    wait_for([&] { return has_checkpoint(out); }, 60.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    kill(pid, SIGKILL);
    const Ran killed = finish(pid, dir.path());
    EXPECT_EQ(killed.code, -SIGKILL) << "the run ended before the kill; delay " << delay_ms;
    const Ran r = tilth(resume(out.string()), dir.path());
    ASSERT_EQ(r.code, 0) << r.err;
    expect_same_run(straight(), out);
  }
}

TEST_F(M1Unit, ADamagedNewestCheckpointIsSkippedForTheOneBefore) {
  TempDir dir;
  const fs::path out = dir.path() / "out";
  ASSERT_EQ(tilth(run(out.string()) + std::vector<std::string>{"--end", "0.4"}, dir.path()).code,
            0);
  std::vector<fs::path> names;
  for (const auto& e : fs::directory_iterator(out / "checkpoints")) names.push_back(e.path());
  std::sort(names.begin(), names.end());
  ASSERT_EQ(names.size(), 2u) << "the last two are kept";
  {
    std::fstream f(names.back(), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(1000);
    f.put('\x5a');
  }
  const Ran r = tilth(resume(out.string()), dir.path());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("checksum mismatch"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(names.front().filename().string()), std::string::npos) << r.err;
  expect_same_run(straight(), out);
}

TEST_F(M1Unit, AChangedSceneIsRefusedWithWhatChanged) {
  TempDir dir;
  const std::string out = (dir.path() / "out").string();
  ASSERT_EQ(tilth(run(out) + std::vector<std::string>{"--end", "0.1"}, dir.path()).code, 0);
  const Ran r = tilth(
      resume(out) + std::vector<std::string>{"--set", "depth=60 mm", "--set", "bed.dt=2e-4 s"},
      dir.path());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("params.depth: 50 mm -> 60 mm"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bed.dt: 2.5e-4 s -> 2e-4 s"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2 changes"), std::string::npos) << r.err;
}

TEST_F(M1Unit, ResumingAFinishedRunSaysSo) {
  TempDir dir;
  // The straight run's folder, copied: resuming it to the same end has nothing to do.
  const fs::path out = dir.path() / "out";
  fs::copy(straight(), out, fs::copy_options::recursive);
  const std::string before = slurp(out / "log.csv");
  std::vector<std::string> args = resume(out.string());
  const pid_t pid = start(args, dir.path());
  const Ran r = finish(pid, dir.path());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("is complete"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(out / "log.csv"), before);
}

TEST_F(M1Unit, TruncatedCorruptOrForeignCheckpointsAreRefused) {
  TempDir dir;
  const fs::path out = dir.path() / "out";
  ASSERT_EQ(tilth(run(out.string()) + std::vector<std::string>{"--end", "0.1"}, dir.path()).code,
            0);
  std::vector<fs::path> names;
  for (const auto& e : fs::directory_iterator(out / "checkpoints")) names.push_back(e.path());
  std::sort(names.begin(), names.end());
  ASSERT_EQ(names.size(), 2u);
  fs::resize_file(names[1], fs::file_size(names[1]) / 2);  // truncated
  fs::copy_file(dir_->path() / "wet.tbed", names[0],
                fs::copy_options::overwrite_existing);  // a bed file under a checkpoint's name
  const Ran r = tilth(resume(out.string()), dir.path());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not a tilth checkpoint"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("none of the 2 checkpoints reads back whole"), std::string::npos) << r.err;
}

// A checkpoint of an older format (an older build's: what Simulation writes has changed
// since) is refused as such, not misread as a truncated one of this format.
TEST_F(M1Unit, ACheckpointOfAnOlderFormatIsRefusedAsSuch) {
  TempDir dir;
  const fs::path out = dir.path() / "out";
  ASSERT_EQ(tilth(run(out.string()) + std::vector<std::string>{"--end", "0.1"}, dir.path()).code,
            0);
  for (const auto& e : fs::directory_iterator(out / "checkpoints")) {
    // The format version follows the 8-byte magic.
    std::fstream f(e.path(), std::ios::in | std::ios::out | std::ios::binary);
    const std::uint32_t older = 1;
    f.seekp(8);
    f.write(reinterpret_cast<const char*>(&older), sizeof(older));
  }
  const Ran r = tilth(resume(out.string()), dir.path());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("checkpoint format version 1 is an older build's"), std::string::npos)
      << r.err;
}

// A tmpfs of `bytes` at `dir` (root only): the disk-full and read-only cases need one.
bool mount_tmpfs(const fs::path& dir, std::size_t bytes, bool read_only) {
  fs::create_directories(dir);
  const std::string opts = "size=" + std::to_string(bytes);
  return mount("tmpfs", dir.c_str(), "tmpfs", read_only ? MS_RDONLY : 0, opts.c_str()) == 0;
}

TEST_F(M1Unit, AFullDiskStopsTheRunAndLeavesTheLastCheckpointToResumeFrom) {
  TempDir dir;
  const fs::path disk = dir.path() / "disk";
  // Room for the log and two checkpoints (about 0.5 MB each) but not a third beside them.
  if (!mount_tmpfs(disk, 1300 * 1024, false)) GTEST_SKIP() << "cannot mount a tmpfs here";
  const fs::path out = disk / "out";
  const Ran full = tilth(run(out.string()) + std::vector<std::string>{"--end", kEnd}, dir.path());
  EXPECT_EQ(full.code, 4) << full.err;
  EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
  // What is left resumes, on a disk with room, to the straight run's end state.
  const fs::path moved = dir.path() / "moved";
  fs::copy(out, moved, fs::copy_options::recursive);
  umount(disk.c_str());
  for (const auto& e : fs::directory_iterator(moved / "checkpoints"))
    EXPECT_EQ(e.path().extension(), ".tck") << "a temporary file was left: " << e.path();
  const Ran r = tilth(resume(moved.string()), dir.path());
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same_run(straight(), moved);
}

TEST_F(M1Unit, AReadOnlyFolderIsRefusedWithTheReason) {
  TempDir dir;
  const fs::path disk = dir.path() / "ro";
  if (!mount_tmpfs(disk, 1 << 20, true)) GTEST_SKIP() << "cannot mount a tmpfs here";
  const Ran fresh = tilth(run((disk / "out").string()), dir.path());
  umount(disk.c_str());
  EXPECT_EQ(fresh.code, 2) << fresh.err;
  EXPECT_NE(fresh.err.find("Read-only file system"), std::string::npos) << fresh.err;
}

// A bed with no machine: soil, then liquid droplets raining and straws (clumps) falling on it
// from two streams.
const char* kRainAndStraw = R"(tilth: 1
name: rain_and_straw
time: {end: 0.3 s}
bed:
  dt: 1.25e-4 s
  max_overlap: 0.5
  materials:
    soil: {density: 2300 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.38}
    liquid: {density: 1000 kg/m^3, shear_modulus: 1.0e4 Pa, poisson: 0.5}
    steel: {density: 7861 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}
    straw: {density: 640 kg/m^3, shear_modulus: 5.0e6 Pa, poisson: 0.33}
  pairs:
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}
    soil-steel: {restitution: 0.25, friction: 0.81, rolling_friction: 0.22}
    liquid-soil: {restitution: 0.01, friction: 0.01, rolling_friction: 0.01}
    liquid-liquid: {restitution: 0.01, friction: 0.01, rolling_friction: 0.01}
    liquid-steel: {restitution: 0.01, friction: 0.01, rolling_friction: 0.01}
    soil-straw: {restitution: 0.31, friction: 0.50, rolling_friction: 0.29}
    straw-steel: {restitution: 0.24, friction: 0.56, rolling_friction: 0.23}
    straw-straw: {restitution: 0.22, friction: 0.64, rolling_friction: 0.37}
    liquid-straw: {restitution: 0.01, friction: 0.01, rolling_friction: 0.01}
  bin: {size: [0.3 m, 0.3 m, 0.3 m], material: steel}
  fill: {material: soil, radius: 10 mm, height: 0.1 m, settle: {max_time: 0.3 s}}
  liquid: {material: liquid}
  templates:
    straw: {material: straw, spheres: 5, radius: 10 mm, length: 100 mm}
  sources:
    rain:
      material: liquid
      radius: 4 mm
      region: {lo: [0.02 m, 0.02 m, 0.2 m], hi: [0.28 m, 0.28 m, 0.26 m]}
      rate: 400 Hz
      duration: 0.2 s
      velocity: [0, 0, -1 m/s]
    straw:
      template: straw
      region: {lo: [0.02 m, 0.02 m, 0.18 m], hi: [0.28 m, 0.28 m, 0.29 m]}
      rate: 30 Hz
      velocity: [0, 0, -0.5 m/s]
  file: bed.tbed
output: {log_every: 5 ms, checkpoint_every: 0.05 s, paraview: {every: 0.05 s}}
)";

TEST(ResumeBed, StreamsOfDropletsAndClumpsContinueBitForBit) {
  TempDir dir;
  const std::string scene = dir.write("rain.yaml", kRainAndStraw);
  ASSERT_EQ(tilth({"prepare", scene}, dir.path()).code, 0);
  const fs::path a = dir.path() / "a", b = dir.path() / "b";
  ASSERT_EQ(tilth({"run", scene, "--out", a.string()}, dir.path()).code, 0);
  ASSERT_EQ(tilth({"run", scene, "--out", b.string(), "--end", "0.12"}, dir.path()).code, 0);
  const Ran r = tilth({"run", scene, "--resume", b.string()}, dir.path());
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same_run(a, b);
  // The ParaView series as if never stopped: the collections and every entry's file.
  for (const char* f : {"paraview/particles.pvd", "paraview/machine.pvd",
                        "paraview/particles_000006.vtp", "paraview/particles_000003.vtp"})
    EXPECT_TRUE(slurp(a / f) == slurp(b / f)) << f;
  const YAML::Node s = YAML::LoadFile((a / "summary.json").string());
  const std::string log = slurp(a / "log.csv");
  EXPECT_NE(log.find("source.straw.made"), std::string::npos);
}

TEST(ResumeBonded, TheClampedM3BeamUnderItsNoseContinuesBitForBit) {
  TempDir dir;
  // tests/support: compile_m3_small_beam's overrides (41 rings of 6 spheres, 82 mm), at the
  // scene's 30x loading rate.
  const std::vector<std::string> args = {
      tilth::testing::source_dir() + "/scenes/m3_straw_bending.yaml", "--set",
      "bed.tube.radius=1 mm", "--set", "bed.tube.length=82 mm", "--set",
      "bed.tube.outer_diameter=6.9 mm", "--set", "bed.tube.wall=2 mm", "--set", "bed.tube.rings=41",
      "--set", "bed.tube.per_ring=6", "--set", "straw_z=3.455 mm", "--set",
      "bed.bonds.max_gap=0.5 mm", "--set", "travel=1.2 mm", "--set", "nose_speed=9000 mm/min",
      "--set", "output.checkpoint_every=1 ms",
      // Both ends clamped (fixed): what the clamps hold comes from the checkpoint.
      "--set",
      "bed.clamps={left: {region: {lo: [-41 mm, -5 mm, -2 mm], hi: [-37 mm, 5 mm, 9 mm]}}, "
      "right: {region: {lo: [37 mm, -5 mm, -2 mm], hi: [41 mm, 5 mm, 9 mm]}}}"};
  const fs::path a = dir.path() / "a", b = dir.path() / "b";
  ASSERT_EQ(
      tilth(std::vector<std::string>{"run"} + args + std::vector<std::string>{"--out", a.string()},
            dir.path())
          .code,
      0);
  const double end =
      YAML::LoadFile((a / "summary.json").string())["run"]["simulated_s"].as<double>();
  ASSERT_EQ(
      tilth(std::vector<std::string>{"run"} + args +
                std::vector<std::string>{"--out", b.string(), "--end", std::to_string(0.5 * end)},
            dir.path())
          .code,
      0);
  const Ran r = tilth(
      std::vector<std::string>{"run"} + args + std::vector<std::string>{"--resume", b.string()},
      dir.path());
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same_run(a, b);
  const std::string log = slurp(a / "log.csv");
  EXPECT_NE(log.find("bed.bonds"), std::string::npos) << "the scene has no bonds";
  EXPECT_NE(log.find("clamp.right.fz"), std::string::npos) << "the scene has no clamps";
}

// The M1 unit without soil, its shovel digging into a ground plane each turn (Bullet
// contacts between the links and the plane): no warm start to lose, bit for bit.
TEST(ResumeMachine, TheShovelOnAGroundPlaneContinuesBitForBit) {
  TempDir dir;
  const std::vector<std::string> args = {tilth::testing::source_dir() + "/scenes/m1_fourbar.yaml",
                                         "--set",
                                         "ground.height=-0.03 m",
                                         "--set",
                                         "output.checkpoint_every=0.5 s",
                                         "--set",
                                         "output.frames=~"};
  const fs::path a = dir.path() / "a", b = dir.path() / "b";
  auto run = [&](const std::vector<std::string>& more) {
    return tilth(std::vector<std::string>{"run"} + args + more, dir.path());
  };
  ASSERT_EQ(run({"--end", "2", "--out", a.string()}).code, 0);
  ASSERT_EQ(run({"--end", "1", "--out", b.string()}).code, 0);
  const Ran r = run({"--end", "2", "--resume", b.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same_run(a, b);
}

}  // namespace
