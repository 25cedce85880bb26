// CSV files as tilth writes them (log.csv, study.csv): a header row, then rows; fields
// quoted when they hold a comma, a quote or a newline (RFC 4180).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace tilth::report {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as wide as the header
  // Index of column `name`, or nullopt.
  std::optional<std::size_t> column(const std::string& name) const;
};

// Throws tilth::InputError (file, line) on a row of the wrong width or an open quote; a
// last row cut short (a killed run) is dropped.
CsvTable read_csv(const std::string& path);

// The numbers of a table whose fields are all numbers (log.csv), column-major.
std::vector<std::vector<double>> numeric_columns(const CsvTable& t, const std::string& path);

}  // namespace tilth::report
