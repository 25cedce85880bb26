#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "scene/parse_bed.h"
#include "scene/parse_metrics.h"
#include "scene/parse_param_limits.h"
#include "scene/parse_sources.h"
#include "scene/spec.h"

namespace tilth::scene {

namespace {

constexpr int kFormatVersion = 1;

TimeSpec read_time(Reader r) {
  TimeSpec t;
  t.end = r.quantity("end", dim::kTime, Range::positive());
  // Overridden values are located at their "--set KEY=VALUE" (document.cpp).
  t.end_overridden = r.where("end").file.rfind("--set ", 0) == 0;
  t.mbd_dt_given = r.has("mbd_dt");
  t.mbd_dt = r.quantity_or("mbd_dt", dim::kTime, t.mbd_dt, Range::between(1e-8, 0.05));
  t.coupling_where = r.has("coupling") ? r.where("coupling") : r.where();
  t.coupling = r.integer_or("coupling", t.coupling, 1, 10000);
  t.solver_iterations = r.integer_or("solver_iterations", t.solver_iterations, 1, 10000);
  t.loop_erp = r.quantity_or("loop_erp", dim::kNone, t.loop_erp, Range::between(0.0, 1.0));
  r.finish();
  if (t.mbd_dt_given && t.mbd_dt > t.end) r.fail("mbd_dt", "is longer than the simulated time end");
  // Why a cap: beyond it a run would take years; it also keeps step counts in range.
  if (t.mbd_dt_given && t.end / t.mbd_dt > 1e11)
    r.fail("end", fmt::format("{:g} s at mbd_dt {:g} s is {:.3g} steps, more than any run can take",
                              t.end, t.mbd_dt, t.end / t.mbd_dt));
  return t;
}

DriveSpec read_drive(const std::string& name, Reader r) {
  DriveSpec d;
  d.name = name;
  if (r.has("joints")) {
    if (r.has("joint")) r.fail("joints", "give joint (one) or joints (a shaft), not both");
    d.shaft_joints = r.string_list("joints");
    if (d.shaft_joints.size() < 2)
      r.fail("joints", "a shaft has at least two joints (one joint: give joint)");
    d.joint_where = r.where("joints");
  } else {
    d.joint = r.string_or("joint", name);
    d.joint_where = r.has("joint") ? r.where("joint") : r.where();
  }
  d.speed = r.quantity_of("speed", {dim::kAngularVelocity, dim::kVelocity});
  d.speed_where = r.where("speed");
  if (r.has("max_torque") && r.has("max_force"))
    r.fail("max_force", "give max_torque (revolute) or max_force (prismatic), not both");
  if (r.has("max_torque")) {
    d.max_effort =
        Quantity{r.quantity("max_torque", dim::kTorque, Range::positive()), dim::kTorque};
    d.effort_where = r.where("max_torque");
  } else if (r.has("max_force")) {
    d.max_effort = Quantity{r.quantity("max_force", dim::kForce, Range::positive()), dim::kForce};
    d.effort_where = r.where("max_force");
  }
  r.finish();
  return d;
}

JointSpec read_joint(const std::string& name, Reader r) {
  JointSpec j;
  j.joint = name;
  j.where = r.where();
  if (r.has("stiffness"))
    j.stiffness = r.quantity_of("stiffness", {dim::kAngularStiffness, dim::kLinearStiffness});
  if (r.has("damping"))
    j.damping = r.quantity_of("damping", {dim::kAngularDamping, dim::kLinearDamping});
  if (r.has("rest")) j.rest = r.quantity_of("rest", {dim::kAngle, dim::kLength});
  if (j.stiffness && j.stiffness->value < 0.0) r.fail("stiffness", "must not be negative");
  if (j.damping && j.damping->value < 0.0) r.fail("damping", "must not be negative");
  r.finish();
  return j;
}

LoopSpec read_loop(const std::string& name, Reader r) {
  LoopSpec l;
  l.name = name;
  l.where = r.where();
  l.link_a = r.string("link_a");
  l.link_a_where = r.where("link_a");
  l.point_a = r.vec3("point_a", dim::kLength);
  l.link_b = r.string("link_b");
  l.link_b_where = r.where("link_b");
  l.point_b = r.vec3("point_b", dim::kLength);
  r.finish();
  if (l.link_a == l.link_b) r.fail("link_b", "a loop joins two different links");
  return l;
}

HitchSpec read_hitch(Reader r) {
  HitchSpec h;
  h.speed = r.quantity_or("speed", dim::kVelocity, 0.0);
  h.direction = r.vec3_or("direction", dim::kNone, Vec3::UnitX());
  if (std::abs(h.direction.z()) > 1e-12 || h.direction.norm() < 1e-12)
    r.fail("direction", "travel direction must be horizontal and non-zero, e.g. [1, 0, 0]");
  h.direction.normalize();
  std::string mode = r.choice("vertical", {"held", "float"}, "held");
  h.vertical = mode == "held" ? VerticalMode::kHeld : VerticalMode::kFloat;
  if (h.vertical == VerticalMode::kHeld) {
    if (r.has("down_force")) r.fail("down_force", "only used with 'vertical: float'");
    if (r.has("height")) h.height = r.quantity("height", dim::kLength);
  } else {
    if (r.has("height")) r.fail("height", "only used with 'vertical: held'");
    h.down_force = r.quantity("down_force", dim::kForce, Range::non_negative());
  }
  h.max_draft = r.quantity_or("max_draft", dim::kForce, h.max_draft, Range::positive());
  h.max_vertical = r.quantity_or("max_vertical", dim::kForce, h.max_vertical, Range::positive());
  r.finish();
  return h;
}

MachineSpec read_machine(Reader r) {
  MachineSpec m;
  m.urdf = r.existing_file("urdf");
  m.urdf_where = r.where("urdf");
  m.position_where = r.has("position") ? r.where("position") : r.where();
  m.position = r.vec3_or("position", dim::kLength, Vec3::Zero());
  m.rpy = r.vec3_or("rpy", dim::kAngle, Vec3::Zero());
  m.repeat_y_where = r.has("repeat_y") ? r.where("repeat_y") : r.where();
  m.repeat_y = r.quantity_or("repeat_y", dim::kLength, 0.0, Range::positive());
  m.height_from_where = r.has("height_from") ? r.where("height_from") : r.where();
  m.height_from_surface = r.choice("height_from", {"world", "surface"}, "world") == "surface";
  for (auto& [name, dr] : r.named_maps("drives")) m.drives.push_back(read_drive(name, dr));
  for (auto& [name, jr] : r.named_maps("joints")) m.joints.push_back(read_joint(name, jr));
  for (auto& [name, lr] : r.named_maps("loops")) m.loops.push_back(read_loop(name, lr));
  for (auto& [name, cr] : r.named_maps("contacts")) {
    ContactSpec c{name, cr.where(), cr.string("material"), cr.where("material")};
    cr.finish();
    m.contacts.push_back(c);
  }
  for (auto& [name, pr] : r.named_maps("patterns")) {
    PatternSpec p{name, pr.where(), pr.string("link"), pr.where("link"), 1, pr.where("count")};
    const double count = pr.quantity("count", dim::kNone, Range::between(1.0, 360.0));
    if (count != std::floor(count)) pr.fail("count", "must be a whole number of copies");
    p.count = static_cast<int>(count);
    pr.finish();
    m.patterns.push_back(p);
  }
  for (auto& [name, nr] : r.named_maps("nozzles")) m.nozzles.push_back(read_nozzle(name, nr));
  for (auto& [name, vr] : r.named_maps("valves")) m.valves.push_back(read_valve_set(name, vr));
  // A nozzle names its valve alone, so a valve name may be in one set only.
  for (std::size_t a = 0; a < m.valves.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      for (const ValveSpec& va : m.valves[a].valves)
        for (const ValveSpec& vb : m.valves[b].valves)
          if (va.name == vb.name)
            throw InputError(va.where, fmt::format("valve '{}' is in machine.valves.{} too: a "
                                                   "nozzle names its valve alone, so valve names "
                                                   "must differ across the sets",
                                                   va.name, m.valves[b].name));
  m.hitch = read_hitch(r.map("hitch", false));
  r.finish();
  return m;
}

GroundSpec read_ground(Reader r) {
  GroundSpec g;
  g.height = r.quantity_or("height", dim::kLength, g.height);
  g.friction = r.quantity_or("friction", dim::kNone, g.friction, Range::between(0.0, 10.0));
  g.restitution = r.quantity_or("restitution", dim::kNone, g.restitution, Range::between(0.0, 1.0));
  r.finish();
  return g;
}

FramesSpec read_frames(Reader r) {
  FramesSpec f;
  f.every = r.quantity_or("every", dim::kTime, f.every, Range::positive());
  f.width = r.integer_or("width", f.width, 16, 8192);
  f.height = r.integer_or("height", f.height, 16, 8192);
  if (r.has("camera") && r.has("eye"))
    r.fail("eye", "give a camera preset or eye/target, not both");
  if (r.has("eye")) {
    f.camera = "explicit";
    f.eye = r.vec3("eye", dim::kLength);
    f.target = r.vec3("target", dim::kLength);
    f.up = r.vec3_or("up", dim::kNone, f.up);
    if ((f.eye - f.target).norm() < 1e-9) r.fail("target", "must differ from eye");
  } else {
    f.camera = r.choice("camera", {"side", "top", "iso", "follow"}, f.camera);
  }
  f.fov = r.quantity_or("fov", dim::kAngle, f.fov, Range::between(0.01, 3.0));
  f.color_where = r.has("color") ? r.where("color") : r.where();
  f.color = r.choice("color", {"material", "kind", "layer", "liquid", "speed", "bond"}, f.color);
  if (auto slab = r.optional_map("slab")) {
    f.slab_normal = slab->vec3_or("normal", dim::kNone, f.slab_normal);
    if (f.slab_normal.norm() < 1e-12) slab->fail("normal", "must be non-zero");
    double lo = slab->quantity("from", dim::kLength), hi = slab->quantity("to", dim::kLength);
    if (hi <= lo) slab->fail("to", "must be above 'from'");
    f.slab = std::array<double, 2>{lo, hi};
    slab->finish();
  }
  r.finish();
  return f;
}

}  // namespace

SceneSpec parse_scene(const Document& doc) {
  Reader root(doc);
  SceneSpec s;
  s.file = doc.file();
  s.params = doc.params();
  s.settings = YAML::Clone(doc.root());
  int version = root.integer_or("tilth", kFormatVersion, 1, 1000);
  if (version != kFormatVersion)
    root.fail("tilth", fmt::format("scene format {} is not supported (this tilth reads {})",
                                   version, kFormatVersion));
  s.name = root.string_or("name", std::filesystem::path(doc.file()).stem().string());
  root.map("params", false);  // read by the Document
  check_param_limits(doc, root);
  s.gravity = root.vec3_or("gravity", dim::kAcceleration, s.gravity);
  s.time = read_time(root.map("time"));
  if (auto mr = root.optional_map("machine")) s.machine = read_machine(*mr);
  if (auto br = root.optional_map("bed")) s.bed = read_bed(*br, doc.folder());
  if (!s.machine && !s.bed)
    throw InputError(root.where(), "a scene needs a machine:, a bed:, or both");
  if (s.bed && s.machine && s.time.mbd_dt_given)
    throw InputError(root.map("time").where("mbd_dt"),
                     "with a bed, Bullet steps every time.coupling DEM steps: give time.coupling, "
                     "not time.mbd_dt");
  if (s.machine && !s.machine->nozzles.empty() && !s.bed)
    throw InputError(root.map("machine").where("nozzles"),
                     "machine.nozzles spray into a bed: the scene needs a bed: section");
  if (s.machine && !s.machine->contacts.empty() && !s.bed)
    throw InputError(root.map("machine").where("contacts"),
                     "machine.contacts needs a bed: section");
  if (s.machine && s.bed && s.bed->periodic_y && s.machine->repeat_y > 0.0) {
    // Why: a strip whose bed period is not a whole number of its repeats would join two
    // mismatched halves of the machine at the seam (a band cut in two).
    const double width = s.bed->bin_hi.y() - s.bed->bin_lo.y();
    const double strips = width / s.machine->repeat_y;
    if (std::abs(strips - std::round(strips)) > 1e-6 * std::max(1.0, strips))
      throw InputError(s.machine->repeat_y_where,
                       fmt::format("the periodic bed is {:g} m wide, {:.4g} strips of the "
                                   "machine's {:g} m repeat: make bed.bin.size's width a whole "
                                   "number of strips",
                                   width, strips, s.machine->repeat_y));
  }
  if (auto g = root.optional_map("ground")) s.ground = read_ground(*g);
  if (auto mr = root.optional_map("metrics")) s.metrics = read_metrics(*mr, s.bed);
  Reader out = root.map("output", false);
  s.output.log_every_where = out.where("log_every");
  s.output.log_every =
      out.quantity_or("log_every", dim::kTime, s.output.log_every, Range::positive());
  for (auto& [name, rr] : out.named_maps("rollers")) {
    s.output.rollers.push_back(
        {name, rr.where(), rr.quantity("radius", dim::kLength, Range::positive())});
    rr.finish();
  }
  for (auto& [name, rr] : out.named_maps("regions")) {
    if (!s.bed)
      throw InputError(rr.where(),
                       "output.regions weigh the bed's particles: the scene needs "
                       "a bed: section");
    std::array<Vec3, 2> box = read_box(rr.map("box"));
    s.output.regions.push_back(
        {name, rr.where(), box, rr.string_or("link", ""), rr.where("link")});  // "": fixed
    rr.finish();
  }
  s.output.stats_from = out.quantity_or("stats_from", dim::kTime, 0.0, Range::non_negative());
  // A shortened run (--end) may stop before the steady part: it runs, and says so.
  if (s.output.stats_from >= s.time.end && !s.time.end_overridden)
    out.fail("stats_from", "must be before time.end, or the summary has no rows to average");
  if (s.output.stats_from >= s.time.end)
    s.warnings.push_back(fmt::format(
        "the run ends at {:g} s, before output.stats_from ({:g} s): the signals' statistics "
        "cover no rows",
        s.time.end, s.output.stats_from));
  s.output.wall_margin = out.quantity_or("wall_margin", dim::kLength, 0.0, Range::non_negative());
  if (auto steady = out.optional_map("steady")) {
    if (steady->has("signals")) s.output.steady_signals = steady->string_list("signals");
    s.output.steady_batches = steady->integer_or("batches", s.output.steady_batches, 2, 1000);
    steady->finish();
  }
  if (auto frames = out.optional_map("frames")) s.output.frames = read_frames(*frames);
  if (auto snaps = out.optional_map("snapshots")) {
    s.output.snapshot_every = snaps->quantity("every", dim::kTime, Range::positive());
    snaps->finish();
  }
  if (auto pv = out.optional_map("paraview")) {
    s.output.paraview_every = pv->quantity("every", dim::kTime, Range::positive());
    pv->finish();
  }
  s.output.report = out.boolean_or("report", false);
  if (out.has("checkpoint_every")) {
    const std::string text = out.string("checkpoint_every");
    if (text == "auto")
      s.output.checkpoint_every = OutputSpec::kCheckpointAuto;
    else if (text == "none")
      s.output.checkpoint_every = 0.0;
    else
      s.output.checkpoint_every = out.quantity("checkpoint_every", dim::kTime, Range::positive());
  }
  out.finish();
  root.finish();
  if (s.machine && !s.bed && s.output.log_every < s.time.mbd_dt)
    throw InputError(out.where("log_every"),
                     fmt::format("output.log_every ({:g} s) is shorter than time.mbd_dt ({:g} s)",
                                 s.output.log_every, s.time.mbd_dt));
  return s;
}

SceneSpec load_scene(const std::string& path, const std::vector<Override>& overrides) {
  return parse_scene(Document::load(path, overrides));
}

}  // namespace tilth::scene
