// An outside program on the installed tilth: runs the M1 four-bar for 0.1 s, prints the
// crank's speed and torque, and shows that bad input arrives with its location.
//   outside SCENE BAD_SCENE
#include <cstdio>
#include <string>

#include <tilth/tilth.h>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: outside SCENE BAD_SCENE\n");
    return 1;
  }
  try {
    tilth::Scene scene(argv[1], {{"time.end", "0.1 s"}});
    tilth::Simulation sim = scene.simulation();
    sim.advance(scene.end_time());
    const tilth::JointReading crank = sim.machine().joint("crank");
    std::printf("tilth %s: t = %.3f s, crank %.4f rad/s, %.3f N*m\n", tilth::version(), sim.time(),
                crank.velocity, crank.torque);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  try {
    tilth::Scene bad(argv[2]);
    std::fprintf(stderr, "a bad scene was accepted\n");
    return 3;
  } catch (const tilth::InputError& e) {
    std::printf("refused at %s:%d:%d\n", e.where().file.c_str(), e.where().line, e.where().column);
  }
  return 0;
}
