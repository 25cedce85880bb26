// What the public API's handles hold (include/tilth): the compiled scene, and a running
// simulation with its outputs (the run's lifecycle of `tilth run`, which uses it).
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "api/summary.h"
#include "couple/checkpoint.h"
#include "couple/simulation.h"
#include "model/model.h"
#include "tilth/scene.h"
#include "tilth/simulation.h"

namespace tilth {

struct Scene::Impl {
  model::Model model;
};

struct Simulation::Impl {
  // Shared: the simulation reads the model while it steps, and may outlive the Scene.
  std::shared_ptr<const Scene::Impl> scene;
  const model::Model& model() const { return scene->model; }
  std::unique_ptr<couple::Simulation> sim;

  std::filesystem::path out;  // empty: no files
  // A resume with files = false runs in this copy of the run's checkpoints and log
  // (removed with the simulation), so the run's own folder is only read.
  std::filesystem::path scratch;
  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl();
  std::unique_ptr<api::Summary> summary;
  std::unique_ptr<couple::Checkpointer> checkpoints;  // with an output folder
  couple::CheckpointInfo info;
  // A change from the API: no checkpoint after it (a resume would not repeat it).
  bool checkpoints_stopped = false;
  double wall = 0.0;  // s of stepping, this run and the runs it continues, to the last advance
  bool advancing = false;
  std::chrono::steady_clock::time_point advance_start;
  bool complete_at_start = false;  // resumed at its end: no sim, these say where it is
  double complete_time = 0.0;
  long complete_steps = 0;
  bool finished = false;
  std::string out_text;  // out as text, for Simulation::out()
  std::function<std::string()> stop_check;
  std::string stop_reason;
  std::function<void(double)> progress;

  // `tilth run`'s start: fresh (bed prepared or loaded) or from options.resume's
  // latest checkpoint; with an output folder, summary.json "running" first.
  void start(const SimulationOptions& options);
  void start_fresh();
  void start_resumed(const couple::Checkpoint& ck, const std::string& run);  // run: its folder
  void record_change(const std::string& what);
  double wall_now() const;  // s, wall plus the advance in progress
  couple::Simulation& running() const;
  std::vector<std::string> finish();
  // The scene's metrics of the state now into summary.json and their files (a run's end).
  void add_metrics();
  // The same for a run that stops short (`why`: "failed", "interrupted"), marked partial;
  // a metric that cannot be computed is said on stderr, not thrown.
  void add_partial_metrics(const std::string& why);
};

}  // namespace tilth
