#include "dem/state_io.h"

#include <array>

#include <fmt/format.h>

namespace tilth::dem {

namespace {

void put_vec3(ByteWriter& out, const Vec3& v) {
  for (int k = 0; k < 3; ++k) out.put(v[k]);
}

Vec3 get_vec3(ByteReader& in) {
  Vec3 v;
  for (int k = 0; k < 3; ++k) v[k] = in.get<double>();
  return v;
}

// The particle arrays in the order they are written: sizes and values as they are, so the
// read state is the written one bit for bit (capacity aside).
template <class S>
auto particle_doubles(S& s) {
  return std::array{&s.x,      &s.y,    &s.z,       &s.vx,     &s.vy,
                    &s.vz,     &s.wx,   &s.wy,      &s.wz,     &s.fx,
                    &s.fy,     &s.fz,   &s.tx,      &s.ty,     &s.tz,
                    &s.radius, &s.mass, &s.inertia, &s.liquid, &s.liquid_initial};
}

template <class C>
auto clump_vec3s(C& c) {
  return std::array{&c.x, &c.v, &c.L, &c.inertia, &c.f, &c.t};
}

// The neighbour list's lasting part. Its sort scratch (cell_of aside: the mesh pass reads
// cell_start between rebuilds) is rebuilt before use.
template <class L>
auto list_u32s(L& nl) {
  return std::array{&nl.row_start, &nl.nbr,     &nl.slab_start,
                    &nl.wall_p,    &nl.cell_of, &nl.cell_start};
}

template <class L>
auto list_doubles(L& nl) {
  return std::array{&nl.spring, &nl.wsx, &nl.wsy, &nl.wsz};
}

template <class L>
auto list_floats(L& nl) {
  return std::array{&nl.x0, &nl.y0, &nl.z0};
}

void check_size(ByteReader& in, std::size_t size, std::size_t n, const char* what) {
  if (size != n && size != 0)
    in.fail(fmt::format("holds {} values of {} for {} particles", size, what, n));
}

}  // namespace

void write_state(ByteWriter& out, const State& s) {
  out.put(static_cast<std::uint64_t>(s.n));
  for (const auto* v : particle_doubles(s)) out.put_vector(*v);
  out.put_vector(s.material);
  out.put_vector(s.id);
  out.put_vector(s.body);
  const Clumps& c = s.clumps;
  out.put_vector(c.id);
  out.put_vector(c.templ);
  out.put_vector(c.first);
  out.put_vector(c.members);
  out.put_vector(c.mass);
  out.put_vector(c.q);
  for (const auto* v : clump_vec3s(c)) out.put_vector(*v);
  out.put(c.next_id);
  out.put(static_cast<std::uint8_t>(s.liquid_unset));
  out.put(s.time);
  out.put(s.steps);
  out.put(s.next_id);
  out.put(s.removed);
  out.put(s.removed_mass);
  out.put(s.removed_liquid);
  out.put(s.spent);
  out.put(static_cast<std::uint8_t>(s.forces_valid));
  for (double v :
       {s.max_overlap_fraction, s.max_mesh_sweep, s.max_mesh_sweep_speed, s.max_mesh_sweep_time})
    out.put(v);

  const NeighbourList& nl = s.nl;
  out.put(nl.skin);
  out.put(nl.cell);
  put_vec3(out, nl.grid_lo);
  for (std::size_t g : {nl.gx, nl.gy, nl.gz, nl.pairs}) out.put(static_cast<std::uint64_t>(g));
  out.put(nl.r_max);
  for (const auto* v : list_u32s(nl)) out.put_vector(*v);
  for (const auto* v : list_doubles(nl)) out.put_vector(*v);
  for (const auto* v : list_floats(nl)) out.put_vector(*v);
  out.put_vector(nl.wall_w);
  out.put(static_cast<std::uint8_t>(nl.valid));
  out.put(static_cast<std::uint8_t>(nl.rebuild_requested));
  out.put(nl.builds);
}

void read_state(ByteReader& in, State& s) {
  s = State();
  s.n = static_cast<std::size_t>(in.get<std::uint64_t>());
  for (auto* v : particle_doubles(s)) in.get_vector(*v);
  in.get_vector(s.material);
  in.get_vector(s.id);
  in.get_vector(s.body);
  // Every array but the last two (the liquid, optional: empty or one value per particle).
  const auto doubles = particle_doubles(s);
  for (std::size_t i = 0; i + 2 < doubles.size(); ++i)
    if (doubles[i]->size() != s.n) in.fail("has a particle array of the wrong size");
  check_size(in, s.liquid.size(), s.n, "liquid");
  check_size(in, s.liquid_initial.size(), s.n, "initial liquid");
  check_size(in, s.body.size(), s.n, "clump membership");
  if (s.material.size() != s.n || s.id.size() != s.n)
    in.fail("has a particle array of the wrong size");
  Clumps& c = s.clumps;
  in.get_vector(c.id);
  in.get_vector(c.templ);
  in.get_vector(c.first);
  in.get_vector(c.members);
  in.get_vector(c.mass);
  in.get_vector(c.q);
  for (auto* v : clump_vec3s(c)) in.get_vector(*v);
  const std::size_t nc = c.id.size();
  for (std::size_t size : {c.templ.size(), c.first.size(), c.members.size(), c.mass.size(),
                           c.q.size(), c.x.size(), c.v.size(), c.L.size(), c.inertia.size()})
    if (size != nc) in.fail("has clump arrays of different sizes");
  c.next_id = in.get<std::uint32_t>();
  s.liquid_unset = in.get<std::uint8_t>() != 0;
  s.time = in.get<double>();
  s.steps = in.get<std::uint64_t>();
  s.next_id = in.get<std::uint32_t>();
  if (s.next_id > kMaxParticleIds) in.fail("holds more particle ids than tilth keeps");
  for (std::size_t i = 0; i < s.n; ++i)
    if (s.id[i] >= s.next_id) in.fail("has a particle id beyond next_id");
  if (std::string why = s.clump_inconsistency(); !why.empty()) in.fail("has " + why);
  s.removed = in.get<std::uint64_t>();
  s.removed_mass = in.get<double>();
  s.removed_liquid = in.get<double>();
  s.spent = in.get<std::uint64_t>();
  s.forces_valid = in.get<std::uint8_t>() != 0;
  for (double* v : {&s.max_overlap_fraction, &s.max_mesh_sweep, &s.max_mesh_sweep_speed,
                    &s.max_mesh_sweep_time})
    *v = in.get<double>();

  NeighbourList& nl = s.nl;
  nl.skin = in.get<double>();
  nl.cell = in.get<double>();
  nl.grid_lo = get_vec3(in);
  for (std::size_t* g : {&nl.gx, &nl.gy, &nl.gz, &nl.pairs})
    *g = static_cast<std::size_t>(in.get<std::uint64_t>());
  nl.r_max = in.get<double>();
  for (auto* v : list_u32s(nl)) in.get_vector(*v);
  for (auto* v : list_doubles(nl)) in.get_vector(*v);
  for (auto* v : list_floats(nl)) in.get_vector(*v);
  in.get_vector(nl.wall_w);
  nl.valid = in.get<std::uint8_t>() != 0;
  nl.rebuild_requested = in.get<std::uint8_t>() != 0;
  nl.builds = in.get<std::uint64_t>();
  // A valid list must index inside the arrays it was read with (a forged file must not
  // make the step read out of bounds).
  if (nl.valid) {
    const bool rows = nl.row_start.size() == s.n + 1 && nl.row_start.back() == nl.pairs &&
                      nl.pairs <= nl.nbr.size() && 3 * nl.pairs <= nl.spring.size();
    bool inside = rows;
    for (std::size_t p = 0; inside && p < nl.pairs; ++p) inside = nl.nbr[p] < s.n;
    for (std::size_t p = 0; inside && p < nl.wall_p.size(); ++p) inside = nl.wall_p[p] < s.n;
    inside = inside && nl.wall_w.size() == nl.wall_p.size() && nl.wsx.size() >= nl.wall_p.size();
    if (!inside) in.fail("has a neighbour list that does not fit its particles");
  }
}

void write_bonds(ByteWriter& out, const Bonds& b) {
  out.put_vector(b.params);
  out.put_vector(b.id_a);
  out.put_vector(b.id_b);
  out.put_vector(b.kind);
  out.put_vector(b.history);
  out.put_vector(b.intact);
  out.put_vector(b.load);
  out.put(b.broken);
  out.put(b.lost);
  out.put(static_cast<std::uint64_t>(b.parallel_min));
}

void read_bonds(ByteReader& in, Bonds& b, const State& s) {
  b = Bonds();
  in.get_vector(b.params);
  // Derived from the parameters by the same code as when the bonds formed: the same bits.
  for (const BondParams& p : b.params) b.constants.emplace_back(p);
  in.get_vector(b.id_a);
  in.get_vector(b.id_b);
  in.get_vector(b.kind);
  in.get_vector(b.history);
  in.get_vector(b.intact);
  in.get_vector(b.load);
  b.broken = in.get<std::uint64_t>();
  b.lost = in.get<std::uint64_t>();
  b.parallel_min = static_cast<std::size_t>(in.get<std::uint64_t>());
  const std::size_t nb = b.id_a.size();
  if (b.id_b.size() != nb || b.kind.size() != nb || b.history.size() != nb ||
      b.intact.size() != nb || b.load.size() != nb || b.constants.size() != b.params.size())
    in.fail("has bond arrays of different sizes");
  for (std::size_t k = 0; k < nb; ++k)
    if (b.kind[k] >= b.params.size() || b.id_a[k] >= s.next_id || b.id_b[k] >= s.next_id)
      in.fail("has a bond with an unknown kind or particle");
  // The index cache is rebuilt from the ids at the next pass (the same indices).
  b.indices_valid = false;
}

void write_mesh_walls(ByteWriter& out, const MeshWalls& walls) {
  out.put(static_cast<std::uint64_t>(walls.bodies.size()));
  for (const MeshBody& b : walls.bodies) {
    // The pose the last step placed it at: a nozzle's clearance check reads it before the
    // next step places the wall again.
    const Eigen::Matrix4d& m = b.wall.pose().matrix();
    for (int k = 0; k < 16; ++k) out.put(m.data()[k]);
    put_vec3(out, b.wall.velocity());
    put_vec3(out, b.wall.omega());
    put_vec3(out, b.torque_point);
    put_vec3(out, b.wrench.force);
    put_vec3(out, b.wrench.torque);
    out.put(static_cast<std::uint64_t>(b.contacts));
    out.put_vector(b.touching);
    out.put(b.liquid);
    out.put_vector(b.history);
    out.put(b.held_steps);
    out.put(b.held_deepest);
    out.put(b.held_deepest_time);
  }
}

void read_mesh_walls(ByteReader& in, MeshWalls& walls, const State& state) {
  if (in.get<std::uint64_t>() != walls.bodies.size())
    in.fail("holds another number of mesh walls than the scene");
  for (MeshBody& b : walls.bodies) {
    Iso3 pose;
    for (int k = 0; k < 16; ++k) pose.matrix().data()[k] = in.get<double>();
    const Vec3 velocity = get_vec3(in), omega = get_vec3(in);
    b.wall.set_motion(pose, velocity, omega);
    b.torque_point = get_vec3(in);
    b.wrench.force = get_vec3(in);
    b.wrench.torque = get_vec3(in);
    b.contacts = static_cast<std::size_t>(in.get<std::uint64_t>());
    in.get_vector(b.touching);
    for (std::uint32_t i : b.touching)
      if (i >= state.n) in.fail("has a mesh contact with a particle beyond the bed");
    b.liquid = in.get<double>();
    in.get_vector(b.history);
    b.held_steps = in.get<std::uint64_t>();
    b.held_deepest = in.get<double>();
    b.held_deepest_time = in.get<double>();
  }
}

}  // namespace tilth::dem
