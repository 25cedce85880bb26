// The scene reader: YAML, units and expressions, parameters, every section's checks, and
// --set overrides (input lines "#set KEY=VALUE"), then the model compile (URDF, meshes)
// for scenes that read. The input stands as a file in scenes/, so that the committed
// scenes' relative paths resolve.
#include <sstream>

#include "app/commands.h"
#include "fuzz_support.h"
#include "model/model.h"
#include "scene/spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tilth;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expect_refusal_at_most([&] {
    std::vector<scene::Override> overrides;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
      if (line.rfind("#set ", 0) == 0) overrides.push_back(app::parse_override(line.substr(5)));
    const scene::Document doc = scene::Document::parse(
        text, std::string(TILTH_SOURCE_DIR) + "/scenes/fuzz.yaml", overrides);
    const scene::SceneSpec spec = scene::parse_scene(doc);
    model::compile(spec);
  });
  return 0;
}
