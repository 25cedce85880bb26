// Colour maps for the renderer: a perceptual map (viridis) for scalar fields and a
// categorical palette (Tableau 10) for material, particle kind or depth layer.
#pragma once

#include <cstdint>

namespace tilth::render {

struct Rgb8 {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  friend bool operator==(const Rgb8&, const Rgb8&) = default;
};

enum class ColourMap {
  viridis,      // perceptual, dark blue (low) -> yellow (high)
  categorical,  // value rounded to an integer k -> palette colour k mod 10
  grey,         // black (low) -> white (high)
};

// Colour of value `v` on the map over [lo, hi]; values outside are clamped
// (categorical ignores lo/hi and uses the rounded value).
Rgb8 map_colour(ColourMap map, double v, double lo, double hi);

// Colour k (k >= 0, taken modulo the palette size) of the categorical palette.
Rgb8 categorical_colour(long k);

constexpr int kCategoricalCount = 10;

}  // namespace tilth::render
