// tilth photo-index IMAGE --corners ... (--marks MASK | --hsv ... --lab ...): the mixing
// index of a photographed frame (photo/photo_index.h), printed as JSON on stdout.
#include <cmath>
#include <iostream>
#include <sstream>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>

#include "app/commands.h"
#include "core/error.h"
#include "photo/photo_index.h"
#include "post/json.h"

namespace tilth::app {

namespace {

// "v1,v2,...": exactly `count` numbers, or InputError naming the option.
std::vector<double> numbers(const std::string& option, const std::string& text, std::size_t count) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  const SourceLocation where{option + " " + text, 0, 0};
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double d = 0.0;
    try {
      d = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(d))
      throw InputError(where, fmt::format("'{}' is not a number", item));
    v.push_back(d);
  }
  if (v.size() != count)
    throw InputError(where,
                     fmt::format("expected {} comma-separated numbers, got {}", count, v.size()));
  return v;
}

cv::Mat read_image(const std::string& option, const std::string& path, int flags) {
  cv::Mat m = cv::imread(path, flags);
  if (m.empty())
    throw InputError({option.empty() ? path : option + " " + path, 0, 0},
                     "cannot read it as an image (PNG, JPEG, TIFF ...)");
  return m;
}

post::Json int_array(const int* v, std::size_t n) {
  post::Json a = post::Json::array();
  for (std::size_t i = 0; i < n; ++i) a.push_back(v[i]);
  return a;
}

}  // namespace

int photo_index_command(const PhotoIndexOptions& opt) {
  const cv::Mat photo = read_image("", opt.image, cv::IMREAD_COLOR);
  const std::vector<double> c = numbers("--corners", opt.corners, 8);
  photo::Corners corners;
  for (std::size_t k = 0; k < 4; ++k) corners[k] = {c[2 * k], c[2 * k + 1]};
  const std::string problem = photo::corners_problem(corners, photo.cols, photo.rows);
  if (!problem.empty()) throw InputError({"--corners " + opt.corners, 0, 0}, problem);
  const photo::Grid grid;
  const cv::Mat frame = photo::rectify(photo, corners, grid);

  photo::ColourRanges ranges;
  if (!opt.marks.empty()) {
    if (!opt.hsv.empty() || !opt.lab.empty())
      throw InputError({"--marks " + opt.marks, 0, 0}, "give --marks or --hsv and --lab, not both");
    const cv::Mat marks = read_image("--marks", opt.marks, cv::IMREAD_GRAYSCALE);
    cv::Mat framed;
    // Marks drawn on the photo are rectified with it; marks already 1475 x 340 are used as they
    // are.
    if (marks.cols == photo.cols && marks.rows == photo.rows)
      framed = photo::rectify(marks, corners, grid, cv::INTER_NEAREST);
    else if (marks.cols == grid.width && marks.rows == grid.height)
      framed = marks;
    else
      throw InputError(
          {"--marks " + opt.marks, 0, 0},
          fmt::format("the mask is {} x {} px: it must be the photo's {} x {} or the "
                      "frame's {} x {}",
                      marks.cols, marks.rows, photo.cols, photo.rows, grid.width, grid.height));
    try {
      ranges = photo::ranges_from_marks(frame, framed);
    } catch (const std::invalid_argument& e) {
      throw InputError({"--marks " + opt.marks, 0, 0}, e.what());
    }
  } else {
    if (opt.hsv.empty() || opt.lab.empty())
      throw InputError({opt.image, 0, 0},
                       "give the stained regions: --marks MASK, or --hsv and --lab");
    const std::vector<double> h = numbers("--hsv", opt.hsv, 6), l = numbers("--lab", opt.lab, 4);
    for (std::size_t k = 0; k < 3; ++k) {
      ranges.hsv_lo[k] = static_cast<int>(std::lround(h[k]));
      ranges.hsv_hi[k] = static_cast<int>(std::lround(h[k + 3]));
    }
    for (std::size_t k = 0; k < 2; ++k) {
      ranges.ab_lo[k] = static_cast<int>(std::lround(l[k]));
      ranges.ab_hi[k] = static_cast<int>(std::lround(l[k + 2]));
    }
  }
  const cv::Mat wet = photo::wet_pixels(frame, ranges);
  if (!opt.rectified.empty() && !cv::imwrite(opt.rectified, frame))
    throw OutputError(opt.rectified, "OpenCV could not write it");
  if (!opt.mask_out.empty() && !cv::imwrite(opt.mask_out, wet))
    throw OutputError(opt.mask_out, "OpenCV could not write it");
  const metrics::MixingIndex mi = metrics::mixing_index(photo::count_pixels(wet, grid));

  post::Json out = post::Json::object();
  out["index"] = mi.index;
  post::Json cells = post::Json::array();
  for (double v : mi.cells) cells.push_back(v);
  out["cells"] = cells;
  out["wet_pixels"] = mi.wet;
  out["dry_pixels"] = mi.dry;
  const int g[4] = {grid.width, grid.height, grid.cells_x, grid.cells_y};
  out["frame_px"] = int_array(g, 2);
  out["grid"] = int_array(g + 2, 2);
  post::Json th = post::Json::object();
  th["hsv_lo"] = int_array(ranges.hsv_lo.data(), 3);
  th["hsv_hi"] = int_array(ranges.hsv_hi.data(), 3);
  th["ab_lo"] = int_array(ranges.ab_lo.data(), 2);
  th["ab_hi"] = int_array(ranges.ab_hi.data(), 2);
  out["thresholds"] = th;
  std::cout << out.dump() << "\n";
  return kExitOk;
}

}  // namespace tilth::app
