// Public API (docs/api.md). The three error channels of DESIGN.md: bad input (exit 2, with
// file:line:column), numerical failure (exit 3, with time and cause); outputs that cannot be
// written (exit 4, with the path and the system's reason); programming errors are
// assertions. The tilth program and the library throw these same types.
#pragma once

#include <stdexcept>
#include <string>

namespace tilth {

// Exit codes of the tilth program, shared by every subcommand.
enum ExitCode : int { kExitOk = 0, kExitBadInput = 2, kExitNumerical = 3, kExitOutput = 4 };

// A place in an input file; line and column are 1-based, 0 when unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  // "file:line:col", "file:line", or "file", as much as is known.
  std::string str() const;
};

// Bad input: a scene, URDF, mesh or command-line option that cannot be used.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, const std::string& message);
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

// A simulation that went numerically wrong: the run stops with a diagnosis.
class NumericalError : public std::runtime_error {
 public:
  NumericalError(double time, const std::string& message);
  double time() const { return time_; }

 private:
  double time_;
};

// An output that cannot be written (a full disk, a folder that cannot be written): the run
// stops with the path and the system's reason; what was written before stays valid.
class OutputError : public std::runtime_error {
 public:
  OutputError(const std::string& path, const std::string& reason);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace tilth
