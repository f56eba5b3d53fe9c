// Only epoxy's GL header here: Qt's OpenGL headers must not be included before it.
#include <epoxy/gl.h>

#include "MeshRenderer.h"

#include "render/GBuffer.h"
#include "render/GlProgram.h"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace btview {

namespace {
const char *const kMeshVert = R"(
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uLatticeToClip;
uniform mat3 uNormalToEye;
uniform vec3 uOffset;
out vec3 vNormal;
void main() {
  gl_Position = uLatticeToClip * vec4(aPosition - uOffset, 1.0);
  vNormal = uNormalToEye * aNormal;
}
)";
// The same G-buffer as the ray pass: eye-space normal (w = 1 marks a hit) and a distance that
// orders the surfaces along the pixel's ray (window depth is monotonic along it).
const char *const kMeshFrag = R"(
in vec3 vNormal;
layout(location = 0) out vec4 oNormal;
layout(location = 1) out float oDistance;
void main() {
  oNormal = vec4(normalize(vNormal), 1.0);
  oDistance = gl_FragCoord.z;
}
)";

} // namespace

struct MeshRenderer::Gl {
  GLuint meshProgram = 0;
  std::array<GLuint, btv::kMaxSurfaces> vao{}, vbo{}, ibo{};
  std::array<GLsizei, btv::kMaxSurfaces> indexCount{};
  std::array<std::uint64_t, btv::kMaxSurfaces> bytes{};
  std::unique_ptr<btv::GBuffer> gbuffer; // the renderer's G-buffer and shading pass
};

btv::Result<std::unique_ptr<MeshRenderer>> MeshRenderer::create() {
  std::unique_ptr<MeshRenderer> r(new MeshRenderer);
  r->m_gl = std::make_unique<Gl>();
  Gl &g = *r->m_gl;
  auto mesh = btv::linkProgram({{GL_VERTEX_SHADER, "mesh pass vertex shader", kMeshVert},
                                {GL_FRAGMENT_SHADER, "mesh pass fragment shader", kMeshFrag}});
  if (!mesh)
    return btv::makeError("mesh renderer: " + mesh.error().message);
  g.meshProgram = mesh.value();
  auto gbuffer = btv::GBuffer::create();
  if (!gbuffer)
    return btv::makeError("mesh renderer: " + gbuffer.error().message);
  g.gbuffer = std::move(gbuffer).value();
  glGenVertexArrays(btv::kMaxSurfaces, g.vao.data());
  glGenBuffers(btv::kMaxSurfaces, g.vbo.data());
  glGenBuffers(btv::kMaxSurfaces, g.ibo.data());
  return r;
}

MeshRenderer::~MeshRenderer() {
  Gl &g = *m_gl;
  g.gbuffer.reset();
  glDeleteBuffers(btv::kMaxSurfaces, g.vbo.data());
  glDeleteBuffers(btv::kMaxSurfaces, g.ibo.data());
  glDeleteVertexArrays(btv::kMaxSurfaces, g.vao.data());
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

btv::Result<QImage> MeshRenderer::render(const btv::ViewMatrices &vm, const Eigen::Vector3f &offset,
                                         const std::vector<btv::IsoSurface> &surfaces, int w, int h,
                                         const Eigen::Vector4f &background, bool phong) {
  Gl &g = *m_gl;
  if (surfaces.empty() || surfaces.size() > static_cast<std::size_t>(btv::kMaxSurfaces))
    return btv::makeError("mesh renderer: give 1 to 4 surfaces");
  const int count = static_cast<int>(surfaces.size());
  while (glGetError() != GL_NO_ERROR) {
    // Errors raised before this call are not ours to report.
  }
  g.gbuffer->ensure(w, h);
  const glm::mat4 l2c(vm.latticeToClip);
  const glm::mat3 n2e(btv::normalToEye(vm));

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
  for (int k = 0; k < count; ++k) {
    g.gbuffer->beginSurface(k);
    glBindVertexArray(g.vao[static_cast<std::size_t>(k)]);
    glDrawElements(GL_TRIANGLES, g.indexCount[static_cast<std::size_t>(k)], GL_UNSIGNED_INT,
                   nullptr);
  }
  glDisable(GL_DEPTH_TEST);

  // The engine's shading pass, as btv::Renderer runs it.
  g.gbuffer->shade(surfaces, background, phong);

  QImage out(w, h, QImage::Format_RGBA8888);
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * h * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glBindVertexArray(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (const GLenum e = glGetError(); e != GL_NO_ERROR)
    return btv::makeError("mesh renderer: OpenGL error " + std::to_string(e));
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  for (int y = 0; y < h; ++y) // GL rows run from the bottom
    std::memcpy(out.scanLine(y), rgba.data() + row * static_cast<std::size_t>(h - 1 - y), row);
  return out;
}

} // namespace btview
