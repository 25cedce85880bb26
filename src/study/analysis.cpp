// The response model of a designed experiment and its follow-up runs (analysis.h).
#include "study/analysis.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "post/json.h"
#include "study/doe/coded_design.h"

namespace fs = std::filesystem;

namespace tilth::study {

namespace {

std::vector<std::string> letters(std::size_t k) {
  std::vector<std::string> l;
  for (std::size_t f = 0; f < k; ++f) l.push_back(std::string(1, static_cast<char>('A' + f)));
  return l;
}

bool follow_up(const Run& r) { return r.role == "path" || r.role == "confirmation"; }

// A designed run's coded setting as a vector.
Eigen::Map<const Eigen::VectorXd> coded(const Run& r) {
  return {r.coded.data(), static_cast<Eigen::Index>(r.coded.size())};
}

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "–"; }

std::string p_value(double p) {
  if (!std::isfinite(p)) return "–";
  return p < 1e-4 ? "< 0.0001" : fmt::format("{:.4f}", p);
}

// "p = 0.0012", "p < 0.0001".
std::string p_clause(double p) {
  const std::string v = p_value(p);
  return v[0] == '<' ? "p " + v : "p = " + v;
}

// The largest |coded| a design's runs reach: where the model is still interpolating.
double design_bound(const StudyFile& s) {
  if (s.design == Design::kCentralComposite && !s.face_centred)
    return doe::axial_distance(s.factors.size(), doe::AxialDistance::kRotatable);
  return 1.0;
}

std::string values_text(const StudyFile& s, const Eigen::VectorXd& x) {
  std::string t;
  for (std::size_t f = 0; f < s.factors.size(); ++f)
    t += fmt::format("{}{} = {}", f ? ", " : "", s.factors[f].key,
                     s.factors[f].value_at(x(static_cast<Eigen::Index>(f))));
  return t;
}

}  // namespace

doe::ModelOrder model_order(Design d) {
  switch (d) {
    case Design::kFactorial:
      return doe::ModelOrder::kInteraction;
    case Design::kCentralComposite:
    case Design::kBoxBehnken:
      return doe::ModelOrder::kQuadratic;
    default:
      return doe::ModelOrder::kLinear;
  }
}

Analysis analyse(const StudyFile& s, const std::vector<Run>& runs,
                 const std::vector<RunResult>& results) {
  Analysis a;
  a.order = model_order(s.design);
  const std::size_t k = s.factors.size();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (follow_up(runs[i])) continue;
    const double y = results[i].responses[s.analysed];
    (results[i].exit_code == 0 && std::isfinite(y) ? a.used : a.dropped).push_back(i);
  }
  Eigen::MatrixXd x(static_cast<Eigen::Index>(a.used.size()), static_cast<Eigen::Index>(k));
  Eigen::VectorXd y(static_cast<Eigen::Index>(a.used.size()));
  for (std::size_t r = 0; r < a.used.size(); ++r) {
    x.row(static_cast<Eigen::Index>(r)) = coded(runs[a.used[r]]).transpose();
    y(static_cast<Eigen::Index>(r)) = results[a.used[r]].responses[s.analysed];
  }
  try {
    a.fit = doe::fit_model(x, y, doe::model_terms(k, a.order));
    a.fitted = true;
  } catch (const std::invalid_argument& e) {
    a.why_not = e.what();
    return a;
  }
  if (s.has_target && s.design != Design::kSteepestAscent) {
    a.setting = doe::setting_for_target(a.fit, k, s.target, design_bound(s));
    a.predicted = a.fit.predict(a.setting);
    a.has_setting = true;
  }
  return a;
}

std::vector<Run> follow_up_runs(const StudyFile& s, const std::vector<Run>& runs,
                                const Analysis& a) {
  std::vector<Run> more;
  if (!a.fitted) return more;
  std::vector<Run> all = runs;
  auto add = [&](const Eigen::VectorXd& x, const char* role) {
    Run r = coded_run(s, all, std::vector<double>(x.data(), x.data() + x.size()), role);
    all.push_back(r);
    more.push_back(r);
  };
  const std::size_t k = s.factors.size();
  if (s.design == Design::kSteepestAscent) {
    const double target = s.has_target ? s.target : std::numeric_limits<double>::infinity();
    Eigen::MatrixXd path;
    try {
      path = doe::steepest_path(a.fit, k, target, s.path_steps, s.path_step);
    } catch (const std::invalid_argument&) {
      return more;  // a flat model has no path; analysis.md says so
    }
    for (Eigen::Index i = 0; i < path.rows(); ++i) add(path.row(i).transpose(), "path");
  } else if (a.has_setting) {
    add(a.setting, "confirmation");
  }
  return more;
}

std::string write_analysis(const StudyFile& s, const std::vector<Run>& runs,
                           const std::vector<RunResult>& results, const Analysis& a,
                           const std::string& out) {
  const std::size_t k = s.factors.size();
  const std::vector<std::string> names = letters(k);
  const Response& resp = s.responses[s.analysed];
  std::string md = fmt::format(
      "# Analysis of study {}: {}\n\n{} design on scene `{}`. Coded "
      "levels -1 and +1 are each factor's low and high value:\n\n",
      s.name, resp.name, design_name(s.design), s.scene);
  for (std::size_t f = 0; f < k; ++f)
    md += fmt::format("- {} = `{}`: {} .. {}\n", names[f], s.factors[f].key, s.factors[f].values[0],
                      s.factors[f].values[1]);
  if (!a.fitted) {
    md += fmt::format("\nNo model fitted: {} ({} runs gave the response, {} did not).\n", a.why_not,
                      a.used.size(), a.dropped.size());
    const std::string path = (fs::path(out) / "analysis.md").string();
    post::write_atomically(path, md);
    return path;
  }
  const doe::ModelFit& fit = a.fit;
  md += fmt::format(
      "\nModel: {} in the coded factors, least squares over {} runs of the design{}.\n\n",
      a.order == doe::ModelOrder::kLinear        ? "main effects"
      : a.order == doe::ModelOrder::kInteraction ? "main effects and two-factor interactions"
                                                 : "full quadratic",
      fit.runs,
      a.dropped.empty()
          ? ""
          : fmt::format(" ({} runs left out: they did not complete)", a.dropped.size()));
  md +=
      "| term | coefficient | effect (low to high) | sum of squares | F | p "
      "|\n|---|---|---|---|---|---|\n";
  for (std::size_t j = 0; j < fit.terms.size(); ++j) {
    const doe::TermTest& t = fit.tests[j];
    const bool intercept = fit.terms[j].factors.empty();
    const bool square =
        fit.terms[j].factors.size() == 2 && fit.terms[j].factors[0] == fit.terms[j].factors[1];
    md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", fit.terms[j].name(names),
                      num(t.coefficient), intercept || square ? "–" : num(t.effect),
                      intercept ? "–" : num(t.sum_of_squares), intercept ? "–" : num(t.f),
                      intercept ? "–" : p_value(t.p));
  }
  md += fmt::format(
      "\nModel sum of squares {} on {} degrees of freedom, residual {} on {} (mean square "
      "{}); F = {}, {}; R^2 = {}, adjusted R^2 = {}.\n",
      num(fit.ss_model), fit.df_model, num(fit.ss_residual), fit.df_residual, num(fit.ms_residual),
      num(fit.f), p_clause(fit.p), num(fit.r2), num(fit.r2_adjusted));
  if (fit.df_residual == 0)
    md += "\nThe model uses every run: no residual freedom, so no F or p (add centre runs).\n";
  const doe::LackOfFit& lof = fit.lack_of_fit;
  if (lof.available)
    md += fmt::format(
        "\nLack of fit: {} on {} degrees of freedom against pure error {} on {} "
        "(the repeated runs); F = {}, {}{}.\n",
        num(lof.ss_lack_of_fit), lof.df_lack_of_fit, num(lof.ss_pure_error), lof.df_pure_error,
        num(lof.f), p_clause(lof.p),
        lof.p < 0.05 ? ": the model does not fit within the runs' own scatter" : "");
  else
    md +=
        "\nLack of fit: not testable (it needs repeated runs that differ, and residual "
        "freedom beyond them: two or more centre runs made to differ by "
        "design.replicate_by, e.g. each with its own bed seed).\n";
  std::string sig;
  for (std::size_t j = 1; j < fit.terms.size(); ++j)
    if (std::isfinite(fit.tests[j].p) && fit.tests[j].p < 0.05)
      sig += (sig.empty() ? "" : ", ") + fit.terms[j].name(names);
  md += fmt::format("\nSignificant at 5 %: {}.\n", sig.empty() ? "none" : sig);

  auto observed = [&](const char* role) {
    std::string t;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (runs[i].role != role) continue;
      const Eigen::VectorXd x = coded(runs[i]);
      const RunResult& r = results[i];
      const double y = r.responses[s.analysed], yp = fit.predict(x);
      t += fmt::format("| {} | {} | {} | {} | {} |\n", runs[i].name, values_text(s, x), num(yp),
                       r.exit_code == 0 ? num(y) : fmt::format("exit {}", r.exit_code),
                       r.exit_code == 0 && std::isfinite(y) && yp != 0.0
                           ? fmt::format("{:+.2f} %", 100.0 * (y - yp) / std::abs(yp))
                           : std::string("–"));
    }
    return t;
  };
  const std::string head =
      "| run | setting | predicted | observed | observed - predicted |\n|---|---|---|---|---|\n";
  if (s.design == Design::kSteepestAscent) {
    const std::string path_rows = observed("path");
    md += fmt::format(
        "\nPath of steepest {} {} (each step moves the factor with the largest "
        "coefficient by {} coded units):\n\n{}{}",
        s.has_target && fit.predict(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(k))) > s.target
            ? "descent"
            : "ascent",
        s.has_target ? fmt::format("towards {} = {}", resp.name, num(s.target))
                     : std::string("of ") + resp.name,
        num(s.path_step), head, path_rows);
    if (path_rows.empty())
      md += "\nNo path: the first-order model is flat (every main effect is zero).\n";
  }
  if (a.has_setting) {
    md += fmt::format(
        "\nTarget {} = {}: the model reaches {} at {} (coded {}){}.\n\n{}{}", resp.name,
        num(s.target), num(a.predicted), values_text(s, a.setting),
        [&] {
          std::string c;
          for (Eigen::Index f = 0; f < a.setting.size(); ++f)
            c += fmt::format("{}{:.3f}", f ? ", " : "", a.setting(f));
          return c;
        }(),
        std::abs(a.predicted - s.target) > 1e-9 * std::max(1.0, std::abs(s.target))
            ? " (the closest it comes within the design's region)"
            : "",
        head, observed("confirmation"));
  }
  const std::string path = (fs::path(out) / "analysis.md").string();
  post::write_atomically(path, md);
  return path;
}

}  // namespace tilth::study
