#pragma once
/// @file FramePresenter.h
/// @brief Draws a rendered frame (RenderOptions::toTexture) into the current framebuffer: what a
/// window's paint does with the render thread's textures, without any GL in the window's code.
///
/// Usage (in a context of the frame's share group, e.g. QOpenGLWidget::paintGL):
/// @code
///   if (!m_presenter) m_presenter = FramePresenter::create().value();
///   m_presenter->present(frame.texture, frame.fence, {0.1f, 0.1f, 0.12f});
/// @endcode

#include "core/Result.h"

#include <array>
#include <memory>

namespace btv {

class FramePresenter {
public:
  /// Compiles its program in the current context (OpenGL 4.3 core).
  static Result<std::unique_ptr<FramePresenter>> create();
  /// Frees the program and vertex array in the current context (which must be the one it was
  /// created in).
  ~FramePresenter();
  FramePresenter(const FramePresenter &) = delete;
  FramePresenter &operator=(const FramePresenter &) = delete;

  /// Clears the current framebuffer's viewport to `background` (RGB, 0..1), then, for a non-zero
  /// `texture`, makes the GPU wait for the frame's `fence` (waitForFrame: the calling thread
  /// does not block) and draws the texture over the whole viewport (rows from the bottom).
  void present(unsigned texture, void *&fence, const std::array<float, 3> &background);

private:
  FramePresenter() = default;
  unsigned m_program = 0, m_vao = 0;
};

/// Waits until the GPU has finished every command of the current context (glFinish): for
/// benchmarks that time the GPU's work.
void finishGpu();

} // namespace btv
