// The tilth version, set by CMake from project(VERSION).
#pragma once

namespace tilth::api {
inline constexpr const char* kVersion = TILTH_VERSION;
}
