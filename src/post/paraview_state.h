// tilth.pvsm beside a ParaView series: the common view (particles as spheres sized by
// their radius and coloured by the layer they started in, the machine's meshes coloured
// by link), opened with `paraview --state=DIR/tilth.pvsm`. The state is a template made in
// ParaView by tools/paraview/make_state_template.py; this fills in paths and camera.
#pragma once

#include <string>

#include "core/vec.h"

namespace tilth::post {

// Writes FOLDER/tilth.pvsm for the collections FOLDER/particles.pvd and FOLDER/machine.pvd
// (both must exist), viewed from the side (-y) so that the box lo..hi fills the view.
// Absolute paths: the state opens from anywhere while the folder stays where it is.
void write_paraview_state(const std::string& folder, const Vec3& lo, const Vec3& hi);

}  // namespace tilth::post
