#include "render/FramePresenter.h"

#include "render/GlProgram.h"
#include "render/Renderer.h"
#include "render/ShaderSources.h"

#include <epoxy/gl.h>

namespace btv {

Result<std::unique_ptr<FramePresenter>> FramePresenter::create() {
  auto program = linkProgram({{GL_VERTEX_SHADER, "shade.vert", shaderSource("shade.vert")},
                              {GL_FRAGMENT_SHADER, "present.frag", shaderSource("present.frag")}});
  if (!program)
    return program.error();
  std::unique_ptr<FramePresenter> p(new FramePresenter);
  p->m_program = program.value();
  glGenVertexArrays(1, &p->m_vao);
  glUseProgram(p->m_program);
  glUniform1i(glGetUniformLocation(p->m_program, "uFrame"), 0);
  glUseProgram(0);
  if (auto s = glStatus("frame presenter"); !s)
    return s.error();
  return p;
}

FramePresenter::~FramePresenter() {
  glDeleteVertexArrays(1, &m_vao);
  glDeleteProgram(m_program);
}

void FramePresenter::present(unsigned texture, void *&fence,
                             const std::array<float, 3> &background) {
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glClearColor(background[0], background[1], background[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (texture == 0)
    return;
  waitForFrame(fence);
  glUseProgram(m_program);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture);
  glBindVertexArray(m_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glUseProgram(0);
}

void finishGpu() {
  glFinish();
}

} // namespace btv
