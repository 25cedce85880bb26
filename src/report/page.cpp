#include "report/page.h"

#include <cmath>
#include <string_view>

#include <fmt/format.h>

#include "post/markup.h"

namespace tilth::embedded {
extern const std::string_view uplot_js;    // third_party/uplot/uPlot.iife.min.js
extern const std::string_view uplot_css;   // third_party/uplot/uPlot.min.css
extern const std::string_view report_js;   // src/report/report.js
extern const std::string_view report_css;  // src/report/report.css
}  // namespace tilth::embedded

namespace tilth::report {

std::string escape(const std::string& text) { return post::escape_markup(text); }

std::string table(const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows, bool raw_html) {
  std::string h = "<table><thead><tr>";
  for (const std::string& c : header) h += "<th>" + escape(c) + "</th>";
  h += "</tr></thead><tbody>\n";
  for (const auto& r : rows) {
    h += "<tr>";
    for (const std::string& c : r) h += "<td>" + (raw_html ? c : escape(c)) + "</td>";
    h += "</tr>\n";
  }
  return h + "</tbody></table>\n";
}

Page::Page(std::string title) : title_(std::move(title)) {}

void Page::section(const std::string& title, const std::string& html) {
  body_ += fmt::format("<section><h2>{}</h2>\n{}</section>\n", escape(title), html);
}

namespace {

post::Json numbers(const std::vector<double>& v) {
  post::Json a = post::Json::array();
  for (double d : v) a.push_back(std::isfinite(d) ? post::Json(d) : post::Json());
  return a;
}

}  // namespace

std::string Page::chart(Chart c) {
  const std::string id = fmt::format("chart-{}", next_chart_++);
  post::Json j = post::Json::object();
  j["target"] = id;
  j["title"] = c.title;
  j["x_label"] = c.x_label;
  j["y_label"] = c.y_label;
  j["x"] = numbers(c.x);
  post::Json series = post::Json::array();
  for (ChartSeries& s : c.series) {
    // A log scale has no place for zero or below: those points become gaps.
    if (c.log_y)
      for (double& y : s.y)
        if (!(y > 0.0)) y = std::nan("");
    post::Json sj = post::Json::object();
    sj["label"] = s.label;
    sj["y"] = numbers(s.y);
    if (s.points_only) sj["points_only"] = true;
    if (s.dash) sj["dash"] = true;
    series.push_back(sj);
  }
  j["series"] = series;
  if (c.x_mark >= 0.0) j["x_mark"] = c.x_mark;
  if (c.log_y) j["log_y"] = true;
  charts_.push_back(j);
  return fmt::format("<div class=\"chart\" id=\"{}\"></div>\n", id);
}

std::string Page::frames(const std::vector<std::string>& files, const std::vector<double>& times) {
  for (std::size_t k = 0; k < files.size(); ++k) {
    frames_.push_back(files[k]);
    frame_times_.push_back(times[k]);
  }
  // A strip of up to 8 evenly spaced frames, then the viewer.
  std::string h = "<div class=\"strip\">";
  const std::size_t shown = std::min<std::size_t>(8, files.size());
  for (std::size_t s = 0; s < shown; ++s) {
    const std::size_t k = shown > 1 ? s * (files.size() - 1) / (shown - 1) : 0;
    h += fmt::format(
        "<figure><img class=\"frame\" src=\"{}\" alt=\"frame at {:.3f} s\"><figcaption>"
        "{:.3f} s</figcaption></figure>",
        escape(files[k]), times[k], times[k]);
  }
  h +=
      "</div>\n<div class=\"viewer\"><img id=\"frame-view\" class=\"frame\" alt=\"frame\"><br>"
      "<button id=\"frame-play\">play</button> <input id=\"frame-slider\" type=\"range\" min=\"0\" "
      "value=\"0\"> <span id=\"frame-time\"></span></div>\n";
  return h;
}

std::string Page::html() const {
  post::Json data = post::Json::object();
  data["charts"] = charts_;
  data["frames"] = frames_;
  data["frame_times"] = frame_times_;
  std::string json = data.dump(0);
  // Inside <script>, "</" would end the element: JSON allows "<\/" for it.
  for (std::size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at + 3))
    json.replace(at, 2, "<\\/");
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>{}</title>\n"
      "<style>{}</style>\n<style>{}</style>\n</head><body>\n<header><h1>{}</h1><p class=\"by\">"
      "tilth report; plots drawn with uPlot (interactive: drag to zoom, double-click to "
      "reset)</p></header>\n{}"
      "<pre id=\"tilth-errors\" class=\"errors\"></pre><pre id=\"tilth-layout\" hidden></pre>\n"
      "<script type=\"application/json\" id=\"tilth-data\">{}</script>\n<script>{}</script>\n"
      "<script>{}</script>\n</body></html>\n",
      escape(title_), embedded::uplot_css, embedded::report_css, escape(title_), body_, json,
      embedded::uplot_js, embedded::report_js);
}

}  // namespace tilth::report
