// Only epoxy's GL header here: Qt's OpenGL headers must not be included before it.
#include <epoxy/gl.h>

#include "MeshRenderer.h"

#include "render/ShaderSources.h"

#include <Eigen/LU>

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

btv::Result<GLuint> compile(GLenum type, const std::string &body, const char *name) {
  const std::string text = "#version 430 core\n" + body;
  const GLuint sh = glCreateShader(type);
  const char *src = text.c_str();
  glShaderSource(sh, 1, &src, nullptr);
  glCompileShader(sh);
  GLint ok = 0;
  glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetShaderInfoLog(sh, sizeof log, nullptr, log);
    glDeleteShader(sh);
    return btv::makeError(std::string("mesh renderer: ") + name + " does not compile: " + log);
  }
  return sh;
}

btv::Result<GLuint> program(const std::string &vert, const std::string &frag, const char *name) {
  auto v = compile(GL_VERTEX_SHADER, vert, name);
  if (!v)
    return v.error();
  auto f = compile(GL_FRAGMENT_SHADER, frag, name);
  if (!f) {
    glDeleteShader(v.value());
    return f.error();
  }
  const GLuint p = glCreateProgram();
  glAttachShader(p, v.value());
  glAttachShader(p, f.value());
  glLinkProgram(p);
  glDeleteShader(v.value());
  glDeleteShader(f.value());
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    glDeleteProgram(p);
    return btv::makeError(std::string("mesh renderer: ") + name + " does not link: " + log);
  }
  return p;
}
} // namespace

struct MeshRenderer::Gl {
  GLuint meshProgram = 0, shadeProgram = 0, emptyVao = 0;
  std::array<GLuint, btv::kMaxSurfaces> vao{}, vbo{}, ibo{};
  std::array<GLsizei, btv::kMaxSurfaces> indexCount{};
  std::array<std::uint64_t, btv::kMaxSurfaces> bytes{};
  std::array<GLuint, btv::kMaxSurfaces> fbo{}, normalTex{}, distTex{};
  GLuint depthTex = 0, shadeFbo = 0, colorTex = 0;
  int width = 0, height = 0;

  void releaseTargets() {
    if (shadeFbo == 0)
      return;
    glDeleteFramebuffers(btv::kMaxSurfaces, fbo.data());
    glDeleteTextures(btv::kMaxSurfaces, normalTex.data());
    glDeleteTextures(btv::kMaxSurfaces, distTex.data());
    glDeleteFramebuffers(1, &shadeFbo);
    glDeleteTextures(1, &depthTex);
    glDeleteTextures(1, &colorTex);
    shadeFbo = 0;
  }
  void ensureTargets(int w, int h) {
    if (w == width && h == height && shadeFbo != 0)
      return;
    releaseTargets();
    auto tex = [&](GLenum format) {
      GLuint t = 0;
      glGenTextures(1, &t);
      glBindTexture(GL_TEXTURE_2D, t);
      glTexStorage2D(GL_TEXTURE_2D, 1, format, w, h);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      return t;
    };
    depthTex = tex(GL_DEPTH_COMPONENT32F);
    colorTex = tex(GL_RGBA8);
    for (int k = 0; k < btv::kMaxSurfaces; ++k) {
      normalTex[k] = tex(GL_RGBA16F);
      distTex[k] = tex(GL_R32F);
      glGenFramebuffers(1, &fbo[k]);
      glBindFramebuffer(GL_FRAMEBUFFER, fbo[k]);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, normalTex[k], 0);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, distTex[k], 0);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depthTex, 0);
      const GLenum bufs[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
      glDrawBuffers(2, bufs);
    }
    glGenFramebuffers(1, &shadeFbo);
    glBindFramebuffer(GL_FRAMEBUFFER, shadeFbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colorTex, 0);
    width = w;
    height = h;
  }
};

btv::Result<std::unique_ptr<MeshRenderer>> MeshRenderer::create() {
  std::unique_ptr<MeshRenderer> r(new MeshRenderer);
  r->m_gl = std::make_unique<Gl>();
  Gl &g = *r->m_gl;
  auto mesh = program(kMeshVert, kMeshFrag, "mesh pass");
  if (!mesh)
    return mesh.error();
  g.meshProgram = mesh.value();
  auto shade =
      program(btv::shaderSource("shade.vert"), btv::shaderSource("shade.frag"), "shade pass");
  if (!shade)
    return shade.error();
  g.shadeProgram = shade.value();
  glGenVertexArrays(1, &g.emptyVao);
  glGenVertexArrays(btv::kMaxSurfaces, g.vao.data());
  glGenBuffers(btv::kMaxSurfaces, g.vbo.data());
  glGenBuffers(btv::kMaxSurfaces, g.ibo.data());
  return r;
}

MeshRenderer::~MeshRenderer() {
  Gl &g = *m_gl;
  g.releaseTargets();
  glDeleteBuffers(btv::kMaxSurfaces, g.vbo.data());
  glDeleteBuffers(btv::kMaxSurfaces, g.ibo.data());
  glDeleteVertexArrays(btv::kMaxSurfaces, g.vao.data());
  glDeleteVertexArrays(1, &g.emptyVao);
  glDeleteProgram(g.meshProgram);
  glDeleteProgram(g.shadeProgram);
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
  g.ensureTargets(w, h);
  const Eigen::Matrix4f l2c = vm.latticeToClip.cast<float>();
  const Eigen::Matrix3f n2e =
      vm.latticeToEye.topLeftCorner<3, 3>().inverse().transpose().cast<float>();

  glViewport(0, 0, w, h);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glUseProgram(g.meshProgram);
  glUniformMatrix4fv(glGetUniformLocation(g.meshProgram, "uLatticeToClip"), 1, GL_FALSE,
                     l2c.data());
  glUniformMatrix3fv(glGetUniformLocation(g.meshProgram, "uNormalToEye"), 1, GL_FALSE, n2e.data());
  glUniform3f(glGetUniformLocation(g.meshProgram, "uOffset"), offset.x(), offset.y(), offset.z());
  const float zeros[4] = {0, 0, 0, 0};
  const float nan[4] = {std::numeric_limits<float>::quiet_NaN(), 0, 0, 0};
  for (int k = 0; k < count; ++k) {
    glBindFramebuffer(GL_FRAMEBUFFER, g.fbo[static_cast<std::size_t>(k)]);
    glClearBufferfv(GL_COLOR, 0, zeros);
    glClearBufferfv(GL_COLOR, 1, nan);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glBindVertexArray(g.vao[static_cast<std::size_t>(k)]);
    glDrawElements(GL_TRIANGLES, g.indexCount[static_cast<std::size_t>(k)], GL_UNSIGNED_INT,
                   nullptr);
  }
  glDisable(GL_DEPTH_TEST);

  // The engine's shading pass, with the same uniforms as btv::Renderer sets.
  glBindFramebuffer(GL_FRAMEBUFFER, g.shadeFbo);
  const GLuint sp = g.shadeProgram;
  glUseProgram(sp);
  for (int k = 0; k < btv::kMaxSurfaces; ++k) {
    const int kk = std::min(k, count - 1);
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + 2 * k));
    glBindTexture(GL_TEXTURE_2D, g.normalTex[static_cast<std::size_t>(kk)]);
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + 2 * k + 1));
    glBindTexture(GL_TEXTURE_2D, g.distTex[static_cast<std::size_t>(kk)]);
    const std::string idx = "[" + std::to_string(k) + "]";
    glUniform1i(glGetUniformLocation(sp, ("uNormal" + idx).c_str()), 2 * k);
    glUniform1i(glGetUniformLocation(sp, ("uDistance" + idx).c_str()), 2 * k + 1);
    const btv::IsoSurface &s = surfaces[static_cast<std::size_t>(kk)];
    glUniform4f(glGetUniformLocation(sp, ("uSurface" + idx).c_str()), s.color.x(), s.color.y(),
                s.color.z(), std::clamp(s.opacity, 0.0f, 1.0f));
  }
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(glGetUniformLocation(sp, "uCount"), count);
  glUniform4f(glGetUniformLocation(sp, "uBackground"), background.x(), background.y(),
              background.z(), background.w());
  glUniform1i(glGetUniformLocation(sp, "uPhong"), phong ? 1 : 0);
  const Eigen::Vector3f light = Eigen::Vector3f(-0.4f, 0.5f, 0.77f).normalized();
  glUniform3f(glGetUniformLocation(sp, "uLightEye"), light.x(), light.y(), light.z());
  glBindVertexArray(g.emptyVao);
  glDrawArrays(GL_TRIANGLES, 0, 3);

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
