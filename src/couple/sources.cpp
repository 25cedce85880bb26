// Particle sources in a run (see sources.h).
#include "couple/sources.h"

#include <numbers>

#include <fmt/format.h>

#include "core/error.h"
#include "core/posed_box.h"
#include "dem/liquid/liquid.h"

namespace tilth::couple {

Sources::Sources(const model::Model& model) : model_(model) {
  if (!model.bed) return;
  for (const dem::StreamSpec& s : model.bed->streams) streams_.emplace_back(*model.bed->dem, s);
  carried_.resize(streams_.size());
  for (const model::NozzleModel& n : model.nozzles) nozzles_.emplace_back(*model.bed->dem, n.spray);
}

void Sources::add_stream(const dem::StreamSpec& spec) {
  streams_.emplace_back(*model_.bed->dem, spec);
}

void Sources::emit(dem::State& bed, const mbd::Multibody* machine, double dt,
                   const LinkWalls* walls) {
  std::size_t made = 0;
  for (std::size_t k = 0; k < streams_.size(); ++k) {
    if (k < model_.stream_links.size() && model_.stream_links[k] >= 0)
      carry_stream(k, *machine, bed.time);
    made += streams_[k].emit(bed);
  }
  if (machine) made += emit_nozzles(bed, *machine, dt, walls);
  // New particles get their liquid now, so the log's liquid account includes them at once.
  if (made > 0 && model_.bed->dem->spec().liquid) dem::init_liquid(*model_.bed->dem, bed);
}

namespace {

// A nozzle's orifice must stay clear of the coupled parts: a part passing within a droplet
// radius of it would strike a real nozzle, and droplets made there start inside the part,
// where the one-sided mesh contact cannot see them (they come out deep in it, elsewhere).
void check_orifice_clear(const model::Model& model, const model::NozzleModel& nm,
                         const Vec3& orifice, double radius, const LinkWalls& walls, double time) {
  for (std::size_t i = 0; i < walls.count(); ++i) {
    const dem::MeshWall& wall = walls.walls().bodies[i].wall;
    Vec3 lo, hi;
    wall.world_bounds(lo, hi);
    if ((orifice.array() < lo.array() - radius).any() ||
        (orifice.array() > hi.array() + radius).any())
      continue;
    const double d = wall.signed_distance(orifice);
    if (d >= radius) continue;
    const model::Link& part = model.machine.links[static_cast<std::size_t>(walls.link(i))];
    const model::Link& carrier = model.machine.links[static_cast<std::size_t>(nm.link)];
    throw InputError(
        nm.where,
        fmt::format("nozzle '{}' (on link '{}', orifice at {:.4f} {:.4f} {:.4f} m) is {} link "
                    "'{}' at t = {:.6g} s: the part passes over the orifice, where it would "
                    "strike a real nozzle and droplets would start inside it. Move the nozzle "
                    "out of the part's path",
                    nm.name, carrier.name, orifice.x(), orifice.y(), orifice.z(),
                    d < 0.0 ? fmt::format("inside (by {:.1f} mm)", -1e3 * d)
                            : fmt::format("{:.1f} mm, less than its droplets' radius "
                                          "({:.1f} mm), from",
                                          1e3 * d, 1e3 * radius),
                    part.name, time));
  }
}

}  // namespace

void Sources::carry_stream(std::size_t k, const mbd::Multibody& machine, double time) {
  Carried& c = carried_[k];
  const dem::StreamSpec& given = model_.bed->streams[k];  // in the link's frame
  const int link = model_.stream_links[k];
  const mbd::LinkState ls = machine.link_state(link);
  const Mat3 R = ls.pose.linear();
  Vec3 lo, hi;
  posed_box_bounds(ls.pose, given.region.lo, given.region.hi, lo, hi);
  if (!c.placed) {
    c.start = R;
    c.placed = true;
  }
  // A factory outside the domain would make particles that leave as they are made. Why at
  // its start, not the run's: a stream that starts later (SPEC M2's fertiliser, once the
  // shovel is in the bed) may ride in from outside.
  if (!c.checked && time + 0.5 * model_.base_dt() >= given.start) {
    c.checked = true;
    const dem::Box& d = model_.bed->dem->domain();
    if (!d.contains(dem::Box{lo, hi})) {
      const scene::SourceSpec& src = model_.bed->spec.sources[k];
      throw InputError(
          src.where, fmt::format("stream '{}' moves with link '{}' and starts at [{:.4g}, "
                                 "{:.4g}, {:.4g}] .. [{:.4g}, {:.4g}, {:.4g}] m (t = {:.6g} s), "
                                 "not inside the bed's domain [{:.4g}, {:.4g}, {:.4g}] .. "
                                 "[{:.4g}, {:.4g}, {:.4g}] m (the bin, 1 m above it)",
                                 src.name, src.link, lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z(),
                                 time, d.lo.x(), d.lo.y(), d.lo.z(), d.hi.x(), d.hi.y(), d.hi.z()));
    }
  }
  // The box stays the region given only while the link does not turn (it is axis-aligned).
  const double turned = Eigen::AngleAxisd(c.start.transpose() * R).angle();
  if (turned > 1e-3) {
    const scene::SourceSpec& src = model_.bed->spec.sources[k];
    throw InputError(src.where,
                     fmt::format("stream '{}' moves with link '{}', which has turned {:.3g} deg "
                                 "at t = {:.6g} s: a stream's region is a box, carried only by a "
                                 "link that does not turn (more than 1 mrad)",
                                 src.name, src.link, turned * 180.0 / std::numbers::pi, time));
  }
  // New particles move with the link's point at the region's centre, plus their own velocity.
  const Vec3 centre = 0.5 * (lo + hi);
  streams_[k].carry({lo, hi}, R * given.velocity + ls.v + ls.w.cross(centre - ls.com));
}

std::size_t Sources::emit_nozzles(dem::State& bed, const mbd::Multibody& machine, double dt,
                                  const LinkWalls* walls) {
  std::size_t made = 0;
  for (std::size_t k = 0; k < nozzles_.size(); ++k) {
    const model::NozzleModel& nm = model_.nozzles[k];
    const mbd::LinkState ls = machine.link_state(nm.link);
    dem::NozzlePose pose;
    pose.position = ls.pose * nm.position;
    pose.axis = (ls.pose.linear() * nm.direction).normalized();
    pose.fan_axis = ls.pose.linear() * nm.fan_axis;
    // The nozzle point moves with the link: v_com + w x (p - com).
    pose.velocity = ls.v + ls.w.cross(pose.position - ls.com);
    if (nm.window_joint < 0)
      pose.open = true;
    else if (nm.encoder_counts > 0)
      pose.open = dem::count_window_open(
          dem::encoder_count(machine.joint_position(nm.window_joint), nm.encoder_counts),
          nm.encoder_counts, nm.count_from, nm.count_to);
    else
      pose.open = dem::angle_window_open(machine.joint_position(nm.window_joint), nm.window_from,
                                         nm.window_to);
    if (walls)
      check_orifice_clear(model_, nm, pose.position, nm.spray.size.largest(), *walls, bed.time);
    made += nozzles_[k].emit(bed, pose, dt);
  }
  return made;
}

std::vector<std::string> source_columns(const model::Model& model) {
  std::vector<std::string> c;
  auto add = [&](const std::string& name) {
    c.push_back("source." + name + ".made");
    c.push_back("source." + name + ".mass");
  };
  if (model.bed)
    for (const scene::SourceSpec& s : model.bed->spec.sources) add(s.name);
  // Nozzles spray only into a bed, from a machine.
  if (model.bed && model.has_machine())
    for (const model::NozzleModel& n : model.nozzles) add(n.name);
  return c;
}

std::vector<std::string> Sources::columns() const { return source_columns(model_); }

void Sources::sample(std::vector<double>& row) const {
  auto add = [&](const dem::SourceTally& t) {
    row.push_back(static_cast<double>(t.made));
    row.push_back(t.mass);
  };
  for (std::size_t k = 0; k < model_.bed->streams.size(); ++k) add(streams_[k].tally());
  for (const dem::Nozzle& n : nozzles_) add(n.tally());
}

void Sources::write_state(ByteWriter& out) const {
  out.put(static_cast<std::uint64_t>(streams_.size()));
  out.put(static_cast<std::uint64_t>(nozzles_.size()));
  for (const dem::Stream& s : streams_) s.write_state(out);
  for (const dem::Nozzle& n : nozzles_) n.write_state(out);
}

void Sources::read_state(ByteReader& in) {
  if (in.get<std::uint64_t>() != streams_.size() || in.get<std::uint64_t>() != nozzles_.size())
    in.fail("holds another number of streams or nozzles than the scene");
  for (dem::Stream& s : streams_) s.read_state(in);
  for (dem::Nozzle& n : nozzles_) n.read_state(in);
}

}  // namespace tilth::couple
