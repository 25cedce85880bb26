#include "couple/frame_probe.h"

#include <filesystem>

#include <fmt/format.h>

namespace tilth::couple {

FrameProbe::FrameProbe(const model::Model& model, const scene::FramesSpec& spec, std::string folder)
    : model_(model),
      spec_(spec),
      folder_(std::move(folder)),
      renderer_(std::make_unique<render::Renderer>()) {
  std::filesystem::create_directories(folder_);
}

render::Frame FrameProbe::build(const mbd::Multibody& machine) const {
  render::Frame f;
  f.width = spec_.width;
  f.height = spec_.height;
  const model::Machine& mc = model_.machine;
  for (std::size_t l = 0; l < mc.links.size(); ++l) {
    Iso3 pose = machine.link_state(static_cast<int>(l)).pose;
    // Visual geometry if the URDF has it, else what collides.
    const std::vector<model::Geometry>& geoms =
        mc.links[l].visual.empty() ? mc.links[l].collision : mc.links[l].visual;
    for (const model::Geometry& g : geoms) {
      if (g.kind != model::Geometry::Kind::kMesh) continue;  // primitives are not drawn yet
      render::MeshInstance mi;
      mi.vertices = g.mesh->vertices;
      mi.triangles = g.mesh->triangles;
      mi.pose = pose * g.origin;
      f.meshes.push_back(mi);
    }
  }
  if (model_.scene.ground) {
    // The ground as a translucent slab under the machine's path.
    Vec3 c = machine.link_state(mc.root).pose.translation();
    render::BoxOutline ground;
    double h = model_.scene.ground->height;
    ground.lo = Vec3(c.x() - 1.5, c.y() - 1.0, h - 0.02);
    ground.hi = Vec3(c.x() + 1.5, c.y() + 1.0, h);
    ground.face_alpha = 0.25;
    ground.colour = {120, 95, 70};
    f.boxes.push_back(ground);
  }
  const double aspect = static_cast<double>(f.width) / f.height;
  if (spec_.camera == "explicit") {
    f.camera.eye = spec_.eye;
    f.camera.target = spec_.target;
    f.camera.up = spec_.up;
    f.camera.fov_y_deg = spec_.fov * 180.0 / 3.14159265358979323846;
  } else {
    render::Aabb box = render::content_bounds(f);
    // Follow the machine: its bounding box moves with it.
    Vec3 target = box.centre();
    f.camera = render::camera_preset(render::parse_camera_preset(spec_.camera.c_str()), box, aspect,
                                     target, render::PresetAxes{},
                                     spec_.fov * 180.0 / 3.14159265358979323846);
  }
  if (spec_.slab) f.slab = render::Slab{spec_.slab_normal, (*spec_.slab)[0], (*spec_.slab)[1]};
  f.overlay.text = fmt::format("{}\n{}", model_.scene.name, render::time_label(machine.time()));
  return f;
}

void FrameProbe::write(const mbd::Multibody& machine, long index) {
  renderer_->render_png(build(machine),
                        std::filesystem::path(folder_) / fmt::format("{:06d}.png", index));
  ++written_;
}

}  // namespace tilth::couple
