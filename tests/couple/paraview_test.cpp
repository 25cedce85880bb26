// The ParaView series (output.paraview) read back by ParaView's own readers (pvpython):
// point counts, arrays, positions, fields and link poses equal what tilth held, the times
// are the collection's, and the state file tilth.pvsm loads and shows the data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "couple/bed_source.h"
#include "couple/simulation.h"
#include "dem/bed/bed.h"
#include "support/scene_fixture.h"

namespace tilth {
namespace {

using testing::TempDir;

// JSON of exact doubles (17 digits) and integers, for the comparison in Python.
std::string list(const std::vector<double>& v) {
  return fmt::format("[{:.17g}]", fmt::join(v, ","));
}
std::string list(const std::vector<long>& v) { return fmt::format("[{}]", fmt::join(v, ",")); }
std::string strings(const std::vector<std::string>& v) {
  std::vector<std::string> q;
  for (const std::string& s : v) q.push_back("\"" + s + "\"");
  return fmt::format("[{}]", fmt::join(q, ","));
}

// Runs the reader script on the series in `series` (default DIR/out/paraview) with the
// truth; returns its exit status.
int read_back(const TempDir& dir, const std::string& truth, std::string series = "") {
  if (series.empty()) series = (dir.path() / "out" / "paraview").string();
  const std::string truth_path = dir.write("truth.json", truth);
  const std::string cmd = fmt::format("{} {}/tests/post/read_paraview_series.py {} {}",
                                      TILTH_PVPYTHON, testing::source_dir(), series, truth_path);
  return std::system(cmd.c_str());
}

// The machine's links in world coordinates, as tilth poses them at the end of the run.
struct MachineTruth {
  std::vector<double> xyz;
  std::vector<long> link_of_triangle;
  std::vector<std::string> names;
};

MachineTruth machine_truth(const model::Model& m, const mbd::Multibody& mb) {
  MachineTruth t;
  for (std::size_t l = 0; l < m.machine.links.size(); ++l) {
    t.names.push_back(m.machine.links[l].name);
    const auto& link = m.machine.links[l];
    for (const model::Geometry& g : link.visual.empty() ? link.collision : link.visual) {
      if (g.kind != model::Geometry::Kind::kMesh) continue;
      const Iso3 to_world = mb.link_state(static_cast<int>(l)).pose * g.origin;
      for (const Vec3& v : g.mesh->vertices) {
        const Vec3 w = to_world * v;
        t.xyz.insert(t.xyz.end(), {w.x(), w.y(), w.z()});
      }
      t.link_of_triangle.insert(t.link_of_triangle.end(), g.mesh->triangles.size(),
                                static_cast<long>(l));
    }
  }
  return t;
}

TEST(Paraview, MachineSeriesHoldsEveryLinkAtItsPoseAndTheStateShowsIt) {
  TempDir dir;
  model::Model m =
      testing::compile_scene(testing::source_dir() + "/scenes/m1_fourbar.yaml",
                             {{"time.end", "0.1 s"}, {"output.paraview.every", "0.05 s"}});
  std::filesystem::create_directories(dir.path() / "out");
  couple::Simulation sim(m, (dir.path() / "out").string());
  sim.advance(0.1);
  EXPECT_EQ(sim.paraview_written(), 3);
  const MachineTruth t = machine_truth(m, sim.machine());
  ASSERT_GT(t.xyz.size(), 300u);
  const std::string truth = fmt::format(
      R"({{"machine": {{"times": [0, 0.05, 0.1], "last_file": "machine_000002.vtp", "points": {},
  "triangles": {}, "xyz": {}, "link_of_triangle": {}, "field_strings": {{"link_names": {}}}}},
 "particles": {{"times": [0], "last_file": "particles_empty.vtp", "points": 0,
  "point_arrays": ["id", "radius", "velocity", "material", "start_layer"]}}}})",
      t.xyz.size() / 3, t.link_of_triangle.size(), list(t.xyz), list(t.link_of_triangle),
      strings(t.names));
  EXPECT_EQ(read_back(dir, truth), 0);

  // The state file opens in ParaView (headless) and its picture shows the machine.
  const std::string cmd = fmt::format(
      "{0}/tests/post/run_in_xvfb.sh {1} {0}/tests/post/view_paraview_state.py "
      "{2}/out/paraview/tilth.pvsm {2}/shot.png {3}",
      testing::source_dir(), TILTH_PVPYTHON, dir.path().string(), t.xyz.size() / 3);
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

// Soil with straw clumps strewn on it (SPEC M1's materials), in a small bin.
const std::string kStrawBed = R"(tilth: 1
time: {end: 0.004 s}
)" + testing::m1_straw_bed_head() +
                              R"(  bin: {size: [0.3 m, 0.2 m, 0.2 m], material: steel}
  fill: {material: soil, radius: 10 mm, height: 0.12 m, settle: {max_time: 0.05 s}}
  strew:
    straw: {template: straw, mass_per_area: 1.0 kg/m^2, seed: 3}
  file: bed.tbed
output: {paraview: {every: 0.002 s}}
)";

TEST(Paraview, ParticleSeriesHoldsEveryFieldOfTheBed) {
  TempDir dir;
  model::Model m = testing::compile_scene(dir.write("s.yaml", kStrawBed));
  couple::BedReport report;
  std::unique_ptr<dem::State> bed = couple::obtain_bed(*m.bed, false, report);
  ASSERT_GT(bed->clumps.size(), 3u);
  // The start layer by id, from the heights before the run (SPEC M2: 50 mm layers).
  std::map<std::uint32_t, long> layer;
  const double top = couple::surface_height(*bed);  // the run's surface
  for (std::size_t i = 0; i < bed->n; ++i)
    layer[bed->id[i]] = std::clamp(static_cast<long>(std::floor((top - bed->z[i]) / 0.05)), 0L, 3L);
  std::filesystem::create_directories(dir.path() / "out");
  couple::Simulation sim(m, (dir.path() / "out").string(), std::move(bed));
  sim.advance(0.004);
  const dem::State& s = sim.bed();
  std::vector<double> xyz, radius, velocity;
  std::vector<long> id, material, start_layer, kind, clump_id;
  for (std::size_t i = 0; i < s.n; ++i) {
    xyz.insert(xyz.end(), {s.x[i], s.y[i], s.z[i]});
    velocity.insert(velocity.end(), {s.vx[i], s.vy[i], s.vz[i]});
    radius.push_back(s.radius[i]);
    id.push_back(s.id[i]);
    material.push_back(s.material[i]);
    start_layer.push_back(layer.at(s.id[i]));
    clump_id.push_back(s.is_member(i) ? static_cast<long>(s.body[i]) : -1L);
    // Straw clumps are kind 3 (after the three materials), free soil spheres their material.
    kind.push_back(s.is_member(i) ? 3L : static_cast<long>(s.material[i]));
  }
  const std::string truth = fmt::format(
      R"({{"particles": {{"times": [0, 0.002, 0.004], "last_file": "particles_000002.vtp",
  "points": {}, "xyz": {},
  "point_arrays": ["id", "radius", "velocity", "material", "start_layer", "kind", "clump_id"],
  "values": {{"id": {}, "radius": {}, "velocity": {}, "material": {}, "start_layer": {},
             "kind": {}, "clump_id": {}}},
  "field_strings": {{"material_names": ["soil", "straw", "steel"],
                     "kind_names": ["soil", "straw", "steel", "straw clumps"]}}}},
 "machine": {{"times": [0], "last_file": "machine_empty.vtp", "points": 0, "triangles": 0}}}})",
      s.n, list(xyz), list(id), list(radius), list(velocity), list(material), list(start_layer),
      list(kind), list(clump_id));
  EXPECT_EQ(read_back(dir, truth), 0);
}

// Liquid content and bond counts, written when the scene has liquid and bonds: three
// spheres, the first two bonded to the third, the middle one wet.
TEST(Paraview, LiquidAndBondFieldsAreWrittenAsTheSceneHasThem) {
  TempDir dir;
  dem::State s;
  for (int i = 0; i < 3; ++i) s.add_sphere(Vec3(0.02 * i, 0.0, 0.01), 0.01, 2300.0, 0);
  s.liquid = {0.0, 0.25 * s.mass[1], 0.0};
  dem::Bonds bonds;
  bonds.id_a = {s.id[0], s.id[1]};
  bonds.id_b = {s.id[2], s.id[2]};
  couple::ParticleFieldSet fields{{"soil"}, {}, true, true};
  couple::StartLayers layers;
  layers.remember(s);
  std::filesystem::create_directories(dir.path() / "lb");
  post::write_vtp((dir.path() / "lb" / "particles_000000.vtp").string(),
                  couple::particle_polydata(s, fields, layers, &bonds));
  post::PvdCollection((dir.path() / "lb" / "particles.pvd").string())
      .add(0.0, "particles_000000.vtp");
  const std::string truth = fmt::format(
      R"({{"particles": {{"times": [0], "last_file": "particles_000000.vtp", "points": 3,
  "point_arrays": ["id", "radius", "velocity", "material", "start_layer", "liquid_content", "bond_count"],
  "values": {{"liquid_content": [0, {:.17g}, 0], "bond_count": [1, 1, 2], "start_layer": [0, 0, 0]}}}}}})",
      0.25 * s.mass[1] / s.mass[1]);
  EXPECT_EQ(read_back(dir, truth, (dir.path() / "lb").string()), 0);
}

// tilth export: a run's bed snapshots as a series (names from its summary.json), and one
// bed file as one .vtp, equal to the bed files they came from.
TEST(Paraview, ExportTurnsSnapshotsAndBedFilesIntoParaviewFiles) {
  TempDir dir;
  const std::string scene = dir.write("s.yaml", kStrawBed);
  const std::string out = (dir.path() / "out").string();
  const std::string run =
      fmt::format("{} run {} --set output.snapshots.every=0.002s --out {} > {}/log 2>&1",
                  TILTH_PROGRAM, scene, out, dir.path().string());
  ASSERT_EQ(std::system(run.c_str()), 0);
  const std::string exp =
      fmt::format("{} export {} >> {}/log 2>&1", TILTH_PROGRAM, out, dir.path().string());
  ASSERT_EQ(std::system(exp.c_str()), 0);
  const dem::State last = dem::load_bed(out + "/snapshots/000002.tbed");
  std::vector<double> xyz;
  std::vector<long> id;
  for (std::size_t i = 0; i < last.n; ++i) {
    xyz.insert(xyz.end(), {last.x[i], last.y[i], last.z[i]});
    id.push_back(last.id[i]);
  }
  const std::string truth = fmt::format(
      R"({{"particles": {{"times": [0, 0.002, 0.004], "last_file": "particles_000002.vtp",
  "points": {}, "xyz": {}, "values": {{"id": {}}},
  "point_arrays": ["id", "radius", "velocity", "material", "start_layer", "kind", "clump_id"],
  "field_strings": {{"material_names": ["soil", "straw", "steel"],
                     "kind_names": ["soil", "straw", "steel", "straw clumps"]}}}}}})",
      last.n, list(xyz), list(id));
  EXPECT_EQ(read_back(dir, truth, out + "/paraview_snapshots"), 0);

  // One bed file, without a run's names: materials by number.
  const std::string one =
      fmt::format("{} export {}/bed.tbed -o {}/one/particles_000000.vtp >> {}/log 2>&1",
                  TILTH_PROGRAM, dir.path().string(), dir.path().string(), dir.path().string());
  std::filesystem::create_directories(dir.path() / "one");
  ASSERT_EQ(std::system(one.c_str()), 0);
  const dem::State bed = dem::load_bed((dir.path() / "bed.tbed").string());
  post::PvdCollection pvd((dir.path() / "one" / "particles.pvd").string());
  pvd.add(0.0, "particles_000000.vtp");
  const std::string truth_one = fmt::format(
      R"({{"particles": {{"times": [0], "last_file": "particles_000000.vtp", "points": {},
  "point_arrays": ["id", "radius", "velocity", "material", "start_layer", "kind", "clump_id"],
  "field_strings": {{"material_names": ["material 0", "material 1"]}}}}}})",
      bed.n);
  EXPECT_EQ(read_back(dir, truth_one, (dir.path() / "one").string()), 0);

  // Neither a bed file nor a run folder with snapshots: said, exit 2.
  const std::string bad = fmt::format("{} export {} > {}/bad 2>&1", TILTH_PROGRAM,
                                      dir.path().string(), dir.path().string());
  EXPECT_EQ(WEXITSTATUS(std::system(bad.c_str())), 2);
}

}  // namespace
}  // namespace tilth
