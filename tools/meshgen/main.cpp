// tilth_meshgen: writes the committed M1, M2, M4 and rig STL parts and URDF files from their
// parametric source and prints the geometry report (docs/models/m1_tossing.md, rigs.md).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <string>

#include "bending_rig.h"
#include "core/error.h"
#include "m1_machine.h"
#include "m1_model.h"
#include "m2_blade_file.h"
#include "m2_rotor.h"
#include "m4_side_throw.h"
#include "rotary_rig.h"
#include "test_rigs.h"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  using namespace tilth::meshgen;
  std::string out, m2_blades;
  bool report = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else if (arg == "--m2-blades" && i + 1 < argc) {
      m2_blades = argv[++i];
    } else if (arg == "--report") {
      report = true;
    } else {
      std::cerr << "usage: tilth_meshgen --out REPO_ROOT [--report] [--m2-blades FILE]\n"
                   "  writes meshes/{m1_tossing,m1_machine,m2_rotor,m4_side_throw,rigs}/*.stl and "
                   "models/{m1_tossing,m1_machine,m2_rotor,m4_side_throw,rigs}/*.urdf "
                   "under REPO_ROOT;\n  --report prints the geometry figures;\n  "
                   "--m2-blades FILE takes M2's blades from FILE (tools/meshgen/m2_blades.yaml "
                   "holds SPEC's, the default).\n";
      return arg == "--help" ? 0 : 2;
    }
  }
  if (out.empty() && !report) {
    std::cerr << "tilth_meshgen: give --out REPO_ROOT and/or --report (see --help)\n";
    return 2;
  }
  try {
    // Read first: a blade file with no solution is refused before anything is written.
    const tilth::meshgen::M2Layout m2 =
        m2_blades.empty() ? M2Layout{} : read_m2_blade_file(m2_blades);
    if (!out.empty()) {
      auto files = generate_all();
      files.merge(generate_rigs());
      files.merge(generate_bending_rig());
      files.merge(generate_rotary_rig());
      files.merge(generate_m1_machine());
      files.merge(generate_m4_machine());
      files.merge(generate_m2_machine(m2));
      for (const auto& [rel, bytes] : files) {
        const fs::path path = fs::path(out) / rel;
        fs::create_directories(path.parent_path());
        std::ofstream f(path, std::ios::binary);
        f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        if (!f) {
          std::cerr << "tilth_meshgen: cannot write " << path << "\n";
          return 2;
        }
      }
    }
    if (report) {
      const double psi = solve_mount_angle(FourBar{}, -25.0 * std::numbers::pi / 180, 0.0);
      std::cout << report_text(build_unit(psi), "m1_unit (reference)") << "\n"
                << report_text(build_unit(0.0), "m1_unit_ad_vertical (psi = 0)") << "\n"
                << rigs_report_text(build_rigs()) << "\n"
                << m1_machine_report_text(build_m1_machine()) << "\n"
                << m4_machine_report_text(build_m4_machine()) << "\n"
                << m2_machine_report_text(build_m2_machine(M2Extent::whole, m2)) << "\n"
                << m2_machine_report_text(build_m2_machine(M2Extent::strip, m2));
    }
  } catch (const tilth::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "tilth_meshgen: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
