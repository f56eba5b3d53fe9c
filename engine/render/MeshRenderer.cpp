// The marching-cubes reference pass: meshes into the renderer's G-buffer (shaders/mesh.*),
// then the renderer's own shading pass.
#include "render/MeshRenderer.h"

#include "render/GBuffer.h"
#include "render/GlProgram.h"
#include "render/ShaderSources.h"

#include <epoxy/gl.h>

#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace btv {

struct MeshRenderer::Gl {
  GLuint meshProgram = 0;
  std::array<GLuint, kMaxSurfaces> vao{}, vbo{}, ibo{};
  std::array<GLsizei, kMaxSurfaces> indexCount{};
  std::array<std::uint64_t, kMaxSurfaces> bytes{};
  std::unique_ptr<GBuffer> gbuffer; // the renderer's G-buffer and shading pass
};

Result<std::unique_ptr<MeshRenderer>> MeshRenderer::create() {
  std::unique_ptr<MeshRenderer> r(new MeshRenderer);
  r->m_gl = std::make_unique<Gl>();
  Gl &g = *r->m_gl;
  auto mesh = linkProgram({{GL_VERTEX_SHADER, "mesh.vert", shaderSource("mesh.vert")},
                           {GL_FRAGMENT_SHADER, "mesh.frag", shaderSource("mesh.frag")}});
  if (!mesh)
    return makeError("mesh renderer: " + mesh.error().message);
  g.meshProgram = mesh.value();
  auto gbuffer = GBuffer::create();
  if (!gbuffer)
    return makeError("mesh renderer: " + gbuffer.error().message);
  g.gbuffer = std::move(gbuffer).value();
  glGenVertexArrays(kMaxSurfaces, g.vao.data());
  glGenBuffers(kMaxSurfaces, g.vbo.data());
  glGenBuffers(kMaxSurfaces, g.ibo.data());
  return r;
}

MeshRenderer::~MeshRenderer() {
  Gl &g = *m_gl;
  g.gbuffer.reset();
  glDeleteBuffers(kMaxSurfaces, g.vbo.data());
  glDeleteBuffers(kMaxSurfaces, g.ibo.data());
  glDeleteVertexArrays(kMaxSurfaces, g.vao.data());
  glDeleteProgram(g.meshProgram);
}

void MeshRenderer::setMesh(int slot, const Mesh &mesh) {
  Gl &g = *m_gl;
  const auto k = static_cast<std::size_t>(slot);
  // Interleaved position and normal per vertex.
  const std::size_t n = mesh.positions.size() / 3;
  std::vector<float> data(n * 6);
  for (std::size_t i = 0; i < n; ++i) {
    std::memcpy(&data[i * 6], &mesh.positions[i * 3], 3 * sizeof(float));
    std::memcpy(&data[i * 6 + 3], &mesh.normals[i * 3], 3 * sizeof(float));
  }
  glBindVertexArray(g.vao[k]);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo[k]);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
               GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo[k]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<const void *>(3 * sizeof(float)));
  glBindVertexArray(0);
  g.indexCount[k] = static_cast<GLsizei>(mesh.indices.size());
  g.bytes[k] = data.size() * sizeof(float) + mesh.indices.size() * sizeof(std::uint32_t);
}

std::uint64_t MeshRenderer::gpuBytes() const {
  std::uint64_t total = 0;
  for (std::uint64_t b : m_gl->bytes)
    total += b;
  return total;
}

Result<RenderedImage> MeshRenderer::render(const ViewMatrices &vm, const Eigen::Vector3f &offset,
                                           const std::vector<IsoSurface> &surfaces, int w, int h,
                                           const Eigen::Vector4f &background, bool phong,
                                           bool toTexture,
                                           const std::vector<Eigen::Vector4d> &clip) {
  Gl &g = *m_gl;
  if (surfaces.empty() || surfaces.size() > static_cast<std::size_t>(kMaxSurfaces))
    return makeError("mesh renderer: give 1 to 4 surfaces");
  const int count = static_cast<int>(surfaces.size());
  (void)glStatus("before the mesh pass"); // errors raised before this call are not ours
  g.gbuffer->ensure(w, h);
  const glm::mat4 l2c(vm.latticeToClip);
  const glm::mat3 n2e(normalToEye(vm));

  glViewport(0, 0, w, h);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glUseProgram(g.meshProgram);
  glUniformMatrix4fv(glGetUniformLocation(g.meshProgram, "uLatticeToClip"), 1, GL_FALSE,
                     glm::value_ptr(l2c));
  glUniformMatrix3fv(glGetUniformLocation(g.meshProgram, "uNormalToEye"), 1, GL_FALSE,
                     glm::value_ptr(n2e));
  glUniform3f(glGetUniformLocation(g.meshProgram, "uOffset"), offset.x(), offset.y(), offset.z());
  const int clips = static_cast<int>(std::min<std::size_t>(clip.size(), kMaxClipPlanes));
  std::array<glm::vec4, kMaxClipPlanes> planes{};
  for (int i = 0; i < clips; ++i)
    planes[static_cast<std::size_t>(i)] =
        glm::vec4(clip[static_cast<std::size_t>(i)].x(), clip[static_cast<std::size_t>(i)].y(),
                  clip[static_cast<std::size_t>(i)].z(), clip[static_cast<std::size_t>(i)].w());
  glUniform4fv(glGetUniformLocation(g.meshProgram, "uClip"), kMaxClipPlanes,
               glm::value_ptr(planes[0]));
  glUniform1i(glGetUniformLocation(g.meshProgram, "uClipCount"), clips);
  for (int i = 0; i < kMaxClipPlanes; ++i)
    (i < clips ? glEnable : glDisable)(GL_CLIP_DISTANCE0 + static_cast<GLenum>(i));
  for (int k = 0; k < count; ++k) {
    g.gbuffer->beginSurface(k);
    glBindVertexArray(g.vao[static_cast<std::size_t>(k)]);
    glDrawElements(GL_TRIANGLES, g.indexCount[static_cast<std::size_t>(k)], GL_UNSIGNED_INT,
                   nullptr);
  }
  glDisable(GL_DEPTH_TEST);
  for (int i = 0; i < clips; ++i)
    glDisable(GL_CLIP_DISTANCE0 + static_cast<GLenum>(i));

  // The engine's shading pass, as Renderer runs it.
  g.gbuffer->shade(surfaces, background, phong);

  RenderedImage out;
  out.width = w;
  out.height = h;
  if (toTexture) {
    g.gbuffer->copyColor(out.texture, out.fence);
  } else {
    out.rgba.resize(static_cast<std::size_t>(w) * h * 4);
    g.gbuffer->readColor(out.rgba.data());
  }
  glBindVertexArray(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (auto s = glStatus("mesh renderer"); !s) {
    releaseFrameTexture(out.texture, out.fence);
    return s.error();
  }
  return out;
}

} // namespace btv
