// What every tilth fuzz harness shares: the input as a file (the readers take paths), and
// the rule that an input may be refused only with tilth::InputError (a located message,
// exit 2). Any other exception is what `tilth` would report as an internal error (exit 1):
// the harness aborts on it, so libFuzzer keeps the input as a crash.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"

namespace tilth::fuzz {

// DIR/input.EXT in a folder of this process's own, rewritten for each input.
inline std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& ext,
                               const std::filesystem::path& dir = {}) {
  static const std::filesystem::path own =
      std::filesystem::temp_directory_path() / ("tilth_fuzz_" + std::to_string(getpid()));
  const std::filesystem::path folder = dir.empty() ? own : dir;
  std::filesystem::create_directories(folder);
  const std::string path = (folder / ("input" + ext)).string();
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

// Runs `read`; InputError is a refusal, anything else a finding.
template <class F>
void expect_refusal_at_most(F&& read) {
  try {
    read();
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tilth fuzz: not an InputError: %s\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "tilth fuzz: a non-standard exception escaped\n");
    std::abort();
  }
}

}  // namespace tilth::fuzz
