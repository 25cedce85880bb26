// Test support: write scenes and URDFs to a fresh temporary folder and compile them, so a
// test states its whole set-up inline.
#pragma once

#include <filesystem>
#include <string>

#include "model/model.h"

namespace tilth::testing {

class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }
  // Writes `text` to `name` inside the folder; returns the full path.
  std::string write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

// SPEC M1 soil and steel with their pairs: the materials: and pairs: keys of a bed section
// (two-space indent, ends with a newline), shared by the tests' inline scenes.
extern const std::string kM1SoilAndSteel;

// The head of a bed section with SPEC M1's soil, liquid agent (material `liquid`) and steel
// and their pairs, at SPEC M1's 2.5e-4 s and max_overlap 0.5 ("bed:" to the pairs; the
// caller adds bin, fill and liquid). A function: a global string here would be read by other
// files' globals before it is made.
std::string m1_wet_bed_head();
// The head of a bed section with SPEC M1's soil, straw and steel, their pairs and a straw
// template `straw` (5 spheres of 10 mm, 100 mm long), at 1.25e-4 s ("bed:" to the template;
// the caller adds bin, fill and strew). Why half SPEC M1's step: 2.5e-4 s is 65 % of the
// straw's Rayleigh time (3.8e-4 s) and is refused.
std::string m1_straw_bed_head();

// The repository root (for models/, meshes/, scenes/).
std::string source_dir();

// scenes/m3_straw_bending.yaml made a small bonded beam (41 rings of 6 spheres of r 1 mm,
// 82 mm long, the nose down 1.2 mm: it touches after 0.1 mm), followed by `more`.
model::Model compile_m3_small_beam(const std::vector<scene::Override>& more);

// Parses and compiles a scene file.
model::Model compile_scene(const std::string& path,
                           const std::vector<scene::Override>& overrides = {});

}  // namespace tilth::testing
