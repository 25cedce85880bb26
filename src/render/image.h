// RGB8 images (rows top first) as the renderer returns them, 2D drawing for overlays
// (filled rectangles, bitmap text), and PNG files written atomically and read back.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

#include "render/colour_map.h"

namespace tilth::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // 3 bytes per pixel, row 0 at the top (3*width*height)

  Image() = default;
  Image(int w, int h, Rgb8 fill = {});
  Rgb8 at(int x, int y) const;  // x right, y down from the top-left pixel
  void set(int x, int y, Rgb8 c);
};

// Fills [x0, x0+w) x [y0, y0+h), clipped to the image.
void fill_rect(Image& img, int x0, int y0, int w, int h, Rgb8 c);

// Draws one line of text with its top-left corner at (x, y); each font pixel becomes a
// scale x scale block. Returns the width drawn (px).
int draw_text(Image& img, int x, int y, std::string_view text, Rgb8 c, int scale);
int text_width(std::string_view text, int scale);
int text_height(int scale);

// Writes an 8-bit RGB PNG. Why atomic: it is written to "<path>.tmp.<pid>" and renamed,
// so a run killed midway never leaves a truncated PNG under `path`. Throws
// std::runtime_error on failure. compression_level: 0 (none) .. 9 (smallest).
void write_png(const Image& img, const std::filesystem::path& path, int compression_level = 2);

// Reads an 8-bit or 16-bit RGB/RGBA/grey PNG into RGB8; throws std::runtime_error.
Image read_png(const std::filesystem::path& path);

}  // namespace tilth::render
