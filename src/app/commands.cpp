#include "app/commands.h"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "app/progress.h"
#include "app/summary.h"
#include "app/version.h"
#include "couple/simulation.h"
#include "model/model.h"
#include "scene/spec.h"

namespace tilth::app {

namespace fs = std::filesystem;

scene::Override parse_override(const std::string& text) {
  std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError({"--set " + text, 0, 0}, "expected KEY=VALUE, e.g. --set depth=50mm");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

namespace {

model::Model load(const RunOptions& opt) {
  std::vector<scene::Override> overrides = opt.overrides;
  if (opt.end > 0) overrides.push_back({"time.end", fmt::format("{} s", opt.end)});
  scene::Document doc = scene::Document::load(opt.scene, overrides);
  return model::compile(scene::parse_scene(doc));
}

const char* joint_type(const model::Joint& j) {
  switch (j.type) {
    case model::Joint::Type::kRevolute:
      return "revolute";
    case model::Joint::Type::kContinuous:
      return "continuous";
    case model::Joint::Type::kPrismatic:
      return "prismatic";
    case model::Joint::Type::kFixed:
      return "fixed";
  }
  return "?";
}

}  // namespace

int check_command(const RunOptions& opt) {
  model::Model m = load(opt);
  const model::Machine& mc = m.machine;
  const scene::SceneSpec& s = m.scene;
  fmt::print("scene     {} ({})\n", s.name, s.file);
  for (const scene::Param& p : s.params)
    fmt::print("param     {} = {}{}\n", p.name, p.text,
               p.overridden ? "  (set on the command line)" : "");
  fmt::print("machine   {} from {}: {} links, {:.3f} kg\n", mc.name, mc.urdf, mc.links.size(),
             mc.total_mass());
  for (const model::Link& l : mc.links)
    fmt::print("  link    {:<16} {:9.4f} kg  {} collision shapes\n", l.name, l.mass,
               l.collision.size());
  for (const model::Joint& j : mc.joints)
    fmt::print("  joint   {:<16} {:<10} {} -> {}\n", j.name, joint_type(j), mc.links[j.parent].name,
               mc.links[j.child].name);
  for (const model::Drive& d : m.drives)
    fmt::print("  drive   {:<16} joint {} at {:g} {} (limit {:g} {})\n", d.name,
               mc.joints[d.joint].name, d.speed, mc.joints[d.joint].is_angular() ? "rad/s" : "m/s",
               d.max_effort, mc.joints[d.joint].is_angular() ? "N*m" : "N");
  for (std::size_t i = 0; i < m.loops.size(); ++i) {
    const model::Loop& l = m.loops[i];
    fmt::print("  loop    {:<16} {} <-> {} (gap at start {:.3g} mm)\n", l.name,
               mc.links[l.a.link].name, mc.links[l.b.link].name, m.loop_gap0[i] * 1e3);
  }
  const scene::HitchSpec& h = s.machine.hitch;
  fmt::print("hitch     {:g} m/s along [{:g} {:g} {:g}], vertical {}\n", h.speed, h.direction.x(),
             h.direction.y(), h.direction.z(),
             h.vertical == scene::VerticalMode::kHeld
                 ? "held"
                 : fmt::format("floating under {:g} N down-force", h.down_force));
  fmt::print("ground    {}\n",
             s.ground ? fmt::format("plane at z = {:g} m", s.ground->height) : "none");
  fmt::print("time      end {:g} s, mbd_dt {:g} s: {} steps, {} solver iterations\n", s.time.end,
             s.time.mbd_dt, m.mbd_steps(), s.time.solver_iterations);
  fmt::print("particles none (no bed in this scene)\n");

  // Cost: measured on a short stretch of the real run, not guessed.
  couple::Simulation sim(m, "");
  const long probe = std::min(200L, m.mbd_steps());
  auto t0 = std::chrono::steady_clock::now();
  sim.advance(static_cast<double>(probe) * s.time.mbd_dt);
  double per_step = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
                    static_cast<double>(std::max(1L, probe));
  fmt::print("cost      {:.3g} ms per step (measured over {} steps): about {:.1f} s for the run\n",
             per_step * 1e3, probe, per_step * static_cast<double>(m.mbd_steps()));
  fmt::print("ok\n");
  return kExitOk;
}

int run_command(const RunOptions& opt) {
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  model::Model m = load(opt);
  fs::path out = opt.out.empty() ? fs::path("out") / m.scene.name : fs::path(opt.out);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec)
    throw InputError({"--out " + out.string(), 0, 0},
                     fmt::format("cannot create folder: {}", ec.message()));

  Summary summary(m, (out / "summary.json").string());
  summary.write("running");
  std::unique_ptr<couple::Simulation> sim_ptr;
  try {
    sim_ptr = std::make_unique<couple::Simulation>(m, out.string());
  } catch (const std::exception& e) {
    // E.g. no OpenGL context for the frames: say so in the summary too.
    summary.write("failed", e.what());
    throw;
  }
  couple::Simulation& sim = *sim_ptr;
  Progress progress(m.scene.time.end, isatty(STDERR_FILENO) != 0);
  sim.on_row = [&](const std::vector<double>& row) { progress.update(row[0]); };
  auto t0 = std::chrono::steady_clock::now();
  try {
    sim.advance(m.scene.time.end);
  } catch (const std::exception& e) {
    progress.finish();
    summary.set_run(sim,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    summary.write("failed", e.what());
    std::cerr << fmt::format("tilth: outputs so far are in {}/\n", out.string());
    throw;
  }
  progress.finish();
  summary.set_run(sim,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  summary.write("complete");
  std::string frames =
      sim.frames_written() ? fmt::format(", frames/ with {} images", sim.frames_written()) : "";
  fmt::print(
      "tilth {}: {} simulated {:g} s in {} steps; outputs in {}/ (log.csv, summary.json{})\n",
      kVersion, m.scene.name, sim.time(), sim.steps(), out.string(), frames);
  return kExitOk;
}

}  // namespace tilth::app
