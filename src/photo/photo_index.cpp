#include "photo/photo_index.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

namespace tilth::photo {

std::string corners_problem(const Corners& c, int width, int height) {
  for (std::size_t k = 0; k < 4; ++k)
    // Pixel centres are at integers: the photo's outer edges are at -0.5 and size - 0.5.
    if (c[k].x < -0.5 || c[k].y < -0.5 || c[k].x > width - 0.5 || c[k].y > height - 0.5)
      return fmt::format("corner {} ({:g}, {:g}) is outside the {} x {} photo", k + 1, c[k].x,
                         c[k].y, width, height);
  // With y down, a clockwise turn has a positive cross product at every corner.
  int positive = 0, negative = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    const Point& a = c[k];
    const Point& b = c[(k + 1) % 4];
    const Point& d = c[(k + 2) % 4];
    const double cross = (b.x - a.x) * (d.y - b.y) - (b.y - a.y) * (d.x - b.x);
    if (cross == 0)
      return fmt::format("corners {}, {} and {} lie on one line", k + 1, (k + 1) % 4 + 1,
                         (k + 2) % 4 + 1);
    ++(cross > 0 ? positive : negative);
  }
  if (negative == 4)
    return "the corners go anticlockwise: give them clockwise from the frame's top left";
  if (positive != 4) return "the corners do not make a convex quadrilateral (are two swapped?)";
  return "";
}

cv::Mat rectify(const cv::Mat& image, const Corners& c, const Grid& g, int interpolation) {
  const cv::Point2f from[4] = {{float(c[0].x), float(c[0].y)},
                               {float(c[1].x), float(c[1].y)},
                               {float(c[2].x), float(c[2].y)},
                               {float(c[3].x), float(c[3].y)}};
  // Pixel centres: the corners map to the outer edges of the outer pixels.
  const float w = static_cast<float>(g.width), h = static_cast<float>(g.height);
  const cv::Point2f to[4] = {
      {-0.5f, -0.5f}, {w - 0.5f, -0.5f}, {w - 0.5f, h - 0.5f}, {-0.5f, h - 0.5f}};
  cv::Mat out;
  cv::warpPerspective(image, out, cv::getPerspectiveTransform(from, to),
                      cv::Size(g.width, g.height), interpolation, cv::BORDER_REPLICATE);
  return out;
}

namespace {

// HSV and Lab of a BGR 8-bit image (OpenCV's 8-bit scales).
void hsv_and_lab(const cv::Mat& bgr, cv::Mat& hsv, cv::Mat& lab) {
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  cv::cvtColor(bgr, lab, cv::COLOR_BGR2Lab);
}

}  // namespace

ColourRanges ranges_from_marks(const cv::Mat& bgr, const cv::Mat& marks) {
  cv::Mat hsv, lab;
  hsv_and_lab(bgr, hsv, lab);
  ColourRanges r;
  r.hsv_lo = {255, 255, 255};
  r.ab_lo = {255, 255};
  long marked = 0;
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      if (marks.at<std::uint8_t>(y, x) == 0) continue;
      ++marked;
      const cv::Vec3b h = hsv.at<cv::Vec3b>(y, x), l = lab.at<cv::Vec3b>(y, x);
      for (int k = 0; k < 3; ++k) {
        r.hsv_lo[k] = std::min<int>(r.hsv_lo[k], h[k]);
        r.hsv_hi[k] = std::max<int>(r.hsv_hi[k], h[k]);
      }
      for (int k = 0; k < 2; ++k) {
        r.ab_lo[k] = std::min<int>(r.ab_lo[k], l[k + 1]);
        r.ab_hi[k] = std::max<int>(r.ab_hi[k], l[k + 1]);
      }
    }
  if (marked == 0) throw std::invalid_argument("the marks cover no pixel of the frame");
  return r;
}

cv::Mat wet_pixels(const cv::Mat& bgr, const ColourRanges& r) {
  cv::Mat hsv, lab, in_hsv, in_ab;
  hsv_and_lab(bgr, hsv, lab);
  cv::inRange(hsv, cv::Scalar(r.hsv_lo[0], r.hsv_lo[1], r.hsv_lo[2]),
              cv::Scalar(r.hsv_hi[0], r.hsv_hi[1], r.hsv_hi[2]), in_hsv);
  // L takes any value: brightness does not decide.
  cv::inRange(lab, cv::Scalar(0, r.ab_lo[0], r.ab_lo[1]), cv::Scalar(255, r.ab_hi[0], r.ab_hi[1]),
              in_ab);
  cv::Mat wet;
  cv::bitwise_and(in_hsv, in_ab, wet);
  return wet;
}

std::vector<metrics::CellCount> count_pixels(const cv::Mat& wet, const Grid& g) {
  std::vector<metrics::CellCount> cells(static_cast<std::size_t>(g.cells_x * g.cells_y));
  for (int y = 0; y < wet.rows; ++y) {
    const int row = y * g.cells_y / g.height;
    for (int x = 0; x < wet.cols; ++x) {
      auto& c = cells[static_cast<std::size_t>(row * g.cells_x + x * g.cells_x / g.width)];
      (wet.at<std::uint8_t>(y, x) ? c.wet : c.dry) += 1.0;
    }
  }
  return cells;
}

}  // namespace tilth::photo
