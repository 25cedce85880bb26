// tilth: simulates agricultural implements working a bed of soil, straw and additives.
#include <omp.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "api/version.h"
#include "app/commands.h"
#include "core/error.h"

int main(int argc, char** argv) {
  using namespace tilth;
  // Why: spinning OpenMP threads lose half the speed (or far more) whenever the cores are
  // shared; libgomp reads its wait policy before main, so set it and start again once.
  if (!std::getenv("OMP_WAIT_POLICY")) {
    setenv("OMP_WAIT_POLICY", "passive", 1);
    execv("/proc/self/exe", argv);
    // execv only returns on failure: carry on with the default policy.
  }
  CLI::App cli{"tilth: agricultural implements in soil, straw and additives (Bullet + DEM)"};
  cli.set_version_flag("--version", std::string("tilth ") + api::kVersion);
  cli.require_subcommand(1);

  // Option checks that say in words what is allowed (CLI11's range check prints DBL_MAX).
  const CLI::Validator positive_seconds(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != 0) return "expected a time in seconds, e.g. 0.5";
        return std::isfinite(v) && v > 0.0 ? "" : "must be a time above 0 s, e.g. 0.5";
      },
      "SECONDS > 0");
  const CLI::Validator thread_count(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const long v = std::strtol(text.c_str(), &end, 10);
        if (end == text.c_str() || *end != 0 || v < 0)
          return "must be a whole number of threads, 1 or more, or 0 for one per core";
        return "";
      },
      "N >= 0");
  const std::string kThreadsHelp =
      fmt::format("worker threads; 0 (the default) means one per core ({} on this machine)",
                  omp_get_num_procs());
  app::RunOptions opt;
  std::vector<std::string> sets;
  auto add_scene_options = [&](CLI::App* sub) {
    sub->add_option("SCENE", opt.scene, "scene file (YAML)")->required();
    sub->add_option(
        "--set", sets,
        "override a value: NAME=VALUE sets a scene parameter, dotted.path=VALUE any other "
        "value (e.g. --set machine.drives.crank.speed=150rpm)");
  };
  CLI::App* run = cli.add_subcommand("run", "run a scene, writing log.csv and summary.json");
  add_scene_options(run);
  run->add_option("--out", opt.out, "output folder (default out/<scene name>)");
  run->add_option("--resume", opt.resume,
                  "continue the run in this output folder from its latest checkpoint (the same "
                  "scene and --set; --end may go further)");
  run->add_option("--end", opt.end, "simulated time to stop at, s (default: the scene's time.end)")
      ->check(positive_seconds);
  run->add_option("--threads", opt.threads, kThreadsHelp)->check(thread_count);
  CLI::App* prepare =
      cli.add_subcommand("prepare", "fill and settle the scene's bed and save it to bed.file");
  add_scene_options(prepare);
  prepare->add_option("--threads", opt.threads, kThreadsHelp)->check(thread_count);
  app::RenderOptions ropt;
  CLI::App* render = cli.add_subcommand("render", "draw a saved bed (bed file) to a PNG image");
  render->add_option("STATE_FILE", ropt.state, "bed file written by tilth prepare or tilth run")
      ->required();
  render->add_option("-o,--output", ropt.output, "PNG file to write (default bed.png)");
  render->add_option("--camera", ropt.camera, "side, top, iso (default) or follow");
  render->add_option("--color", ropt.color, "material (default), kind, speed or layer");
  render->add_option("--slab", ropt.slab, "cut-away: nx,ny,nz,lo,hi in m, e.g. 0,1,0,0.15,0.25");
  render->add_option("--start", ropt.start,
                     "with --color layer: the bed file the start layers are taken from (a "
                     "run's starting bed; default: STATE_FILE itself)");
  render->add_option("--width", ropt.width, "image width in pixels (default 1280)");
  render->add_option("--height", ropt.height, "image height in pixels (default 720)");
  CLI::App* check =
      cli.add_subcommand("check", "validate a scene and print what the run will hold and cost");
  add_scene_options(check);
  app::ExportOptions eopt;
  CLI::App* export_cmd =
      cli.add_subcommand("export", "write a bed file, or a run's bed snapshots, as ParaView files");
  export_cmd->add_option("INPUT", eopt.input, "bed file (.tbed), or a run's output folder")
      ->required();
  export_cmd->add_option(
      "-o,--output", eopt.output,
      "file (.vtp) or folder to write (default BED.vtp, OUT/paraview_snapshots)");
  app::ReportOptions repopt;
  CLI::App* report =
      cli.add_subcommand("report", "write OUT/report.html for a run's or a study's output folder");
  report->add_option("OUT", repopt.folder, "output folder of tilth run or tilth study")->required();
  app::StudyOptions sopt;
  CLI::App* study = cli.add_subcommand(
      "study", "run a study (settings varied over runs of a scene) and report its trade-offs");
  study->add_option("STUDY", sopt.file, "study file (YAML, docs/studies.md)")->required();
  study->add_option("--jobs", sopt.jobs, "runs at a time (default 1); each gets the cores / jobs")
      ->check(CLI::Range(1, 256));
  study->add_option("--out", sopt.out, "output folder (default out/studies/<study name>)");
  study->add_flag("--plan", sopt.plan,
                  "check the study against its scene and list its runs, without running them");

  app::PhotoIndexOptions popt;
  CLI::App* photo = cli.add_subcommand(
      "photo-index", "the mixing index of a photographed sampling frame (JSON on stdout)");
  photo->add_option("IMAGE", popt.image, "photo of the frame on the worked ground")->required();
  photo
      ->add_option("--corners", popt.corners,
                   "x1,y1,...,x4,y4: the frame's inner corners in px, clockwise from top left")
      ->required();
  photo->add_option("--marks", popt.marks,
                    "mask image, non-black where stained regions are marked");
  photo->add_option("--hsv", popt.hsv, "instead of --marks: h0,s0,v0,h1,s1,v1 (OpenCV 8-bit)");
  photo->add_option("--lab", popt.lab, "with --hsv: a0,b0,a1,b1 (OpenCV 8-bit, 128 neutral)");
  photo->add_option("--rectified", popt.rectified, "write the rectified 1475 x 340 px frame here");
  photo->add_option("--mask-out", popt.mask_out, "write the wet mask (white = wet) here");

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = cli.exit(e);
    // CLI11 returns 0 for --help and --version; every real parse error is bad input.
    return code == 0 ? kExitOk : kExitBadInput;
  }
  try {
    for (const std::string& s : sets) opt.overrides.push_back(app::parse_override(s));
    if (run->parsed()) return app::run_command(opt);
    if (prepare->parsed()) return app::prepare_command(opt);
    if (render->parsed()) return app::render_command(ropt);
    if (study->parsed()) return app::study_command(sopt);
    if (export_cmd->parsed()) return app::export_command(eopt);
    if (report->parsed()) return app::report_command(repopt);
    if (photo->parsed()) return app::photo_index_command(popt);
    return app::check_command(opt);
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  } catch (const NumericalError& e) {
    std::cerr << "tilth: " << e.what() << '\n';
    return kExitNumerical;
  } catch (const OutputError& e) {
    std::cerr << "tilth: error: " << e.what() << '\n';
    return kExitOutput;
  } catch (const std::exception& e) {
    std::cerr << "tilth: error: " << e.what() << '\n';
    return 1;
  }
}
