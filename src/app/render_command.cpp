// tilth render STATE_FILE: a still image of a saved bed (bed file), without a scene.
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "app/commands.h"
#include "couple/frame_probe.h"
#include "dem/bed/bed.h"
#include "render/renderer.h"

namespace tilth::app {

namespace {

// "nx,ny,nz,lo,hi" (m) -> Slab; e.g. "0,1,0,0.15,0.25" keeps 0.15 <= y <= 0.25.
render::Slab parse_slab(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(part, &used));
      if (used != part.size()) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      throw InputError({"--slab " + text, 0, 0},
                       fmt::format("'{}' is not a number (expected nx,ny,nz,lo,hi in m)", part));
    }
  }
  if (v.size() != 5 || std::hypot(v[0], v[1], v[2]) < 1e-12 || v[4] <= v[3])
    throw InputError({"--slab " + text, 0, 0},
                     "expected nx,ny,nz,lo,hi with a non-zero normal and lo < hi");
  return render::Slab{Vec3(v[0], v[1], v[2]), v[3], v[4]};
}

}  // namespace

int render_command(const RenderOptions& opt) {
  if (opt.width < 16 || opt.height < 16 || opt.width > 8192 || opt.height > 8192)
    throw InputError({"--width/--height", 0, 0}, "image size must be 16 .. 8192 pixels");
  render::CameraPreset preset;
  try {
    preset = render::parse_camera_preset(opt.camera.c_str());
  } catch (const std::exception&) {
    throw InputError({"--camera " + opt.camera, 0, 0}, "expected side, top, iso or follow");
  }
  if (opt.color != "material" && opt.color != "speed" && opt.color != "layer" &&
      opt.color != "kind" && opt.color != "liquid")
    throw InputError({"--color " + opt.color, 0, 0},
                     "expected material, kind, speed, layer or liquid (a bed file carries no "
                     "bonds)");
  dem::State bed = dem::load_bed(opt.state);
  if (opt.color == "liquid" && bed.liquid.size() != bed.n)
    throw InputError({opt.state, 0, 0},
                     "--color liquid: this bed file holds no liquid (save it from a run with "
                     "bed.liquid, e.g. output.snapshots)");
  render::Frame f;
  f.width = opt.width;
  f.height = opt.height;
  couple::ParticleColouring colouring;
  std::vector<std::string> names;
  int materials = 0;
  for (std::size_t i = 0; i < bed.n; ++i)
    materials = std::max(materials, static_cast<int>(bed.material[i]) + 1);
  // A bed file stores material indices, not names: the scene that made it has those.
  for (int m = 0; m < materials; ++m) names.push_back(fmt::format("material {}", m));
  if (!opt.start.empty()) {
    if (opt.color != "layer")
      throw InputError({"--start " + opt.start, 0, 0}, "--start goes with --color layer");
    // The layers each particle started in, from the run's first bed (by particle id).
    colouring.layers().remember(dem::load_bed(opt.start));
  }
  if (bed.n > 0) f.spheres.push_back(colouring.set(bed, opt.color, names));
  if (!opt.slab.empty()) f.slab = parse_slab(opt.slab);
  f.camera = render::camera_preset(preset, render::content_bounds(f),
                                   static_cast<double>(f.width) / f.height);
  f.overlay.text =
      fmt::format("{}\n{} particles, {}", opt.state, bed.n, render::time_label(bed.time));
  render::Renderer renderer;
  renderer.render_png(f, opt.output);
  fmt::print("tilth render: {} particles from {} -> {} ({} x {})\n", bed.n, opt.state, opt.output,
             f.width, f.height);
  return kExitOk;
}

}  // namespace tilth::app
