#include "couple/frame_probe.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include <fmt/format.h>

namespace tilth::couple {

namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;
}  // namespace

FrameProbe::FrameProbe(const model::Model& model, const scene::FramesSpec& spec, std::string folder)
    : model_(model),
      spec_(spec),
      folder_(std::move(folder)),
      renderer_(std::make_unique<render::Renderer>()) {
  std::filesystem::create_directories(folder_);
}

render::SphereSet ParticleColouring::set(const dem::State& bed, const std::string& color,
                                         const std::vector<std::string>& material_names,
                                         const dem::Bonds* bonds,
                                         const std::vector<std::string>& template_names) {
  const std::size_t n = bed.n;
  render::SphereSet s;
  s.x = std::span<const double>(bed.x.data(), n);
  s.y = std::span<const double>(bed.y.data(), n);
  s.z = std::span<const double>(bed.z.data(), n);
  s.radius = std::span<const double>(bed.radius.data(), n);
  scalar_.resize(n);
  if (color == "speed") {
    for (std::size_t i = 0; i < n; ++i)
      scalar_[i] = std::sqrt(bed.vx[i] * bed.vx[i] + bed.vy[i] * bed.vy[i] + bed.vz[i] * bed.vz[i]);
    s.map = render::ColourMap::viridis;
    s.label = "speed [m/s]";
  } else if (color == "bond") {
    // Intact bonds per particle: a broken straw shows its cut as a band of fewer bonds.
    const std::vector<std::int32_t> count = bond_counts(bed, bonds);
    double most = 1.0;
    for (std::size_t i = 0; i < n; ++i) {
      scalar_[i] = count[i];
      most = std::max(most, scalar_[i]);
    }
    s.map = render::ColourMap::viridis;
    s.scalar_min = 0.0;
    s.scalar_max = most;
    s.label = "intact bonds per particle";
  } else if (color == "liquid") {
    // Liquid content (mass fraction); droplets (all liquid) show at the top of the scale.
    const bool wet = bed.liquid.size() == n;
    for (std::size_t i = 0; i < n; ++i) scalar_[i] = wet ? bed.liquid[i] / bed.mass[i] : 0.0;
    s.map = render::ColourMap::viridis;
    s.scalar_min = 0.0;
    s.scalar_max = 0.3;  // just above the SPEC M1 saturation (0.286)
    s.label = "liquid content [-]";
  } else if (color == "layer") {
    // The layer each particle started in: heights remembered by id at the first frame.
    layers_.remember(bed);
    for (std::size_t i = 0; i < n; ++i) scalar_[i] = layers_.layer(bed, i);
    s.map = render::ColourMap::categorical;
    s.scalar_min = 0.0;
    s.scalar_max = StartLayers::kDeepest;
    s.label = "start layer";
    s.category_names = {"0-50 mm", "50-100 mm", "100-150 mm", "deeper"};
  } else if (color == "kind" && !bed.body.empty()) {
    const std::vector<std::int32_t> kind = particle_kinds(bed, material_names.size());
    for (std::size_t i = 0; i < n; ++i) scalar_[i] = kind[i];
    s.map = render::ColourMap::categorical;
    s.label = "kind";
    s.category_names = material_names;
    const std::size_t templates = clump_template_count(bed);
    for (std::size_t k = 0; k < templates; ++k)
      s.category_names.push_back(k < template_names.size()
                                     ? fmt::format("{} clumps", template_names[k])
                                     : fmt::format("clump template {}", k));
  } else {
    // material, or kind without clumps: every particle kind is then one material.
    for (std::size_t i = 0; i < n; ++i) scalar_[i] = bed.material[i];
    s.map = render::ColourMap::categorical;
    s.label = "material";
    s.category_names = material_names;
  }
  s.scalar = scalar_;
  return s;
}

render::Frame FrameProbe::build(const mbd::Multibody* machine, const dem::State* bed, double time,
                                const dem::Bonds* bonds) {
  render::Frame f;
  f.width = spec_.width;
  f.height = spec_.height;
  if (machine) {
    const model::Machine& mc = model_.machine;
    for (std::size_t l = 0; l < mc.links.size(); ++l) {
      Iso3 pose = machine->link_state(static_cast<int>(l)).pose;
      // Visual geometry if the URDF has it, else what collides.
      const auto& geoms = mc.links[l].visual.empty() ? mc.links[l].collision : mc.links[l].visual;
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
      Vec3 c = machine->link_state(mc.root).pose.translation();
      render::BoxOutline ground;
      double h = model_.scene.ground->height;
      ground.lo = Vec3(c.x() - 1.5, c.y() - 1.0, h - 0.02);
      ground.hi = Vec3(c.x() + 1.5, c.y() + 1.0, h);
      ground.face_alpha = 0.25;
      ground.colour = {120, 95, 70};
      f.boxes.push_back(ground);
    }
  }
  if (bed && bed->n > 0) {
    std::vector<std::string> names;
    for (const auto& m : model_.bed->dem->materials()) names.push_back(m.name);
    std::vector<std::string> templates;
    for (const auto& t : model_.bed->dem->templates()) templates.push_back(t.name);
    f.spheres.push_back(colouring_.set(*bed, spec_.color, names, bonds, templates));
    const scene::BedSpec& b = model_.bed->spec;
    render::BoxOutline bin;
    bin.lo = b.bin_lo;
    bin.hi = b.bin_hi;
    f.boxes.push_back(bin);
  }
  const double aspect = static_cast<double>(f.width) / f.height;
  if (spec_.camera == "explicit") {
    f.camera.eye = spec_.eye;
    f.camera.target = spec_.target;
    f.camera.up = spec_.up;
    f.camera.fov_y_deg = spec_.fov * kDeg;
  } else {
    render::Aabb box = render::content_bounds(f);
    // Follow the machine when there is one (the bin would make it tiny), else the bed.
    Vec3 target = box.centre();
    if (machine && spec_.camera == "follow") {
      render::Frame only_machine;
      only_machine.meshes = f.meshes;
      render::Aabb mbox = render::content_bounds(only_machine);
      box = mbox;
      target = mbox.centre();
    }
    f.camera = render::camera_preset(render::parse_camera_preset(spec_.camera.c_str()), box, aspect,
                                     target, render::PresetAxes{}, spec_.fov * kDeg);
  }
  if (spec_.slab) f.slab = render::Slab{spec_.slab_normal, (*spec_.slab)[0], (*spec_.slab)[1]};
  f.overlay.text = fmt::format("{}\n{}", model_.scene.name, render::time_label(time));
  return f;
}

void FrameProbe::write(const mbd::Multibody* machine, const dem::State* bed, double time,
                       long index, const dem::Bonds* bonds) {
  renderer_->render_png(build(machine, bed, time, bonds),
                        std::filesystem::path(folder_) / fmt::format("{:06d}.png", index));
  ++written_;
}

void FrameProbe::write_state(ByteWriter& out) const {
  out.put(written_);
  colouring_.layers().write_state(out);
}

void FrameProbe::read_state(ByteReader& in) {
  written_ = in.get<int>();
  colouring_.layers().read_state(in);
}

}  // namespace tilth::couple
