#include "couple/landing.h"

#include <algorithm>
#include <cmath>

#include "dem/neighbour/neighbour.h"

namespace tilth::couple {

Landing::Landing(const model::Model& model) : model_(model) {
  const scene::ThrowingSpec& t = *model.scene.metrics.throwing;
  material_ = model.bed->dem->material_index(t.material);
  floor_ = model.scene.bed->bin_lo.z();
  height_ = t.height;
  rest_speed_ = t.rest_speed;
  remove_ = t.remove;
}

std::vector<std::uint8_t> Landing::at_rest(const dem::State& s) const {
  const dem::Clumps& cl = s.clumps;
  std::vector<std::uint8_t> flag(cl.next_id, 0);
  if (cl.size() == 0) return flag;
  // Per clump id: the fastest member's speed, and whether its members are of the material.
  std::vector<double> fastest(cl.next_id, 0.0);
  std::vector<std::uint8_t> counted(cl.next_id, 0);
  for (std::size_t i = 0; i < s.n; ++i) {
    if (!s.is_member(i)) continue;
    const std::uint32_t b = s.body[i];
    const double v2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i];
    fastest[b] = std::max(fastest[b], v2);
    counted[b] = s.material[i] == material_ ? 1 : 0;
  }
  const double rest2 = rest_speed_ * rest_speed_;
  for (std::size_t c = 0; c < cl.size(); ++c) {
    const std::uint32_t b = cl.id[c];
    flag[b] = counted[b] && fastest[b] < rest2 && cl.x[c].z() - floor_ < height_ ? 1 : 0;
  }
  return flag;
}

std::vector<LandedPiece> Landing::landed_now(const dem::State& s) const {
  std::vector<LandedPiece> out = landed_;
  const std::vector<std::uint8_t> flag = at_rest(s);
  const dem::Clumps& cl = s.clumps;
  for (std::size_t c = 0; c < cl.size(); ++c)
    if (flag[cl.id[c]]) out.push_back({s.time, cl.x[c].x(), cl.x[c].y(), cl.mass[c]});
  return out;
}

void Landing::sweep(dem::State& s) {
  if (!remove_) return;
  const std::vector<std::uint8_t> flag = at_rest(s);
  const dem::Clumps& cl = s.clumps;
  for (std::size_t c = 0; c < cl.size(); ++c) {
    if (!flag[cl.id[c]]) continue;
    landed_.push_back({s.time, cl.x[c].x(), cl.x[c].y(), cl.mass[c]});
    landed_mass_ += cl.mass[c];
    s.retire.push_back(cl.id[c]);
  }
  // Why now: the build takes them out keeping every other contact's history (by id).
  if (!s.retire.empty()) dem::rebuild_neighbours(*model_.bed->dem, s);
}

double Landing::mass_in_bed(const dem::State& s) const {
  const dem::Clumps& cl = s.clumps;
  const auto& templates = model_.bed->dem->templates();
  double m = 0.0;
  for (std::size_t c = 0; c < cl.size(); ++c)
    if (templates[cl.templ[c]].material == material_) m += cl.mass[c];
  return m;
}

void Landing::sample(std::vector<double>& row) const {
  row.push_back(static_cast<double>(landed_.size()));
  row.push_back(landed_mass_);
}

void Landing::write_state(ByteWriter& out) const {
  out.put(static_cast<std::uint64_t>(landed_.size()));
  for (const LandedPiece& p : landed_)
    for (double v : {p.t, p.x, p.y, p.mass}) out.put(v);
  out.put(landed_mass_);
}

void Landing::read_state(ByteReader& in) {
  const auto n = in.get<std::uint64_t>();
  if (n > (1ull << 32)) in.fail("holds an impossible count of landed pieces");
  landed_.resize(static_cast<std::size_t>(n));
  for (LandedPiece& p : landed_)
    for (double* v : {&p.t, &p.x, &p.y, &p.mass}) *v = in.get<double>();
  landed_mass_ = in.get<double>();
}

}  // namespace tilth::couple
