#include "render/Renderer.h"

#include "render/ShaderSources.h"

#include <epoxy/gl.h>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <string>

namespace btv {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Generated GLSL tables: the de Casteljau index maps of the cubic and quadratic multi-indices.
std::string tableSource() {
  const auto &mi = cubicMultiIndices();
  std::vector<std::array<int, 4>> quads;
  for (int i = 2; i >= 0; --i)
    for (int j = 2 - i; j >= 0; --j)
      for (int k = 2 - i - j; k >= 0; --k)
        quads.push_back({i, j, k, 2 - i - j - k});
  auto quadIndex = [&](std::array<int, 4> q) {
    return static_cast<int>(std::find(quads.begin(), quads.end(), q) - quads.begin());
  };
  std::string s = "const ivec4 BTV_CUBIC_UP[10] = ivec4[10](";
  for (std::size_t n = 0; n < quads.size(); ++n) {
    s += n ? ", ivec4(" : "ivec4(";
    for (int r = 0; r < 4; ++r) {
      std::array<int, 4> c = quads[n];
      c[static_cast<std::size_t>(r)] += 1;
      s += std::to_string(cubicIndex(c[0], c[1], c[2], c[3])) + (r < 3 ? ", " : ")");
    }
  }
  s += ");\nconst ivec4 BTV_QUAD_UP[4] = ivec4[4](";
  for (int m = 0; m < 4; ++m) {
    s += m ? ", ivec4(" : "ivec4(";
    for (int r = 0; r < 4; ++r) {
      std::array<int, 4> q{0, 0, 0, 0};
      q[static_cast<std::size_t>(m)] += 1;
      q[static_cast<std::size_t>(r)] += 1;
      s += std::to_string(quadIndex(q)) + (r < 3 ? ", " : ")");
    }
  }
  s += ");\n";
  (void)mi;
  return s;
}

Result<GLuint> compile(GLenum type, const std::string &name, const std::string &body) {
  const std::string src =
      "#version 430 core\n" + tableSource() + shaderSource("common.glsl") + "\n#line 1\n" + body;
  GLuint sh = glCreateShader(type);
  const char *p = src.c_str();
  glShaderSource(sh, 1, &p, nullptr);
  glCompileShader(sh);
  GLint ok = 0;
  glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
  if (ok == GL_FALSE) {
    GLint len = 0;
    glGetShaderiv(sh, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<std::size_t>(std::max(len, 1)), '\0');
    glGetShaderInfoLog(sh, len, nullptr, log.data());
    glDeleteShader(sh);
    return makeError("shader " + name + " does not compile:\n" + log);
  }
  return sh;
}

Result<GLuint> program(const std::vector<std::pair<GLenum, std::string>> &stages,
                       const char *feedbackVarying = nullptr) {
  GLuint prog = glCreateProgram();
  std::vector<GLuint> shaders;
  for (const auto &[type, name] : stages) {
    auto sh = compile(type, name, shaderSource(name));
    if (!sh) {
      for (GLuint s : shaders)
        glDeleteShader(s);
      glDeleteProgram(prog);
      return sh.error();
    }
    glAttachShader(prog, sh.value());
    shaders.push_back(sh.value());
  }
  if (feedbackVarying != nullptr)
    glTransformFeedbackVaryings(prog, 1, &feedbackVarying, GL_INTERLEAVED_ATTRIBS);
  glLinkProgram(prog);
  for (GLuint s : shaders)
    glDeleteShader(s);
  GLint ok = 0;
  glGetProgramiv(prog, GL_LINK_STATUS, &ok);
  if (ok == GL_FALSE) {
    GLint len = 0;
    glGetProgramiv(prog, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<std::size_t>(std::max(len, 1)), '\0');
    glGetProgramInfoLog(prog, len, nullptr, log.data());
    glDeleteProgram(prog);
    return makeError("shader program " + stages.front().second + " does not link:\n" + log);
  }
  return prog;
}

Status glStatus(const std::string &where) {
  GLenum e = glGetError();
  if (e == GL_NO_ERROR)
    return Ok{};
  std::string codes;
  for (; e != GL_NO_ERROR; e = glGetError())
    codes += " 0x" + [](GLenum v) {
      char b[16];
      std::snprintf(b, sizeof b, "%04x", v);
      return std::string(b);
    }(e);
  return makeError("OpenGL error during " + where + ":" + codes);
}

Eigen::Matrix4d latticeToPatient(const BTVolume &v) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = v.placement.direction * v.placement.spacing.asDiagonal();
  m.topRightCorner<3, 1>() =
      v.placement.toPatient(v.latticeOffset().cast<double>()); // voxel coords -> patient
  return m;
}

} // namespace

struct Renderer::Gl {
  GLuint cullProgram = 0, rayProgram = 0, shadeProgram = 0;
  GLuint vao = 0, rayVao = 0;
  GLuint weights = 0, gather = 0, geometry = 0, tf = 0, query[2] = {0, 0};
  // Per isosurface slot: the cull output and the G-buffer.
  GLuint feedback[kMaxSurfaces] = {};
  std::uint64_t feedbackCapacity[kMaxSurfaces] = {}; // tetrahedra
  std::size_t survivors[kMaxSurfaces] = {};
  float culledIso[kMaxSurfaces] = {};
  bool culled[kMaxSurfaces] = {};
  GLuint fbo[kMaxSurfaces] = {}, normalTex[kMaxSurfaces] = {}, distTex[kMaxSurfaces] = {};
  GLuint depthTex = 0, shadeFbo = 0, colorTex = 0;
  int fbWidth = 0, fbHeight = 0;
  std::uint64_t weightBytes = 0, tableBytes = 0;
  std::uint64_t tetTotal = 0;
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();
  int tetCount = 0, typeCount = 0;
  bool half = false;
  Eigen::Matrix4d model = Eigen::Matrix4d::Identity();

  void setCommon(GLuint prog) const {
    glUseProgram(prog);
    glUniform3i(glGetUniformLocation(prog, "uDims"), dims[0], dims[1], dims[2]);
    glUniform1i(glGetUniformLocation(prog, "uTetCount"), tetCount);
    glUniform1i(glGetUniformLocation(prog, "uTypeCount"), typeCount);
    glUniform1i(glGetUniformLocation(prog, "uHalf"), half ? 1 : 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, half ? 1 : 0, weights);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, half ? 0 : 1, weights);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, gather);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, geometry);
  }
  void releaseTargets() {
    if (shadeFbo == 0)
      return;
    glDeleteFramebuffers(kMaxSurfaces, fbo);
    glDeleteTextures(kMaxSurfaces, normalTex);
    glDeleteTextures(kMaxSurfaces, distTex);
    glDeleteFramebuffers(1, &shadeFbo);
    glDeleteTextures(1, &depthTex);
    glDeleteTextures(1, &colorTex);
    shadeFbo = 0;
  }
  void ensureTargets(int w, int h) {
    if (w == fbWidth && h == fbHeight && shadeFbo != 0)
      return;
    releaseTargets();
    auto makeTex = [&](GLenum fmt) {
      GLuint t = 0;
      glGenTextures(1, &t);
      glBindTexture(GL_TEXTURE_2D, t);
      glTexStorage2D(GL_TEXTURE_2D, 1, fmt, w, h);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      return t;
    };
    depthTex = makeTex(GL_DEPTH_COMPONENT32F);
    colorTex = makeTex(GL_RGBA8);
    for (int k = 0; k < kMaxSurfaces; ++k) {
      normalTex[k] = makeTex(GL_RGBA16F);
      distTex[k] = makeTex(GL_R32F);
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
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    fbWidth = w;
    fbHeight = h;
  }
};

Result<std::unique_ptr<Renderer>> Renderer::create() {
  std::unique_ptr<Renderer> r(new Renderer);
  r->m_gl = std::make_unique<Gl>();
  Gl &g = *r->m_gl;
  auto cull =
      program({{GL_VERTEX_SHADER, "cull.vert"}, {GL_GEOMETRY_SHADER, "cull.geom"}}, "tetId");
  if (!cull)
    return cull.error();
  g.cullProgram = cull.value();
  auto ray = program({{GL_VERTEX_SHADER, "ray.vert"},
                      {GL_GEOMETRY_SHADER, "ray.geom"},
                      {GL_FRAGMENT_SHADER, "ray.frag"}});
  if (!ray)
    return ray.error();
  g.rayProgram = ray.value();
  auto shade = program({{GL_VERTEX_SHADER, "shade.vert"}, {GL_FRAGMENT_SHADER, "shade.frag"}});
  if (!shade)
    return shade.error();
  g.shadeProgram = shade.value();
  glGenVertexArrays(1, &g.vao);
  glGenVertexArrays(1, &g.rayVao);
  glGenTransformFeedbacks(1, &g.tf);
  glGenQueries(2, g.query);
  glGenBuffers(kMaxSurfaces, g.feedback);
  if (auto s = glStatus("renderer set-up"); !s)
    return s.error();
  return r;
}

Renderer::~Renderer() {
  if (!m_gl)
    return;
  Gl &g = *m_gl;
  glDeleteProgram(g.cullProgram);
  glDeleteProgram(g.rayProgram);
  glDeleteProgram(g.shadeProgram);
  glDeleteVertexArrays(1, &g.vao);
  glDeleteVertexArrays(1, &g.rayVao);
  GLuint bufs[3] = {g.weights, g.gather, g.geometry};
  glDeleteBuffers(3, bufs);
  glDeleteBuffers(kMaxSurfaces, g.feedback);
  glDeleteTransformFeedbacks(1, &g.tf);
  glDeleteQueries(2, g.query);
  g.releaseTargets();
}

std::uint64_t Renderer::gpuBytes() const {
  std::uint64_t feedback = 0;
  for (std::uint64_t c : m_gl->feedbackCapacity)
    feedback += c * 4;
  return m_gl->weightBytes + m_gl->tableBytes + feedback;
}

Status Renderer::upload(const BTVolume &v) {
  Gl &g = *m_gl;
  const Partition &p = v.partition();
  g.tetTotal = static_cast<std::uint64_t>(v.voxelCount()) * p.tetCount();
  if (g.tetTotal == 0)
    return makeError("render: the BT volume is empty");
  if (g.tetTotal > 0x7fffffffull)
    return makeError("render: " + std::to_string(g.tetTotal) +
                     " tetrahedra are more than one draw call can address; crop or downsample "
                     "the scan");
  g.dims = v.dims();
  g.tetCount = p.tetCount();
  g.typeCount = p.pointTypeCount();
  g.half = v.precision() == Precision::Float16;
  g.model = latticeToPatient(v);
  // GPU memory budget: refuse before uploading what the driver cannot hold.
  const std::uint64_t weightBytes = (v.weightCount() + 1) * (g.half ? 2u : 4u);
  GLint64 maxBlock = 0;
  glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &maxBlock);
  const std::uint64_t cullBytes = std::max<std::uint64_t>(1u << 16, g.tetTotal / 8) * 4u;
  const std::uint64_t need = weightBytes + cullBytes;
  auto mib = [](std::uint64_t b) { return std::to_string((b + (1u << 20) - 1) >> 20) + " MiB"; };
  const std::string advice = g.half ? "crop the scan or prune near-background bricks"
                                    : "convert with --fp16 (half the size) or crop the scan";
  if (maxBlock > 0 && weightBytes > static_cast<std::uint64_t>(maxBlock))
    return makeError("render: the weights need " + mib(weightBytes) + " but this GPU allows " +
                     mib(static_cast<std::uint64_t>(maxBlock)) + " per shader buffer; " + advice);
  if (epoxy_has_gl_extension("GL_NVX_gpu_memory_info")) {
    GLint availKiB = 0;
    glGetIntegerv(0x9049 /* GL_GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM_NVX */, &availKiB);
    if (availKiB > 0 && need > static_cast<std::uint64_t>(availKiB) * 1024u)
      return makeError("render: the volume needs about " + mib(need) + " of GPU memory but " +
                       mib(static_cast<std::uint64_t>(availKiB) * 1024u) + " are free; " + advice);
  }
  GLuint *bufs[3] = {&g.weights, &g.gather, &g.geometry};
  for (GLuint *b : bufs)
    if (*b == 0)
      glGenBuffers(1, b);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, g.weights);
  if (g.half) {
    std::vector<std::uint16_t> w = v.weights16();
    if (w.size() % 2 != 0)
      w.push_back(0);
    glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(w.size() * 2), w.data(),
                 GL_STATIC_DRAW);
    g.weightBytes = w.size() * 2;
  } else {
    const auto &w = v.weights32();
    glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(w.size() * 4), w.data(),
                 GL_STATIC_DRAW);
    g.weightBytes = w.size() * 4;
  }
  std::vector<GLint> gather(static_cast<std::size_t>(p.tetCount()) * kCubicCount);
  std::vector<float> geom(static_cast<std::size_t>(p.tetCount()) * 8 * 4, 0.0f);
  for (int h = 0; h < p.tetCount(); ++h) {
    for (int a = 0; a < kCubicCount; ++a)
      gather[static_cast<std::size_t>(h * kCubicCount + a)] =
          static_cast<GLint>(v.gatherDelta(h, a));
    const auto &G = p.baryGradient(h);
    for (int i = 0; i < 4; ++i)
      for (int c = 0; c < 3; ++c) {
        geom[static_cast<std::size_t>((h * 8 + i) * 4 + c)] =
            static_cast<float>(p.tet(h)[i][c]) / 6.0f;
        geom[static_cast<std::size_t>((h * 8 + 4 + i) * 4 + c)] = static_cast<float>(G(i, c));
      }
  }
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, g.gather);
  glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(gather.size() * 4), gather.data(),
               GL_STATIC_DRAW);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, g.geometry);
  glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(geom.size() * 4), geom.data(),
               GL_STATIC_DRAW);
  g.tableBytes = (gather.size() + geom.size()) * 4;
  for (bool &c : g.culled)
    c = false;
  return glStatus("upload");
}

Result<std::size_t> Renderer::cull(float iso, int slot) {
  Gl &g = *m_gl;
  if (g.tetTotal == 0)
    return makeError("render: nothing uploaded");
  if (slot < 0 || slot >= kMaxSurfaces)
    return makeError("render: at most " + std::to_string(kMaxSurfaces) + " isosurfaces");
  if (g.culled[slot] && g.culledIso[slot] == iso)
    return g.survivors[slot];
  if (g.feedbackCapacity[slot] == 0) {
    g.feedbackCapacity[slot] =
        std::min<std::uint64_t>(g.tetTotal, std::max<std::uint64_t>(1u << 16, g.tetTotal / 8));
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, g.feedback[slot]);
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER,
                 static_cast<GLsizeiptr>(g.feedbackCapacity[slot] * 4), nullptr, GL_DYNAMIC_COPY);
  }
  // Drawing needs a complete framebuffer even with rasterization off (surfaceless contexts have
  // no default one).
  if (g.shadeFbo == 0)
    g.ensureTargets(16, 16);
  glBindFramebuffer(GL_FRAMEBUFFER, g.shadeFbo);
  for (int attempt = 0; attempt < 2; ++attempt) {
    g.setCommon(g.cullProgram);
    glUniform1f(glGetUniformLocation(g.cullProgram, "uIso"), iso);
    glBindVertexArray(g.vao);
    glEnable(GL_RASTERIZER_DISCARD);
    glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, g.tf);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, g.feedback[slot]);
    glBeginQuery(GL_PRIMITIVES_GENERATED, g.query[0]);
    glBeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, g.query[1]);
    glBeginTransformFeedback(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(g.tetTotal));
    glEndTransformFeedback();
    glEndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
    glEndQuery(GL_PRIMITIVES_GENERATED);
    glDisable(GL_RASTERIZER_DISCARD);
    glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, 0);
    GLuint64 generated = 0, written = 0;
    glGetQueryObjectui64v(g.query[0], GL_QUERY_RESULT, &generated);
    glGetQueryObjectui64v(g.query[1], GL_QUERY_RESULT, &written);
    if (auto s = glStatus("cull"); !s)
      return s.error();
    if (generated <= g.feedbackCapacity[slot]) {
      g.survivors[slot] = static_cast<std::size_t>(written);
      g.culledIso[slot] = iso;
      g.culled[slot] = true;
      return g.survivors[slot];
    }
    // Too small: grow to what the cull produced and run it again.
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, g.feedback[slot]);
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, static_cast<GLsizeiptr>(generated * 4), nullptr,
                 GL_DYNAMIC_COPY);
    g.feedbackCapacity[slot] = generated;
  }
  return makeError("render: the cull output did not fit its buffer");
}

Camera Camera::standard(const BTVolume &v, StandardView view, double azimuthDeg,
                        double elevationDeg) {
  Camera c;
  const Eigen::Matrix4d m = latticeToPatient(v);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (int corner = 0; corner < 8; ++corner) {
    Eigen::Vector4d q(corner & 1 ? v.dims()[0] : 0, corner & 2 ? v.dims()[1] : 0,
                      corner & 4 ? v.dims()[2] : 0, 1.0);
    const Eigen::Vector3d p = (m * q).head<3>();
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  c.target = 0.5 * (lo + hi);
  switch (view) {
  case StandardView::Anterior:
    c.forward = {0, 1, 0}, c.up = {0, 0, 1};
    break;
  case StandardView::Posterior:
    c.forward = {0, -1, 0}, c.up = {0, 0, 1};
    break;
  case StandardView::Left:
    c.forward = {-1, 0, 0}, c.up = {0, 0, 1};
    break;
  case StandardView::Right:
    c.forward = {1, 0, 0}, c.up = {0, 0, 1};
    break;
  case StandardView::Superior:
    c.forward = {0, 0, -1}, c.up = {0, -1, 0};
    break;
  case StandardView::Inferior:
    c.forward = {0, 0, 1}, c.up = {0, -1, 0};
    break;
  }
  const Eigen::AngleAxisd az(azimuthDeg * kPi / 180.0, c.up);
  c.forward = az * c.forward;
  const Eigen::Vector3d right = c.forward.cross(c.up).normalized();
  const Eigen::AngleAxisd el(elevationDeg * kPi / 180.0, right);
  c.forward = (el * c.forward).normalized();
  c.up = (el * c.up).normalized();
  c.halfHeight = 0.5 * (hi - lo).norm() * 1.02;
  return c;
}

namespace {
ViewMatrices viewMatricesFor(const Camera &camera, const Eigen::Matrix4d &model, int width,
                             int height) {
  // lattice -> patient -> eye -> clip
  const Eigen::Vector3d f = camera.forward.normalized();
  const Eigen::Vector3d r = f.cross(camera.up).normalized();
  const Eigen::Vector3d u = r.cross(f);
  const double radius = camera.halfHeight;
  const double distance =
      camera.perspective ? radius / std::sin(0.5 * camera.fovYDegrees * kPi / 180.0) : 2.0 * radius;
  const Eigen::Vector3d eye = camera.target - distance * f;
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = r.transpose();
  view.block<1, 3>(1, 0) = u.transpose();
  view.block<1, 3>(2, 0) = -f.transpose();
  view.block<3, 1>(0, 3) = -view.topLeftCorner<3, 3>() * eye;
  const double aspect = static_cast<double>(width) / height;
  const double nearZ = std::max(distance - 1.05 * radius, 1e-3 * radius);
  const double farZ = distance + 1.05 * radius;
  Eigen::Matrix4d proj = Eigen::Matrix4d::Zero();
  if (camera.perspective) {
    const double t = std::tan(0.5 * camera.fovYDegrees * kPi / 180.0) / camera.zoom;
    proj(0, 0) = 1.0 / (aspect * t);
    proj(1, 1) = 1.0 / t;
    proj(2, 2) = -(farZ + nearZ) / (farZ - nearZ);
    proj(2, 3) = -2.0 * farZ * nearZ / (farZ - nearZ);
    proj(3, 2) = -1.0;
  } else {
    proj(0, 0) = camera.zoom / (aspect * radius);
    proj(1, 1) = camera.zoom / radius;
    proj(2, 2) = -2.0 / (farZ - nearZ);
    proj(2, 3) = -(farZ + nearZ) / (farZ - nearZ);
    proj(3, 3) = 1.0;
  }
  ViewMatrices vm;
  vm.latticeToPatient = model;
  vm.latticeToEye = view * model;
  vm.latticeToClip = proj * vm.latticeToEye;
  const Eigen::Matrix4d patientToLattice = model.inverse();
  vm.directionLattice = (patientToLattice.topLeftCorner<3, 3>() * f).normalized();
  vm.eyeLattice = (patientToLattice * eye.homogeneous()).head<3>();
  return vm;
}
} // namespace

ViewMatrices viewMatrices(const Camera &camera, const BTVolume &volume, int width, int height) {
  return viewMatricesFor(camera, latticeToPatient(volume), width, height);
}

Result<RenderedImage> Renderer::render(const Camera &camera, const RenderOptions &o) {
  Gl &g = *m_gl;
  if (o.width < 1 || o.height < 1 || o.width > 16384 || o.height > 16384)
    return makeError("render: image size " + std::to_string(o.width) + "x" +
                     std::to_string(o.height) + " is outside 1..16384");
  if (o.surfaces.empty() || o.surfaces.size() > static_cast<std::size_t>(kMaxSurfaces))
    return makeError("render: give 1 to " + std::to_string(kMaxSurfaces) + " isosurfaces");
  const int count = static_cast<int>(o.surfaces.size());
  RenderedImage img;
  for (int k = 0; k < count; ++k) {
    auto n = cull(o.surfaces[static_cast<std::size_t>(k)].value, k);
    if (!n)
      return n.error();
    img.survivors.push_back(n.value());
  }
  g.ensureTargets(o.width, o.height);

  const ViewMatrices vm = viewMatricesFor(camera, g.model, o.width, o.height);
  const Eigen::Matrix4f l2c = vm.latticeToClip.cast<float>();
  const Eigen::Matrix4f c2l = vm.latticeToClip.inverse().cast<float>();
  const Eigen::Matrix3f n2e =
      vm.latticeToEye.topLeftCorner<3, 3>().inverse().transpose().cast<float>();
  const Eigen::Vector3f dir = vm.directionLattice.cast<float>();
  const Eigen::Vector3f eyeL = vm.eyeLattice.cast<float>();

  // Pass 2: ray casting, one G-buffer per isosurface.
  glViewport(0, 0, o.width, o.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  // Faces are wound outward in voxel coordinates; a mirroring placement (negative determinant)
  // flips which of them face the camera.
  glFrontFace(vm.latticeToEye.topLeftCorner<3, 3>().determinant() >= 0 ? GL_CCW : GL_CW);
  g.setCommon(g.rayProgram);
  const GLuint rp = g.rayProgram;
  glUniformMatrix4fv(glGetUniformLocation(rp, "uLatticeToClip"), 1, GL_FALSE, l2c.data());
  glUniformMatrix4fv(glGetUniformLocation(rp, "uClipToLattice"), 1, GL_FALSE, c2l.data());
  glUniformMatrix3fv(glGetUniformLocation(rp, "uNormalToEye"), 1, GL_FALSE, n2e.data());
  glUniform3f(glGetUniformLocation(rp, "uRayDirLattice"), dir.x(), dir.y(), dir.z());
  glUniform3f(glGetUniformLocation(rp, "uEyeLattice"), eyeL.x(), eyeL.y(), eyeL.z());
  glUniform1i(glGetUniformLocation(rp, "uPerspective"), camera.perspective ? 1 : 0);
  glUniform2f(glGetUniformLocation(rp, "uViewport"), static_cast<float>(o.width),
              static_cast<float>(o.height));
  glBindVertexArray(g.rayVao);
  glEnableVertexAttribArray(0);
  const float zeros[4] = {0, 0, 0, 0};
  const float nan[4] = {std::numeric_limits<float>::quiet_NaN(), 0, 0, 0};
  for (int k = 0; k < count; ++k) {
    glBindFramebuffer(GL_FRAMEBUFFER, g.fbo[k]);
    glClearBufferfv(GL_COLOR, 0, zeros);
    glClearBufferfv(GL_COLOR, 1, nan);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glUniform1f(glGetUniformLocation(rp, "uIso"), o.surfaces[static_cast<std::size_t>(k)].value);
    glBindBuffer(GL_ARRAY_BUFFER, g.feedback[k]);
    glVertexAttribIPointer(0, 1, GL_UNSIGNED_INT, 4, nullptr);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(g.survivors[k]));
  }
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);

  // Pass 3: shading and compositing.
  glBindFramebuffer(GL_FRAMEBUFFER, g.shadeFbo);
  const GLuint sp = g.shadeProgram;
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
    const IsoSurface &s = o.surfaces[static_cast<std::size_t>(kk)];
    glUniform4f(glGetUniformLocation(sp, ("uSurface" + idx).c_str()), s.color.x(), s.color.y(),
                s.color.z(), std::clamp(s.opacity, 0.0f, 1.0f));
  }
  glUniform1i(glGetUniformLocation(sp, "uCount"), count);
  glUniform4f(glGetUniformLocation(sp, "uBackground"), o.background.x(), o.background.y(),
              o.background.z(), o.background.w());
  glUniform1i(glGetUniformLocation(sp, "uPhong"), o.phong ? 1 : 0);
  const Eigen::Vector3f light = Eigen::Vector3f(-0.4f, 0.5f, 0.77f).normalized();
  glUniform3f(glGetUniformLocation(sp, "uLightEye"), light.x(), light.y(), light.z());
  glBindVertexArray(g.vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);

  img.width = o.width;
  img.height = o.height;
  img.rgba.resize(static_cast<std::size_t>(o.width) * o.height * 4);
  img.distance.resize(static_cast<std::size_t>(o.width) * o.height);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, o.width, o.height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, g.fbo[0]);
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, o.width, o.height, GL_RED, GL_FLOAT, img.distance.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (auto s = glStatus("render"); !s)
    return s.error();
  // Rows from the top.
  const std::size_t rowBytes = static_cast<std::size_t>(o.width) * 4;
  for (int y = 0; y < o.height / 2; ++y) {
    const auto top = static_cast<std::ptrdiff_t>(y),
               bottom = static_cast<std::ptrdiff_t>(o.height - 1 - y);
    std::swap_ranges(img.rgba.begin() + top * static_cast<std::ptrdiff_t>(rowBytes),
                     img.rgba.begin() + (top + 1) * static_cast<std::ptrdiff_t>(rowBytes),
                     img.rgba.begin() + bottom * static_cast<std::ptrdiff_t>(rowBytes));
    std::swap_ranges(img.distance.begin() + top * o.width,
                     img.distance.begin() + (top + 1) * o.width,
                     img.distance.begin() + bottom * o.width);
  }
  return img;
}

} // namespace btv
