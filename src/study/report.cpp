// The study's tables and plots (report.h).
#include "study/report.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>

#include <fmt/format.h>

#include "post/json.h"

namespace fs = std::filesystem;

namespace tilth::study {

namespace {

const char* status_of(int exit_code) {
  switch (exit_code) {
    case 0:
      return "complete";
    case 2:
      return "bad input";
    case 3:
      return "unstable";
    default:
      return "failed";
  }
}

std::string number(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : ""; }

// CSV field: quoted when it holds a comma, a quote or a newline.
std::string csv_field(const std::string& t) {
  if (t.find_first_of(",\"\n") == std::string::npos) return t;
  std::string q = "\"";
  for (char c : t) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string md_cell(std::string t) {
  for (std::size_t p = 0; (p = t.find('|', p)) != std::string::npos; p += 2) t.replace(p, 1, "\\|");
  for (char& c : t)
    if (c == '\n') c = ' ';
  return t;
}

bool have_gnuplot() { return std::system("command -v gnuplot > /dev/null 2>&1") == 0; }

// A gnuplot script for response k: every finished run as a labelled point, the Pareto front
// as a line, the reference marked.
std::string plot_script(const StudyFile& s, const std::vector<Run>& runs,
                        const std::vector<RunResult>& results, std::size_t k,
                        const std::vector<double>& err, const std::vector<bool>& front,
                        const std::string& png) {
  std::string pts, fr, ref;
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (results[i].exit_code != 0 || !std::isfinite(err[i])) continue;
    const std::string row = fmt::format("{:.9g} {:.9g} \"{}\"\n", results[i].wall_s,
                                        100.0 * std::abs(err[i]), runs[i].name);
    pts += row;
    if (runs[i].reference) ref += row;
    if (front[i]) order.push_back(i);
  }
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return results[a].wall_s < results[b].wall_s; });
  for (std::size_t i : order)
    fr += fmt::format("{:.9g} {:.9g}\n", results[i].wall_s, 100.0 * std::abs(err[i]));
  const Response& r = s.responses[k];
  return fmt::format(
      "set terminal pngcairo size 900,600 font 'DejaVu Sans,10'\n"
      "set output '{png}'\n"
      "set title \"{study}: {name} ({path})\\nerror to the reference run against wall time; "
      "line: Pareto front\" noenhanced\n"
      "set xlabel 'wall time of the run [s]'\n"
      "set ylabel '|relative error| of {name} [%]' noenhanced\n"
      "set grid\nset key below\nset xrange [0:*]\nset yrange [0:*]\nset offsets 0, graph 0.05, "
      "graph 0.1, 0\n"
      "$runs << EOD\n{pts}EOD\n$front << EOD\n{fr}EOD\n$ref << EOD\n{ref}EOD\n"
      "plot $front using 1:2 with linespoints lw 2 pt 7 ps 1.6 lc rgb '#d62728' title 'Pareto "
      "front', \\\n"
      "     $runs using 1:2 with points pt 7 ps 1.0 lc rgb '#1f77b4' title 'runs', \\\n"
      "     $runs using 1:2:3 with labels offset 0.8,0.8 notitle, \\\n"
      "     $ref using 1:2 with points pt 6 ps 2.5 lw 2 lc rgb 'black' title 'reference'\n",
      fmt::arg("png", png), fmt::arg("study", s.name), fmt::arg("name", r.name),
      fmt::arg("path", r.path), fmt::arg("pts", pts), fmt::arg("fr", fr), fmt::arg("ref", ref));
}

}  // namespace

double relative_error(double value, double reference) {
  if (!std::isfinite(value) || !std::isfinite(reference) || reference == 0.0)
    return std::numeric_limits<double>::quiet_NaN();
  return (value - reference) / std::abs(reference);
}

std::vector<bool> pareto_front(const std::vector<RunResult>& results, std::size_t k,
                               const std::vector<double>& errors) {
  (void)k;
  const std::size_t n = results.size();
  std::vector<bool> front(n, false);
  auto ok = [&](std::size_t i) { return results[i].exit_code == 0 && std::isfinite(errors[i]); };
  for (std::size_t i = 0; i < n; ++i) {
    if (!ok(i)) continue;
    bool dominated = false;
    for (std::size_t j = 0; j < n && !dominated; ++j) {
      if (j == i || !ok(j)) continue;
      const double ti = results[i].wall_s, tj = results[j].wall_s;
      const double ei = std::abs(errors[i]), ej = std::abs(errors[j]);
      dominated = tj <= ti && ej <= ei && (tj < ti || ej < ei);
    }
    front[i] = !dominated;
  }
  return front;
}

ReportFiles write_report(const StudyFile& s, const std::vector<Run>& runs,
                         const std::vector<RunResult>& results, std::size_t reference,
                         const std::string& out) {
  const std::size_t nr = s.responses.size();
  // errors[k][i]: response k of run i against the reference run.
  std::vector<std::vector<double>> errors(nr, std::vector<double>(runs.size()));
  std::vector<std::vector<bool>> fronts(nr);
  for (std::size_t k = 0; k < nr; ++k) {
    for (std::size_t i = 0; i < runs.size(); ++i)
      errors[k][i] = relative_error(results[i].responses[k], results[reference].responses[k]);
    fronts[k] = pareto_front(results, k, errors[k]);
  }

  ReportFiles files;
  files.csv = (fs::path(out) / "study.csv").string();
  std::string csv = "run,reference";
  for (const Factor& f : s.factors) csv += fmt::format(",{}", csv_field(f.key));
  csv += ",exit_code,status,wall_s,max_rss_mb";
  for (const Response& r : s.responses)
    csv += fmt::format(",{},{},{}", csv_field(r.name), csv_field(r.name + "_rel_error"),
                       csv_field(r.name + "_pareto"));
  csv += ",message\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunResult& res = results[i];
    csv += fmt::format("{},{}", runs[i].name, runs[i].reference ? "yes" : "no");
    for (std::size_t f = 0; f < s.factors.size(); ++f)
      csv += fmt::format(",{}", csv_field(runs[i].values[f]));
    csv += fmt::format(",{},{},{},{}", res.exit_code, status_of(res.exit_code), number(res.wall_s),
                       number(res.max_rss_mb));
    for (std::size_t k = 0; k < nr; ++k)
      csv += fmt::format(",{},{},{}", number(res.responses[k]), number(errors[k][i]),
                         fronts[k][i] ? "yes" : "no");
    csv += fmt::format(",{}\n", csv_field(res.message));
  }
  post::write_atomically(files.csv, csv);

  files.markdown = (fs::path(out) / "study.md").string();
  std::string md = fmt::format(
      "# Study {}\n\nScene `{}`, {} runs ({} design); reference run {} "
      "({}). Errors are relative to the reference; * marks the runs on "
      "the Pareto front of wall time and |error| of that response.\n\n",
      s.name, s.scene, runs.size(), design_name(s.design),
      runs[reference].name, runs[reference].label(s));
  md += "| run |";
  for (const Factor& f : s.factors) md += fmt::format(" {} |", md_cell(f.key));
  md += " status | wall s | peak MB |";
  for (const Response& r : s.responses) md += fmt::format(" {} | error |", md_cell(r.name));
  md += "\n|---|";
  for (std::size_t f = 0; f < s.factors.size(); ++f) md += "---|";
  md += "---|---|---|";
  for (std::size_t k = 0; k < nr; ++k) md += "---|---|";
  md += "\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunResult& res = results[i];
    // Designed experiments: say what the run is (axial, centre, path, confirmation).
    const bool say_role = !runs[i].role.empty() && runs[i].role != "design";
    md += fmt::format("| {}{}{} |", runs[i].name, runs[i].reference ? " (ref)" : "",
                      say_role ? " " + runs[i].role : std::string());
    for (std::size_t f = 0; f < s.factors.size(); ++f)
      md += fmt::format(" {} |", md_cell(runs[i].values[f]));
    md += fmt::format(" {} | {:.1f} | {:.0f} |",
                      res.exit_code == 0
                          ? "complete"
                          : fmt::format("{} (exit {})", status_of(res.exit_code), res.exit_code),
                      res.wall_s, res.max_rss_mb);
    for (std::size_t k = 0; k < nr; ++k)
      md += fmt::format(" {} | {}{} |", number(res.responses[k]),
                        std::isfinite(errors[k][i]) ? fmt::format("{:+.2f} %", 100.0 * errors[k][i])
                                                    : std::string("–"),
                        fronts[k][i] ? " *" : "");
    md += "\n";
  }
  bool any_failed = false;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (results[i].exit_code != 0) {
      if (!any_failed) md += "\nRuns that did not complete:\n\n";
      any_failed = true;
      md += fmt::format("- {} ({}): exit {}: {}\n", runs[i].name, md_cell(runs[i].label(s)),
                        results[i].exit_code, md_cell(results[i].message));
    }
  post::write_atomically(files.markdown, md);

  // Plots: one gnuplot script per response, run when gnuplot is there.
  const bool gp = have_gnuplot();
  for (std::size_t k = 0; k < nr; ++k) {
    const std::string png =
        (fs::path(out) / fmt::format("plot_{}.png", s.responses[k].name)).string();
    const std::string script =
        (fs::path(out) / fmt::format("plot_{}.gp", s.responses[k].name)).string();
    post::write_atomically(script, plot_script(s, runs, results, k, errors[k], fronts[k], png));
    if (!gp) continue;
    const std::string cmd = fmt::format("gnuplot '{}' > '{}.log' 2>&1", script, script);
    if (std::system(cmd.c_str()) == 0 && fs::exists(png)) files.plots.push_back(png);
  }
  if (!gp)
    files.plot_note =
        "gnuplot is not installed (Debian: gnuplot-nox; tools/setup.sh installs "
        "it): the plot scripts plot_*.gp are written, not drawn";
  return files;
}

}  // namespace tilth::study
