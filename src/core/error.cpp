#include "core/error.h"

#include <fmt/format.h>

namespace tilth {

std::string SourceLocation::str() const {
  if (line <= 0) return file;
  if (column <= 0) return fmt::format("{}:{}", file, line);
  return fmt::format("{}:{}:{}", file, line, column);
}

InputError::InputError(SourceLocation where, const std::string& message)
    : std::runtime_error(fmt::format("{}: error: {}", where.str(), message)),
      where_(std::move(where)),
      message_(message) {}

NumericalError::NumericalError(double time, const std::string& message)
    : std::runtime_error(fmt::format("numerical failure at t = {:.6g} s: {}", time, message)),
      time_(time) {}

OutputError::OutputError(const std::string& path, const std::string& reason)
    : std::runtime_error(fmt::format("cannot write '{}': {}", path, reason)), path_(path) {}

}  // namespace tilth
