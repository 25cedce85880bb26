// Bookkeeping of dem::Clumps (clumps.h): memory, angular velocity, compaction.
#include "dem/clumps/clumps.h"
#include "dem/capacity_bytes.h"

namespace tilth::dem {

namespace {

template <class V>
void keep_only(V& v, const std::vector<std::uint8_t>& keep) {
  std::size_t w = 0;
  for (std::size_t c = 0; c < v.size(); ++c)
    if (keep[c]) v[w++] = v[c];
  v.resize(w);
}
}  // namespace

std::size_t Clumps::bytes() const {
  return capacity_bytes(id) + capacity_bytes(templ) + capacity_bytes(first) +
         capacity_bytes(members) + capacity_bytes(x) + capacity_bytes(q) + capacity_bytes(v) +
         capacity_bytes(L) + capacity_bytes(mass) + capacity_bytes(inertia) + capacity_bytes(f) +
         capacity_bytes(t) + map.bytes();
}

Vec3 Clumps::omega(std::size_t c) const {
  return q[c] * (q[c].conjugate() * L[c]).cwiseQuotient(inertia[c]);
}

void Clumps::compact(const std::vector<std::uint8_t>& keep) {
  keep_only(id, keep);
  keep_only(templ, keep);
  keep_only(first, keep);
  keep_only(members, keep);
  keep_only(x, keep);
  keep_only(q, keep);
  keep_only(v, keep);
  keep_only(L, keep);
  keep_only(mass, keep);
  keep_only(inertia, keep);
  f.resize(id.size());
  t.resize(id.size());
}

}  // namespace tilth::dem
