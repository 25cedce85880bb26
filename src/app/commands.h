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
  int threads = 0;  // 0: all cores
};

int run_command(const RunOptions& options);
int check_command(const RunOptions& options);
int prepare_command(const RunOptions& options);

// "key=value" -> Override; throws InputError naming the option on a malformed one.
scene::Override parse_override(const std::string& text);

}  // namespace tilth::app
