#pragma once
/// @file GlProgram.h
/// @brief Compiling and linking GLSL programs with their logs in the error (a current OpenGL 4.3
/// context is needed). Shared by the renderer, its G-buffer and the workstation's mesh pass.
///
/// Usage:
/// @code
///   auto p = linkProgram({{GL_VERTEX_SHADER, "shade.vert", shaderSource("shade.vert")},
///                         {GL_FRAGMENT_SHADER, "shade.frag", shaderSource("shade.frag")}});
/// @endcode

#include "core/Result.h"

#include <string>
#include <vector>

namespace btv {

/// @brief One stage: its GL type (GL_VERTEX_SHADER, ...), a name for messages, and its source
/// without the `#version` line, which linkProgram prepends.
struct ShaderStage {
  unsigned type = 0;
  std::string name;
  std::string source;
};

/// Compiles and links `stages`; `feedbackVarying` names the one transform-feedback output, if
/// any. Errors carry the stage's name and the GLSL log.
Result<unsigned> linkProgram(const std::vector<ShaderStage> &stages,
                             const char *feedbackVarying = nullptr);

/// Ok, or an error naming `where` and the pending OpenGL error codes (which it clears).
Status glStatus(const std::string &where);

} // namespace btv
