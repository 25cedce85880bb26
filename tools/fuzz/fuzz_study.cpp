// The study file reader (form, values, designs, analysis), without its scene checks.
#include "fuzz_support.h"
#include "study/study_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tilth;
  const std::string path = fuzz::write_input(data, size, ".yaml");
  fuzz::expect_refusal_at_most([&] { study::load_study(path); });
  return 0;
}
