#pragma once
/// @file HeadlessContext.h
/// @brief An OpenGL 4.3+ core context without a window, through EGL: Mesa's surfaceless
/// platform first (llvmpipe or a GPU driver), then EGL devices (NVIDIA), then the default display.
///
/// Usage:
/// @code
///   auto ctx = HeadlessContext::create();
///   if (!ctx) return fail(ctx.error().message);
///   // GL calls are valid on this thread while ctx lives.
/// @endcode

#include "core/Result.h"

#include <memory>
#include <string>

namespace btv {

class HeadlessContext {
public:
  /// Creates the context and makes it current on the calling thread.
  static Result<std::unique_ptr<HeadlessContext>> create();
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext &) = delete;
  HeadlessContext &operator=(const HeadlessContext &) = delete;

  /// "OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits), EGL surfaceless".
  [[nodiscard]] const std::string &description() const { return m_description; }

private:
  HeadlessContext() = default;
  void *m_display = nullptr;
  void *m_context = nullptr;
  std::string m_description;
};

} // namespace btv
