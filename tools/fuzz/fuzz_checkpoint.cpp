// The checkpoint reader and the resume path that rebuilds a Simulation from it (bed,
// neighbour lists, clumps, liquid, sources, probes), against tools/fuzz/checkpoint_scene.yaml.
// The input is a checkpoint's payload: the harness frames it with a valid checksum, so the
// mutations reach the state reader instead of stopping at the checksum. (The framing itself
// is the bed file's, fuzzed by fuzz_bed.)
#include <filesystem>
#include <memory>

#include "core/byte_io.h"
#include "couple/checkpoint.h"
#include "couple/simulation.h"
#include "fuzz_support.h"
#include "model/model.h"
#include "scene/spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tilth;
  static const model::Model model =
      model::compile(scene::load_scene(TILTH_SOURCE_DIR "/tools/fuzz/checkpoint_scene.yaml"));
  static const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("tilth_fuzz_ckp_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir / "checkpoints");
  const std::string path = (dir / "checkpoints" / "step_000000000001.tck").string();
  const char magic[8] = {'T', 'I', 'L', 'T', 'H', 'C', 'K', 'P'};
  write_framed_file(path, magic, 1,
                    std::vector<char>(reinterpret_cast<const char*>(data),
                                      reinterpret_cast<const char*>(data) + size),
                    false);
  fuzz::expect_refusal_at_most([&] {
    const couple::Checkpoint ck = couple::read_checkpoint(path);
    ByteReader in(ck.payload, path, "checkpoint");
    in.seek(ck.state_at);
    couple::Simulation sim(model, "", in);
  });
  return 0;
}
