// Image helpers, bitmap text, and PNG input/output with libpng (setjmp error handling as
// in the libpng manual, section "Setting up error handling").
#include "render/image.h"

#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>

#include "render/font.h"

namespace tilth::render {

Image::Image(int w, int h, Rgb8 fill) : width(w), height(h) {
  rgb.resize(3 * static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = fill.r;
    rgb[i + 1] = fill.g;
    rgb[i + 2] = fill.b;
  }
}

Rgb8 Image::at(int x, int y) const {
  const std::size_t i = 3 * (static_cast<std::size_t>(y) * width + x);
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

void Image::set(int x, int y, Rgb8 c) {
  const std::size_t i = 3 * (static_cast<std::size_t>(y) * width + x);
  rgb[i] = c.r;
  rgb[i + 1] = c.g;
  rgb[i + 2] = c.b;
}

void fill_rect(Image& img, int x0, int y0, int w, int h, Rgb8 c) {
  const int xa = std::max(x0, 0), xb = std::min(x0 + w, img.width);
  const int ya = std::max(y0, 0), yb = std::min(y0 + h, img.height);
  for (int y = ya; y < yb; ++y)
    for (int x = xa; x < xb; ++x) img.set(x, y, c);
}

int text_width(std::string_view text, int scale) {
  if (text.empty()) return 0;
  return (static_cast<int>(text.size()) * kGlyphAdvance - 1) * scale;
}

int text_height(int scale) { return kGlyphHeight * scale; }

int draw_text(Image& img, int x, int y, std::string_view text, Rgb8 c, int scale) {
  int pen = x;
  for (char ch : text) {
    const auto& rows = glyph(ch);
    for (int r = 0; r < kGlyphHeight; ++r)
      for (int col = 0; col < kGlyphWidth; ++col)
        if ((rows[r] >> (kGlyphWidth - 1 - col)) & 1u)
          fill_rect(img, pen + col * scale, y + r * scale, scale, scale, c);
    pen += kGlyphAdvance * scale;
  }
  return text_width(text, scale);
}

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f != nullptr) std::fclose(f);
  }
};

// libpng reports errors by longjmp (libpng manual, "Setting up error handling"); the
// message is kept here. Functions that call setjmp hold only trivially destructible
// locals, so the jump skips no destructor.
struct PngError {
  char message[256] = "unknown libpng error";
};

void png_fail(png_structp png, png_const_charp msg) {
  auto* err = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(err->message, sizeof err->message, "%s", msg);
  png_longjmp(png, 1);
}

void png_warn(png_structp, png_const_charp) {}

bool write_png_stream(const Image& img, std::FILE* f, int level, PngError* err) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, err, png_fail, png_warn);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, f);
  png_set_compression_level(png, level);
  // Why only SUB: it is the cheapest useful filter; adaptive filtering costs more time.
  png_set_filter(png, 0, PNG_FILTER_SUB);
  png_set_IHDR(png, info, static_cast<png_uint_32>(img.width), static_cast<png_uint_32>(img.height),
               8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < img.height; ++y)
    png_write_row(png, img.rgb.data() + 3 * static_cast<std::size_t>(y) * img.width);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// Reads into `img` (already default-constructed); returns false on a libpng error.
bool read_png_stream(std::FILE* f, Image* img, PngError* err) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, err, png_fail, png_warn);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, f);
  png_read_info(png, info);
  const png_byte type = png_get_color_type(png, info);
  // Normalise every input to 8-bit RGB.
  if (png_get_bit_depth(png, info) == 16) png_set_strip_16(png);
  if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA) {
    png_set_expand_gray_1_2_4_to_8(png);
    png_set_gray_to_rgb(png);
  }
  if (type & PNG_COLOR_MASK_ALPHA) png_set_strip_alpha(png);
  png_read_update_info(png, info);
  const auto w = png_get_image_width(png, info);
  const auto h = png_get_image_height(png, info);
  if (png_get_rowbytes(png, info) != 3 * static_cast<std::size_t>(w)) {
    std::snprintf(err->message, sizeof err->message, "unsupported pixel format");
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  img->width = static_cast<int>(w);
  img->height = static_cast<int>(h);
  img->rgb.resize(3 * static_cast<std::size_t>(w) * h);
  for (png_uint_32 y = 0; y < h; ++y)
    png_read_row(png, img->rgb.data() + 3 * static_cast<std::size_t>(y) * w, nullptr);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

void write_png(const Image& img, const std::filesystem::path& path, int compression_level) {
  if (img.width <= 0 || img.height <= 0)
    throw std::runtime_error("write_png: empty image for " + path.string());
  std::filesystem::path tmp = path;
  tmp += ".tmp." + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr)
    throw std::runtime_error("write_png: cannot open " + tmp.string() + " for writing");
  PngError err;
  const bool ok = write_png_stream(img, f, compression_level, &err);
  const bool closed = std::fflush(f) == 0 && std::fclose(f) == 0;
  std::error_code ec;
  if (!ok || !closed) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("write_png: writing " + path.string() +
                             " failed: " + (ok ? "write error" : err.message));
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("write_png: cannot rename to " + path.string());
  }
}

Image read_png(const std::filesystem::path& path) {
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) throw std::runtime_error("read_png: cannot open " + path.string());
  Image img;
  PngError err;
  if (!read_png_stream(f.get(), &img, &err))
    throw std::runtime_error("read_png: " + path.string() + ": " + err.message);
  return img;
}

}  // namespace tilth::render
