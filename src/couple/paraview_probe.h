// The run as a ParaView time series: DIR/paraview/particles_NNNNNN.vtp (the bed, one point
// per sphere with its fields) and machine_NNNNNN.vtp (every link's mesh at its pose), the
// collections particles.pvd and machine.pvd, and tilth.pvsm, a state file for the common
// view (post/paraview_state.h). A part the scene lacks is an empty series, so that the one
// state file serves every scene.
#pragma once

#include <string>
#include <vector>

#include "core/byte_io.h"
#include "couple/particle_fields.h"
#include "dem/bonds/bonds.h"
#include "dem/state.h"
#include "mbd/multibody.h"
#include "model/model.h"
#include "post/vtk_xml.h"

namespace tilth::couple {

// What the particle files carry besides position and radius (the scene decides).
struct ParticleFieldSet {
  std::vector<std::string> material_names;
  std::vector<std::string> template_names;  // clump templates; kinds follow the materials
  bool bonds = false;                       // bond_count (zeros until the bonds form)
  bool liquid = false;                      // liquid_content
};

// Point data: id, radius, velocity, material, start_layer; kind and clump_id with clumps,
// liquid_content with liquid, bond_count with bonds. Field data: material and kind names.
post::VtpPolyData particle_polydata(const dem::State& bed, const ParticleFieldSet& fields,
                                    const StartLayers& layers, const dem::Bonds* bonds);

// Every link's meshes (visual if it has them, else collision) in world coordinates, cell
// data `link` (index into the field data `link_names`). Primitive shapes are not written.
post::VtpPolyData machine_polydata(const model::Model& model, const mbd::Multibody& machine);

class ParaviewProbe {
 public:
  ParaviewProbe(const model::Model& model, std::string folder);
  // Writes the current state as entry `index` at `time` (either part may be absent).
  void write(const mbd::Multibody* machine, const dem::State* bed, double time, long index,
             const dem::Bonds* bonds = nullptr);
  int written() const { return written_; }
  // Checkpoints: entries written so far and the start heights; reading rewrites the .pvd.
  void write_state(ByteWriter& out) const;
  void read_state(ByteReader& in);

 private:
  // tilth.pvsm, after the first entries (with an empty series for a part the scene lacks).
  void write_state(const dem::State* bed, const post::VtpPolyData& mesh);

  const model::Model& model_;
  std::string folder_;
  ParticleFieldSet fields_;
  StartLayers layers_;
  post::PvdCollection particles_, machine_;
  int written_ = 0;
};

}  // namespace tilth::couple
