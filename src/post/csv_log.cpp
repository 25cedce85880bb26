#include "post/csv_log.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

namespace tilth::post {

CsvLog::CsvLog(const std::string& path, const std::vector<std::string>& columns)
    : columns_(columns.size()) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_)
    throw std::runtime_error(fmt::format("cannot write '{}': {}", path, std::strerror(errno)));
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) header += (i ? "," : "") + columns[i];
  header += '\n';
  std::fwrite(header.data(), 1, header.size(), file_);
  std::fflush(file_);
}

CsvLog::~CsvLog() {
  if (file_) std::fclose(file_);
}

void CsvLog::row(const std::vector<double>& values) {
  if (values.size() != columns_)
    throw std::logic_error(
        fmt::format("CSV row has {} values for {} columns", values.size(), columns_));
  buffer_.clear();
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) buffer_ += ',';
    // Why 10 significant digits: enough to difference torques and angles in analysis.
    fmt::format_to(std::back_inserter(buffer_), "{:.10g}", values[i]);
  }
  buffer_ += '\n';
  std::fwrite(buffer_.data(), 1, buffer_.size(), file_);
  std::fflush(file_);
}

}  // namespace tilth::post
