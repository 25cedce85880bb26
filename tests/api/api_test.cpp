// The public C++ API (include/tilth) as an outside program sees it: this file includes
// tilth/tilth.h only and links libtilth.so.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "tilth/tilth.h"

namespace {

namespace fs = std::filesystem;

const std::string kSource = TILTH_SOURCE_DIR;

// A fresh folder under the system's temporary one, removed at the end.
struct Folder {
  fs::path path;
  Folder() {
    std::random_device rd;
    path = fs::temp_directory_path() / ("tilth_api_" + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~Folder() { fs::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return (path / name).string();
  }
};

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A box of M1 soil spheres, not settled (they are still falling when the run starts).
const char* kLooseBed = R"(tilth: 1
name: loose_bed
time: {end: 0.2 s}
bed:
  dt: 2.5e-4 s
  materials:
    soil: {density: 2300 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.38}
    steel: {density: 7861 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}
  pairs:
    soil-soil: {restitution: 0.37, friction: 0.44}
    soil-steel: {restitution: 0.25, friction: 0.81}
  bin: {size: [0.2 m, 0.2 m, 0.3 m], material: steel}
  fill: {material: soil, radius: 10 mm, height: 0.1 m, settle: {max_time: 0.01 s}}
output: {log_every: 10 ms}
)";

TEST(PublicApi, SceneLoadsWithSettingsAsTheProgramsSet) {
  tilth::Scene scene(kSource + "/scenes/m1_fourbar.yaml",
                     {{"crank_speed", "150 rpm"}, {"time.end", "0.2 s"}});
  EXPECT_EQ(scene.name(), "m1_fourbar");
  EXPECT_DOUBLE_EQ(scene.end_time(), 0.2);
  bool found = false;
  for (const tilth::Parameter& p : scene.parameters())
    if (p.name == "crank_speed") {
      found = true;
      EXPECT_EQ(p.value, "150 rpm");
      EXPECT_TRUE(p.overridden);
    }
  EXPECT_TRUE(found);
  EXPECT_TRUE(scene.has_machine());
  EXPECT_FALSE(scene.has_bed());
  ASSERT_EQ(scene.drives().size(), 1u);
  EXPECT_EQ(scene.drives()[0], "crank");
}

TEST(PublicApi, BadInputIsAnInputErrorWithFileLineAndColumn) {
  Folder dir;
  const std::string path = dir.write("bad.yaml", "tilth: 1\nname: bad\ntime: {end: -1 s}\n");
  try {
    tilth::Scene scene(path);
    FAIL() << "a negative end time was accepted";
  } catch (const tilth::InputError& e) {
    EXPECT_EQ(e.where().file, path);
    EXPECT_EQ(e.where().line, 3);
    EXPECT_GT(e.where().column, 0);
    EXPECT_NE(std::string(e.what()).find(path + ":3:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(tilth::Scene(kSource + "/scenes/m1_fourbar.yaml", {{"no_such_param", "1"}}),
               tilth::InputError);
}

TEST(PublicApi, MachineJointsTorquesAndHitchBetweenSteps) {
  tilth::Scene scene(kSource + "/scenes/m1_fourbar.yaml", {{"time.end", "0.3 s"}});
  tilth::Simulation sim = scene.simulation();
  sim.advance(0.1);
  EXPECT_NEAR(sim.time(), 0.1, 1e-9);
  const tilth::JointReading crank = sim.machine().joint("crank");
  EXPECT_TRUE(crank.driven);
  // Held at 180 r/min by its drive.
  EXPECT_NEAR(crank.velocity, 180.0 * 2.0 * std::numbers::pi / 60.0, 1e-3 * 18.85);
  EXPECT_NE(crank.torque, 0.0);
  EXPECT_NEAR(sim.machine().hitch_position(), 0.83 * 0.1, 1e-3);
  EXPECT_THROW(sim.machine().joint("no_such_joint"), tilth::InputError);
  EXPECT_THROW(sim.bed(), tilth::InputError);
}

TEST(PublicApi, DriveSpeedChangedBetweenStepsIsObeyed) {
  tilth::Scene scene(kSource + "/scenes/m1_fourbar.yaml", {{"time.end", "0.4 s"}});
  tilth::Simulation sim = scene.simulation();
  sim.advance(0.1);
  const double slower = 100.0 * 2.0 * std::numbers::pi / 60.0;  // 100 r/min
  sim.set_drive_speed("crank", slower);
  const double angle0 = sim.machine().joint("crank").position;
  sim.advance(0.3);
  const tilth::JointReading crank = sim.machine().joint("crank");
  EXPECT_NEAR(crank.velocity, slower, 1e-3 * slower);
  EXPECT_NEAR(crank.position - angle0, slower * 0.2, 0.01);
  EXPECT_THROW(sim.set_drive_speed("no_such_drive", 1.0), tilth::InputError);
  EXPECT_NE(sim.summary().find("drive 'crank' set to"), std::string::npos);
}

TEST(PublicApi, BedArraysAreViewsThatSeeTheParticlesMove) {
  Folder dir;
  tilth::Scene scene(dir.write("loose.yaml", kLooseBed));
  tilth::Simulation sim = scene.simulation();
  const tilth::Bed bed = sim.bed();
  ASSERT_GT(bed.size(), 100u);
  const std::span<const double> z = bed.z();
  const double* data = z.data();
  double sum0 = 0.0;
  for (double v : z) sum0 += v;
  sim.advance(0.05);
  // The same memory, new values: no copy was taken.
  ASSERT_EQ(sim.bed().z().data(), data);
  double sum1 = 0.0;
  for (double v : sim.bed().z()) sum1 += v;
  EXPECT_LT(sum1, sum0);  // falling
  EXPECT_EQ(bed.radius().size(), bed.size());
  EXPECT_EQ(bed.id().size(), bed.size());
  EXPECT_TRUE(bed.liquid().empty());
  EXPECT_EQ(scene.materials()[bed.material()[0]], "soil");
  for (int c : bed.bond_counts()) EXPECT_EQ(c, 0);
}

TEST(PublicApi, AddedSourceMakesParticlesAndBadOnesAreRefused) {
  Folder dir;
  tilth::Scene scene(dir.write("loose.yaml", kLooseBed));
  tilth::Simulation sim = scene.simulation();
  const std::size_t n0 = sim.bed().size();
  tilth::ParticleSource src;
  src.material = "soil";
  src.radius = 0.005;
  src.lo = {0.02, 0.02, 0.22};
  src.hi = {0.18, 0.18, 0.28};
  src.rate = 2000.0;
  sim.add_source(src);
  sim.advance(0.05);
  // 2000 per s for 0.05 s: 100 due (fewer only if the box had no room).
  EXPECT_GE(sim.bed().size(), n0 + 90);
  EXPECT_LE(sim.bed().size(), n0 + 101);
  tilth::ParticleSource bad = src;
  bad.material = "clay";
  EXPECT_THROW(sim.add_source(bad), tilth::InputError);
  bad = src;
  bad.hi = {0.18, 0.18, 5.0};  // above the domain (1 m over the bin)
  EXPECT_THROW(sim.add_source(bad), tilth::InputError);
  bad = src;
  bad.mass_rate = 1.0;  // and rate: two rates
  EXPECT_THROW(sim.add_source(bad), tilth::InputError);
}

TEST(PublicApi, OutputsAreThoseOfTilthRun) {
  Folder dir;
  tilth::Scene scene(kSource + "/scenes/m1_fourbar.yaml",
                     {{"time.end", "0.1 s"},
                      {"output.frames.every", "10 s"},
                      {"metrics.peaks", "{peak_crank_torque_Nm: {signal: crank.torque}}"}});
  const fs::path out = dir.path / "run";
  tilth::Simulation sim = scene.simulation({out.string(), ""});
  EXPECT_NE(read(out / "summary.json").find("\"running\""), std::string::npos);
  sim.advance(scene.end_time());
  sim.finish();
  const std::string summary = read(out / "summary.json");
  EXPECT_NE(summary.find("\"complete\""), std::string::npos);
  EXPECT_NE(summary.find("crank.torque"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "log.csv"));
  EXPECT_THROW(sim.finish(), tilth::InputError);
  // metrics.peaks: the crank torque where its magnitude is largest in log.csv.
  std::istringstream log(read(out / "log.csv"));
  std::string line, cell;
  std::getline(log, line);
  std::size_t col = 0;
  for (std::istringstream h(line); std::getline(h, cell, ','); ++col)
    if (cell == "crank.torque") break;
  double peak = 0.0;
  while (std::getline(log, line)) {
    std::istringstream r(line);
    for (std::size_t c = 0; c <= col; ++c) std::getline(r, cell, ',');
    const double v = std::stod(cell);
    if (std::abs(v) > std::abs(peak)) peak = v;
  }
  const std::string key = "\"peak_crank_torque_Nm\": ";
  const std::size_t at = summary.rfind(key);  // the metrics, after the settings echo
  ASSERT_NE(at, std::string::npos) << "no metrics.peak_crank_torque_Nm";
  EXPECT_NEAR(std::stod(summary.substr(at + key.size())), peak, 1e-9 * std::abs(peak));
  EXPECT_GT(std::abs(peak), 1.0) << "the crank carries its unit's inertia";
}

// One stalk dropped 0.1 m lands (Hertz: 0.02 of the radii's sum deep) and rests; at 0.61 s a
// second is shot into the floor at 20 m/s (about 0.16 deep, past max_overlap 0.05): the run
// fails there.
const char* kLandThenFail = R"(tilth: 1
name: land_then_fail
time: {end: 1 s}
bed:
  dt: 0.2 rayleigh
  max_overlap: 0.05
  materials:
    stalk: {density: 1350 kg/m^3, shear_modulus: 6.9e7 Pa, poisson: 0.35}
    soil: {density: 1800 kg/m^3, shear_modulus: 6.9e7 Pa, poisson: 0.25}
  pairs:
    stalk-stalk: {restitution: 0.45, friction: 0.5, rolling_friction: 0.05}
    stalk-soil: {restitution: 0.2, friction: 0.6, rolling_friction: 0.29}
  bin: {size: [6 m, 3 m, 1 m], material: soil, walls: floor}
  templates:
    stalk: {material: stalk, spheres: 12, radius: 3.5 mm, length: 126 mm}
  sources:
    drop: {template: stalk, place: centres, region: {lo: [1 m, 1 m, 0.1 m], hi: [1.01 m, 1.01 m, 0.101 m]},
           rate: 100 Hz, duration: 0.015 s}
    shot: {template: stalk, place: centres, region: {lo: [3 m, 1 m, 0.1 m], hi: [3.01 m, 1.01 m, 0.101 m]},
           rate: 100 Hz, start: 0.6 s, duration: 0.015 s, velocity: [0, 0, -20 m/s]}
metrics:
  throwing: {material: stalk, origin_y: 2.5 m, direction: -y, along_from: 0.5 m}
output: {log_every: 10 ms}
)";

TEST(PublicApi, AFailedRunKeepsTheMetricsOfWhatHadHappenedMarkedPartial) {
  Folder dir;
  tilth::Scene scene(dir.write("land_then_fail.yaml", kLandThenFail));
  const fs::path out = dir.path / "run";
  tilth::Simulation sim = scene.simulation({out.string(), ""});
  EXPECT_THROW(sim.advance(scene.end_time()), tilth::NumericalError);
  const double stopped = sim.time();
  EXPECT_GT(stopped, 0.6);
  EXPECT_LT(stopped, 0.7);
  const std::string summary = read(out / "summary.json");
  EXPECT_NE(summary.find("\"failed\""), std::string::npos);
  // The first stalk had landed: one piece, about 1.5 m from the origin line, in the landed
  // record and the metric, which says it is of the run up to the failure.
  std::istringstream landed(read(out / "landed.csv"));
  std::string line;
  std::getline(landed, line);
  EXPECT_EQ(line.rfind("t_s,", 0), 0u) << line;
  int pieces = 0;
  while (std::getline(landed, line)) ++pieces;
  EXPECT_EQ(pieces, 1);
  const auto number_after = [&summary](const std::string& key) {
    const std::size_t at = summary.rfind("\"" + key + "\": ");
    if (at == std::string::npos) return std::nan("");
    return std::stod(summary.substr(at + key.size() + 4));
  };
  EXPECT_EQ(number_after("landed_pieces"), 1.0);
  EXPECT_NEAR(number_after("throwing_width_m"), 1.5, 0.07);  // where it lay, +- half a stalk
  EXPECT_NEAR(number_after("until_s"), stopped, 1e-9);
  EXPECT_NE(summary.find("\"metrics_partial\""), std::string::npos);
  EXPECT_NE(summary.find("the metrics are of the run up to t = "), std::string::npos);
}

// A look into a finished run from its checkpoint (files = false) steps on in memory and
// leaves the run's folder as it was: summary.json and log.csv byte for byte.
TEST(PublicApi, AResumeWithoutFilesLeavesTheRunsFolderAsItWas) {
  Folder dir;
  const std::string scene_path = kSource + "/scenes/m1_fourbar.yaml";
  const fs::path out = dir.path / "run";
  {
    tilth::Scene scene(scene_path, {{"time.end", "0.1 s"},
                                    {"output.frames.every", "10 s"},
                                    {"output.checkpoint_every", "0.05 s"}});
    tilth::Simulation sim = scene.simulation({out.string(), ""});
    sim.advance(scene.end_time());
    sim.finish();
  }
  const std::string summary = read(out / "summary.json"), log = read(out / "log.csv");
  ASSERT_NE(summary.find("\"complete\""), std::string::npos);
  tilth::Scene further(scene_path, {{"time.end", "0.2 s"},
                                    {"output.frames.every", "10 s"},
                                    {"output.checkpoint_every", "0.05 s"}});
  tilth::SimulationOptions look;
  look.resume = out.string();
  look.files = false;
  std::string scratch;
  {
    tilth::Simulation sim = further.simulation(look);
    scratch = sim.out();
    EXPECT_NE(fs::path(scratch), out);
    EXPECT_NEAR(sim.time(), 0.1, 1e-9);
    sim.advance(0.2);
    EXPECT_NEAR(sim.time(), 0.2, 1e-9);
    EXPECT_NE(sim.machine().joint("crank").position, 0.0);
  }
  EXPECT_EQ(read(out / "summary.json"), summary);
  EXPECT_EQ(read(out / "log.csv"), log);
  EXPECT_FALSE(fs::exists(scratch)) << "the scratch copy " << scratch << " was left behind";
}

TEST(PublicApi, AChangeFromTheApiStopsCheckpoints) {
  Folder dir;
  tilth::Scene scene(kSource + "/scenes/m1_fourbar.yaml", {{"time.end", "0.2 s"},
                                                           {"output.frames.every", "10 s"},
                                                           {"output.checkpoint_every", "0.05 s"}});
  const fs::path out = dir.path / "run";
  tilth::Simulation sim = scene.simulation({out.string(), ""});
  sim.advance(0.1);
  EXPECT_FALSE(sim.last_checkpoint().empty());
  sim.set_drive_speed("crank", 10.0);
  EXPECT_TRUE(sim.last_checkpoint().empty());
  sim.advance(0.2);
  sim.finish();
  EXPECT_TRUE(sim.last_checkpoint().empty());
  if (fs::exists(out / "checkpoints"))
    for (const auto& entry : fs::directory_iterator(out / "checkpoints"))
      ADD_FAILURE() << "left behind: " << entry.path();
  EXPECT_NE(read(out / "summary.json").find("checkpoints stopped"), std::string::npos);
}

TEST(PublicApi, TheSimulationOutlivesItsScene) {
  std::optional<tilth::Simulation> sim;
  {
    tilth::Scene scene(kSource + "/scenes/m1_fourbar.yaml", {{"time.end", "0.1 s"}});
    sim.emplace(scene.simulation());
  }
  sim->advance(0.05);
  EXPECT_NEAR(sim->time(), 0.05, 1e-9);
  EXPECT_STREQ(tilth::version(), TILTH_VERSION);
}

}  // namespace
