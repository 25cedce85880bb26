// dem::IdIndexMap: particle id -> current index, refreshed only when the state may have been
// re-sorted or changed (a neighbour rebuild, a removal or insertion, another state). Bonds
// and clumps keep particle ids (stable) and look their particles up through it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tilth::dem {

struct IdIndexMap {
  // "No particle" (dem::kNone). Why here and not at namespace scope: model.h's
  // RollingModel::kNone would shadow it there.
  static constexpr std::uint32_t kMissing = 0xFFFFFFFFu;
  std::vector<std::uint32_t> index_of_id;  // id -> index or kMissing (state.next_id)
  std::uint64_t builds = ~std::uint64_t{0};
  std::size_t n = 0;
  std::uint32_t next_id = 0;
  const std::uint32_t* ids = nullptr;  // state.id.data() when the map was made

  // True when the map was rebuilt (indices cached from it must be refreshed too). S is
  // dem::State (a template: state.h includes this file).
  template <class S>
  bool refresh(const S& s) {
    if (builds == s.nl.builds && n == s.n && next_id == s.next_id && ids == s.id.data())
      return false;
    index_of_id.assign(s.next_id, kMissing);
    for (std::size_t i = 0; i < s.n; ++i) index_of_id[s.id[i]] = static_cast<std::uint32_t>(i);
    builds = s.nl.builds;
    n = s.n;
    next_id = s.next_id;
    ids = s.id.data();
    return true;
  }
  std::uint32_t operator[](std::uint32_t id) const {
    return id < index_of_id.size() ? index_of_id[id] : kMissing;
  }
  std::size_t bytes() const { return index_of_id.capacity() * sizeof(std::uint32_t); }
};

}  // namespace tilth::dem
