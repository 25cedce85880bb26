// The mesh loader (assimp, then tilth's checks: empty, degenerate, non-finite), on STL
// input, binary or ASCII.
#include "fuzz_support.h"
#include "model/mesh_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tilth;
  const std::string path = fuzz::write_input(data, size, ".stl");
  fuzz::expect_refusal_at_most([&] {
    model::load_mesh(path, Vec3(0.001, 0.001, 0.001), {"fuzz.urdf", 1, 1});
  });
  return 0;
}
