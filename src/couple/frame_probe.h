// Still images of a run: builds a render::Frame from the machine's posed link meshes and
// the bed's particles (coloured as the scene asks) and writes DIR/frames/NNNNNN.png.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/byte_io.h"
#include "couple/particle_fields.h"
#include "dem/bonds/bonds.h"
#include "dem/state.h"
#include "mbd/multibody.h"
#include "model/model.h"
#include "render/renderer.h"

namespace tilth::couple {

// Colours for a bed's particles by material, speed or the depth layer they started in
// (couple/particle_fields.h). Keeps the value buffer and the start heights.
class ParticleColouring {
 public:
  // The returned set refers to `bed` and to this object's buffer: both must outlive it.
  // `bonds`: for the colouring by bond state (intact bonds per particle); may be null.
  // `template_names`: the clump templates' (kind colours clump members by template, as
  // "NAME clumps"; a missing name reads "clump template k").
  render::SphereSet set(const dem::State& bed, const std::string& color,
                        const std::vector<std::string>& material_names,
                        const dem::Bonds* bonds = nullptr,
                        const std::vector<std::string>& template_names = {});
  StartLayers& layers() { return layers_; }
  const StartLayers& layers() const { return layers_; }

 private:
  std::vector<double> scalar_;
  StartLayers layers_;  // heights when first coloured
};

class FrameProbe {
 public:
  FrameProbe(const model::Model& model, const scene::FramesSpec& spec, std::string folder);
  // Renders the current state (either part may be absent) as frame number `index`.
  void write(const mbd::Multibody* machine, const dem::State* bed, double time, long index,
             const dem::Bonds* bonds = nullptr);
  int written() const { return written_; }
  // Checkpoints: frames written so far and the start heights of the colouring.
  void write_state(ByteWriter& out) const;
  void read_state(ByteReader& in);

 private:
  render::Frame build(const mbd::Multibody* machine, const dem::State* bed, double time,
                      const dem::Bonds* bonds);

  const model::Model& model_;
  scene::FramesSpec spec_;
  std::string folder_;
  std::unique_ptr<render::Renderer> renderer_;
  int written_ = 0;
  ParticleColouring colouring_;
};

}  // namespace tilth::couple
