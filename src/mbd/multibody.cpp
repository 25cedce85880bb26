#include "mbd/multibody.h"

#include <cmath>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletDynamics/Featherstone/btMultiBodyPoint2Point.h>
#include <btBulletDynamicsCommon.h>
#include <fmt/format.h>
#include <Eigen/Eigenvalues>

#include "core/error.h"

namespace tilth::mbd {

bool bullet_is_double_precision() { return sizeof(btScalar) == 8; }

namespace {

// Bullet link index layout: 0 = hitch carriage along travel, 1 = the URDF root link on the
// vertical hitch joint, then one Bullet link per remaining URDF link.
constexpr int kCarriage = 0;
constexpr int kRootLink = 1;
// Why: the carriage only transmits the draft; a light carriage keeps its own inertia out
// of the logged draft (it moves at constant speed, so it adds nothing in steady state).
constexpr double kCarriageMass = 1.0;   // kg
constexpr double kMaxJointSpeed = 1e4;  // rad/s or m/s
constexpr int kGroundGroup = 1;
constexpr int kMachineGroup = 2;

btVector3 bt(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 ei(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btQuaternion bt_quat(const Mat3& r) {
  Quat q(r);
  return {q.x(), q.y(), q.z(), q.w()};
}
Mat3 ei(const btMatrix3x3& m) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  return r;
}
btTransform bt(const Iso3& t) {
  btMatrix3x3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = t.linear()(i, j);
  return btTransform(m, bt(Vec3(t.translation())));
}

// A link's Bullet frame sits at its centre of mass on the principal axes of inertia.
struct PrincipalFrame {
  Iso3 in_link = Iso3::Identity();  // Bullet frame in the URDF link frame
  Vec3 inertia = Vec3::Ones();      // principal moments, kg m^2
};

PrincipalFrame principal_frame(const model::Link& l) {
  PrincipalFrame f;
  Eigen::SelfAdjointEigenSolver<Mat3> eig(l.inertia);
  Mat3 v = eig.eigenvectors();
  if (v.determinant() < 0) v.col(2) = -v.col(2);
  f.in_link.linear() = v;
  f.in_link.translation() = l.com;
  // Why a floor: Bullet divides by the moments; a point mass would give inf.
  double floor = std::max(1e-9, 1e-9 * l.mass);
  f.inertia = eig.eigenvalues().cwiseMax(floor);
  return f;
}

}  // namespace

struct Multibody::Impl {
  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::unique_ptr<btCollisionObject> ground;
  std::vector<btMultiBodyJointMotor*> drive_motors;  // by model drive
  btMultiBodyJointMotor* draft_motor = nullptr;
  btMultiBodyJointMotor* lift_motor = nullptr;  // held mode only
  std::vector<int> bullet_link;                 // URDF link -> Bullet link
  std::vector<int> joint_link;                  // URDF joint -> Bullet link (its child)
  std::vector<PrincipalFrame> frames;           // by URDF link
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;
  mutable std::vector<btVector3> omega, vel;  // compTreeLinkVelocities output
  double height_target = 0.0;

  btCollisionShape* own(std::unique_ptr<btCollisionShape> s) {
    shapes.push_back(std::move(s));
    return shapes.back().get();
  }
  btCollisionShape* make_shape(const model::Geometry& g);
  void add_collider(int link, const std::vector<model::Geometry>& geoms, const Iso3& bullet_in_link,
                    bool collides, const model::Model& m);
  btMultiBodyJointMotor* add_motor(int link, double velocity, double max_effort, double dt) {
    auto motor =
        std::make_unique<btMultiBodyJointMotor>(body.get(), link, velocity, max_effort * dt);
    btMultiBodyJointMotor* raw = motor.get();
    world->addMultiBodyConstraint(raw);
    constraints.push_back(std::move(motor));
    return raw;
  }
};

btCollisionShape* Multibody::Impl::make_shape(const model::Geometry& g) {
  using K = model::Geometry::Kind;
  switch (g.kind) {
    case K::kBox:
      return own(std::make_unique<btBoxShape>(bt(Vec3(g.size / 2))));
    case K::kSphere:
      return own(std::make_unique<btSphereShape>(g.radius));
    case K::kCylinder:
      return own(std::make_unique<btCylinderShapeZ>(btVector3(g.radius, g.radius, g.length / 2)));
    case K::kMesh: {
      // Bullet touches only the ground plane here, so the convex hull of a part suffices;
      // the soil sees the exact triangles (DEM walls).
      auto hull = std::make_unique<btConvexHullShape>();
      for (const Vec3& v : g.mesh->vertices) hull->addPoint(bt(v), false);
      hull->recalcLocalAabb();
      hull->setMargin(0.0);
      return own(std::move(hull));
    }
  }
  return nullptr;
}

void Multibody::Impl::add_collider(int link, const std::vector<model::Geometry>& geoms,
                                   const Iso3& bullet_in_link, bool collides,
                                   const model::Model& m) {
  auto compound = std::make_unique<btCompoundShape>();
  Iso3 link_in_bullet = bullet_in_link.inverse();
  for (const model::Geometry& g : geoms)
    compound->addChildShape(bt(Iso3(link_in_bullet * g.origin)), make_shape(g));
  // Why: a link without a collider gets no motor or loop constraint solved (STACK.md).
  if (geoms.empty())
    compound->addChildShape(btTransform::getIdentity(), own(std::make_unique<btSphereShape>(1e-3)));
  btCollisionShape* shape = own(std::move(compound));
  auto col = std::make_unique<btMultiBodyLinkCollider>(body.get(), link);
  col->setCollisionShape(shape);
  col->setFriction(1.0);  // Bullet multiplies: the ground's value is the pair's value
  col->setRestitution(1.0);
  btTransform tr;
  tr.setOrigin(body->localPosToWorld(link, btVector3(0, 0, 0)));
  btMatrix3x3 basis = body->localFrameToWorld(link, btMatrix3x3::getIdentity());
  tr.setBasis(basis);
  col->setWorldTransform(tr);
  int mask = collides && m.scene.ground ? kGroundGroup : 0;
  world->addCollisionObject(col.get(), kMachineGroup, mask);
  body->getLink(link).m_collider = col.get();
  colliders.push_back(std::move(col));
}

Multibody::Multibody(const model::Model& model, double lift)
    : impl_(std::make_unique<Impl>()), model_(model) {
  if (!bullet_is_double_precision())
    throw std::runtime_error(
        "tilth was linked against single-precision Bullet; it needs bullet-float64");
  const model::Machine& mc = model.machine;
  const scene::SceneSpec& sc = model.scene;
  const double dt = sc.time.mbd_dt;
  Impl& I = *impl_;

  I.config = std::make_unique<btDefaultCollisionConfiguration>();
  I.dispatcher = std::make_unique<btCollisionDispatcher>(I.config.get());
  I.broadphase = std::make_unique<btDbvtBroadphase>();
  I.solver = std::make_unique<btMultiBodyConstraintSolver>();
  I.world = std::make_unique<btMultiBodyDynamicsWorld>(I.dispatcher.get(), I.broadphase.get(),
                                                       I.solver.get(), I.config.get());
  I.world->setGravity(bt(sc.gravity));
  btContactSolverInfo& info = I.world->getSolverInfo();
  info.m_numIterations = sc.time.solver_iterations;
  info.m_erp = sc.time.loop_erp;
  info.m_erp2 = sc.time.loop_erp;

  const int n_links = static_cast<int>(mc.links.size()) + 1;  // + carriage
  I.body = std::make_unique<btMultiBody>(n_links, 0.0, btVector3(0, 0, 0), true, false);
  btMultiBody& mb = *I.body;
  mb.setLinearDamping(0.0);  // Bullet damps 0.04 by default (STACK.md)
  mb.setAngularDamping(0.0);
  mb.setUseGyroTerm(true);
  mb.setMaxCoordinateVelocity(kMaxJointSpeed);  // default 100 rad/s would clip 2000 r/min rotors
  mb.setMaxAppliedImpulse(1e9);
  mb.setHasSelfCollision(false);

  I.frames.resize(mc.links.size());
  for (std::size_t l = 0; l < mc.links.size(); ++l) I.frames[l] = principal_frame(mc.links[l]);
  I.bullet_link.assign(mc.links.size(), -1);
  I.joint_link.assign(mc.joints.size(), -1);

  const Vec3 d = sc.machine->hitch.direction;
  const Iso3 root_start = Eigen::Translation3d(0.0, 0.0, lift) * model.root_start;
  const Iso3 root_b = root_start * I.frames[mc.root].in_link;  // root Bullet frame, world
  // Carriage: world-aligned, at the origin when q = 0, sliding along the travel direction.
  mb.setupPrismatic(kCarriage, kCarriageMass, btVector3(1e-3, 1e-3, 1e-3), -1,
                    btQuaternion::getIdentity(), bt(d), btVector3(0, 0, 0), btVector3(0, 0, 0),
                    true);
  // Root link on the vertical hitch joint; its pivot is its own centre of mass at the start.
  const model::Link& root = mc.links[mc.root];
  Mat3 r_root = root_b.linear();
  mb.setupPrismatic(kRootLink, root.mass, bt(I.frames[mc.root].inertia), kCarriage,
                    bt_quat(r_root.transpose()), bt(Vec3(r_root.transpose() * Vec3::UnitZ())),
                    bt(Vec3(root_b.translation())), btVector3(0, 0, 0), true);
  I.bullet_link[mc.root] = kRootLink;

  int next = kRootLink + 1;
  for (int ji : mc.joint_order) {
    const model::Joint& j = mc.joints[ji];
    const PrincipalFrame& fp = I.frames[j.parent];
    const PrincipalFrame& fc = I.frames[j.child];
    const model::Link& child = mc.links[j.child];
    int link = next++;
    I.bullet_link[j.child] = link;
    I.joint_link[ji] = link;
    Mat3 vp = fp.in_link.linear(), vc = fc.in_link.linear();
    // Parent-frame vectors to child-frame vectors at q = 0 (Bullet's rotParentToThis).
    Mat3 rot = vc.transpose() * j.origin.linear().transpose() * vp;
    btVector3 parent_com_to_pivot =
        bt(Vec3(vp.transpose() * (j.origin.translation() - fp.in_link.translation())));
    btVector3 pivot_to_com = bt(Vec3(vc.transpose() * child.com));
    btVector3 axis = bt(Vec3(vc.transpose() * j.axis));
    int parent = I.bullet_link[j.parent];
    switch (j.type) {
      case model::Joint::Type::kRevolute:
      case model::Joint::Type::kContinuous:
        mb.setupRevolute(link, child.mass, bt(fc.inertia), parent, bt_quat(rot), axis,
                         parent_com_to_pivot, pivot_to_com, true);
        break;
      case model::Joint::Type::kPrismatic:
        mb.setupPrismatic(link, child.mass, bt(fc.inertia), parent, bt_quat(rot), axis,
                          parent_com_to_pivot, pivot_to_com, true);
        break;
      case model::Joint::Type::kFixed:
        mb.setupFixed(link, child.mass, bt(fc.inertia), parent, bt_quat(rot), parent_com_to_pivot,
                      pivot_to_com);
        break;
    }
  }
  mb.finalizeMultiDof();
  I.world->addMultiBody(&mb, kMachineGroup, 0);

  // Initial state: consistent velocities so motors do not start at their limits (STACK.md).
  mb.setJointVel(kCarriage, sc.machine->hitch.speed);
  for (std::size_t ji = 0; ji < mc.joints.size(); ++ji) {
    if (!mc.joints[ji].moves()) continue;
    mb.setJointPos(I.joint_link[ji], model.q0[ji]);
    mb.setJointVel(I.joint_link[ji], model.qdot0[ji]);
  }
  I.scratch_q.resize(n_links + 1);
  I.scratch_v.resize(n_links + 1);
  mb.forwardKinematics(I.scratch_q, I.scratch_v);
  mb.updateCollisionObjectWorldTransforms(I.scratch_q, I.scratch_v);

  I.add_collider(kCarriage, {}, Iso3::Identity(), false, model);
  for (std::size_t l = 0; l < mc.links.size(); ++l)
    I.add_collider(I.bullet_link[l], mc.links[l].collision, I.frames[l].in_link, true, model);

  if (sc.ground) {
    I.shapes.push_back(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), sc.ground->height));
    I.ground = std::make_unique<btCollisionObject>();
    I.ground->setCollisionShape(I.shapes.back().get());
    I.ground->setFriction(sc.ground->friction);
    I.ground->setRestitution(sc.ground->restitution);
    I.world->addCollisionObject(I.ground.get(), kGroundGroup, kMachineGroup);
  }

  // Tractor: holds the travel speed; holds the height or lets the machine float.
  const scene::HitchSpec& h = sc.machine->hitch;
  I.draft_motor = I.add_motor(kCarriage, h.speed, h.max_draft, dt);
  if (h.vertical == scene::VerticalMode::kHeld) {
    I.height_target =
        (h.height ? *h.height + lift : root_start.translation().z()) - root_start.translation().z();
    I.lift_motor = I.add_motor(kRootLink, 0.0, h.max_vertical, dt);
    I.lift_motor->setPositionTarget(I.height_target, 1.0);
    I.lift_motor->setVelocityTarget(0.0, 1.0);
  }
  for (const model::Drive& dr : model.drives)
    I.drive_motors.push_back(I.add_motor(I.joint_link[dr.joint], dr.speed, dr.max_effort, dt));
  for (std::size_t ji = 0; ji < mc.joints.size(); ++ji) {
    const model::Joint& j = mc.joints[ji];
    if (!j.limits) continue;
    auto lim = std::make_unique<btMultiBodyJointLimitConstraint>(&mb, I.joint_link[ji],
                                                                 (*j.limits)[0], (*j.limits)[1]);
    I.world->addMultiBodyConstraint(lim.get());
    I.constraints.push_back(std::move(lim));
  }
  for (const model::Loop& loop : model.loops) {
    // Pivots are given in the URDF link frames; Bullet wants them in its link frames.
    Vec3 pa = I.frames[loop.a.link].in_link.inverse() * loop.a.point;
    Vec3 pb = I.frames[loop.b.link].in_link.inverse() * loop.b.point;
    auto p2p = std::make_unique<btMultiBodyPoint2Point>(&mb, I.bullet_link[loop.a.link], &mb,
                                                        I.bullet_link[loop.b.link], bt(pa), bt(pb));
    p2p->setMaxAppliedImpulse(1e9);
    I.world->addMultiBodyConstraint(p2p.get());
    I.constraints.push_back(std::move(p2p));
  }
  I.omega.resize(n_links + 1);
  I.vel.resize(n_links + 1);
  drive_effort_.assign(model.drives.size(), 0.0);
  drive_since_.assign(model.drives.size(), 0.0);
  for (const model::Drive& drive : model.drives) {
    drive_speed_.push_back(drive.speed);
    drive_angle0_.push_back(model.q0[drive.joint]);
  }
}

Multibody::~Multibody() {
  Impl& I = *impl_;
  for (auto& c : I.constraints) I.world->removeMultiBodyConstraint(c.get());
  for (auto& c : I.colliders) I.world->removeCollisionObject(c.get());
  if (I.ground) I.world->removeCollisionObject(I.ground.get());
  I.world->removeMultiBody(I.body.get());
}

void Multibody::add_link_wrench(int link, const Vec3& force, const Vec3& torque) {
  int bl = impl_->bullet_link[link];
  impl_->body->addLinkForce(bl, bt(force));
  impl_->body->addLinkTorque(bl, bt(torque));
}

void Multibody::step() {
  Impl& I = *impl_;
  const double dt = model_.scene.time.mbd_dt;
  btMultiBody& mb = *I.body;
  const scene::HitchSpec& h = model_.scene.machine->hitch;
  if (h.vertical == scene::VerticalMode::kFloat)
    mb.addLinkForce(kRootLink, btVector3(0, 0, -h.down_force));
  for (const model::PassiveJoint& p : model_.passive) {
    int bl = I.joint_link[p.joint];
    double tau = -p.stiffness * (mb.getJointPos(bl) - p.rest) - p.damping * mb.getJointVel(bl);
    mb.addJointTorque(bl, tau);
  }
  // A shaft's joints are held at start angle + speed * t: a velocity target alone would let
  // their phases drift apart under unequal loads. Bullet's servo asks for the speed plus
  // (target - angle) / dt, so the target is the angle due at the step's start.
  for (std::size_t i = 0; i < I.drive_motors.size(); ++i) {
    if (model_.drives[i].shaft < 0) continue;
    I.drive_motors[i]->setPositionTarget(
        drive_angle0_[i] + drive_speed_[i] * (time_ - drive_since_[i]), 1.0);
    I.drive_motors[i]->setVelocityTarget(drive_speed_[i], 1.0);
  }
  // maxSubSteps = 0: one step of exactly dt.
  I.world->stepSimulation(dt, 0, dt);
  mb.forwardKinematics(I.scratch_q, I.scratch_v);
  time_ += dt;
  ++steps_;

  for (std::size_t i = 0; i < I.drive_motors.size(); ++i)
    drive_effort_[i] = I.drive_motors[i]->getAppliedImpulse(0) / dt;
  hitch_draft_ = I.draft_motor->getAppliedImpulse(0) / dt;
  hitch_vertical_ = I.lift_motor ? I.lift_motor->getAppliedImpulse(0) / dt : -h.down_force;

  // Diagnose a blow-up at once, not after a log full of NaN.
  for (int l = 0; l < mb.getNumLinks(); ++l) {
    if (!std::isfinite(mb.getJointPos(l)) || !std::isfinite(mb.getJointVel(l))) {
      std::string name = l == kCarriage ? "hitch carriage" : "machine";
      for (std::size_t u = 0; u < I.joint_link.size(); ++u)
        if (I.joint_link[u] == l) name = "joint '" + model_.machine.joints[u].name + "'";
      throw NumericalError(time_,
                           fmt::format("{} has a non-finite position or speed; likely causes: "
                                       "time.mbd_dt too long for the stiffest spring or fastest "
                                       "drive, or a drive limit far beyond the parts' inertia",
                                       name));
    }
  }
  for (std::size_t u = 0; u < I.joint_link.size(); ++u) {
    if (!model_.machine.joints[u].moves()) continue;
    double v = std::abs(mb.getJointVel(I.joint_link[u]));
    // Why: Bullet clamps joint speeds at its maximum, so a blow-up saturates there
    // instead of turning into NaN; half of it is beyond any machine's rotor.
    if (v > 0.5 * kMaxJointSpeed)
      throw NumericalError(
          time_, fmt::format("joint '{}' moves at {:.3g} (rad/s or m/s), beyond any drive: the "
                             "machine has blown up. Likely causes: time.mbd_dt too long for a "
                             "spring or contact, or an unbalanced load",
                             model_.machine.joints[u].name, v));
  }
  for (std::size_t i = 0; i < model_.loops.size(); ++i) {
    double gap = loop_gap(static_cast<int>(i));
    // Why 10 mm: far beyond solver drift (STACK.md: 0.16 mm at 1 kHz), so the loop has broken.
    if (gap > 0.01)
      throw NumericalError(
          time_, fmt::format("loop '{}' opened by {:.1f} mm; the constraint solver cannot "
                             "hold it: shorten time.mbd_dt, raise time.solver_iterations "
                             "or time.loop_erp",
                             model_.loops[i].name, gap * 1e3));
  }
}

void Multibody::write_state(ByteWriter& out) const {
  const btMultiBody& mb = *impl_->body;
  out.put(time_);
  out.put(static_cast<std::int64_t>(steps_));
  out.put_vector(drive_effort_);
  out.put(hitch_draft_);
  out.put(hitch_vertical_);
  out.put(static_cast<std::uint64_t>(mb.getNumLinks()));
  for (int l = 0; l < mb.getNumLinks(); ++l) {
    out.put(mb.getJointPos(l));
    out.put(mb.getJointVel(l));
  }
}

void Multibody::read_state(ByteReader& in) {
  Impl& I = *impl_;
  btMultiBody& mb = *I.body;
  time_ = in.get<double>();
  steps_ = static_cast<long>(in.get<std::int64_t>());
  in.get_vector(drive_effort_);
  if (drive_effort_.size() != model_.drives.size())
    in.fail("holds another number of drives than the scene");
  hitch_draft_ = in.get<double>();
  hitch_vertical_ = in.get<double>();
  if (in.get<std::uint64_t>() != static_cast<std::uint64_t>(mb.getNumLinks()))
    in.fail("holds another number of machine links than the scene");
  for (int l = 0; l < mb.getNumLinks(); ++l) {
    const double q = in.get<double>(), qd = in.get<double>();
    if (!std::isfinite(q) || !std::isfinite(qd)) in.fail("holds a non-finite joint state");
    mb.setJointPos(l, q);
    mb.setJointVel(l, qd);
  }
  mb.forwardKinematics(I.scratch_q, I.scratch_v);
  mb.updateCollisionObjectWorldTransforms(I.scratch_q, I.scratch_v);
}

void Multibody::set_drive_speed(int drive, double speed) {
  const auto i = static_cast<std::size_t>(drive);
  drive_angle0_[i] += drive_speed_[i] * (time_ - drive_since_[i]);
  drive_since_[i] = time_;
  drive_speed_[i] = speed;
  impl_->drive_motors[i]->setVelocityTarget(speed, 1.0);
}

double Multibody::joint_position(int joint) const {
  return impl_->body->getJointPos(impl_->joint_link[joint]);
}
double Multibody::joint_velocity(int joint) const {
  return impl_->body->getJointVel(impl_->joint_link[joint]);
}
double Multibody::hitch_position() const { return impl_->body->getJointPos(kCarriage); }
double Multibody::hitch_speed() const { return impl_->body->getJointVel(kCarriage); }
double Multibody::hitch_height() const {
  return link_state(model_.machine.root).pose.translation().z();
}

LinkState Multibody::link_state(int link) const {
  const Impl& I = *impl_;
  int bl = I.bullet_link[link];
  const btMultiBody& mb = *I.body;
  LinkState s;
  btTransform world = mb.getLink(bl).m_cachedWorldTransform;
  Iso3 bullet_frame = Iso3::Identity();
  bullet_frame.linear() = ei(world.getBasis());
  bullet_frame.translation() = ei(world.getOrigin());
  s.pose = bullet_frame * I.frames[link].in_link.inverse();
  s.com = bullet_frame.translation();
  // Velocities come in the link's own frame, index 0 being the base.
  I.body->compTreeLinkVelocities(I.omega.data(), I.vel.data());
  s.w = bullet_frame.linear() * ei(I.omega[bl + 1]);
  s.v = bullet_frame.linear() * ei(I.vel[bl + 1]);
  return s;
}

double Multibody::loop_gap(int loop) const {
  const model::Loop& l = model_.loops[loop];
  Vec3 a = link_state(l.a.link).pose * l.a.point;
  Vec3 b = link_state(l.b.link).pose * l.b.point;
  return (a - b).norm();
}

}  // namespace tilth::mbd
