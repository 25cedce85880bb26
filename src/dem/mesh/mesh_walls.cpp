// Sphere-mesh contact forces with the composed contact law (see mesh_walls.h).
#include "dem/mesh/mesh_walls.h"

#include <algorithm>
#include <cmath>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <fmt/format.h>

#include "dem/contact/contact_kernel.h"

namespace tilth::dem {

std::size_t MeshWalls::add(std::shared_ptr<const TriangleMesh> mesh, int material,
                           const Vec3& reference_in_mesh, std::string label) {
  if (label.empty()) label = fmt::format("mesh {}", bodies.size());
  bodies.push_back(MeshBody{MeshWall(std::move(mesh), reference_in_mesh),
                            std::move(label),
                            material,
                            Vec3::Zero(),
                            Wrench{},
                            0,
                            {},
                            0.0,
                            {},
                            {}});
  return bodies.size() - 1;
}

namespace {

// Why per-candidate sums: particles are processed in parallel, and each particle's
// contribution to the mesh wrench is summed first, then all of them in candidate order,
// so the wrench (and the particles) do not depend on the number of threads.
// The riskier of two contacts (ties to the lower particle index: thread-independent), and
// the deeper overlap of the two.
// The first history entry with a key not below `key` (history is sorted by key).
std::vector<MeshBody::History>::const_iterator history_from(const MeshBody& b, std::uint64_t key) {
  return std::lower_bound(b.history.begin(), b.history.end(), key,
                          [](const MeshBody::History& e, std::uint64_t kk) { return e.key < kk; });
}

void keep_riskier(MeshOverlap& into, const MeshOverlap& c) {
  const double deepest = std::max(into.deepest, c.deepest);
  const std::uint64_t held = into.held + c.held;
  const double held_deepest = std::max(into.held_deepest, c.held_deepest);
  const bool swept = c.max_sweep > into.max_sweep;
  const double ms = swept ? c.max_sweep : into.max_sweep;
  const double mv = swept ? c.max_sweep_speed : into.max_sweep_speed;
  if (c.risk > into.risk || (c.risk == into.risk && c.particle < into.particle)) into = c;
  into.deepest = deepest;
  into.max_sweep = ms;
  into.max_sweep_speed = mv;
  into.held = held;
  into.held_deepest = held_deepest;
}

template <class Rolling>
MeshOverlap body_forces(const Model& model, State& s, MeshWalls& mw, MeshBody& b,
                        std::size_t body) {
  const NeighbourList& nl = s.nl;
  b.contacts = 0;
  Vec3 lo, hi;
  b.wall.world_bounds(lo, hi);
  // Particles moved at most skin/2 since they were binned.
  const double grow = nl.r_max + 0.5 * nl.skin + 1e-9;
  const Vec3 qlo = lo - Vec3::Constant(grow);
  const Vec3 qhi = hi + Vec3::Constant(grow);
  const std::size_t dims[3] = {nl.gx, nl.gy, nl.gz};
  std::size_t c0[3], c1[3];
  mw.candidates.clear();
  mw.image_y.clear();
  // A periodic bed (periodic.h): each particle meets the part once, through its image
  // nearest the part's middle in y. A part that runs across the seam is built with its
  // neighbours' copies out past both seams (docs/physics-mesh.md, "Periodic beds").
  const Periodic& per = model.periodic();
  const double mid_y = 0.5 * (lo.y() + hi.y());
  bool outside = false;
  for (int a = 0; a < 3; ++a) {
    if (a == 1 && per.on) {
      c0[a] = 0;
      c1[a] = dims[a] - 1;
      continue;
    }
    const double l = (qlo[a] - nl.grid_lo[a]) / nl.cell;
    const double h = (qhi[a] - nl.grid_lo[a]) / nl.cell;
    if (h < 0.0 || l >= static_cast<double>(dims[a])) outside = true;
    c0[a] = l <= 0.0 ? 0 : static_cast<std::size_t>(l);
    c1[a] = std::min(dims[a] - 1, static_cast<std::size_t>(std::max(h, 0.0)));
  }
  if (!outside)
    for (std::size_t ix = c0[0]; ix <= c1[0]; ++ix)
      for (std::size_t iy = c0[1]; iy <= c1[1]; ++iy)
        for (std::size_t iz = c0[2]; iz <= c1[2]; ++iz) {
          const std::size_t c = (ix * nl.gy + iy) * nl.gz + iz;
          for (std::uint32_t i = nl.cell_start[c]; i < nl.cell_start[c + 1]; ++i) {
            const double ri = s.radius[i];
            const double yi = per.on ? mid_y + per.dy(s.y[i] - mid_y) : s.y[i];
            if (s.x[i] < lo.x() - ri || yi < lo.y() - ri || s.z[i] < lo.z() - ri ||
                s.x[i] > hi.x() + ri || yi > hi.y() + ri || s.z[i] > hi.z() + ri)
              continue;
            mw.candidates.push_back(i);
            mw.image_y.push_back(yi);
          }
        }
  const auto nc = static_cast<std::ptrdiff_t>(mw.candidates.size());
  mw.sums.assign(7 * mw.candidates.size(), 0.0);
#ifdef _OPENMP
  const std::size_t nt = static_cast<std::size_t>(omp_get_max_threads());
#else
  const std::size_t nt = 1;
#endif
  if (mw.threads.size() < nt) mw.threads.resize(nt);
  for (auto& t : mw.threads) t.next.clear();

  const PairConstants* prow = &model.pair(0, b.material);
  const std::size_t nm = static_cast<std::size_t>(model.material_count());
  const double dt = model.dt();
  const Vec3 wall_omega = b.wall.omega();
  const Vec3 about = b.torque_point;
  const int liquid_material = model.spec().liquid ? model.spec().liquid->material : -1;
  MeshOverlap deepest;
  deepest.body = body;
#pragma omp parallel if (nc >= 256)
  {
    MeshOverlap mine;
    mine.body = body;
#ifdef _OPENMP
    MeshWalls::PerThread& t = mw.threads[static_cast<std::size_t>(omp_get_thread_num())];
#else
    MeshWalls::PerThread& t = mw.threads[0];
#endif
#pragma omp for schedule(dynamic, 16)
    for (std::ptrdiff_t q = 0; q < nc; ++q) {
      const std::uint32_t i = mw.candidates[static_cast<std::size_t>(q)];
      const double ri = s.radius[i];
      const Vec3 centre(s.x[i], mw.image_y[static_cast<std::size_t>(q)], s.z[i]);
      std::size_t n_hit = b.wall.contacts(centre, ri, 0.0, t.scratch, t.buffer);
      if (n_hit > t.buffer.size()) {
        t.buffer.resize(2 * n_hit);
        n_hit = b.wall.contacts(centre, ri, 0.0, t.scratch, t.buffer);
      }
      // A centre behind a face: the patches this particle touched last step hold it
      // (mesh_contact.h), looked up only then (history keys are id << 32 | feature, sorted).
      // An edge or corner it touched holds it by the patches of the faces around it: so a
      // sphere driven over a blade's edge into the blade is pushed back out.
      if (t.scratch.behind_a_face) {
        t.held.clear();
        const TriangleMesh& tm = b.wall.mesh();
        const std::uint64_t first = static_cast<std::uint64_t>(s.id[i]) << 32;
        // Why the faces around an edge or corner: they hold a sphere driven over it.
        auto hold_faces = [&](std::span<const std::uint32_t> faces) {
          for (std::uint32_t f : faces)
            t.held.push_back(feature_key(FeatureKind::kPatch, tm.triangle_patch(f)));
        };
        for (auto it = history_from(b, first); it != b.history.end() && (it->key >> 32) == s.id[i];
             ++it) {
          const auto feature = static_cast<std::uint32_t>(it->key);
          const std::uint32_t index = feature_index(feature);
          switch (feature_kind(feature)) {
            case FeatureKind::kPatch:
              t.held.push_back(feature);
              break;
            case FeatureKind::kEdge:
              hold_faces(tm.edge_faces(index));
              break;
            case FeatureKind::kVertex:
              hold_faces(tm.vertex_faces(index));
              break;
          }
        }
        std::sort(t.held.begin(), t.held.end());
        t.held.erase(std::unique(t.held.begin(), t.held.end()), t.held.end());
        if (!t.held.empty()) {
          n_hit = b.wall.contacts(centre, ri, 0.0, t.scratch, t.buffer, t.held);
          if (n_hit > t.buffer.size()) {
            t.buffer.resize(2 * n_hit);
            n_hit = b.wall.contacts(centre, ri, 0.0, t.scratch, t.buffer, t.held);
          }
        }
      }
      double* sum = &mw.sums[7 * static_cast<std::size_t>(q)];
      for (std::size_t k = 0; k < n_hit; ++k) {
        const MeshContact& mc = t.buffer[k];
        const double d = mc.overlap;
        if (!(d > 0.0)) continue;
        // Body 1 the sphere, body 2 the wall: n from the sphere into the wall.
        const double n[3] = {-mc.normal.x(), -mc.normal.y(), -mc.normal.z()};
        const double wxi = s.wx[i], wyi = s.wy[i], wzi = s.wz[i];
        // Contact point in the middle of the overlap, lever arm a_i = R_i - d/2; the
        // mesh feels the opposite force at the same point (angular momentum balances).
        const double ai = ri - 0.5 * d;
        const Vec3 cp = centre + ai * Vec3(n[0], n[1], n[2]);
        const Vec3 vw = b.wall.velocity_at(cp);
        const double v[3] = {s.vx[i] + ai * (wyi * n[2] - wzi * n[1]) - vw.x(),
                             s.vy[i] + ai * (wzi * n[0] - wxi * n[2]) - vw.y(),
                             s.vz[i] + ai * (wxi * n[1] - wyi * n[0]) - vw.z()};
        // The rolling law's spin: relative to the wall, or the particle's own (EDEM).
        const double ow = Rolling::kOwnSpin ? 0.0 : 1.0;
        const double w[3] = {wxi - ow * wall_omega.x(), wyi - ow * wall_omega.y(),
                             wzi - ow * wall_omega.z()};
        const std::uint64_t key = (static_cast<std::uint64_t>(s.id[i]) << 32) | mc.feature;
        MeshBody::History h{key, {0.0, 0.0, 0.0}};
        const auto it = history_from(b, key);
        if (it != b.history.end() && it->key == key) h = *it;
        ContactResult r;
        contact_force<Rolling>(prow[static_cast<std::size_t>(s.material[i]) * nm], d, ri, s.mass[i],
                               n, v, w, dt, h.s, r);
        t.next.push_back(h);
        s.fx[i] += r.f[0];
        s.fy[i] += r.f[1];
        s.fz[i] += r.f[2];
        s.tx[i] += ai * r.tt[0] + ri * r.mr[0];
        s.ty[i] += ai * r.tt[1] + ri * r.mr[1];
        s.tz[i] += ai * r.tt[2] + ri * r.mr[2];
        // Reaction on the mesh: -F at cp, and the rolling couple -R_i m_r.
        const Vec3 f(-r.f[0], -r.f[1], -r.f[2]);
        const Vec3 tq = (cp - about).cross(f) - ri * Vec3(r.mr[0], r.mr[1], r.mr[2]);
        sum[0] += f.x();
        sum[1] += f.y();
        sum[2] += f.z();
        sum[3] += tq.x();
        sum[4] += tq.y();
        sum[5] += tq.z();
        sum[6] += 1.0;
        const double vn = v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
        const double fraction = 0.5 * d / ri;
        // A liquid particle is caught by the part in this step (dem/liquid/liquid_parts.h):
        // where it would be one step on does not matter.
        const bool caught = s.material[i] == liquid_material;
        const double ahead = caught ? fraction : 0.5 * (d + std::max(0.0, vn) * dt) / ri;
        // The sweep is the sliding part of the relative motion (the approach is `ahead`'s).
        const double speed =
            std::sqrt(std::max(0.0, v[0] * v[0] + v[1] * v[1] + v[2] * v[2] - vn * vn));
        const double sweep = caught ? 0.0 : speed * dt / ri;
        // Every contact is held past the surface by the faces it was on or around (above).
        const double risk = std::max(
            {fraction / kMeshOverlapLimit, ahead / kMeshCrossingLimit, sweep / kMeshSweepLimit});
        if (d > ri) {
          ++mine.held;
          mine.held_deepest = std::max(mine.held_deepest, d / ri);
        }
        mine.deepest = std::max(mine.deepest, fraction);
        if (sweep > mine.max_sweep) {
          mine.max_sweep = sweep;
          mine.max_sweep_speed = speed;
        }
        if (risk > mine.risk) {
          const double ms = mine.max_sweep, mv = mine.max_sweep_speed;
          const std::uint64_t nh = mine.held;
          const double hd = mine.held_deepest;
          mine = MeshOverlap{mine.deepest, risk,  fraction, ahead, i,  body, cp,
                             vn,           sweep, speed,    ms,    mv, nh,   hd};
        }
      }
    }
#pragma omp critical(tilth_mesh_deepest)
    keep_riskier(deepest, mine);
  }
  b.held_steps += deepest.held;
  if (deepest.held_deepest > b.held_deepest) {
    b.held_deepest = deepest.held_deepest;
    b.held_deepest_time = s.time;
  }
  Wrench wr;
  b.touching.clear();
  for (std::ptrdiff_t q = 0; q < nc; ++q) {
    const double* sum = &mw.sums[7 * static_cast<std::size_t>(q)];
    wr.force += Vec3(sum[0], sum[1], sum[2]);
    wr.torque += Vec3(sum[3], sum[4], sum[5]);
    b.contacts += static_cast<std::size_t>(sum[6]);
    if (sum[6] > 0.0) b.touching.push_back(mw.candidates[static_cast<std::size_t>(q)]);
  }
  b.wrench = wr;
  // New history: keys are unique, so sorting makes the order independent of the threads.
  b.next.clear();
  for (auto& t : mw.threads) b.next.insert(b.next.end(), t.next.begin(), t.next.end());
  std::sort(b.next.begin(), b.next.end(),
            [](const MeshBody::History& p, const MeshBody::History& q) { return p.key < q.key; });
  b.history.swap(b.next);
  return deepest;
}

template <class Rolling>
MeshOverlap all_bodies(const Model& model, State& s, MeshWalls& mw) {
  MeshOverlap m;
  for (std::size_t k = 0; k < mw.bodies.size(); ++k) {
    keep_riskier(m, body_forces<Rolling>(model, s, mw, mw.bodies[k], k));
  }
  return m;
}

}  // namespace

MeshOverlap mesh_forces(const Model& model, State& s, MeshWalls& mw) {
  switch (model.rolling()) {
    case RollingModel::kNone:
      return all_bodies<NoRolling>(model, s, mw);
    case RollingModel::kConstantTorque:
      return all_bodies<ConstantTorqueRolling>(model, s, mw);
    case RollingModel::kEdem:
      return all_bodies<OwnSpinRolling>(model, s, mw);
  }
  return {};
}

}  // namespace tilth::dem
