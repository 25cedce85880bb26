// A CSV time-series log that a killed run leaves valid: the header and each row reach the
// file in one write, flushed at once.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace tilth::post {

class CsvLog {
 public:
  CsvLog(const std::string& path, const std::vector<std::string>& columns);
  // Continues a log at `size` bytes (a checkpoint's end of log): rows past it, written by a
  // run killed after its checkpoint, are cut. Throws when the header is not `columns`.
  CsvLog(const std::string& path, const std::vector<std::string>& columns, std::uint64_t size);
  ~CsvLog();
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;

  // One value per column, in the order given to the constructor.
  void row(const std::vector<double>& values);
  std::size_t columns() const { return columns_; }
  std::uint64_t bytes() const { return bytes_; }  // written so far, header included

 private:
  std::FILE* file_ = nullptr;
  std::size_t columns_ = 0;
  std::string buffer_;
  std::uint64_t bytes_ = 0;
  std::string path_;
  void write(const std::string& text);  // all of it, flushed; OutputError on failure
};

}  // namespace tilth::post
