#include "post/csv_log.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.h"

namespace tilth::post {

namespace {

std::string header_of(const std::vector<std::string>& columns) {
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) header += (i ? "," : "") + columns[i];
  return header + '\n';
}

}  // namespace

CsvLog::CsvLog(const std::string& path, const std::vector<std::string>& columns)
    : columns_(columns.size()), path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw OutputError(path, std::strerror(errno));
  write(header_of(columns));
}

CsvLog::CsvLog(const std::string& path, const std::vector<std::string>& columns, std::uint64_t size)
    : columns_(columns.size()), path_(path) {
  file_ = std::fopen(path.c_str(), "r+");
  if (!file_) throw OutputError(path, std::strerror(errno));
  // The constructor throws, so no destructor closes the file: close it first.
  auto fail = [this](const auto& error) {
    std::fclose(file_);
    file_ = nullptr;
    throw error;
  };
  const std::string header = header_of(columns);
  std::string found(header.size(), '\0');
  if (std::fread(found.data(), 1, found.size(), file_) != found.size() || found != header)
    fail(std::runtime_error(fmt::format(
        "'{}' does not start with this scene's log columns: it is not this run's log", path)));
  // A log shorter than at the checkpoint lost rows the checkpoint counts: no continuing it.
  if (std::fseek(file_, 0, SEEK_END) != 0 || std::ftell(file_) < static_cast<long>(size))
    fail(std::runtime_error(fmt::format(
        "'{}' is shorter than at the checkpoint ({} bytes): rows are missing", path, size)));
  if (::ftruncate(fileno(file_), static_cast<off_t>(size)) != 0 ||
      std::fseek(file_, 0, SEEK_END) != 0)
    fail(OutputError(path, std::strerror(errno)));
  bytes_ = size;
}

CsvLog::~CsvLog() {
  if (file_) std::fclose(file_);
}

void CsvLog::write(const std::string& text) {
  // Why checked: a full disk must stop the run, not leave a log with rows silently missing.
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size() || std::fflush(file_) != 0)
    throw OutputError(path_, std::strerror(errno));
  bytes_ += text.size();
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
  write(buffer_);
}

}  // namespace tilth::post
