// The mixing index from a photograph of the worked ground (SPEC M1, "Field side"): the
// frame's four inner corners mapped by a perspective transform to a 1475 x 340 px image
// (1 px = 1 mm), wet pixels those inside both the HSV and the CIE Lab (a, b; L dropped to
// ignore brightness) thresholds taken from hand-marked stained regions, and the index of
// metrics/mixing_index.h on the same 20 x 5 grid, pixels counted as the simulation counts
// particles. Used by `tilth photo-index` (app/photo_command.cpp).
#pragma once

#include <array>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "metrics/mixing_index.h"

namespace tilth::photo {

struct Point {
  double x = 0.0, y = 0.0;  // px, image coordinates (y down)
};
// The frame's inner corners, clockwise from its top left as the photo shows it:
// top left, top right, bottom right, bottom left.
using Corners = std::array<Point, 4>;

// The rectified frame and its grid: cell (col, row) holds the pixels with
// col = floor(x cells_x / width), row = floor(y cells_y / height); cells are numbered
// row * cells_x + col from the top left.
struct Grid {
  int width = 1475;  // px, along the frame's long side (top left to top right)
  int height = 340;  // px
  int cells_x = 20;
  int cells_y = 5;
};

// Thresholds in OpenCV's 8-bit scales: H 0..179, S and V 0..255; a and b 0..255 with 128
// neutral. Inclusive on both ends.
struct ColourRanges {
  std::array<int, 3> hsv_lo{}, hsv_hi{};
  std::array<int, 2> ab_lo{}, ab_hi{};
};

// Why the corners are refused, or "" when they are usable: each inside the width x height
// photo, and together a convex quadrilateral going clockwise.
std::string corners_problem(const Corners& corners, int width, int height);

// The frame's inside mapped onto grid.width x grid.height (bilinear for photos, nearest
// for masks).
cv::Mat rectify(const cv::Mat& image, const Corners& corners, const Grid& grid,
                int interpolation = cv::INTER_LINEAR);

// Min and max of H, S, V and a, b over the marked pixels (mask non-zero) of a BGR image.
// Throws std::invalid_argument when nothing is marked.
ColourRanges ranges_from_marks(const cv::Mat& bgr, const cv::Mat& marks);

// 255 where the pixel is inside both the HSV and the ab ranges (bitwise AND), else 0.
cv::Mat wet_pixels(const cv::Mat& bgr, const ColourRanges& ranges);

// Wet and dry pixel counts per cell of a rectified mask.
std::vector<metrics::CellCount> count_pixels(const cv::Mat& wet, const Grid& grid);

}  // namespace tilth::photo
