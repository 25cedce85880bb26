#include "couple/paraview_probe.h"

#include <filesystem>

#include <fmt/format.h>

#include "post/paraview_state.h"

namespace tilth::couple {

post::VtpPolyData particle_polydata(const dem::State& bed, const ParticleFieldSet& fields,
                                    const StartLayers& layers, const dem::Bonds* bonds) {
  const std::size_t n = bed.n;
  post::VtpPolyData d;
  d.vertex_per_point = true;
  d.points.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    d.points[3 * i] = bed.x[i];
    d.points[3 * i + 1] = bed.y[i];
    d.points[3 * i + 2] = bed.z[i];
  }
  post::VtpArray& id = d.add_point_ints("id");
  for (std::size_t i = 0; i < n; ++i) id.ints.push_back(static_cast<std::int32_t>(bed.id[i]));
  d.add_point_reals("radius").reals.assign(bed.radius.begin(),
                                           bed.radius.begin() + static_cast<long>(n));
  post::VtpArray& v = d.add_point_reals("velocity", 3);
  for (std::size_t i = 0; i < n; ++i)
    v.reals.insert(v.reals.end(), {bed.vx[i], bed.vy[i], bed.vz[i]});
  post::VtpArray& material = d.add_point_ints("material");
  for (std::size_t i = 0; i < n; ++i) material.ints.push_back(bed.material[i]);
  post::VtpArray& layer = d.add_point_ints("start_layer");
  for (std::size_t i = 0; i < n; ++i) layer.ints.push_back(layers.layer(bed, i));
  d.field_strings.push_back({"material_names", fields.material_names});
  if (!fields.template_names.empty()) {
    d.add_point_ints("kind").ints = particle_kinds(bed, fields.material_names.size());
    post::VtpArray& clump = d.add_point_ints("clump_id");
    for (std::size_t i = 0; i < n; ++i)
      clump.ints.push_back(bed.is_member(i) ? static_cast<std::int32_t>(bed.body[i]) : -1);
    std::vector<std::string> kinds = fields.material_names;
    for (const std::string& t : fields.template_names) kinds.push_back(t + " clumps");
    d.field_strings.push_back({"kind_names", kinds});
  }
  if (fields.liquid) {
    post::VtpArray& liquid = d.add_point_reals("liquid_content");
    // Mass fraction, as the frames colour it (droplets read 1).
    for (std::size_t i = 0; i < n; ++i) liquid.reals.push_back(bed.liquid[i] / bed.mass[i]);
  }
  if (fields.bonds) d.add_point_ints("bond_count").ints = bond_counts(bed, bonds);
  return d;
}

post::VtpPolyData machine_polydata(const model::Model& model, const mbd::Multibody& machine) {
  post::VtpPolyData d;
  post::VtpArray& link_of = d.cell_data.emplace_back();
  link_of.name = "link";
  link_of.integer = true;
  std::vector<std::string> names;
  const model::Machine& mc = model.machine;
  for (std::size_t l = 0; l < mc.links.size(); ++l) {
    names.push_back(mc.links[l].name);
    const Iso3 pose = machine.link_state(static_cast<int>(l)).pose;
    const auto& geoms = mc.links[l].visual.empty() ? mc.links[l].collision : mc.links[l].visual;
    for (const model::Geometry& g : geoms) {
      if (g.kind != model::Geometry::Kind::kMesh) continue;
      const Iso3 to_world = pose * g.origin;
      const auto first = static_cast<std::int32_t>(d.point_count());
      for (const Vec3& p : g.mesh->vertices) {
        const Vec3 w = to_world * p;
        d.points.insert(d.points.end(), {w.x(), w.y(), w.z()});
      }
      for (const auto& t : g.mesh->triangles) {
        d.triangles.insert(d.triangles.end(), {first + t[0], first + t[1], first + t[2]});
        link_of.ints.push_back(static_cast<std::int32_t>(l));
      }
    }
  }
  d.field_strings.push_back({"link_names", names});
  return d;
}

ParaviewProbe::ParaviewProbe(const model::Model& model, std::string folder)
    : model_(model),
      folder_(std::move(folder)),
      particles_(folder_ + "/particles.pvd"),
      machine_(folder_ + "/machine.pvd") {
  std::filesystem::create_directories(folder_);
  if (model.bed) {
    for (const auto& m : model.bed->dem->materials()) fields_.material_names.push_back(m.name);
    for (const auto& t : model.bed->dem->templates()) fields_.template_names.push_back(t.name);
    fields_.bonds = model.bed->bonds.has_value();
    fields_.liquid = model.bed->dem->spec().liquid.has_value();
  }
}

void ParaviewProbe::write(const mbd::Multibody* machine, const dem::State* bed, double time,
                          long index, const dem::Bonds* bonds) {
  if (bed) {
    layers_.remember(*bed);
    const std::string name = fmt::format("particles_{:06d}.vtp", index);
    post::write_vtp(folder_ + "/" + name, particle_polydata(*bed, fields_, layers_, bonds));
    particles_.add(time, name);
  }
  post::VtpPolyData mesh;
  if (machine) {
    mesh = machine_polydata(model_, *machine);
    const std::string name = fmt::format("machine_{:06d}.vtp", index);
    post::write_vtp(folder_ + "/" + name, mesh);
    machine_.add(time, name);
  }
  if (written_ == 0) write_state(bed, mesh);
  ++written_;
}

void ParaviewProbe::write_state(const dem::State* bed, const post::VtpPolyData& mesh) {
  // The state file opens both collections: a part the scene lacks gets an empty one.
  if (!bed) {
    dem::State none;
    post::write_vtp(folder_ + "/particles_empty.vtp",
                    particle_polydata(none, fields_, layers_, nullptr));
    particles_.add(0.0, "particles_empty.vtp");
  }
  if (mesh.points.empty() && machine_.size() == 0) {
    post::write_vtp(folder_ + "/machine_empty.vtp", mesh);
    machine_.add(0.0, "machine_empty.vtp");
  }
  // The view holds the bin and the machine as it starts.
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  if (model_.bed) {
    lo = model_.bed->spec.bin_lo;
    hi = model_.bed->spec.bin_hi;
  }
  for (std::size_t i = 0; i < mesh.point_count(); ++i) {
    const Vec3 p(mesh.points[3 * i], mesh.points[3 * i + 1], mesh.points[3 * i + 2]);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (lo.x() > hi.x()) lo = -(hi = Vec3::Constant(0.5));  // nothing to see: a unit box
  post::write_paraview_state(folder_, lo, hi);
}

void ParaviewProbe::write_state(ByteWriter& out) const {
  out.put(written_);
  layers_.write_state(out);
  particles_.write_state(out);
  machine_.write_state(out);
}

void ParaviewProbe::read_state(ByteReader& in) {
  written_ = in.get<int>();
  layers_.read_state(in);
  particles_.read_state(in);
  machine_.read_state(in);
}

}  // namespace tilth::couple
