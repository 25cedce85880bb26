// Bad input: the real tilth binary on malformed scenes, URDFs, --set overrides and options
// (tests/app/bad_input/). Each must exit with status 2 (never a signal, never 1), print
// `file:LINE:COL: error: ...` naming the problem, and a failed `tilth run` writes no outputs.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string kBadInputDir = std::string(TILTH_SOURCE_DIR) + "/tests/app/bad_input";

struct Outcome {
  bool exited = false;  // false: killed by a signal
  int code = -1;        // exit status, when exited
  int signal = 0;       // signal number, when killed
  std::string err;      // everything written to stderr
  std::string out;      // everything written to stdout
};

// Runs tilth with `args` in `cwd`, capturing stdout and stderr. No shell is involved, so
// arguments with spaces ("--set", "time.end=-1 s") pass through as they are.
Outcome run_tilth(const std::vector<std::string>& args, const std::string& cwd) {
  int err_pipe[2], out_pipe[2];
  if (pipe(err_pipe) != 0 || pipe(out_pipe) != 0) ADD_FAILURE() << "pipe failed";
  pid_t pid = fork();
  if (pid == 0) {
    dup2(err_pipe[1], STDERR_FILENO);
    dup2(out_pipe[1], STDOUT_FILENO);
    close(err_pipe[0]);
    close(err_pipe[1]);
    close(out_pipe[0]);
    close(out_pipe[1]);
    if (chdir(cwd.c_str()) != 0) _exit(126);
    // Why: a hang is a failure too; SIGALRM survives exec and shows up as a signal.
    alarm(120);
    std::vector<char*> argv;
    std::string bin = TILTH_BIN;
    argv.push_back(bin.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(bin.c_str(), argv.data());
    _exit(127);
  }
  close(err_pipe[1]);
  close(out_pipe[1]);
  Outcome o;
  // Why non-blocking reads of both pipes: a child that fills one pipe while we wait on the
  // other would deadlock.
  char buf[4096];
  bool err_is_open = true, out_is_open = true;
  fcntl(err_pipe[0], F_SETFL, O_NONBLOCK);
  fcntl(out_pipe[0], F_SETFL, O_NONBLOCK);
  while (err_is_open || out_is_open) {
    bool progress = false;
    for (auto [fd, is_open, dest] : {std::tuple{err_pipe[0], &err_is_open, &o.err},
                                     std::tuple{out_pipe[0], &out_is_open, &o.out}}) {
      if (!*is_open) continue;
      ssize_t n = read(fd, buf, sizeof buf);
      if (n > 0) {
        dest->append(buf, static_cast<std::size_t>(n));
        progress = true;
      } else if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
        *is_open = false;
      }
    }
    if (!progress) usleep(1000);
  }
  close(err_pipe[0]);
  close(out_pipe[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  o.exited = WIFEXITED(status);
  o.code = o.exited ? WEXITSTATUS(status) : -1;
  o.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return o;
}

struct Case {
  std::string name;                   // test name
  std::vector<std::string> args;      // tilth arguments; "{out}" becomes a fresh output folder
  std::string prefix;                 // stderr starts with this ("" for CLI11's own messages)
  std::vector<std::string> contains;  // substrings of the message naming the key or problem
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::vector<std::string> check(const std::string& file, std::vector<std::string> extra = {}) {
  std::vector<std::string> a{"check", file};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// tilth photo-index on the small frame photo with its marks, corners as given.
std::vector<std::string> photo(const std::string& corners) {
  return {"photo-index", "frame_photo.png", "--corners", corners, "--marks", "frame_marks.png"};
}

std::vector<std::string> run(const std::string& file, std::vector<std::string> extra = {}) {
  std::vector<std::string> a{"run", file, "--out", "{out}"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// Every location below was read off the file in tests/app/bad_input/ (1-based line:column
// of the offending key or value); messages that come from the command line carry the
// `--set KEY=VALUE` as their location, URDF parse errors without a position the file alone.
const std::vector<Case> kCases = {
    // --- YAML and the scene schema ---
    {"yaml_syntax",
     check("yaml_syntax.yaml"),
     "yaml_syntax.yaml:6:7: error: ",
     {"end of sequence flow not found"}},
    {"not_a_mapping",
     check("not_a_mapping.yaml"),
     "not_a_mapping.yaml:1:1: error: ",
     {"must be a YAML mapping"}},
    {"unknown_key_top",
     check("unknown_key_top.yaml"),
     "unknown_key_top.yaml:6:1: error: ",
     {"unknown key 'solver'"}},
    {"unknown_key_nested",
     check("unknown_key_nested.yaml"),
     "unknown_key_nested.yaml:4:3: error: ",
     {"unknown key 'time.dt'", "mbd_dt"}},
    {"map_for_number",
     check("map_for_number.yaml"),
     "map_for_number.yaml:4:5: error: ",
     {"time.end: expected a time"}},
    {"string_for_map",
     check("string_for_map.yaml"),
     "string_for_map.yaml:6:10: error: ",
     {"machine.hitch: must be a mapping"}},
    {"bad_unit",
     check("bad_unit.yaml"),
     "bad_unit.yaml:3:11: error: ",
     {"time.end", "unknown unit 'furlongs'"}},
    // The column counts the opening quote: 'f' of furlongs is column 12.
    {"duplicate_key",
     check("duplicate_key.yaml"),
     "duplicate_key.yaml:5:3: error: ",
     {"key 'time.end' is given twice"}},
    {"quoted_bad_unit",
     check("quoted_bad_unit.yaml"),
     "quoted_bad_unit.yaml:3:12: error: ",
     {"time.end", "unknown unit 'furlongs'"}},
    {"exponent_overflow",
     check("exponent_overflow.yaml"),
     "exponent_overflow.yaml:3:12: error: ",
     {"time.end"}},
    {"wrong_dimension",
     check("wrong_dimension.yaml"),
     "wrong_dimension.yaml:7:12: error: ",
     {"machine.hitch.speed: '100 mm' has the wrong unit", "expected a speed"}},
    {"negative_end",
     check("negative_end.yaml"),
     "negative_end.yaml:3:8: error: ",
     {"time.end: '-1 s' is out of range: must be > 0"}},
    {"loop_erp_range",
     check("loop_erp_range.yaml"),
     "loop_erp_range.yaml:4:13: error: ",
     {"time.loop_erp: '2' is out of range: must be <= 1"}},
    {"missing_end",
     check("missing_end.yaml"),
     "missing_end.yaml:3:3: error: ",
     {"time.end: required value is missing"}},
    {"missing_urdf_key",
     check("missing_urdf_key.yaml"),
     "missing_urdf_key.yaml:5:3: error: ",
     {"machine.urdf: required value is missing"}},
    {"missing_urdf_file",
     check("missing_urdf_file.yaml"),
     "missing_urdf_file.yaml:5:9: error: ",
     {"machine.urdf", "'no_such_machine.urdf' does not exist"}},
    {"missing_scene_file",
     check("no_such_scene.yaml"),
     "no_such_scene.yaml: error: ",
     {"cannot open scene file"}},
    {"unknown_param",
     check("unknown_param.yaml"),
     "unknown_param.yaml:8:28: error: ",
     {"machine.position", "unknown parameter '$nope'"}},
    {"nonscalar_key",
     check("nonscalar_key.yaml"),
     "nonscalar_key.yaml:7:5: error: ",
     {"machine.drives"}},
    {"hitch_height_float",
     check("hitch_height_float.yaml"),
     "hitch_height_float.yaml:10:13: error: ",
     {"machine.hitch.height: only used with 'vertical: held'"}},
    {"bad_choice",
     check("bad_choice.yaml"),
     "bad_choice.yaml:7:15: error: ",
     {"machine.hitch.vertical: 'sideways' is not one of: held, float"}},
    {"format_version",
     check("format_version.yaml"),
     "format_version.yaml:2:8: error: ",
     {"scene format 2 is not supported"}},
    {"bed_no_fill",
     check("bed_no_fill.yaml"),
     "bed_no_fill.yaml:16:9: error: ",
     {"bed file", "no_such_bed.tbed' does not exist", "no recipe"}},
    {"bed_log_every_short",
     check("bed_log_every_short.yaml"),
     "bed_log_every_short.yaml:18:14: error: ",
     {"output.log_every (0.0001 s) is shorter than the bed's dt (0.00025 s)"}},
    {"bed_liquid_is_fill",
     check("bed_liquid_is_fill.yaml"),
     "bed_liquid_is_fill.yaml:17:22: error: ",
     {"the liquid 'soil' must be a material of its own, not the fill's"}},
    {"drag_unknown_material",
     check("drag_unknown_material.yaml"),
     "drag_unknown_material.yaml:21:13: error: ",
     {"material 'clay' is not in bed.materials (soil, steel)"}},
    {"drag_on_the_bin",
     check("drag_unknown_material.yaml", {"--set", "bed.drag.materials.clay=~", "--set",
                                          "bed.drag.materials.steel.coefficient=0.5"}),
     "--set bed.drag.materials.steel.coefficient=0.5: error: ",
     {"'steel' is the bin's material: the air acts on particles, not on the bin"}},
    {"drag_coefficient_with_a_unit",
     check("drag_unknown_material.yaml", {"--set", "bed.drag.materials.clay.coefficient=0.4 m"}),
     "--set bed.drag.materials.clay.coefficient=0.4 m: error: ",
     {"bed.drag.materials.clay.coefficient", "has the wrong unit"}},
    {"drag_on_nothing",
     check("drag_unknown_material.yaml", {"--set", "bed.drag.materials.clay=~"}),
     "drag_unknown_material.yaml:21:7: error: ",
     {"bed.drag.materials: name the materials the air acts on"}},
    {"source_link_without_machine",
     check("source_link_without_machine.yaml"),
     "source_link_without_machine.yaml:19:13: error: ",
     {"bed.sources.factory.link: the stream moves with a machine link, and this scene has no "
      "machine"}},
    {"source_link_unknown",
     check("source_link_unknown.yaml"),
     "source_link_unknown.yaml:19:13: error: ",
     {"link 'hopper' does not exist in"}},
    {"coarse_grain_with_drag",
     check("drag_unknown_material.yaml", {"--set", "bed.coarse_grain=2"}),
     "--set bed.coarse_grain=2: error: ",
     {"coarse graining scales a bed of spheres; this bed has air drag (its area per mass)"}},
    {"m4_factory_outside_the_domain",
     check("m4_factory_outside.yaml"),
     "m4_factory_outside.yaml:24:7: error: ",
     {"stream 'factory' moves with link 'frame' and starts at [2.5, -0.15, 0.77]",
      "not inside the bed's domain"}},
    {"m4_five_blades",
     check("m4_factory_outside.yaml", {"--set", "blades=5"}),
     "--set blades=5: error: ",
     {"parameter 'blades' = 5 is outside what the scene allows: min 2, max 4"}},
    {"m4_one_blade",
     check("m4_factory_outside.yaml", {"--set", "blades=1"}),
     "--set blades=1: error: ",
     {"parameter 'blades' = 1 is outside what the scene allows: min 2, max 4"}},
    {"m4_wheel_speed_zero",
     check("m4_factory_outside.yaml", {"--set", "wheel_speed=0 rpm"}),
     "--set wheel_speed=0 rpm: error: ",
     {"parameter 'wheel_speed' = 0 rpm is outside what the scene allows: above 0"}},
    {"m4_drag_coefficient_negative",
     check("m4_factory_outside.yaml", {"--set", "bed.drag.materials.stalk.coefficient=-0.1"}),
     "--set bed.drag.materials.stalk.coefficient=-0.1: error: ",
     {"bed.drag.materials.stalk.coefficient: '-0.1' is out of range"}},
    {"clamp_holds_nothing",
     check("clamp_holds_nothing.yaml"),
     "clamp_holds_nothing.yaml:18:15: error: ",
     {"bed.clamps.left: no particle's centre lies in the region", "would hold nothing"}},
    {"clamp_on_a_link_without_machine",
     check("clamp_on_a_link.yaml"),
     "clamp_on_a_link.yaml:18:13: error: ",
     {"bed.clamps.left.link: the clamp is held by a machine link, and this scene has no "
      "machine"}},
    {"bonds_unknown_material",
     check("bonds_unknown_material.yaml"),
     "bonds_unknown_material.yaml:16:15: error: ",
     {"material 'wheat' is not in bed.materials (straw, steel)"}},
    {"bonds_negative_stiffness",
     check("bonds_negative_stiffness.yaml"),
     "bonds_negative_stiffness.yaml:17:23: error: ",
     {"bed.bonds.normal_stiffness: '-3.04e10 N/m^3' is out of range: must be > 0"}},
    {"bonds_wrong_unit",
     check("bonds_wrong_unit.yaml"),
     "bonds_wrong_unit.yaml:18:22: error: ",
     {"bed.bonds.shear_stiffness", "expected a stiffness per area"}},
    {"bonds_two_reaches",
     check("bonds_two_reaches.yaml"),
     "bonds_two_reaches.yaml:23:21: error: ",
     {"give either max_gap or contact_radius, not both"}},
    {"tube_and_fill",
     check("tube_and_fill.yaml"),
     "tube_and_fill.yaml:14:9: error: ",
     {"give fill: (a lattice) or tube: (a tube of spheres), not both"}},
    {"bed_density_scale_zero",
     check("bed_density_scale_zero.yaml"),
     "bed_density_scale_zero.yaml:15:18: error: ",
     {"bed.density_scale: '0' is out of range: must be > 0"}},
    {"bed_periodic_clamp",
     check("bed_periodic_clamp.yaml"),
     "bed_periodic_clamp.yaml:17:7: error: ",
     {"a clamp cannot hold particles in a bed periodic in y"}},
    {"bed_periodic_too_narrow",
     check("bed_periodic_too_narrow.yaml"),
     "bed_periodic_too_narrow.yaml:11:15: error: ",
     {"a periodic bed 0.06 m wide is less than three neighbour cells", "at least 0.0675 m"}},
    {"m2_strip_not_whole_bands",
     check("m2_strip_not_whole_bands.yaml"),
     "m2_strip_not_whole_bands.yaml:8:13: error: ",
     {"the periodic bed is 0.3 m wide, 1.2 strips of the machine's 0.25 m repeat"}},
    {"m2_depth_past_the_tube",
     check("../../../scenes/m2_rotor.yaml", {"--set", "depth=300 mm"}),
     "--set depth=300 mm: error: ",
     {"parameter 'depth' = 300 mm is outside what the scene allows: max 0.17, above 0"}},
    {"seedbed_straw_template_of_soil",
     check("seedbed_straw_template_of_soil.yaml"),
     "seedbed_straw_template_of_soil.yaml:19:49: error: ",
     {"template 'clod' is made of 'soil', not of the straw 'straw'"}},
    {"bed_max_speed_zero",
     check("bed_max_speed_zero.yaml"),
     "bed_max_speed_zero.yaml:15:14: error: ",
     {"bed.max_speed: '0 m/s' is out of range: must be > 0"}},
    {"bed_density_scale_file_only",
     check("bed_no_fill.yaml", {"--set", "bed.density_scale=10"}),
     "--set bed.density_scale=10: error: ",
     {"it needs bed.fill or bed.tube"}},
    {"strew_unknown_template",
     check("strew_unknown_template.yaml"),
     "strew_unknown_template.yaml:19:23: error: ",
     {"bed.strew.lying.template: no template 'hay' in bed.templates"}},
    {"template_too_short",
     check("template_too_short.yaml"),
     "template_too_short.yaml:17:65: error: ",
     {"bed.templates.straw.length", "shorter than one sphere's diameter"}},
    {"strew_no_room",
     {"prepare", "strew_no_room.yaml"},
     "",  // found while preparing: the progress line comes first
     {"strew_no_room.yaml:19:12: error: strew: no room for 3357 'straw' clumps on 0.09 m^2"}},
    {"strew_wrong_unit",
     check("strew_wrong_unit.yaml"),
     "strew_wrong_unit.yaml:19:45: error: ",
     {"bed.strew.lying.mass_per_area", "expected a quantity in kg m^-2"}},
    {"log_every_short",
     check("log_every_short.yaml"),
     "log_every_short.yaml:8:14: error: ",
     {"output.log_every", "shorter than time.mbd_dt"}},
    // --- names checked against the URDF ---
    {"drive_unknown_joint",
     check("drive_unknown_joint.yaml"),
     "drive_unknown_joint.yaml:8:14: error: ",
     {"joint 'crankshaft' does not exist"}},
    {"drive_linear_speed",
     check("drive_linear_speed.yaml"),
     "drive_linear_speed.yaml:8:14: error: ",
     {"joint 'crank' is revolute: its drive speed"}},
    {"drive_twice",
     check("drive_twice.yaml"),
     "drive_twice.yaml:10:14: error: ",
     {"joint 'crank' already has a drive"}},
    {"loop_unknown_link",
     check("loop_unknown_link.yaml"),
     "loop_unknown_link.yaml:10:15: error: ",
     {"link 'rocker_arm' does not exist"}},
    {"loop_open",
     check("loop_open.yaml"),
     "loop_open.yaml:8:7: error: ",
     {"loop 'C' is open by 314.00 mm"}},
    // --- URDF and meshes ---
    {"urdf_malformed", check("urdf_malformed.yaml"), "malformed.urdf: error: ", {"invalid URDF"}},
    // The second parent joint of 'rocker' in file order is close_loop, line 19.
    {"urdf_loop",
     check("urdf_loop.yaml"),
     "loop.urdf:19:3: error: ",
     {"link 'rocker' is the child of two joints", "close_loop", "machine.loops"}},
    {"urdf_missing_mesh",
     check("urdf_missing_mesh.yaml"),
     "missing_mesh.urdf:3:3: error: ",
     {"mesh file 'no_such_part.stl' does not exist"}},
    {"urdf_package_missing",
     check("urdf_package_missing.yaml"),
     "package_missing.urdf:3:3: error: ",
     {"no folder named 'no_such_package'"}},
    {"urdf_floating",
     check("urdf_floating.yaml"),
     "floating.urdf:9:3: error: ",
     {"joint 'free': type not supported"}},
    {"urdf_massless",
     check("urdf_massless.yaml"),
     "massless.urdf:6:3: error: ",
     {"link 'arm' moves on joint 'hinge' but has no mass"}},
    // --- --set on the valid base scene ---
    {"set_unknown_param",
     check("valid.yaml", {"--set", "nope=1"}),
     "--set nope=1: error: ",
     {"'nope' is not a parameter"}},
    {"set_param_wrong_dimension",
     check("valid.yaml", {"--set", "crank_speed=3 m/s"}),
     "--set crank_speed=3 m/s: error: ",
     {"parameter 'crank_speed' is declared as '180 rpm'"}},
    {"set_path_out_of_range",
     check("valid.yaml", {"--set", "time.end=-1 s"}),
     "--set time.end=-1 s: error: ",
     {"time.end: '-1 s' is out of range"}},
    {"set_path_wrong_joint_kind",
     check("valid.yaml", {"--set", "machine.drives.crank.speed=1 m/s"}),
     "--set machine.drives.crank.speed=1 m/s: error: ",
     {"joint 'crank' is revolute"}},
    // A parameter set on the command line is checked where the scene uses it.
    {"set_param_then_invalid",
     check("valid.yaml", {"--set", "end_time=-1 s"}),
     "valid.yaml:7:8: error: ",
     {"time.end: '$end_time' is out of range"}},
    {"set_creates_required",
     check("valid.yaml", {"--set", "machine.hitch.vertical=float"}),
     "valid.yaml:22:5: error: ",
     {"machine.hitch.down_force: required value is missing"}},
    {"set_creates_unknown_key",
     check("valid.yaml", {"--set", "machine.ground.height=1"}),
     "--set machine.ground.height=1: error: ",
     {"unknown key 'machine.ground'"}},
    {"set_not_key_value",
     check("valid.yaml", {"--set", "foo"}),
     "--set foo: error: ",
     {"expected KEY=VALUE"}},
    {"set_value_not_yaml",
     check("valid.yaml", {"--set", "time.end=[1"}),
     "--set time.end=[1: error: ",
     {"value is not valid YAML"}},
    {"set_into_value",
     check("valid.yaml", {"--set", "time.end.x=1"}),
     "--set time.end.x=1: error: ",
     {"'time.end' is a value, not a section"}},
    {"set_index_out_of_range",
     check("valid.yaml", {"--set", "machine.loops.C.point_a.7=1"}),
     "--set machine.loops.C.point_a.7=1: error: ",
     {"'7' is not an index"}},
    {"set_into_list_item",
     check("valid.yaml", {"--set", "machine.loops.C.point_a.1.x=1"}),
     "--set machine.loops.C.point_a.1.x=1: error: ",
     {"machine.loops.C.point_a.1"}},
    {"set_empty_component",
     check("valid.yaml", {"--set", "time..end=1"}),
     "--set time..end=1: error: ",
     {"empty component"}},
    {"bed_dt_fraction_too_large",
     check("bed_dt_fraction_too_large.yaml"),
     "bed_dt_fraction_too_large.yaml:6:7: error: ",
     {"bed.dt = 0.5 Rayleigh times", "above the stable limit"}},
    {"bed_dt_fraction_above_one",
     check("bed_dt_fraction_too_large.yaml", {"--set", "bed.dt=2 rayleigh"}),
     "--set bed.dt=2 rayleigh: error: ",
     {"'2 rayleigh': expected a fraction of the Rayleigh time"}},
    {"nozzle_on_missing_link",
     check("../../../scenes/m1_unit_spray.yaml", {"--set", "machine.nozzles.top.link=hopper"}),
     "--set machine.nozzles.top.link=hopper: error: ",
     {"link 'hopper' does not exist"}},
    {"valve_windows_leave_a_gap",
     check("valve_windows.yaml", {"--set", "machine.valves.bottom.windows.valve_2.to=1300"}),
     "valve_windows.yaml:12:9: error: ",
     {"windows do not tile the turn of 2000 counts", "counts 1300 .. 1333", "in no window"}},
    {"valve_windows_overlap",
     check("valve_windows.yaml", {"--set", "machine.valves.bottom.windows.valve_2.from=600"}),
     "valve_windows.yaml:13:18: error: ",
     {"count 600 (108 deg) is in the windows of 'valve_1' and 'valve_2'"}},
    {"valve_in_two_sets",
     check("valve_in_two_sets.yaml"),
     "valve_in_two_sets.yaml:13:23: error: ",
     {"valve 'left' is in machine.valves.bottom too"}},
    {"nozzle_behind_missing_valve",
     check("../../../scenes/m1_machine.yaml", {"--set", "machine.nozzles.bottom_1.valve=valve_9"}),
     "--set machine.nozzles.bottom_1.valve=valve_9: error: ",
     {"no valve 'valve_9' in machine.valves (valves: valve_1, valve_2, valve_3)"}},
    {"mixing_space_outside_bin",
     check("mixing_space_outside_bin.yaml"),
     "mixing_space_outside_bin.yaml:29:14: error: ",
     {"metrics.mixing_index.spaces.a.x", "x = 0.05 .. 0.25 m, outside the bin's 0 .. 0.2 m"}},
    {"mixing_space_across_outside_bin",
     check("mixing_space_outside_bin.yaml", {"--set", "metrics.mixing_index.spaces.a.x=0.1m",
                                             "--set", "metrics.mixing_index.spaces.a.y=0.18m"}),
     "--set metrics.mixing_index.spaces.a.y=0.18m: error: ",
     {"y = 0.13 .. 0.23 m, outside the bin's 0 .. 0.2 m"}},
    {"mixing_without_liquid",
     check("mixing_space_outside_bin.yaml", {"--set", "bed.liquid=~"}),
     "mixing_space_outside_bin.yaml:29:7: error: ",
     {"metrics.mixing_index.spaces", "the bed needs bed.liquid"}},
    {"mixing_counts_the_liquid",
     check("mixing_space_outside_bin.yaml", {"--set", "metrics.mixing_index.materials=[liquid]"}),
     "--set metrics.mixing_index.materials=[liquid]: error: ",
     {"'liquid' is the liquid: only solids are counted"}},
    {"mixing_unknown_material",
     check("mixing_space_outside_bin.yaml", {"--set", "metrics.mixing_index.materials=[clay]"}),
     "--set metrics.mixing_index.materials=[clay]: error: ",
     {"'clay' is not a bed material"}},
    {"mixing_too_many_cells",
     check("mixing_space_outside_bin.yaml", {"--set", "metrics.mixing_index.spaces.a.x=0.1m",
                                             "--set", "metrics.mixing_index.cells_along=5000",
                                             "--set", "metrics.mixing_index.cells_across=5000"}),
     "--set metrics.mixing_index.cells_across=5000: error: ",
     {"5000 x 5000 cells is more than a million"}},
    {"mixing_layer_below_floor",
     check("mixing_space_outside_bin.yaml", {"--set", "metrics.mixing_index.spaces.a.x=0.1m",
                                             "--set", "metrics.mixing_index.top=0.02m"}),
     "mixing_space_outside_bin.yaml:25:12: error: ",
     {"metrics.mixing_index.depth", "the layer reaches -0.03 m, below the bin's floor at 0 m"}},
    {"photo_corners_outside",
     photo("20,20,250,20,180,80,20,80"),
     "--corners 20,20,250,20,180,80,20,80: error: ",
     {"corner 2 (250, 20) is outside the 200 x 100 photo"}},
    {"photo_corners_crossed",
     photo("20,20,180,80,180,20,20,80"),
     "--corners 20,20,180,80,180,20,20,80: error: ",
     {"do not make a convex quadrilateral"}},
    {"photo_corners_anticlockwise",
     photo("20,20,20,80,180,80,180,20"),
     "--corners 20,20,20,80,180,80,180,20: error: ",
     {"anticlockwise"}},
    {"photo_corners_malformed",
     photo("20,20,x,20,180,80,20,80"),
     "--corners 20,20,x,20,180,80,20,80: error: ",
     {"'x' is not a number"}},
    {"photo_corners_too_few",
     photo("20,20,180,20"),
     "--corners 20,20,180,20: error: ",
     {"expected 8 comma-separated numbers, got 4"}},
    {"photo_without_marks",
     {"photo-index", "frame_photo.png", "--corners", "20,20,180,20,180,80,20,80"},
     "frame_photo.png: error: ",
     {"--marks MASK, or --hsv and --lab"}},
    {"photo_not_an_image",
     {"photo-index", "valid.yaml", "--corners", "20,20,180,20,180,80,20,80"},
     "valid.yaml: error: ",
     {"cannot read it as an image"}},
    {"photo_marks_not_an_image",
     {"photo-index", "frame_photo.png", "--corners", "20,20,180,20,180,80,20,80", "--marks",
      "floating.urdf"},
     "--marks floating.urdf: error: ",
     {"cannot read it as an image"}},
    {"coarse_grain_liquid",
     check("coarse_grain_liquid.yaml"),
     "coarse_grain_liquid.yaml:22:17: error: ",
     {"bed.coarse_grain", "this bed has a liquid", "no scaling rule"}},
    {"coarse_grain_above_ten",
     check("bed_log_every_short.yaml", {"--set", "bed.coarse_grain=11"}),
     "--set bed.coarse_grain=11: error: ",
     {"bed.coarse_grain"}},
    {"height_from_without_bed",
     check("valid.yaml", {"--set", "machine.height_from=surface"}),
     "--set machine.height_from=surface: error: ",
     {"height_from: surface needs a bed"}},
    {"steady_unknown_signal",
     run("steady_unknown_signal.yaml"),
     "steady_unknown_signal.yaml:17:28: error: ",
     {"output.steady.signals: 'hitch.draftt' is not a signal", "hitch.draft, hitch.vertical"}},
    {"set_stats_after_end",
     run("valid.yaml", {"--set", "output.stats_from=1 s"}),
     "--set output.stats_from=1 s: error: ",
     {"stats_from: must be before time.end"}},
    // --- command-line options (CLI11's messages carry no location) ---
    {"check_no_scene", {"check"}, "", {"SCENE is required"}},
    {"run_no_scene", {"run"}, "", {"SCENE is required"}},
    {"no_subcommand", {}, "", {"subcommand is required"}},
    {"unknown_option", check("valid.yaml", {"--bogus"}), "", {"--bogus"}},
    {"run_end_negative",
     run("valid.yaml", {"--end", "-1"}),
     "",
     {"--end", "must be a time above 0 s, e.g. 0.5"}},
    {"run_end_zero", run("valid.yaml", {"--end", "0"}), "", {"--end", "must be a time above 0 s"}},
    {"run_end_not_a_number",
     run("valid.yaml", {"--end", "1.5s"}),
     "",
     {"--end", "expected a time in seconds"}},
    {"run_threads_negative",
     run("valid.yaml", {"--threads", "-2"}),
     "",
     {"--threads", "or 0 for one per core"}},
    // --- tilth run fails before writing anything ---
    {"run_bad_unit", run("bad_unit.yaml"), "bad_unit.yaml:3:11: error: ", {"furlongs"}},
    {"run_loop_open", run("loop_open.yaml"), "loop_open.yaml:8:7: error: ", {"loop 'C'"}},
    {"run_missing_mesh",
     run("urdf_missing_mesh.yaml"),
     "missing_mesh.urdf:3:3: error: ",
     {"no_such_part.stl"}},
    {"run_set_unknown_param",
     run("valid.yaml", {"--set", "nope=1"}),
     "--set nope=1: error: ",
     {"'nope' is not a parameter"}},
    {"run_set_out_of_range",
     run("valid.yaml", {"--set", "time.end=-1 s"}),
     "--set time.end=-1 s: error: ",
     {"out of range"}},
};

class BadInput : public testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitsTwoWithLocatedMessage) {
  const Case& c = GetParam();
  fs::path out = fs::path(testing::TempDir()) / ("tilth_bad_input_" + c.name);
  fs::remove_all(out);
  std::vector<std::string> args = c.args;
  for (std::string& a : args)
    if (a == "{out}") a = out.string();

  Outcome o = run_tilth(args, kBadInputDir);

  ASSERT_TRUE(o.exited) << "tilth was killed by signal " << o.signal << "\nstderr:\n" << o.err;
  EXPECT_EQ(o.code, 2) << "stderr:\n" << o.err;
  if (!c.prefix.empty()) {
    EXPECT_EQ(o.err.substr(0, c.prefix.size()), c.prefix) << "full stderr:\n" << o.err;
  }
  for (const std::string& s : c.contains)
    EXPECT_NE(o.err.find(s), std::string::npos) << "missing '" << s << "' in:\n" << o.err;
  // A failed run leaves no log.csv or summary.json behind.
  EXPECT_FALSE(fs::exists(out / "log.csv")) << out;
  EXPECT_FALSE(fs::exists(out / "summary.json")) << out;
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(Cases, BadInput, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<Case>& i) { return i.param.name; });

// The base scene of the --set cases is itself valid: the failures above are the overrides'.
TEST(BadInputBase, ValidSceneChecksClean) {
  Outcome o = run_tilth(check("valid.yaml"), kBadInputDir);
  ASSERT_TRUE(o.exited) << "signal " << o.signal;
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("param     crank_speed = 180 rpm"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("time      end 0.05 s: 50 steps of 0.001 s"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("\nok\n"), std::string::npos) << o.out;
}

// A valid --set is accepted and shows in what check prints.
TEST(BadInputBase, ValidOverridesAreApplied) {
  Outcome o =
      run_tilth(check("valid.yaml", {"--set", "crank_speed=90 r/min", "--set", "time.end=20 ms"}),
                kBadInputDir);
  ASSERT_TRUE(o.exited) << "signal " << o.signal;
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("crank_speed = 90 r/min  (set on the command line)"), std::string::npos)
      << o.out;
  // 90 r/min = 3 pi rad/s = 9.42478 rad/s.
  EXPECT_NE(o.out.find("at 9.42478 rad/s"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("end 0.02 s: 20 steps of 0.001 s"), std::string::npos) << o.out;
}

// The small frame photo (left half dye blue, right half soil brown, marks inside the blue)
// gives an index near 1/2 on the 100 cells; the frame's edge rows blend with the grey
// around it and count dry.
TEST(BadInputBase, PhotoIndexPrintsItsJson) {
  Outcome o = run_tilth(photo("19.5,19.5,179.5,19.5,179.5,79.5,19.5,79.5"), kBadInputDir);
  ASSERT_TRUE(o.exited) << "signal " << o.signal;
  EXPECT_EQ(o.code, 0) << o.err;
  const auto at = o.out.find("\"index\": ");
  ASSERT_NE(at, std::string::npos) << o.out;
  const double index = std::stod(o.out.substr(at + 9));
  EXPECT_GT(index, 0.48);
  EXPECT_LT(index, 0.5);
  EXPECT_NE(o.out.find("\"cells\": ["), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("\"grid\": [\n    20,\n    5\n  ]"), std::string::npos) << o.out;
}

TEST(BadInputBase, VersionAndHelpExitZero) {
  Outcome v = run_tilth({"--version"}, kBadInputDir);
  ASSERT_TRUE(v.exited);
  EXPECT_EQ(v.code, 0);
  EXPECT_EQ(v.out.rfind("tilth ", 0), 0u) << v.out;
  for (const char* sub : {"run", "check"}) {
    Outcome h = run_tilth({sub, "--help"}, kBadInputDir);
    ASSERT_TRUE(h.exited);
    EXPECT_EQ(h.code, 0) << sub;
    EXPECT_NE(h.out.find("--set"), std::string::npos) << sub << ":\n" << h.out;
  }
}

}  // namespace
