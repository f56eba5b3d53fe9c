#include "render/GBuffer.h"

#include "render/GlProgram.h"
#include "render/ShaderSources.h"
#include "render/Shading.h"

#include <epoxy/gl.h>

#include <atomic>

#include <algorithm>
#include <cctype>
#include <limits>
#include <string>

namespace btv {

struct GBuffer::Gl {
  GLuint program = 0, emptyVao = 0;
  GLuint fbo[kMaxSurfaces] = {}, normalTex[kMaxSurfaces] = {}, distTex[kMaxSurfaces] = {};
  // A depth buffer per surface: a frame continued later (RenderOptions::continueFrame) draws
  // into every surface's again.
  GLuint depthTex[kMaxSurfaces] = {};
  GLuint shadeFbo = 0, colorTex = 0;
  GLuint capTex = 0; ///< RG32F: the cut faces' value and distance (setCaps)
  bool caps = false;
  float capWidth = 400.0f, capLevel = 40.0f;
  int width = 0, height = 0;

  void release() {
    if (shadeFbo == 0)
      return;
    glDeleteFramebuffers(kMaxSurfaces, fbo);
    glDeleteTextures(kMaxSurfaces, normalTex);
    glDeleteTextures(kMaxSurfaces, distTex);
    glDeleteFramebuffers(1, &shadeFbo);
    glDeleteTextures(kMaxSurfaces, depthTex);
    glDeleteTextures(1, &colorTex);
    glDeleteTextures(1, &capTex);
    shadeFbo = 0;
    caps = false;
  }
};

Result<std::unique_ptr<GBuffer>> GBuffer::create() {
  std::unique_ptr<GBuffer> gb(new GBuffer);
  gb->m_gl = std::make_unique<Gl>();
  auto p = linkProgram({{GL_VERTEX_SHADER, "shade.vert", shaderSource("shade.vert")},
                        {GL_FRAGMENT_SHADER, "shade.frag", shaderSource("shade.frag")}});
  if (!p)
    return p.error();
  gb->m_gl->program = p.value();
  glGenVertexArrays(1, &gb->m_gl->emptyVao);
  return gb;
}

GBuffer::~GBuffer() {
  m_gl->release();
  glDeleteVertexArrays(1, &m_gl->emptyVao);
  glDeleteProgram(m_gl->program);
}

bool GBuffer::allocated() const {
  return m_gl->shadeFbo != 0;
}

void GBuffer::ensure(int w, int h) {
  Gl &g = *m_gl;
  if (w == g.width && h == g.height && g.shadeFbo != 0)
    return;
  g.release();
  auto makeTex = [&](GLenum fmt) {
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexStorage2D(GL_TEXTURE_2D, 1, fmt, w, h);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return t;
  };
  g.colorTex = makeTex(GL_RGBA8);
  g.capTex = makeTex(GL_RG32F);
  for (int k = 0; k < kMaxSurfaces; ++k) {
    g.normalTex[k] = makeTex(GL_RGBA16F);
    g.distTex[k] = makeTex(GL_R32F);
    g.depthTex[k] = makeTex(GL_DEPTH_COMPONENT32F);
    glGenFramebuffers(1, &g.fbo[k]);
    glBindFramebuffer(GL_FRAMEBUFFER, g.fbo[k]);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, g.normalTex[k], 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, g.distTex[k], 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, g.depthTex[k], 0);
    const GLenum bufs[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glDrawBuffers(2, bufs);
  }
  glGenFramebuffers(1, &g.shadeFbo);
  glBindFramebuffer(GL_FRAMEBUFFER, g.shadeFbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, g.colorTex, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  g.width = w;
  g.height = h;
}

void GBuffer::beginSurface(int k) {
  const float zeros[4] = {0, 0, 0, 0};
  const float nan[4] = {std::numeric_limits<float>::quiet_NaN(), 0, 0, 0};
  glBindFramebuffer(GL_FRAMEBUFFER, m_gl->fbo[k]);
  glClearBufferfv(GL_COLOR, 0, zeros);
  glClearBufferfv(GL_COLOR, 1, nan);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
}

void GBuffer::continueSurface(int k) {
  glBindFramebuffer(GL_FRAMEBUFFER, m_gl->fbo[k]);
}

void GBuffer::setCaps(const std::vector<float> &value, const std::vector<float> &distance,
                      float width, float level) {
  Gl &g = *m_gl;
  const std::size_t n = static_cast<std::size_t>(g.width) * g.height;
  if (value.size() != n || distance.size() != n) {
    g.caps = false;
    return;
  }
  // Interleaved, and rows from the bottom as GL has them.
  std::vector<float> rg(2 * n);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const std::size_t from = static_cast<std::size_t>(y) * g.width + x;
      const std::size_t to = static_cast<std::size_t>(g.height - 1 - y) * g.width + x;
      rg[2 * to] = value[from];
      rg[2 * to + 1] = distance[from];
    }
  glBindTexture(GL_TEXTURE_2D, g.capTex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, g.width, g.height, GL_RG, GL_FLOAT, rg.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  g.caps = true;
  g.capWidth = width;
  g.capLevel = level;
}

void GBuffer::clearCaps() {
  m_gl->caps = false;
}

void GBuffer::bindColor() const {
  glBindFramebuffer(GL_FRAMEBUFFER, m_gl->shadeFbo);
}

void GBuffer::shade(const std::vector<IsoSurface> &surfaces, const Eigen::Vector4f &background,
                    bool phong, unsigned underlay) {
  const Gl &g = *m_gl;
  const int count = static_cast<int>(surfaces.size());
  bindColor();
  const GLuint sp = g.program;
  glUseProgram(sp);
  for (int k = 0; k < kMaxSurfaces; ++k) {
    const int kk = std::min(k, count - 1);
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + 2 * k));
    glBindTexture(GL_TEXTURE_2D, g.normalTex[kk]);
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + 2 * k + 1));
    glBindTexture(GL_TEXTURE_2D, g.distTex[kk]);
    const std::string idx = "[" + std::to_string(k) + "]";
    glUniform1i(glGetUniformLocation(sp, ("uNormal" + idx).c_str()), 2 * k);
    glUniform1i(glGetUniformLocation(sp, ("uDistance" + idx).c_str()), 2 * k + 1);
    const IsoSurface &s = surfaces[static_cast<std::size_t>(kk)];
    glUniform4f(glGetUniformLocation(sp, ("uSurface" + idx).c_str()), s.color.x(), s.color.y(),
                s.color.z(), std::clamp(s.opacity, 0.0f, 1.0f));
    glUniform1f(glGetUniformLocation(sp, ("uIso" + idx).c_str()), s.value);
  }
  glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + 2 * kMaxSurfaces + 1));
  glBindTexture(GL_TEXTURE_2D, g.capTex);
  glUniform1i(glGetUniformLocation(sp, "uCap"), 2 * kMaxSurfaces + 1);
  glUniform1i(glGetUniformLocation(sp, "uHasCaps"), g.caps ? 1 : 0);
  glUniform2f(glGetUniformLocation(sp, "uCapWindow"), g.capWidth, g.capLevel);
  glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + 2 * kMaxSurfaces));
  glBindTexture(GL_TEXTURE_2D, underlay);
  glUniform1i(glGetUniformLocation(sp, "uUnderlay"), 2 * kMaxSurfaces);
  glUniform1i(glGetUniformLocation(sp, "uHasUnderlay"), underlay != 0 ? 1 : 0);
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(glGetUniformLocation(sp, "uCount"), count);
  glUniform4f(glGetUniformLocation(sp, "uBackground"), background.x(), background.y(),
              background.z(), background.w());
  glUniform1i(glGetUniformLocation(sp, "uPhong"), phong ? 1 : 0);
  const Eigen::Vector3f light = lightEye();
  glUniform3f(glGetUniformLocation(sp, "uLightEye"), light.x(), light.y(), light.z());
  glUniform4f(glGetUniformLocation(sp, "uGooch"), kGooch.blue, kGooch.yellow, kGooch.alpha,
              kGooch.beta);
  glBindVertexArray(g.emptyVao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
}

namespace {
/// Reads the bound read framebuffer's current attachment and reverses the rows (GL's run from
/// the bottom).
template <class T>
void readTopDown(int width, int height, GLenum format, GLenum type, int channels, T *out) {
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, format, type, out);
  const auto row = static_cast<std::ptrdiff_t>(width) * channels;
  for (int y = 0; y < height / 2; ++y)
    std::swap_ranges(out + y * row, out + (y + 1) * row, out + (height - 1 - y) * row);
}
} // namespace

namespace {
std::atomic<std::uint64_t> g_readbacks{0};
} // namespace

std::uint64_t readbackCount() {
  return g_readbacks.load();
}

void releaseFrameTexture(unsigned texture, void *fence) {
  if (fence)
    glDeleteSync(static_cast<GLsync>(fence));
  if (texture) {
    const GLuint t = texture;
    glDeleteTextures(1, &t);
  }
}

namespace {
/// A frame's texture: RGBA8, linear filtering (views scale it), clamped at the edges.
GLuint newFrameTexture(int width, int height) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, width, height);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  return t;
}
} // namespace

void GBuffer::copyColor(unsigned &texture, void *&fence) const {
  const Gl &g = *m_gl;
  const GLuint t = newFrameTexture(g.width, g.height);
  GLuint fbo = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
  glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, g.shadeFbo);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glBlitFramebuffer(0, 0, g.width, g.height, 0, 0, g.width, g.height, GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &fbo);
  texture = t;
  fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  glFlush();
}

unsigned copyFrameTexture(unsigned texture, int width, int height) {
  const GLuint t = newFrameTexture(width, height);
  glCopyImageSubData(texture, GL_TEXTURE_2D, 0, 0, 0, 0, t, GL_TEXTURE_2D, 0, 0, 0, 0, width,
                     height, 1);
  return t;
}

void frameTextureFromImage(RenderedImage &image) {
  const GLuint t = newFrameTexture(image.width, image.height);
  glBindTexture(GL_TEXTURE_2D, t);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // GL's rows run from the bottom: the image's last row first.
  const std::size_t row = static_cast<std::size_t>(image.width) * 4;
  for (int y = 0; y < image.height; ++y)
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, image.height - 1 - y, image.width, 1, GL_RGBA,
                    GL_UNSIGNED_BYTE, image.rgba.data() + static_cast<std::size_t>(y) * row);
  glBindTexture(GL_TEXTURE_2D, 0);
  image.texture = t;
  image.fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  glFlush();
  image.rgba.clear();
  image.rgba.shrink_to_fit();
  image.distance.clear();
  image.distance.shrink_to_fit();
}

void waitForFrame(void *&fence) {
  if (!fence)
    return;
  const auto sync = static_cast<GLsync>(fence);
  glWaitSync(sync, 0, GL_TIMEOUT_IGNORED);
  glDeleteSync(sync);
  fence = nullptr;
}

void readFrameTexture(unsigned texture, int width, int height, std::uint8_t *out) {
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous); // a widget's own framebuffer, say
  GLuint fbo = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  readTopDown(width, height, GL_RGBA, GL_UNSIGNED_BYTE, 4, out);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  glDeleteFramebuffers(1, &fbo);
}

bool isSoftwareRenderer(std::string_view description) {
  std::string lower(description);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char *name : {"llvmpipe", "softpipe", "swiftshader", "software"})
    if (lower.find(name) != std::string::npos)
      return true;
  return false;
}

std::string currentContextDescription() {
  std::string out = "OpenGL ";
  for (const GLenum name : {GL_VERSION, GL_RENDERER}) {
    if (name == GL_RENDERER)
      out += ", ";
    if (const auto *s = reinterpret_cast<const char *>(glGetString(name)))
      out += s;
  }
  return out;
}

void GBuffer::readColor(std::uint8_t *out) const {
  ++g_readbacks;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, m_gl->shadeFbo);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  readTopDown(m_gl->width, m_gl->height, GL_RGBA, GL_UNSIGNED_BYTE, 4, out);
}

void GBuffer::readDistance(int k, float *out) const {
  ++g_readbacks;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, m_gl->fbo[k]);
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  readTopDown(m_gl->width, m_gl->height, GL_RED, GL_FLOAT, 1, out);
}

} // namespace btv
