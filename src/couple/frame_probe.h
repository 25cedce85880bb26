// Still images of a run: builds a render::Frame from the machine's posed link meshes (and,
// once a bed exists, its particles) and writes DIR/frames/NNNNNN.png.
#pragma once

#include <memory>
#include <string>

#include "mbd/multibody.h"
#include "model/model.h"
#include "render/renderer.h"

namespace tilth::couple {

class FrameProbe {
 public:
  FrameProbe(const model::Model& model, const scene::FramesSpec& spec, std::string folder);
  // Renders the current state as frame number `index`.
  void write(const mbd::Multibody& machine, long index);
  int written() const { return written_; }

 private:
  render::Frame build(const mbd::Multibody& machine) const;

  const model::Model& model_;
  scene::FramesSpec spec_;
  std::string folder_;
  std::unique_ptr<render::Renderer> renderer_;
  int written_ = 0;
};

}  // namespace tilth::couple
