// Still images of a run: builds a render::Frame from the machine's posed link meshes and
// the bed's particles (coloured as the scene asks) and writes DIR/frames/NNNNNN.png.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dem/state.h"
#include "mbd/multibody.h"
#include "model/model.h"
#include "render/renderer.h"

namespace tilth::couple {

class FrameProbe {
 public:
  FrameProbe(const model::Model& model, const scene::FramesSpec& spec, std::string folder);
  // Renders the current state (either part may be absent) as frame number `index`.
  void write(const mbd::Multibody* machine, const dem::State* bed, double time, long index);
  int written() const { return written_; }

 private:
  render::Frame build(const mbd::Multibody* machine, const dem::State* bed, double time);

  const model::Model& model_;
  scene::FramesSpec spec_;
  std::string folder_;
  std::unique_ptr<render::Renderer> renderer_;
  int written_ = 0;
  std::vector<double> scalar_;   // per-particle colour value of the current frame
  std::vector<double> start_z_;  // m, by particle id: height in the first frame
  double start_surface_ = 0.0;   // m, top of the bed in the first frame
};

}  // namespace tilth::couple
