// Colour maps: viridis from its degree-6 polynomial fit (mattz, Shadertoy "WlfXRN",
// CC0; within ~0.01 of matplotlib's table), the Tableau 10 categorical palette.
#include "render/colour_map.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace tilth::render {

namespace {

std::uint8_t to_byte(double c) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0));
}

Rgb8 viridis(double t) {
  static constexpr std::array<std::array<double, 3>, 7> c = {{
      {0.2777273272234177, 0.005407344544966578, 0.3340998053353061},
      {0.1050930431085774, 1.404613529898575, 1.384590162594685},
      {-0.3308618287255563, 0.214847559468213, 0.09509516302823659},
      {-4.634230498983486, -5.799100973351585, -19.33244095627987},
      {6.228269936347081, 14.17993336680509, 56.69055260068105},
      {4.776384997670288, -13.74514537774601, -65.35303263337234},
      {-5.435455855934631, 4.645852612178535, 26.3124352495832},
  }};
  std::array<double, 3> v{};
  for (int ch = 0; ch < 3; ++ch) {
    double acc = c[6][ch];
    for (int k = 5; k >= 0; --k) acc = c[k][ch] + t * acc;  // Horner
    v[ch] = acc;
  }
  return {to_byte(v[0]), to_byte(v[1]), to_byte(v[2])};
}

}  // namespace

Rgb8 categorical_colour(long k) {
  static constexpr std::array<Rgb8, kCategoricalCount> palette = {{
      {31, 119, 180},   // blue
      {255, 127, 14},   // orange
      {44, 160, 44},    // green
      {214, 39, 40},    // red
      {148, 103, 189},  // purple
      {140, 86, 75},    // brown
      {227, 119, 194},  // pink
      {127, 127, 127},  // grey
      {188, 189, 34},   // olive
      {23, 190, 207},   // cyan
  }};
  const long n = kCategoricalCount;
  return palette[static_cast<std::size_t>(((k % n) + n) % n)];
}

Rgb8 map_colour(ColourMap map, double v, double lo, double hi) {
  if (map == ColourMap::categorical) return categorical_colour(std::lround(v));
  double t = hi > lo ? (v - lo) / (hi - lo) : 0.5;
  if (!(t >= 0.0)) t = 0.0;  // also maps NaN to the low end
  t = std::min(t, 1.0);
  if (map == ColourMap::grey) {
    const std::uint8_t g = to_byte(t);
    return {g, g, g};
  }
  return viridis(t);
}

}  // namespace tilth::render
