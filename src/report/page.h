// One self-contained HTML page: sections of tables and figures, charts drawn in the
// browser by uPlot (vendored, inline) from data embedded as JSON. Works offline from the
// file system; images are referenced relative to the page.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "post/json.h"

namespace tilth::report {

// Text for HTML (element content and attribute values).
std::string escape(const std::string& text);
// A table; cells are escaped unless `raw_html`.
std::string table(const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows, bool raw_html = false);

struct ChartSeries {
  std::string label;
  std::vector<double> y;  // NaN: a gap
  bool points_only = false;
  bool dash = false;
};

struct Chart {
  Chart(std::string t, std::string xl, std::string yl)
      : title(std::move(t)), x_label(std::move(xl)), y_label(std::move(yl)) {}
  std::string title, x_label, y_label;
  std::vector<double> x;  // ascending
  std::vector<ChartSeries> series;
  double x_mark = -1.0;  // a dashed line at this x when >= 0 (the statistics window's start)
  bool log_y = false;
};

class Page {
 public:
  explicit Page(std::string title);
  // A section (h2 and its HTML).
  void section(const std::string& title, const std::string& html);
  // The HTML of a placeholder the chart is drawn into (put it in a section).
  std::string chart(Chart c);
  // A frames viewer (slider and play) over images relative to the page; returns its HTML.
  std::string frames(const std::vector<std::string>& files, const std::vector<double>& times);
  std::string html() const;

 private:
  std::string title_;
  std::string body_;
  post::Json charts_ = post::Json::array();
  post::Json frames_ = post::Json::array();
  post::Json frame_times_ = post::Json::array();
  int next_chart_ = 0;
};

}  // namespace tilth::report
