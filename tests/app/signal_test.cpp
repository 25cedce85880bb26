// SIGINT and SIGTERM stop a run after the step in progress: exit 128 + the signal, every
// log row whole, summary.json valid with status "interrupted" and the time it reached.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include <yaml-cpp/yaml.h>

#include "support/scene_fixture.h"

namespace {

using tilth::testing::TempDir;

// Starts `tilth run m1_fourbar.yaml --end 1000 --out DIR/out`, waits until its log has
// rows, sends `sig`, and returns the exit status.
int run_and_signal(const TempDir& dir, int sig) {
  const std::string out = (dir.path() / "out").string();
  const std::string scene = tilth::testing::source_dir() + "/scenes/m1_fourbar.yaml";
  pid_t pid = fork();
  if (pid == 0) {
    freopen("/dev/null", "w", stdout);
    freopen((dir.path() / "stderr").string().c_str(), "w", stderr);
    execl(TILTH_BIN, TILTH_BIN, "run", scene.c_str(), "--end", "1000", "--out", out.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait for the run to be stepping (log rows past the header), at most 60 s.
  for (int i = 0; i < 600; ++i) {
    std::ifstream log(out + "/log.csv");
    std::string line;
    int rows = 0;
    while (std::getline(log, line) && rows < 50) ++rows;
    if (rows >= 50) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

void expect_whole_outputs(const TempDir& dir, const char* signal_name) {
  const std::filesystem::path out = dir.path() / "out";
  const YAML::Node s = YAML::LoadFile((out / "summary.json").string());
  EXPECT_EQ(s["status"].as<std::string>(), "interrupted");
  EXPECT_NE(s["message"].as<std::string>().find(signal_name), std::string::npos);
  const double reached = s["run"]["simulated_s"].as<double>();
  EXPECT_GT(reached, 0.0);
  EXPECT_LT(reached, 1000.0);
  // Every row as wide as the header; the last one at the time the summary gives.
  std::ifstream log(out / "log.csv");
  std::string header, line, last;
  std::getline(log, header);
  const auto fields = [](const std::string& l) { return std::count(l.begin(), l.end(), ',') + 1; };
  long rows = 0;
  while (std::getline(log, line)) {
    EXPECT_EQ(fields(line), fields(header)) << "row " << rows;
    last = line;
    ++rows;
  }
  EXPECT_GT(rows, 10);
  EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), reached, 0.0051);  // log_every 5 ms
}

TEST(Signals, SigtermStopsTheRunWithItsOutputsWhole) {
  TempDir dir;
  EXPECT_EQ(run_and_signal(dir, SIGTERM), 128 + SIGTERM);
  expect_whole_outputs(dir, "SIGTERM");
}

TEST(Signals, SigintStopsTheRunWithItsOutputsWhole) {
  TempDir dir;
  EXPECT_EQ(run_and_signal(dir, SIGINT), 128 + SIGINT);
  expect_whole_outputs(dir, "SIGINT");
}

}  // namespace
