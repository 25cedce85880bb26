// Bytes a vector holds allocated (its capacity, not its size): what the memory reports of
// the state, the bonds and the clumps add up.
#pragma once

#include <cstddef>

namespace tilth::dem {

template <class V>
std::size_t capacity_bytes(const V& v) {
  return v.capacity() * sizeof(typename V::value_type);
}

}  // namespace tilth::dem
