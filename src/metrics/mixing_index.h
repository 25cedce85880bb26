// The mixing index of SPEC M1 (the liquid-soil mixing study): how evenly two kinds of
// particles (wet and dry soil) share the sub-cells of a sampling space. One code for both
// sources: the simulation counts particles per sub-cell (metrics/sampling_space.h), the
// photograph counts pixels (photo/photo_index.h).
//
// Definition (SPEC M1, "Metric: mixing index"), E = 2 types, n_ki the count of type k in
// sub-cell i:
//   f_k   = max(sum_i n_1i, sum_i n_2i) / sum_i n_ki          participation factor
//   P_ki  = n_ki f_k / max(n_1i f_1, n_2i f_2)                proportion factor
//   I'_i  = (2 - sum_k P_ki) / (E - 1)  if P_wet,i = 1, else (sum_k P_ki - 2) / (E - 1)
//   I_i   = (I'_i + 1) / 2
//   I     = (1 / N) sum_i I_i sum_k n_ki,  N = sum_i sum_k n_ki
// Cases the formula leaves open, decided here (docs/models/m1_machine.md, "Mixing index"):
//   - an empty sub-cell (no particle of either type) has no I_i (NaN) and weighs nothing in I;
//   - a type absent from the whole space (sum_i n_ki = 0) has f_k infinite and n_ki = 0 in
//     every cell: n_ki f_k is taken as 0, so P_ki = 0 and the other type is alone (I = 0
//     when all are dry, 1 when all are wet);
//   - a space with no particle at all has no index (NaN).
#pragma once

#include <cstdint>
#include <vector>

namespace tilth::metrics {

struct CellCount {
  double dry = 0.0;  // type 1: particles (or pixels) at or below the initial liquid content
  double wet = 0.0;  // type 2: above it
};

struct MixingIndex {
  double index = 0.0;         // I, in [0, 1]; NaN when the space holds nothing
  std::vector<double> cells;  // I_i per sub-cell, in the caller's order; NaN when empty
  double dry = 0.0;           // sum_i n_1i
  double wet = 0.0;           // sum_i n_2i
};

// The index of one sampling space from its sub-cells' counts.
MixingIndex mixing_index(const std::vector<CellCount>& cells);

// Mean and coefficient of variation (sample standard deviation over the mean) of the
// spaces' indices; NaN entries are left out; cv is NaN with fewer than two.
struct IndexSpread {
  double mean = 0.0;
  double cv = 0.0;
  std::size_t spaces = 0;  // indices counted
};
IndexSpread index_spread(const std::vector<double>& indices);

}  // namespace tilth::metrics
