#include "report/csv.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/error.h"

namespace tilth::report {

std::optional<std::size_t> CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  return std::nullopt;
}

namespace {

// Splits `text` into records of fields; `complete` is false when the text ends inside a
// record (no final newline, or an open quote).
std::vector<std::vector<std::string>> records(const std::string& text, bool& complete) {
  std::vector<std::vector<std::string>> out;
  std::vector<std::string> rec;
  std::string field;
  bool quoted = false, any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    any = true;
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      rec.push_back(std::move(field));
      field.clear();
    } else if (c == '\n') {
      rec.push_back(std::move(field));
      field.clear();
      out.push_back(std::move(rec));
      rec.clear();
      any = false;
    } else if (c != '\r') {
      field += c;
    }
  }
  complete = !quoted && !any;
  return out;
}

}  // namespace

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot open the file");
  std::stringstream ss;
  ss << in.rdbuf();
  bool complete = true;
  std::vector<std::vector<std::string>> recs = records(ss.str(), complete);
  if (recs.empty()) throw InputError({path, 1, 1}, "no header row");
  CsvTable t;
  t.header = std::move(recs[0]);
  for (std::size_t r = 1; r < recs.size(); ++r) {
    if (recs[r].size() != t.header.size())
      throw InputError(
          {path, static_cast<int>(r + 1), 1},
          fmt::format("{} fields, the header has {}", recs[r].size(), t.header.size()));
    t.rows.push_back(std::move(recs[r]));
  }
  return t;
}

std::vector<std::vector<double>> numeric_columns(const CsvTable& t, const std::string& path) {
  std::vector<std::vector<double>> cols(t.header.size());
  for (auto& c : cols) c.reserve(t.rows.size());
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    for (std::size_t c = 0; c < t.header.size(); ++c) {
      const std::string& f = t.rows[r][c];
      char* end = nullptr;
      const double v = std::strtod(f.c_str(), &end);
      if (f.empty() || *end != 0)
        throw InputError({path, static_cast<int>(r + 2), static_cast<int>(c + 1)},
                         fmt::format("'{}' in column {} is not a number", f, t.header[c]));
      cols[c].push_back(v);
    }
  return cols;
}

}  // namespace tilth::report
