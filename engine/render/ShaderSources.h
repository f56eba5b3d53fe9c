#pragma once
/// @file ShaderSources.h
/// @brief The GLSL sources of shaders/, compiled into the library at build time.

#include <string>

namespace btv {

/// The text of shaders/`name` (e.g. "ray.frag"); empty if there is no such file.
const std::string &shaderSource(const std::string &name);

} // namespace btv
