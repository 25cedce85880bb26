// A tiny built-in 5x7 bitmap font (printable ASCII) for labels drawn on rendered images;
// no font files are needed.
#pragma once

#include <array>
#include <cstdint>

namespace tilth::render {

constexpr int kGlyphWidth = 5;    // px at scale 1
constexpr int kGlyphHeight = 7;   // px at scale 1
constexpr int kGlyphAdvance = 6;  // px at scale 1, glyph plus one column of space

// Seven rows, top first; bit 4 is the leftmost pixel. Characters outside 32..126 give '?'.
const std::array<std::uint8_t, 7>& glyph(char c);

}  // namespace tilth::render
