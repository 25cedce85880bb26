// A CSV time-series log that a killed run leaves valid: the header and each row reach the
// file in one write, flushed at once.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace tilth::post {

class CsvLog {
 public:
  CsvLog(const std::string& path, const std::vector<std::string>& columns);
  ~CsvLog();
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;

  // One value per column, in the order given to the constructor.
  void row(const std::vector<double>& values);
  std::size_t columns() const { return columns_; }

 private:
  std::FILE* file_ = nullptr;
  std::size_t columns_ = 0;
  std::string buffer_;
};

}  // namespace tilth::post
