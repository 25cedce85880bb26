// The bed file reader (format version, sizes, checksum, optional fields, clumps).
#include "dem/bed/bed.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tilth;
  const std::string path = fuzz::write_input(data, size, ".tbed");
  fuzz::expect_refusal_at_most([&] { dem::load_bed(path); });
  return 0;
}
