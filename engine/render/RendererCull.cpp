// The cull pass (pass 1): the tetrahedra whose weights straddle an isovalue, streamed out of a
// geometry shader by transform feedback, whole or chunk by chunk of the active bricks.
#include "render/GlProgram.h"
#include "render/RendererGl.h"

#include <algorithm>
#include <string>

namespace btv {

Result<std::size_t> Renderer::cull(float iso) {
  Gl &g = *m_gl;
  if (const CullOutput *done = g.culled(iso))
    return done->survivors;
  auto active = beginCull(iso);
  if (!active)
    return active.error();
  CullOutput &out = g.output(iso);
  auto n = cullBricks(out, 0, active.value(), 0);
  if (!n)
    return n.error();
  out.survivors = n.value();
  out.complete = true;
  return n.value();
}

std::vector<std::uint32_t> Renderer::survivorIds(float iso) const {
  const Gl &g = *m_gl;
  const auto it = std::find_if(g.culls.begin(), g.culls.end(),
                               [&](const std::unique_ptr<CullOutput> &c) { return c->iso == iso; });
  if (it == g.culls.end() || (*it)->survivors == 0)
    return {};
  std::vector<std::uint32_t> ids((*it)->survivors);
  glBindBuffer(GL_COPY_READ_BUFFER, (*it)->buffer);
  glGetBufferSubData(GL_COPY_READ_BUFFER, 0, static_cast<GLsizeiptr>(ids.size() * 4), ids.data());
  return ids;
}

Result<std::size_t> Renderer::beginCull(float iso) {
  Gl &g = *m_gl;
  ++m_cullPasses;
  if (g.tetTotal == 0)
    return makeError("render: nothing uploaded");
  if (!g.stats.activeFor.empty() && !canDraw(iso))
    return makeError("render: isovalue " + std::to_string(iso) +
                     " is not one the upload holds the active bricks of; upload again for it");
  if (g.stats.pruned && iso <= g.stats.background + g.stats.epsilon)
    return makeError("render: isovalue " + std::to_string(iso) +
                     " lies in the pruned background band (at or below " +
                     std::to_string(g.stats.background + g.stats.epsilon) +
                     "); upload without pruning or with a smaller epsilon");
  CullOutput &out = g.output(iso);
  out.complete = false; // until all of its bricks are culled
  out.survivors = 0;
  // Hierarchical cull: only the kept bricks whose weight range contains the isovalue go to the
  // per-tetrahedron pass.
  g.active.clear();
  for (std::size_t b = 0; b < g.brickKeep.size(); ++b)
    if (g.brickKeep[b] != 0 && (!g.brickCull || (g.brickLo[b] <= iso && g.brickHi[b] >= iso)))
      g.active.push_back(static_cast<GLuint>(b));
  g.activeIso = iso;
  if (g.active.empty())
    return std::size_t{0};
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, g.activeBricks);
  glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, static_cast<GLsizeiptr>(g.active.size() * 4),
                  g.active.data());
  if (out.capacity == 0) {
    out.capacity = std::min<std::uint64_t>(
        g.stats.keptTetrahedra, std::max<std::uint64_t>(1u << 16, g.stats.keptTetrahedra / 8));
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, out.buffer);
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, static_cast<GLsizeiptr>(out.capacity * 4), nullptr,
                 GL_DYNAMIC_COPY);
  }
  return g.active.size();
}

Result<std::size_t> Renderer::cullBricks(CullOutput &out, std::size_t first, std::size_t count,
                                         std::size_t offset) {
  Gl &g = *m_gl;
  if (count == 0)
    return std::size_t{0};
  // One point per tetrahedron of the bricks, or per voxel (which may emit all of its own).
  const std::uint64_t brickTets = static_cast<std::uint64_t>(g.tetCount) << (3 * g.brickShift);
  const std::uint64_t brickPoints =
      g.cullPerVoxel ? std::uint64_t{1} << (3 * g.brickShift) : brickTets;
  // Drawing needs a complete framebuffer even with rasterization off (surfaceless contexts have
  // no default one).
  glBindFramebuffer(GL_FRAMEBUFFER, g.cullFbo);
  for (int attempt = 0; attempt < 2; ++attempt) {
    g.setCommon(g.cullProgram);
    glUniform1f(glGetUniformLocation(g.cullProgram, "uIso"), g.activeIso);
    glBindVertexArray(g.vao);
    glEnable(GL_RASTERIZER_DISCARD);
    glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, g.tf);
    const std::uint64_t room = out.capacity - offset;
    GLuint64 generated = count * brickTets, written = 0; // room 0: grow first
    if (room > 0) {
      glBindBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 0, out.buffer,
                        static_cast<GLintptr>(offset * 4), static_cast<GLsizeiptr>(room * 4));
      glBeginQuery(GL_PRIMITIVES_GENERATED, g.query[0]);
      glBeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, g.query[1]);
      glBeginTransformFeedback(GL_POINTS);
      glUniform1i(glGetUniformLocation(g.cullProgram, "uBrickPoints"),
                  static_cast<GLint>(brickPoints));
      glDrawArrays(GL_POINTS, static_cast<GLint>(first * brickPoints),
                   static_cast<GLsizei>(count * brickPoints));
      glEndTransformFeedback();
      glEndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
      glEndQuery(GL_PRIMITIVES_GENERATED);
      glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, 0);
      glGetQueryObjectui64v(g.query[0], GL_QUERY_RESULT, &generated);
      glGetQueryObjectui64v(g.query[1], GL_QUERY_RESULT, &written);
    }
    glDisable(GL_RASTERIZER_DISCARD);
    if (auto s = glStatus("cull"); !s)
      return s.error();
    if (generated <= room)
      return static_cast<std::size_t>(written);
    // Too small: grow to what the cull produced, keep the survivors before `offset`, and run
    // these bricks again.
    // A whole cull grows to what it produced; one in chunks at least doubles (fewer copies).
    const std::uint64_t capacity =
        offset == 0 ? generated
                    : std::max<std::uint64_t>(
                          offset + generated,
                          std::min<std::uint64_t>(2 * out.capacity, g.stats.keptTetrahedra));
    GLuint grown = 0;
    glGenBuffers(1, &grown);
    glBindBuffer(GL_COPY_WRITE_BUFFER, grown);
    glBufferData(GL_COPY_WRITE_BUFFER, static_cast<GLsizeiptr>(capacity * 4), nullptr,
                 GL_DYNAMIC_COPY);
    if (offset > 0) {
      glBindBuffer(GL_COPY_READ_BUFFER, out.buffer);
      glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 0, 0,
                          static_cast<GLsizeiptr>(offset * 4));
    }
    glDeleteBuffers(1, &out.buffer);
    out.buffer = grown;
    out.capacity = capacity;
  }
  return makeError("render: the cull output did not fit its buffer");
}

} // namespace btv
