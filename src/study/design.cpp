// The runs of a design (design.h).
#include "study/design.h"

#include <algorithm>

#include <fmt/format.h>

#include "study/doe/coded_design.h"

namespace tilth::study {

std::vector<scene::Override> Run::overrides(const StudyFile& s) const {
  std::vector<scene::Override> o;
  for (const auto& [key, value] : s.fixed) o.push_back({key, value});
  for (std::size_t f = 0; f < s.factors.size(); ++f) o.push_back({s.factors[f].key, values[f]});
  for (const scene::Override& e : extra) o.push_back(e);
  if (!bed_file.empty()) o.push_back({"bed.file", bed_file});
  return o;
}

std::string Run::label(const StudyFile& s) const {
  std::string l;
  for (std::size_t f = 0; f < s.factors.size(); ++f)
    l += fmt::format("{}{}={}", f ? " " : "", s.factors[f].key, values[f]);
  for (const scene::Override& e : extra) l += fmt::format(" {}={}", e.key, e.value);
  return l;
}

namespace {

// The coded matrix of a designed experiment, centre runs included, and each row's role.
std::pair<Eigen::MatrixXd, std::vector<std::string>> coded_matrix(const StudyFile& s) {
  const std::size_t k = s.factors.size();
  Eigen::MatrixXd x;
  std::size_t axial = 0;  // rows after the two-level part that are axial runs
  switch (s.design) {
    case Design::kFactorial:
    case Design::kSteepestAscent:
      x = doe::two_level_factorial(k);
      break;
    case Design::kPlackettBurman:
      x = doe::plackett_burman(k);
      break;
    case Design::kCentralComposite:
      x = doe::central_composite(
          k, 0, s.face_centred ? doe::AxialDistance::kFaceCentred : doe::AxialDistance::kRotatable);
      axial = 2 * k;
      break;
    case Design::kBoxBehnken:
      x = doe::box_behnken(k, 0);
      break;
    default:
      return {};
  }
  const auto centre = static_cast<Eigen::Index>(s.centre_runs);
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(x.rows() + centre, x.cols());
  c.topRows(x.rows()) = x;
  std::vector<std::string> roles(static_cast<std::size_t>(c.rows()), "design");
  for (std::size_t r = 0; r < axial; ++r)
    roles[static_cast<std::size_t>(x.rows()) - axial + r] = "axial";
  for (Eigen::Index r = x.rows(); r < c.rows(); ++r) roles[static_cast<std::size_t>(r)] = "centre";
  return {c, roles};
}

}  // namespace

Run coded_run(const StudyFile& s, const std::vector<Run>& runs, const std::vector<double>& coded,
              const std::string& role) {
  Run r;
  r.index = runs.size();
  r.name = fmt::format("{:03d}", r.index);
  r.coded = coded;
  r.role = role;
  for (std::size_t f = 0; f < s.factors.size(); ++f)
    r.values.push_back(s.factors[f].value_at(coded[f]));
  return r;
}

std::vector<Run> design_runs(const StudyFile& s) {
  if (s.coded()) {
    const auto [x, roles] = coded_matrix(s);
    std::vector<Run> runs;
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      const Eigen::VectorXd row = x.row(i).transpose();
      runs.push_back(coded_run(s, runs, std::vector<double>(row.data(), row.data() + row.size()),
                               roles[static_cast<std::size_t>(i)]));
    }
    // Replicated centre runs: the j-th gets replicate_by = j + 1.
    if (!s.replicate_by.empty()) {
      int j = 0;
      for (Run& r : runs)
        if (r.role == "centre") r.extra.push_back({s.replicate_by, std::to_string(++j)});
    }
    // The reference: the first centre run, else the first run.
    auto c =
        std::find_if(runs.begin(), runs.end(), [](const Run& r) { return r.role == "centre"; });
    (c == runs.end() ? runs.front() : *c).reference = true;
    return runs;
  }
  std::vector<std::vector<std::size_t>> levels;
  const std::size_t nf = s.factors.size();
  if (s.design == Design::kGrid) {
    // Odometer order: the last key changes fastest.
    std::vector<std::size_t> l(nf, 0);
    for (bool done = false; !done;) {
      levels.push_back(l);
      done = true;
      for (std::size_t f = nf; f-- > 0;) {
        if (++l[f] < s.factors[f].values.size()) {
          done = false;
          break;
        }
        l[f] = 0;
      }
    }
  } else {
    levels.push_back(s.baseline);
    for (std::size_t f = 0; f < nf; ++f)
      for (std::size_t v = 0; v < s.factors[f].values.size(); ++v) {
        if (v == s.baseline[f]) continue;
        std::vector<std::size_t> l = s.baseline;
        l[f] = v;
        levels.push_back(l);
      }
  }
  std::vector<Run> runs;
  for (std::size_t k = 0; k < levels.size(); ++k) {
    Run r;
    r.index = k;
    r.name = fmt::format("{:03d}", k);
    r.levels = levels[k];
    for (std::size_t f = 0; f < nf; ++f) r.values.push_back(s.factors[f].values[levels[k][f]]);
    r.reference = levels[k] == s.reference;
    runs.push_back(std::move(r));
  }
  return runs;
}

}  // namespace tilth::study
