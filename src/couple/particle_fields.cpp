#include "couple/particle_fields.h"

#include <algorithm>
#include <cmath>

#include "couple/bed_source.h"
#include "dem/id_map.h"

namespace tilth::couple {

void StartLayers::remember(const dem::State& bed) {
  if (!start_z_.empty() || bed.n == 0) return;
  start_z_.assign(bed.next_id, 0.0);
  // The run's surface (free spheres' tops, 99th percentile): standing stubble, or a sphere
  // resting high, must not put the whole soil a layer or more down.
  start_surface_ = surface_height(bed);
  for (std::size_t i = 0; i < bed.n; ++i) start_z_[bed.id[i]] = bed.z[i];
}

int StartLayers::layer(const dem::State& bed, std::size_t i) const {
  const double z0 = bed.id[i] < start_z_.size() ? start_z_[bed.id[i]] : start_surface_;
  // Why the floor at 0: what started above the surface (straw on it, stubble standing in it)
  // is in the top layer, not a layer of its own.
  return static_cast<int>(
      std::clamp(std::floor((start_surface_ - z0) / kLayer), 0.0, static_cast<double>(kDeepest)));
}

std::size_t clump_template_count(const dem::State& bed) {
  std::size_t templates = 0;
  for (std::size_t c = 0; c < bed.clumps.size(); ++c)
    templates = std::max(templates, static_cast<std::size_t>(bed.clumps.templ[c]) + 1);
  return templates;
}

std::vector<std::int32_t> particle_kinds(const dem::State& bed, std::size_t material_count) {
  std::vector<std::int32_t> kind(bed.n);
  std::vector<std::uint32_t> templ_of(bed.clumps.next_id, 0);
  for (std::size_t c = 0; c < bed.clumps.size(); ++c)
    templ_of[bed.clumps.id[c]] = bed.clumps.templ[c];
  const auto nm = static_cast<std::int32_t>(material_count);
  for (std::size_t i = 0; i < bed.n; ++i)
    kind[i] = bed.is_member(i) ? nm + static_cast<std::int32_t>(templ_of[bed.body[i]])
                               : static_cast<std::int32_t>(bed.material[i]);
  return kind;
}

std::vector<std::int32_t> bond_counts(const dem::State& bed, const dem::Bonds* bonds) {
  std::vector<std::int32_t> count(bed.n, 0);
  if (!bonds) return count;
  dem::IdIndexMap index;
  index.refresh(bed);
  for (std::size_t k = 0; k < bonds->size(); ++k)
    for (std::uint32_t id : {bonds->id_a[k], bonds->id_b[k]})
      if (index[id] != dem::kNone) ++count[index[id]];
  return count;
}

void StartLayers::write_state(ByteWriter& out) const {
  out.put_vector(start_z_);
  out.put(start_surface_);
}

void StartLayers::read_state(ByteReader& in) {
  in.get_vector(start_z_);
  start_surface_ = in.get<double>();
}

}  // namespace tilth::couple
