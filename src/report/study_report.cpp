// The study report: study.csv as a table, each response's error against the wall time
// (the trade the study measures), the response against a varied setting, and the study's
// own plots and analysis.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

#include <fmt/format.h>

#include "core/error.h"
#include "post/json.h"
#include "report/csv.h"
#include "report/page.h"
#include "report/run_report.h"

namespace fs = std::filesystem;

namespace tilth::report {

namespace {

// The leading number of a field ("0.025 rayleigh" -> 0.025), or NaN.
double leading_number(const std::string& f) {
  char* end = nullptr;
  const double v = std::strtod(f.c_str(), &end);
  return end == f.c_str() ? std::nan("") : v;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

std::string write_study_report(const std::string& folder) {
  const fs::path dir(folder);
  const std::string csv_path = (dir / "study.csv").string();
  const CsvTable t = read_csv(csv_path);
  const auto col = [&](const char* name) {
    const auto c = t.column(name);
    if (!c) throw InputError({csv_path, 1, 1}, fmt::format("no column '{}'", name));
    return *c;
  };
  const std::size_t ref_col = col("reference"), exit_col = col("exit_code"),
                    wall_col = col("wall_s");
  const std::size_t run_col = col("run");
  std::vector<std::string> responses;
  for (const std::string& h : t.header)
    if (h.size() > 10 && h.compare(h.size() - 10, 10, "_rel_error") == 0)
      responses.push_back(h.substr(0, h.size() - 10));
  std::vector<std::size_t> varied;
  for (std::size_t c = ref_col + 1; c < exit_col; ++c) varied.push_back(c);

  const std::string name = dir.filename().string();
  Page page("study " + name);
  // The table, each run linked to its own report when it has one.
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : t.rows) {
    std::vector<std::string> row;
    for (std::size_t c = 0; c < r.size(); ++c) {
      std::string cell = escape(r[c]);
      if (c == run_col && fs::exists(dir / "runs" / r[c] / "report.html"))
        cell = fmt::format("<a href=\"runs/{0}/report.html\">{0}</a>", escape(r[c]));
      row.push_back(cell);
    }
    rows.push_back(row);
  }
  page.section("Runs", fmt::format("<p>{} runs; errors are relative to the reference run.</p>\n",
                                   t.rows.size()) +
                           table(t.header, rows, true));

  // Error against cost: the runs that finished, in order of wall time.
  std::vector<std::size_t> done;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    if (t.rows[i][exit_col] == "0" && std::isfinite(leading_number(t.rows[i][wall_col])))
      done.push_back(i);
  std::sort(done.begin(), done.end(), [&](std::size_t a, std::size_t b) {
    return leading_number(t.rows[a][wall_col]) < leading_number(t.rows[b][wall_col]);
  });
  std::string trade;
  for (const std::string& r : responses) {
    const std::size_t e = *t.column(r + "_rel_error");
    Chart ch{fmt::format("{}: |error| against wall time", r), "wall time [s]", "|error| [%]"};
    ChartSeries s{"runs", {}, true};
    for (std::size_t i : done) {
      ch.x.push_back(leading_number(t.rows[i][wall_col]));
      s.y.push_back(100.0 * std::abs(leading_number(t.rows[i][e])));
    }
    ch.series.push_back(std::move(s));
    trade += page.chart(std::move(ch));
  }
  if (!trade.empty()) page.section("Error against cost", trade);

  // Each response against the first varied setting, when it is a number in every run.
  if (!varied.empty()) {
    const std::size_t v = varied.front();
    std::vector<std::size_t> order = done;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return leading_number(t.rows[a][v]) < leading_number(t.rows[b][v]);
    });
    const bool numeric =
        !order.empty() && std::all_of(order.begin(), order.end(), [&](std::size_t i) {
          return std::isfinite(leading_number(t.rows[i][v]));
        });
    std::string against;
    for (const std::string& r : responses) {
      if (!numeric) break;
      const std::size_t rc = *t.column(r);
      Chart ch{fmt::format("{} against {}", r, t.header[v]), t.header[v], r};
      ChartSeries s{r, {}, varied.size() > 1};
      for (std::size_t i : order) {
        ch.x.push_back(leading_number(t.rows[i][v]));
        s.y.push_back(leading_number(t.rows[i][rc]));
      }
      ch.series.push_back(std::move(s));
      against += page.chart(std::move(ch));
    }
    if (!against.empty()) page.section("Responses against " + t.header[v], against);
  }

  std::vector<std::string> plots;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".png") plots.push_back(e.path().filename().string());
  std::sort(plots.begin(), plots.end());
  std::string figs;
  for (const std::string& p : plots)
    figs += fmt::format("<p><img class=\"figure\" src=\"{0}\" alt=\"{0}\"></p>\n", escape(p));
  if (!figs.empty()) page.section("The study's plots (tilth study, gnuplot)", figs);
  if (fs::exists(dir / "analysis.md"))
    page.section("Analysis (analysis.md)",
                 "<pre>" + escape(read_text(dir / "analysis.md")) + "</pre>\n");
  const std::string out = (dir / "report.html").string();
  post::write_atomically(out, page.html());
  return out;
}

}  // namespace tilth::report
