// The tilth program's subcommands; main.cpp only parses the command line and maps
// exceptions to exit codes.
#pragma once

#include <string>
#include <vector>

#include "scene/document.h"

namespace tilth::app {

struct RunOptions {
  std::string scene;
  std::string out;    // empty: out/<scene name>
  double end = -1.0;  // s; < 0: the scene's time.end
  std::vector<scene::Override> overrides;
  int threads = 0;     // 0: all cores
  std::string resume;  // a run's output folder to continue from its latest checkpoint
};

// tilth render STATE_FILE -o image.png [--camera] [--color] [--slab] [--width] [--height]
struct RenderOptions {
  std::string state;
  std::string output = "bed.png";
  std::string camera = "iso";
  std::string color = "material";
  std::string slab;   // "nx,ny,nz,lo,hi" (m), empty: everything
  std::string start;  // --color layer: the bed the layers are taken from (empty: this one)
  int width = 1280, height = 720;
};

// tilth study STUDY.yaml [--jobs N] [--out DIR]
struct StudyOptions {
  std::string file;
  int jobs = 1;
  std::string out;    // empty: out/studies/<study name>
  bool plan = false;  // check the study and list its runs; run nothing
};

// tilth export BED.tbed|OUT [-o PATH]
struct ExportOptions {
  std::string input;   // a bed file, or a run's output folder (its snapshots/)
  std::string output;  // empty: BED.vtp, or OUT/paraview_snapshots/
};

// tilth report OUT: OUT/report.html from a run's or a study's outputs
struct ReportOptions {
  std::string folder;
};

// tilth photo-index IMAGE: the mixing index of a photographed frame (app/photo_command.cpp)
struct PhotoIndexOptions {
  std::string image;
  std::string corners;    // "x1,y1,...,x4,y4" px, clockwise from the frame's top left
  std::string marks;      // mask image: non-black pixels mark stained regions
  std::string hsv, lab;   // instead of marks: "h0,s0,v0,h1,s1,v1" and "a0,b0,a1,b1" (8-bit)
  std::string rectified;  // optional: write the rectified frame here
  std::string mask_out;   // optional: write the wet mask here
};

int run_command(const RunOptions& options);
int photo_index_command(const PhotoIndexOptions& options);
int export_command(const ExportOptions& options);
int report_command(const ReportOptions& options);
int study_command(const StudyOptions& options);
int render_command(const RenderOptions& options);
int check_command(const RunOptions& options);
int prepare_command(const RunOptions& options);

// "key=value" -> Override; throws InputError naming the option on a malformed one.
scene::Override parse_override(const std::string& text);

}  // namespace tilth::app
