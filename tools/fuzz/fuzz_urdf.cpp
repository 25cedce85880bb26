// The URDF loader (urdfdom, then tilth's checks: masses, loops, meshes). The input stands
// as ROOT/models/fuzz/input.urdf with ROOT/meshes linked to the repository's, so that the
// committed URDFs' "../../meshes/..." resolve.
#include "fuzz_support.h"
#include "model/machine.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tilth;
  static const std::filesystem::path root =
      std::filesystem::temp_directory_path() / ("tilth_fuzz_urdf_" + std::to_string(getpid()));
  static const std::filesystem::path dir = root / "models" / "fuzz";
  static const bool linked = [] {
    std::filesystem::create_directories(dir);
    std::error_code ec;
    std::filesystem::create_directory_symlink(std::string(TILTH_SOURCE_DIR) + "/meshes",
                                              root / "meshes", ec);
    return true;
  }();
  (void)linked;
  const std::string path = fuzz::write_input(data, size, ".urdf", dir);
  fuzz::expect_refusal_at_most([&] { model::load_urdf(path); });
  return 0;
}
