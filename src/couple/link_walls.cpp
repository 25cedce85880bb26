#include "couple/link_walls.h"

#include "dem/state_io.h"

#include <cstdint>
#include <stdexcept>

#include <fmt/format.h>

namespace tilth::couple {

namespace {

// All collision meshes of a link, in the link frame, as one DEM mesh.
std::shared_ptr<const dem::TriangleMesh> link_mesh(const model::Link& link) {
  std::vector<double> xyz;
  std::vector<std::uint32_t> tri;
  for (const model::Geometry& g : link.collision) {
    if (g.kind != model::Geometry::Kind::kMesh) continue;
    const auto base = static_cast<std::uint32_t>(xyz.size() / 3);
    for (const Vec3& v : g.mesh->vertices) {
      Vec3 p = g.origin * v;
      xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    }
    for (const auto& t : g.mesh->triangles)
      for (int k = 0; k < 3; ++k)
        tri.push_back(base + static_cast<std::uint32_t>(t[static_cast<std::size_t>(k)]));
  }
  return std::make_shared<const dem::TriangleMesh>(xyz, tri);
}

}  // namespace

LinkWalls::LinkWalls(const model::Model& model) : model_(model) {
  for (const model::CoupledLink& c : model.coupled) {
    const model::Link& link = model.machine.links[static_cast<std::size_t>(c.link)];
    walls_.add(link_mesh(link), c.material, link.com, fmt::format("link '{}'", link.name));
    links_.push_back(c.link);
  }
  start_.resize(links_.size());
  sum_.resize(links_.size());
  last_.resize(links_.size());
}

void LinkWalls::begin_interval(const mbd::Multibody& machine) {
  for (std::size_t i = 0; i < links_.size(); ++i) start_[i] = machine.link_state(links_[i]);
}

Iso3 pose_after(const mbd::LinkState& s, double tau) {
  // Constant twist about the centre of mass: c(t) = c0 + v tau, R(t) = exp(w tau) R0.
  Iso3 pose = s.pose;
  const double angle = s.w.norm() * tau;
  if (angle > 0.0) {
    Mat3 rot = Eigen::AngleAxisd(angle, s.w.normalized()).toRotationMatrix();
    pose.linear() = rot * s.pose.linear();
    pose.translation() = s.com + s.v * tau + rot * (s.pose.translation() - s.com);
  } else {
    pose.translation() += s.v * tau;
  }
  return pose;
}

void LinkWalls::place(double tau) {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const mbd::LinkState& s = start_[i];
    const Iso3 pose = pose_after(s, tau);
    dem::MeshBody& b = walls_.bodies[i];
    b.wall.set_motion(pose, s.v, s.w);
    // Torques about the centre of mass, where Bullet takes link forces.
    b.torque_point = s.com + s.v * tau;
  }
}

std::size_t LinkWalls::overlapping(std::size_t i, const dem::State& bed) {
  dem::MeshBody& b = walls_.bodies[i];
  Vec3 lo, hi;
  b.wall.world_bounds(lo, hi);
  std::size_t count = 0;
  for (std::size_t p = 0; p < bed.n; ++p) {
    const Vec3 c(bed.x[p], bed.y[p], bed.z[p]);
    const double r = bed.radius[p];
    if ((c.array() < lo.array() - r).any() || (c.array() > hi.array() + r).any()) continue;
    std::size_t nc = b.wall.contacts(c, r, 0.0, scratch_, contacts_);
    if (nc > contacts_.size()) {
      contacts_.resize(2 * nc);
      nc = b.wall.contacts(c, r, 0.0, scratch_, contacts_);
    }
    for (std::size_t k = 0; k < nc; ++k)
      if (contacts_[k].overlap > 0.0) {
        ++count;
        break;
      }
  }
  return count;
}

void LinkWalls::accumulate() {
  const double dt = model_.bed->dem->dt();
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const dem::Wrench& w = walls_.bodies[i].wrench;
    sum_[i].force += w.force;
    sum_[i].torque += w.torque;
    impulse_ += w.force * dt;
  }
  ++steps_in_interval_;
}

void LinkWalls::apply(mbd::Multibody& machine) {
  const double inv = steps_in_interval_ > 0 ? 1.0 / steps_in_interval_ : 0.0;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    last_[i] = {sum_[i].force * inv, sum_[i].torque * inv};
    machine.add_link_wrench(links_[i], last_[i].force, last_[i].torque);
    sum_[i] = {};
  }
  steps_in_interval_ = 0;
}

void LinkWalls::write_state(ByteWriter& out) const {
  if (steps_in_interval_ != 0) throw std::logic_error("checkpoint inside a coupling interval");
  dem::write_mesh_walls(out, walls_);
  for (const dem::Wrench& w : last_)
    for (const Vec3* v : {&w.force, &w.torque})
      for (int k = 0; k < 3; ++k) out.put((*v)[k]);
  for (int k = 0; k < 3; ++k) out.put(impulse_[k]);
}

void LinkWalls::read_state(ByteReader& in, const dem::State& bed) {
  dem::read_mesh_walls(in, walls_, bed);
  for (dem::Wrench& w : last_)
    for (Vec3* v : {&w.force, &w.torque})
      for (int k = 0; k < 3; ++k) (*v)[k] = in.get<double>();
  for (int k = 0; k < 3; ++k) impulse_[k] = in.get<double>();
  for (dem::Wrench& s : sum_) s = {};
  steps_in_interval_ = 0;
}

}  // namespace tilth::couple
