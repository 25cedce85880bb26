#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "model/link_pattern.h"
#include "model/model.h"

namespace tilth::model {

long Model::mbd_steps() const {
  return static_cast<long>(std::ceil(scene.time.end / scene.time.mbd_dt - 1e-9));
}

double Model::base_dt() const { return bed ? bed->dem->dt() : scene.time.mbd_dt; }

long Model::base_steps() const {
  return static_cast<long>(std::ceil(scene.time.end / base_dt() - 1e-9));
}

namespace {

int joint_or_fail(const Machine& m, const std::string& name, const SourceLocation& where) {
  int j = m.find_joint(name);
  if (j < 0) {
    std::string names;
    for (const Joint& jt : m.joints)
      if (jt.moves()) names += (names.empty() ? "" : ", ") + jt.name;
    throw InputError(where, fmt::format("joint '{}' does not exist in '{}' (movable joints: {})",
                                        name, m.urdf, names));
  }
  if (!m.joints[j].moves())
    throw InputError(where,
                     fmt::format("joint '{}' is fixed: it cannot be driven or sprung", name));
  return j;
}

int link_or_fail(const Machine& m, const std::string& name, const SourceLocation& where) {
  int l = m.find_link(name);
  if (l < 0) throw InputError(where, fmt::format("link '{}' does not exist in '{}'", name, m.urdf));
  return l;
}

// The link a bed part moves with, -1 when `name` is empty (fixed in space); `no_machine` is
// the message when one is named and the scene has no machine.
int link_or_fixed(const Model& m, const std::string& name, const SourceLocation& where,
                  const std::string& no_machine) {
  if (name.empty()) return -1;
  if (!m.has_machine()) throw InputError(where, no_machine);
  return link_or_fail(m.machine, name, where);
}

// Angular joints take angular quantities, prismatic joints linear ones.
void check_kind(const Joint& j, const Quantity& q, Dimension angular, Dimension linear,
                const char* what, const SourceLocation& where) {
  Dimension want = j.is_angular() ? angular : linear;
  if (!(q.dimension == want))
    throw InputError(where,
                     fmt::format("joint '{}' is {}: its {} must be in {}", j.name,
                                 j.is_angular() ? "revolute" : "prismatic", what, want.str()));
}

Iso3 pose_from(const Vec3& xyz, const Vec3& rpy) {
  Iso3 t = Iso3::Identity();
  t.translation() = xyz;
  // URDF convention: fixed-axis roll, pitch, yaw, i.e. R = Rz(yaw) Ry(pitch) Rx(roll).
  t.linear() =
      (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
       Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
          .toRotationMatrix();
  return t;
}

// The smallest inertia a joint can see: its child subtree turning (or sliding) alone about
// the joint's axis at the start pose. It gives the highest natural frequency of a spring on
// that joint, so checking it is conservative.
double subtree_inertia(const Machine& mc, int joint) {
  const Joint& j = mc.joints[joint];
  std::vector<Iso3> pose =
      link_poses(mc, Iso3::Identity(), std::vector<double>(mc.joints.size(), 0.0));
  Vec3 axis = pose[j.child].linear() * j.axis;
  Vec3 point = pose[j.child].translation();
  std::vector<bool> in_subtree(mc.links.size(), false);
  in_subtree[j.child] = true;
  for (int ji : mc.joint_order)
    if (in_subtree[mc.joints[ji].parent]) in_subtree[mc.joints[ji].child] = true;
  double inertia = 0.0;
  for (std::size_t l = 0; l < mc.links.size(); ++l) {
    if (!in_subtree[l]) continue;
    const Link& link = mc.links[l];
    if (!j.is_angular()) {
      inertia += link.mass;
      continue;
    }
    Mat3 r = pose[l].linear();
    Vec3 com = pose[l] * link.com;
    Vec3 arm = (com - point) - axis * axis.dot(com - point);
    inertia += axis.dot(r * link.inertia * r.transpose() * axis) + link.mass * arm.squaredNorm();
  }
  return inertia;
}

// Springs and dampers act explicitly on Bullet's semi-implicit Euler step: stable only for
// omega_n dt < 2 and c dt / I < 2 (the step's own limits); refuse at half of those.
void check_passive_stability(const Model& m, const PassiveJoint& p, const scene::SceneSpec& s) {
  const Joint& j = m.machine.joints[p.joint];
  SourceLocation where = j.where;
  for (const scene::JointSpec& js : s.machine->joints)
    if (js.joint == j.name) where = js.where;
  const double dt = s.time.mbd_dt;
  // With a bed the Bullet step is time.coupling x bed.dt; that is what the user changes.
  const char* step_name = m.bed ? "the Bullet step (time.coupling x bed.dt)" : "time.mbd_dt";
  const double inertia = subtree_inertia(m.machine, p.joint);
  const double omega_dt = std::sqrt(p.stiffness / inertia) * dt;
  if (omega_dt > 1.0)
    throw InputError(
        where,
        fmt::format("joint '{}': stiffness {:g} on an inertia of {:g} has a natural period of "
                    "{:.3g} s; {} = {:g} s is too long for it (omega dt = {:.2f}, "
                    "stable below 1): make it <= {:.3g} s (omega dt = 0.5) or use a softer spring",
                    j.name, p.stiffness, inertia, 2 * std::numbers::pi * dt / omega_dt, step_name,
                    dt, omega_dt, dt / omega_dt * 0.5));
  const double damping_dt = p.damping * dt / inertia;
  if (damping_dt > 1.0)
    throw InputError(
        where, fmt::format("joint '{}': damping {:g} on an inertia of {:g} decays in {:.3g} s, "
                           "shorter than {} = {:g} s: make it <= {:.3g} s or use less damping",
                           j.name, p.damping, inertia, inertia / p.damping, step_name, dt,
                           0.5 * inertia / p.damping));
}

// A nozzle behind a valve of machine.valves: its encoder joint and count window.
void valve_of_nozzle(const Model& m, const scene::MachineSpec& ms, const scene::NozzleSpec& nz,
                     NozzleModel& nm) {
  std::vector<std::string> names;
  for (const scene::ValveSetSpec& set : ms.valves)
    for (const scene::ValveSpec& v : set.valves) {
      names.push_back(v.name);
      if (v.name != nz.valve) continue;
      nm.window_joint = joint_or_fail(m.machine, set.joint, set.joint_where);
      if (!m.machine.joints[static_cast<std::size_t>(nm.window_joint)].is_angular())
        throw InputError(
            set.joint_where,
            fmt::format("machine.valves.{}: encoder joint '{}' must turn (it counts the "
                        "angle)",
                        set.name, set.joint));
      nm.encoder_counts = set.counts;
      nm.count_from = v.from;
      nm.count_to = v.to;
      nm.valve = set.name + "." + v.name;
      return;
    }
  throw InputError(
      nz.valve_where,
      fmt::format("nozzle '{}': no valve '{}' in machine.valves{}", nz.name, nz.valve,
                  names.empty() ? std::string(" (there are none)")
                                : fmt::format(" (valves: {})", fmt::join(names, ", "))));
}

// The machine half of the Model: URDF, drives, passive joints, loops, start state.
void compile_machine(Model& m, const scene::SceneSpec& s) {
  m.machine = load_urdf(s.machine->urdf);
  m.patterns = apply_patterns(m.machine, s.machine->patterns);
  const Machine& mc = m.machine;

  std::vector<bool> driven(mc.joints.size(), false);
  // One drive per joint; a shaft's joints each get one, all at the shaft's speed.
  auto add_drive = [&](const scene::DriveSpec& d, const std::string& joint,
                       const SourceLocation& where, int shaft) {
    Drive drive;
    drive.name = d.name;
    drive.shaft = shaft;
    drive.joint = joint_or_fail(mc, joint, where);
    const Joint& j = mc.joints[drive.joint];
    if (driven[drive.joint])
      throw InputError(where, fmt::format("joint '{}' already has a drive", j.name));
    driven[drive.joint] = true;
    check_kind(j, d.speed, dim::kAngularVelocity, dim::kVelocity, "drive speed", d.speed_where);
    if (shaft >= 0 && !j.is_angular())
      throw InputError(
          where, fmt::format("joint '{}' of shaft '{}' is not a revolute joint", j.name, d.name));
    drive.speed = d.speed.value;
    if (d.max_effort) {
      check_kind(j, *d.max_effort, dim::kTorque, dim::kForce,
                 "drive limit (max_torque or max_force)", d.effort_where);
      drive.max_effort = d.max_effort->value;
    } else {
      // No limit given: effectively unlimited, so the speed is held whatever it takes.
      drive.max_effort = 1e9;
    }
    m.drives.push_back(drive);
  };
  for (const scene::DriveSpec& d : s.machine->drives) {
    if (d.shaft_joints.empty()) {
      add_drive(d, d.joint, d.joint_where, -1);
      continue;
    }
    // The shaft's total is logged as NAME.torque: a joint of that name would log the same.
    for (const Joint& j : mc.joints)
      if (j.name == d.name)
        throw InputError(d.joint_where,
                         fmt::format("shaft '{}' has the name of a joint; its total torque is "
                                     "logged as '{}.torque': name the shaft differently",
                                     d.name, d.name));
    Shaft shaft{d.name, {}};
    for (const auto& [joint, where] : d.shaft_joints) {
      shaft.drives.push_back(static_cast<int>(m.drives.size()));
      add_drive(d, joint, where, static_cast<int>(m.shafts.size()));
    }
    m.shafts.push_back(std::move(shaft));
  }

  for (int ji = 0; ji < static_cast<int>(mc.joints.size()); ++ji)
    if (mc.joints[ji].moves() && mc.joints[ji].damping > 0.0)
      m.passive.push_back({ji, 0.0, mc.joints[ji].damping, 0.0});
  for (const scene::JointSpec& js : s.machine->joints) {
    int ji = joint_or_fail(mc, js.joint, js.where);
    const Joint& j = mc.joints[ji];
    PassiveJoint* p = nullptr;
    for (PassiveJoint& existing : m.passive)
      if (existing.joint == ji) p = &existing;
    if (!p) p = &m.passive.emplace_back(PassiveJoint{ji, 0.0, 0.0, 0.0});
    if (js.stiffness) {
      check_kind(j, *js.stiffness, dim::kAngularStiffness, dim::kLinearStiffness, "stiffness",
                 js.where);
      p->stiffness = js.stiffness->value;
    }
    if (js.damping) {
      check_kind(j, *js.damping, dim::kAngularDamping, dim::kLinearDamping, "damping", js.where);
      p->damping = js.damping->value;
    }
    if (js.rest) {
      check_kind(j, *js.rest, dim::kAngle, dim::kLength, "rest position", js.where);
      p->rest = js.rest->value;
    }
    if (driven[ji] && (p->stiffness > 0.0 || p->damping > 0.0))
      throw InputError(js.where, fmt::format("joint '{}' is driven: a spring or damper on it would "
                                             "only load the motor; remove one of the two",
                                             j.name));
  }

  for (std::size_t i = 0; i < m.passive.size(); ++i) check_passive_stability(m, m.passive[i], s);

  for (const scene::LoopSpec& ls : s.machine->loops) {
    Loop loop;
    loop.name = ls.name;
    loop.a = {link_or_fail(mc, ls.link_a, ls.link_a_where), ls.point_a};
    loop.b = {link_or_fail(mc, ls.link_b, ls.link_b_where), ls.point_b};
    m.loops.push_back(loop);
  }

  m.root_start = pose_from(s.machine->position, s.machine->rpy);
  if (s.machine->height_from_surface && !s.bed)
    throw InputError(s.machine->height_from_where,
                     "machine.height_from: surface needs a bed (there is no surface to measure "
                     "from)");
  m.q0.assign(mc.joints.size(), 0.0);
  std::vector<std::pair<LinkPoint, LinkPoint>> pairs;
  for (const Loop& l : m.loops) pairs.emplace_back(l.a, l.b);
  std::vector<Iso3> pose = link_poses(mc, m.root_start, m.q0);
  for (std::size_t i = 0; i < m.loops.size(); ++i) {
    const Loop& l = m.loops[i];
    double gap = (pose[l.a.link] * l.a.point - pose[l.b.link] * l.b.point).norm();
    m.loop_gap0.push_back(gap);
    // Why 1 mm: a loop open at the start is pulled shut by the solver in one violent step.
    if (gap > 1e-3)
      throw InputError(
          s.machine->loops[i].where,
          fmt::format("loop '{}' is open by {:.2f} mm in the URDF's zero configuration: "
                      "its two points must coincide at the start",
                      l.name, gap * 1e3));
  }
  std::vector<double> known_qdot(mc.joints.size(), 0.0);
  for (const Drive& d : m.drives) known_qdot[d.joint] = d.speed;
  m.qdot0 = loop_consistent_velocities(mc, m.q0, pairs, driven, known_qdot);
}

}  // namespace

Model compile(const scene::SceneSpec& s) {
  Model m;
  m.scene = s;
  if (s.bed) {
    m.bed = compile_bed(*s.bed, s.gravity,
                        s.machine ? std::span<const scene::NozzleSpec>(s.machine->nozzles)
                                  : std::span<const scene::NozzleSpec>());
    // With a bed, Bullet steps every `coupling` DEM steps; the machine is checked at that step.
    if (s.machine) m.scene.time.mbd_dt = s.time.coupling * m.bed->dem->dt();
    const double dt = m.bed->dem->dt();
    if (s.time.end / dt > 1e11)
      throw InputError(s.bed->dt_where,
                       fmt::format("{:g} s at bed.dt {:g} s is {:.3g} steps, more than any run "
                                   "can take",
                                   s.time.end, dt, s.time.end / dt));
    if (s.output.log_every < dt)
      throw InputError(
          s.output.log_every_where,
          fmt::format("output.log_every ({:g} s) is shorter than the bed's dt ({:g} s)",
                      s.output.log_every, dt));
  }
  if (s.machine) compile_machine(m, m.scene);
  if (s.output.frames) {
    // Model only what a scene needs: a colouring by state the scene does not carry is an
    // error, not a silent fallback.
    const scene::FramesSpec& f = *s.output.frames;
    const bool has_liquid = s.bed && s.bed->liquid;
    const bool has_bonds = s.bed && s.bed->bonds;
    if ((f.color == "liquid" && !has_liquid) || (f.color == "bond" && !has_bonds))
      throw InputError(f.color_where,
                       fmt::format("output.frames.color: '{}' needs a bed with {}, which this "
                                   "scene does not have",
                                   f.color, f.color == "liquid" ? "bed.liquid" : "bed.bonds"));
    if (f.color != "material" && !s.bed)
      throw InputError(f.color_where,
                       "output.frames.color colours particles: this scene has no bed");
  }
  for (const scene::RollerSpec& r : s.output.rollers) {
    if (!m.has_machine()) throw InputError(r.where, "output.rollers needs a machine");
    int l = link_or_fail(m.machine, r.link, r.where);
    if (m.machine.links[static_cast<std::size_t>(l)].parent_joint < 0 ||
        !m.machine
             .joints[static_cast<std::size_t>(
                 m.machine.links[static_cast<std::size_t>(l)].parent_joint)]
             .is_angular())
      throw InputError(
          r.where,
          fmt::format("link '{}' does not turn on a revolute joint: it cannot roll", r.link));
    m.roller_links.push_back(l);
  }
  for (const scene::RegionSpec& g : s.output.regions)
    m.region_links.push_back(link_or_fixed(
        m, g.link, g.link_where,
        fmt::format("output.regions.{}.link: the box is carried by a machine link, and this "
                    "scene has no machine (leave link out to fix it in space)",
                    g.name)));
  if (m.bed) {
    for (const scene::SourceSpec& src : s.bed->sources)
      m.stream_links.push_back(link_or_fixed(
          m, src.link, src.link_where,
          fmt::format("bed.sources.{}.link: the stream moves with a machine link, and this "
                      "scene has no machine",
                      src.name)));
    for (const scene::ClampSpec& c : s.bed->clamps)
      m.clamp_links.push_back(link_or_fixed(
          m, c.link, c.link_where,
          fmt::format("bed.clamps.{}.link: the clamp is held by a machine link, and this scene "
                      "has no machine (leave link out to fix it in space)",
                      c.name)));
  }
  if (m.bed && m.has_machine()) {
    for (const scene::NozzleSpec& nz : s.machine->nozzles) {
      NozzleModel nm;
      nm.name = nz.name;
      nm.where = nz.where;
      nm.link = link_or_fail(m.machine, nz.link, nz.link_where);
      nm.position = nz.position;
      nm.direction = nz.direction;
      nm.fan_axis = nz.fan_axis;
      if (!nz.window_joint.empty()) {
        nm.window_joint = joint_or_fail(m.machine, nz.window_joint, nz.window_where);
        if (!m.machine.joints[static_cast<std::size_t>(nm.window_joint)].is_angular())
          throw InputError(nz.window_where,
                           fmt::format("nozzle '{}': window joint '{}' must turn (the window "
                                       "is an angle)",
                                       nz.name, nz.window_joint));
        nm.window_from = nz.window_from;
        nm.window_to = nz.window_to;
      }
      if (!nz.valve.empty()) valve_of_nozzle(m, *s.machine, nz, nm);
      nm.spray.material = m.bed->dem->material_index(nz.material);
      nm.spray.size = {nz.radius, nz.radius_sd};
      nm.spray.mass_rate = nz.mass_rate;
      nm.spray.speed = nz.speed;
      nm.spray.pattern =
          nz.pattern == "cone" ? dem::SprayPattern::kCone : dem::SprayPattern::kFlatFan;
      nm.spray.angle = nz.angle;
      nm.spray.seed = nz.seed;
      m.nozzles.push_back(nm);
    }
    for (const scene::ContactSpec& c : s.machine->contacts) {
      CoupledLink cl;
      cl.link = link_or_fail(m.machine, c.link, c.where);
      cl.material = -1;
      for (std::size_t i = 0; i < s.bed->materials.size(); ++i)
        if (s.bed->materials[i].name == c.material) cl.material = static_cast<int>(i);
      if (cl.material < 0)
        throw InputError(c.material_where,
                         fmt::format("material '{}' is not in bed.materials", c.material));
      bool has_mesh = false;
      for (const Geometry& g : m.machine.links[static_cast<std::size_t>(cl.link)].collision)
        has_mesh = has_mesh || g.kind == Geometry::Kind::kMesh;
      if (!has_mesh)
        throw InputError(
            c.where, fmt::format("link '{}' has no collision mesh to touch the bed with", c.link));
      m.coupled.push_back(cl);
      // A patterned link's copies touch the bed as it does.
      for (const PatternLinks& pl : m.patterns)
        if (pl.original == cl.link)
          for (int copy : pl.copies) m.coupled.push_back({copy, cl.material});
    }
  }
  return m;
}

}  // namespace tilth::model
