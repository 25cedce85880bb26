// tilth::version (include/tilth/tilth.h).
#include "api/version.h"
#include "tilth/tilth.h"

namespace tilth {

const char* version() { return api::kVersion; }

}  // namespace tilth
