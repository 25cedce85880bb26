// tilth report OUT: OUT/report.html from what a run or a study left in OUT.
#include <fmt/format.h>

#include "app/commands.h"
#include "core/error.h"
#include "report/run_report.h"

namespace tilth::app {

int report_command(const ReportOptions& opt) {
  const std::string path = report::write_report(opt.folder);
  fmt::print("tilth report: {}\n", path);
  return kExitOk;
}

}  // namespace tilth::app
