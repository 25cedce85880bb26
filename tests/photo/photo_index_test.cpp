// The photograph's mixing index on synthetic images whose answer is known: a pattern of
// dye-blue and soil-brown cells drawn on the 1475 x 340 px frame, shown straight and under
// a perspective, thresholds from marked pixels, and the corners' checks.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "photo/photo_index.h"

namespace tilth::photo {
namespace {

const cv::Vec3b kBlue(190, 70, 35);    // BGR: a dye blue
const cv::Vec3b kBrown(66, 108, 150);  // BGR: soil brown

// The frame's pattern: in cell (col, row) the left `wet_share(col, row)` of its columns are
// blue, the rest brown; cells as Grid says (col = x * 20 / 1475, row = y * 5 / 340).
template <class Share>
cv::Mat pattern(Share wet_share, std::vector<metrics::CellCount>& counts) {
  const Grid g;
  cv::Mat img(g.height, g.width, CV_8UC3);
  counts.assign(100, {});
  // Each cell's first column and width, from the grid's rule.
  std::vector<int> first(static_cast<std::size_t>(g.cells_x), -1), width(first.size(), 0);
  for (int x = 0; x < g.width; ++x) {
    const auto col = static_cast<std::size_t>(x * g.cells_x / g.width);
    if (first[col] < 0) first[col] = x;
    ++width[col];
  }
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const int col = x * g.cells_x / g.width, row = y * g.cells_y / g.height;
      const auto k = static_cast<std::size_t>(col);
      const bool wet = x - first[k] < wet_share(col, row) * width[k];
      img.at<cv::Vec3b>(y, x) = wet ? kBlue : kBrown;
      auto& c = counts[static_cast<std::size_t>(row * g.cells_x + col)];
      (wet ? c.wet : c.dry) += 1;
    }
  return img;
}

// Marks: a rectangle inside the first blue area found (stained regions marked by hand).
cv::Mat marks_on_blue(const cv::Mat& frame) {
  cv::Mat m = cv::Mat::zeros(frame.rows, frame.cols, CV_8U);
  for (int y = 0; y < frame.rows; ++y)
    for (int x = 0; x < frame.cols; ++x)
      if (frame.at<cv::Vec3b>(y, x) == kBlue) m.at<std::uint8_t>(y, x) = 255;
  cv::erode(m, m, cv::Mat::ones(9, 9, CV_8U));
  return m;
}

double checker(int col, int row) { return (col + row) % 2 ? 1.0 : 0.0; }
double ramp(int col, int row) { return std::fmod(0.13 * col + 0.29 * row, 1.0); }

TEST(PhotoIndex, StraightFrameGivesTheDrawnPatternsExactIndex) {
  std::vector<metrics::CellCount> truth;
  const cv::Mat frame = pattern(ramp, truth);
  // The frame pasted at (100, 80) on a grey photo; the corners on its pixels' outer edges.
  cv::Mat photo(600, 1700, CV_8UC3, cv::Scalar(128, 128, 128));
  frame.copyTo(photo(cv::Rect(100, 80, frame.cols, frame.rows)));
  const Corners c = {{{99.5, 79.5}, {1574.5, 79.5}, {1574.5, 419.5}, {99.5, 419.5}}};
  ASSERT_EQ(corners_problem(c, photo.cols, photo.rows), "");
  const cv::Mat rect = rectify(photo, c, Grid{});
  const ColourRanges r = ranges_from_marks(rect, marks_on_blue(rect));
  const metrics::MixingIndex got = metrics::mixing_index(count_pixels(wet_pixels(rect, r), Grid{}));
  const metrics::MixingIndex want = metrics::mixing_index(truth);
  EXPECT_EQ(got.wet, want.wet);
  EXPECT_EQ(got.dry, want.dry);
  EXPECT_DOUBLE_EQ(got.index, want.index);
  std::printf("ramp pattern: index %.6f\n", got.index);
}

TEST(PhotoIndex, CheckerboardOfPureCellsIsTheWetShare) {
  std::vector<metrics::CellCount> truth;
  const cv::Mat frame = pattern(checker, truth);
  const Corners c = {{{-0.5, -0.5}, {1474.5, -0.5}, {1474.5, 339.5}, {-0.5, 339.5}}};
  const cv::Mat rect = rectify(frame, c, Grid{});
  const ColourRanges r = ranges_from_marks(rect, marks_on_blue(rect));
  const metrics::MixingIndex got = metrics::mixing_index(count_pixels(wet_pixels(rect, r), Grid{}));
  // Pure cells: I_i is 1 in the blue ones and 0 in the brown ones, so I = wet pixels / all.
  double wet = 0;
  for (const auto& t : truth) wet += t.wet;
  EXPECT_DOUBLE_EQ(got.index, wet / (1475.0 * 340.0));
  for (std::size_t i = 0; i < 100; ++i) EXPECT_EQ(got.cells[i], truth[i].wet > 0 ? 1.0 : 0.0) << i;
}

TEST(PhotoIndex, PerspectivePhotoIsRectifiedToWithinTheBlurOfCellEdges) {
  std::vector<metrics::CellCount> truth;
  const cv::Mat frame = pattern(ramp, truth);
  // A camera off to the side and above: the frame's corners land on a trapezoid.
  const cv::Point2f from[4] = {
      {-0.5f, -0.5f}, {1474.5f, -0.5f}, {1474.5f, 339.5f}, {-0.5f, 339.5f}};
  const cv::Point2f to[4] = {{420, 310}, {1510, 290}, {1790, 760}, {160, 800}};
  cv::Mat photo;
  cv::warpPerspective(frame, photo, cv::getPerspectiveTransform(from, to), cv::Size(1920, 1080),
                      cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(90, 90, 90));
  Corners c;
  for (int k = 0; k < 4; ++k) c[static_cast<std::size_t>(k)] = {to[k].x, to[k].y};
  ASSERT_EQ(corners_problem(c, photo.cols, photo.rows), "");
  const cv::Mat rect = rectify(photo, c, Grid{});
  const ColourRanges r = ranges_from_marks(rect, marks_on_blue(rect));
  const metrics::MixingIndex got = metrics::mixing_index(count_pixels(wet_pixels(rect, r), Grid{}));
  const double want = metrics::mixing_index(truth).index;
  std::printf("perspective: index %.5f, drawn %.5f\n", got.index, want);
  // Not exact: the far side of the frame has fewer photo pixels than the rectified frame, and
  // the blended pixels at blue-brown edges are in neither colour's range, so they count dry
  // (0.0084 low, measured).
  EXPECT_NEAR(got.index, want, 0.01);
  EXPECT_LT(got.index, want);
}

TEST(PhotoIndex, MarkedRangesAreTheMarkedPixelsExtremes) {
  cv::Mat img(2, 2, CV_8UC3);
  img.at<cv::Vec3b>(0, 0) = kBlue;
  img.at<cv::Vec3b>(0, 1) = cv::Vec3b(220, 90, 40);
  img.at<cv::Vec3b>(1, 0) = kBrown;
  img.at<cv::Vec3b>(1, 1) = kBrown;
  cv::Mat marks = cv::Mat::zeros(2, 2, CV_8U);
  marks.at<std::uint8_t>(0, 0) = marks.at<std::uint8_t>(0, 1) = 255;
  const ColourRanges r = ranges_from_marks(img, marks);
  cv::Mat hsv;
  cv::cvtColor(img, hsv, cv::COLOR_BGR2HSV);
  const cv::Vec3b a = hsv.at<cv::Vec3b>(0, 0), b = hsv.at<cv::Vec3b>(0, 1);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(r.hsv_lo[k], std::min(a[k], b[k]));
    EXPECT_EQ(r.hsv_hi[k], std::max(a[k], b[k]));
  }
  const cv::Mat wet = wet_pixels(img, r);
  EXPECT_EQ(wet.at<std::uint8_t>(0, 0), 255);
  EXPECT_EQ(wet.at<std::uint8_t>(0, 1), 255);
  EXPECT_EQ(wet.at<std::uint8_t>(1, 0), 0);
  EXPECT_THROW(ranges_from_marks(img, cv::Mat::zeros(2, 2, CV_8U)), std::invalid_argument);
}

TEST(PhotoIndex, CornersOutsideCrossedOrAnticlockwiseAreRefused) {
  const Corners good = {{{10, 10}, {90, 12}, {88, 50}, {12, 48}}};
  EXPECT_EQ(corners_problem(good, 100, 60), "");
  Corners out = good;
  out[2] = {120, 50};
  EXPECT_NE(corners_problem(out, 100, 60).find("corner 3 (120, 50) is outside the 100 x 60 photo"),
            std::string::npos);
  const Corners anti = {{{10, 10}, {12, 48}, {88, 50}, {90, 12}}};
  EXPECT_NE(corners_problem(anti, 100, 60).find("anticlockwise"), std::string::npos);
  const Corners crossed = {{{10, 10}, {88, 50}, {90, 12}, {12, 48}}};
  EXPECT_NE(corners_problem(crossed, 100, 60).find("convex"), std::string::npos);
  const Corners line = {{{10, 10}, {50, 10}, {90, 10}, {12, 48}}};
  EXPECT_NE(corners_problem(line, 100, 60).find("on one line"), std::string::npos);
}

}  // namespace
}  // namespace tilth::photo
