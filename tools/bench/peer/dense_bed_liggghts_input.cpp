// Writes the LIGGGHTS 3.8 side of the dense-bed benchmark (issue 3, "Speed"): a read_data
// file with the shared lattice positions and an input script with the same contact model,
// walls, gravity and time step as tilth's scenes/bench/dense_bed.yaml.
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "common/dense_bed_lattice.h"

namespace {

struct Options {
  std::filesystem::path out_dir;
  int settle_steps = -1;         // -1: take DenseBedParams
  int timed_steps = -1;          // -1: take DenseBedParams
  double skin_radii = 0.15;      // neighbour skin in units of r
  int thermo_every = 500;        // steps between thermo lines
  bool literal_rolling = false;  // true: mu_r as given for every contact (see write_input)
};

[[noreturn]] void usage(const char* argv0) {
  std::cerr << "usage: " << argv0
            << " OUT_DIR [--settle N] [--timed N] [--skin S_IN_RADII] [--thermo N]"
               " [--literal-rolling]\n"
               "writes OUT_DIR/dense_bed.data and OUT_DIR/in.dense_bed\n";
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int a = 1; a < argc; ++a) {
    const std::string_view arg = argv[a];
    const bool has_value = a + 1 < argc;
    if (arg == "--settle" && has_value) {
      o.settle_steps = std::stoi(argv[++a]);
    } else if (arg == "--timed" && has_value) {
      o.timed_steps = std::stoi(argv[++a]);
    } else if (arg == "--skin" && has_value) {
      o.skin_radii = std::stod(argv[++a]);
    } else if (arg == "--thermo" && has_value) {
      o.thermo_every = std::stoi(argv[++a]);
    } else if (arg == "--literal-rolling") {
      o.literal_rolling = true;
    } else if (!arg.starts_with("--") && o.out_dir.empty()) {
      o.out_dir = arg;
    } else {
      usage(argv[0]);
    }
  }
  if (o.out_dir.empty() || o.settle_steps < -1 || o.timed_steps < -1 || o.skin_radii <= 0.0 ||
      o.thermo_every <= 0) {
    usage(argv[0]);
  }
  return o;
}

// Shortest round-trip form: every double is kept exactly, so LIGGGHTS reads the same
// positions tilth generates, and 2.5e-4 stays readable.
std::string g17(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

void write_data(const std::filesystem::path& file, const tilth::bench::DenseBedParams& p) {
  const auto pos = tilth::bench::dense_bed_positions(p);
  std::ofstream f(file);
  f << "LIGGGHTS data file: tilth dense-bed benchmark (tools/bench/common/dense_bed_lattice.h)\n\n"
    << pos.size() << " atoms\n2 atom types\n\n"
    << "0 " << g17(p.box_x) << " xlo xhi\n"
    << "0 " << g17(p.box_y) << " ylo yhi\n"
    << "0 " << g17(p.box_z) << " zlo zhi\n\n"
    << "Atoms\n\n";
  // atom_style sphere (= granular): atom-ID atom-type diameter density x y z. Type 1 is the
  // soil; type 2 is only the walls' material (see write_input).
  const std::string diameter = g17(2.0 * p.radius);
  const std::string density = g17(p.density);
  for (std::size_t i = 0; i < pos.size(); ++i) {
    f << i + 1 << " 1 " << diameter << ' ' << density << ' ' << g17(pos[i][0]) << ' '
      << g17(pos[i][1]) << ' ' << g17(pos[i][2]) << '\n';
  }
  if (!f) throw std::runtime_error("cannot write " + file.string());
}

void write_input(const std::filesystem::path& file, const tilth::bench::DenseBedParams& p,
                 const Options& o) {
  const int settle = o.settle_steps >= 0 ? o.settle_steps : p.settle_steps;
  const int timed = o.timed_steps >= 0 ? o.timed_steps : p.timed_steps;
  const std::string model = "model hertz tangential history rolling_friction cdt";
  const std::string e = g17(p.youngs_modulus());
  const std::string nu = g17(p.poisson);
  const std::string rest = g17(p.restitution);
  const std::string mu = g17(p.friction);
  const std::string mu_r = g17(p.rolling_friction);
  // Why the factor 2: LIGGGHTS 3.8 rolling_model_cdt.h uses the lever R* = R_i R_j/(R_i+R_j)
  // (= R/2 for equal spheres) between particles but R_i against walls, whereas tilth (and
  // EDEM) use each body's own radius R_i. Doubling mu_r for particle-particle contacts of
  // this monodisperse bed gives LIGGGHTS the same torque mu_r R |F_n| as tilth.
  const std::string mu_r_pp = o.literal_rolling ? mu_r : g17(2.0 * p.rolling_friction);
  const std::string rolling_comment =
      o.literal_rolling ? "# Rolling friction as given for all contacts (--literal-rolling).\n"
                        : "# Rolling friction: LIGGGHTS's cdt lever is R* = R/2 between equal "
                          "spheres (R against\n"
                          "# walls); particle-particle mu_r is doubled so the torque is mu_r R "
                          "|F_n| as in tilth.\n";
  // peratomtypepair matrix of 2 types: 11 12 21 22 (22 = wall-wall, never used).
  const auto pair2 = [](const std::string& pp, const std::string& pw) {
    return pp + ' ' + pw + ' ' + pw + ' ' + pw;
  };
  std::ofstream f(file);
  f << "# LIGGGHTS 3.8 input of tilth's dense-bed benchmark; generated by\n"
       "# tools/bench/peer/dense_bed_liggghts_input.cpp, do not edit.\n"
    << "# " << p.count() << " spheres r = " << g17(p.radius) << " m, " << settle
    << " settling steps, then " << timed << " timed steps.\n"
    << "units           si\n"
       "atom_style      sphere\n"
       "atom_modify     map array\n"
       "boundary        f f f\n"
       "newton          off\n"
       "communicate     single vel yes\n"
       "# E = 2 G (1 + nu) is below LIGGGHTS's 5e6 Pa floor for SI units.\n"
       "soft_particles  yes\n"
       "read_data       dense_bed.data\n"
    << "neighbor        " << g17(o.skin_radii * p.radius) << " bin\n"
    << "neigh_modify    delay 0\n\n"
    << "# M1 soil-soil parameters. Type 1: particles; type 2: the walls, same material.\n"
    << "fix m1 all property/global youngsModulus peratomtype " << e << ' ' << e << '\n'
    << "fix m2 all property/global poissonsRatio peratomtype " << nu << ' ' << nu << '\n'
    << "fix m3 all property/global coefficientRestitution peratomtypepair 2 " << pair2(rest, rest)
    << '\n'
    << "fix m4 all property/global coefficientFriction peratomtypepair 2 " << pair2(mu, mu) << '\n'
    << rolling_comment << "fix m5 all property/global coefficientRollingFriction peratomtypepair 2 "
    << pair2(mu_r_pp, mu_r) << "\n\n"
    << "# Hertz normal (damping from e, beta = ln e / sqrt(ln^2 e + pi^2)), Mindlin tangential\n"
       "# stiffness with history capped by Coulomb, constant directional torque rolling friction.\n"
    << "pair_style gran " << model << '\n'
    << "pair_coeff * *\n"
    << "timestep " << g17(p.dt) << '\n'
    << "fix gravi all gravity " << g17(p.gravity) << " vector 0.0 0.0 -1.0\n\n"
    << "# Box walls: floor and four side planes (open top).\n"
    << "fix wz0 all wall/gran " << model << " primitive type 2 zplane 0.0\n"
    << "fix wx0 all wall/gran " << model << " primitive type 2 xplane 0.0\n"
    << "fix wx1 all wall/gran " << model << " primitive type 2 xplane " << g17(p.box_x) << '\n'
    << "fix wy0 all wall/gran " << model << " primitive type 2 yplane 0.0\n"
    << "fix wy1 all wall/gran " << model << " primitive type 2 yplane " << g17(p.box_y) << "\n\n"
    << "fix integr all nve/sphere\n\n"
    << "# Diagnostics: translational (ke) and rotational kinetic energy (J), extent of the bed,\n"
       "# fastest particle; atoms lost through the fixed boundaries are reported, not fatal.\n"
       "compute rke all erotate/sphere\n"
       "compute lo all reduce min x y z\n"
       "compute hi all reduce max x y z\n"
       "variable vmag atom sqrt(vx*vx+vy*vy+vz*vz)\n"
       "compute vmax all reduce max v_vmag\n"
       "thermo_style custom step atoms ke c_rke c_vmax c_lo[1] c_hi[1] c_lo[2] c_hi[2] c_lo[3] "
       "c_hi[3] cpu\n"
       "thermo_modify lost warn norm no flush yes\n"
    << "thermo " << o.thermo_every << "\n\n"
    << "# Settling (not timed), then the timed run: its 'Loop time' line is the benchmark.\n"
    << "run " << settle << '\n'
    << "run " << timed << '\n';
  if (!f) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  const tilth::bench::DenseBedParams p;
  try {
    std::filesystem::create_directories(o.out_dir);
    write_data(o.out_dir / "dense_bed.data", p);
    write_input(o.out_dir / "in.dense_bed", p, o);
  } catch (const std::exception& e) {
    std::cerr << "dense_bed_liggghts_input: " << e.what() << '\n';
    return 1;
  }
  std::cout << "wrote " << (o.out_dir / "dense_bed.data").string() << " (" << p.count()
            << " spheres) and " << (o.out_dir / "in.dense_bed").string() << '\n';
  return 0;
}
