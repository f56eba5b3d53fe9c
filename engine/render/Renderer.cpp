#include "render/Renderer.h"

#include "render/Caps.h"
#include "render/GBuffer.h"
#include "render/GlProgram.h"
#include "render/RendererGl.h"
#include "render/ShaderSources.h"

#include "core/Bricks.h"

#include <epoxy/gl.h>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <string>

namespace btv {

namespace {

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

/// The renderer's passes: the generated tables and common.glsl before each stage's own source.
Result<GLuint> program(const std::vector<std::pair<GLenum, std::string>> &stages,
                       const char *feedbackVarying = nullptr, const std::string &defines = {}) {
  std::vector<ShaderStage> full;
  for (const auto &[type, name] : stages)
    full.push_back({type, name,
                    defines + tableSource() + shaderSource("common.glsl") + "\n#line 1\n" +
                        shaderSource(name)});
  return linkProgram(full, feedbackVarying);
}

} // namespace

WeightLayout layoutWeights(const std::vector<std::uint8_t> &stored, const BTVolume &volume, int B,
                           std::uint64_t maxChunkBytes) {
  WeightLayout out;
  GLint64 maxBlock = 0;
  glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &maxBlock);
  out.chunkBytes = maxBlock > 0 ? static_cast<std::uint64_t>(maxBlock) : (1ull << 31);
  if (maxChunkBytes > 0)
    out.chunkBytes = std::min(out.chunkBytes, maxChunkBytes);
  out.voxelBytes = static_cast<std::uint64_t>(volume.partition().pointTypeCount()) *
                   (volume.precision() == Precision::Float16 ? 2u : 4u);
  const std::uint64_t chunkVoxels =
      std::min<std::uint64_t>((out.chunkBytes / 4 * 4) / out.voxelBytes, kChunkVoxelMask);
  out.offsets.assign(stored.size(), 0xffffffffu);
  out.chunkFill.assign(1, 0);
  for (std::size_t i = 0; i < stored.size(); ++i)
    if (stored[i] != 0) {
      const std::uint64_t n = storageBrickVoxels(volume, B, i);
      if (out.chunkFill.back() + n > chunkVoxels)
        out.chunkFill.push_back(0);
      out.offsets[i] =
          static_cast<GLuint>(((out.chunkFill.size() - 1) << kChunkShift) | out.chunkFill.back());
      out.chunkFill.back() += n;
    }
  return out;
}

Status checkDrawable(const BTVolume &v, int B) {
  const std::uint64_t tetTotal =
      static_cast<std::uint64_t>(v.voxelCount()) * v.partition().tetCount();
  if (tetTotal == 0)
    return makeError("render: the BT volume is empty");
  if (tetTotal > 0x7fffffffull)
    return makeError("render: " + std::to_string(tetTotal) +
                     " tetrahedra are more than one draw call can address; crop or downsample "
                     "the scan");
  if (B < 1 || B > 16 || (B & (B - 1)) != 0)
    return makeError("render: brick size " + std::to_string(B) + " is not a power of two in 1..16");
  return Ok{};
}

std::uint64_t freeVideoBytes() {
  if (!epoxy_has_gl_extension("GL_NVX_gpu_memory_info"))
    return 0;
  GLint availKiB = 0;
  glGetIntegerv(0x9049 /* GL_GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM_NVX */, &availKiB);
  return availKiB > 0 ? static_cast<std::uint64_t>(availKiB) * 1024u : 0;
}

void Renderer::Gl::ensureBuffers() {
  GLuint *bufs[4] = {&gather, &geometry, &brickOffsets, &activeBricks};
  for (GLuint *b : bufs)
    if (*b == 0)
      glGenBuffers(1, b);
  if (weights[0] == 0)
    glGenBuffers(kMaxWeightChunks, weights);
}

void Renderer::Gl::setVolume(const BTVolume &v, int B) {
  dims = v.dims();
  tetCount = v.partition().tetCount();
  typeCount = v.partition().pointTypeCount();
  half = v.precision() == Precision::Float16;
  model = latticeToPatient(v);
  source = v.source;
  brickShift = 0;
  while ((1 << brickShift) < B)
    ++brickShift;
  voxelBricks = brickGrid(dims, B);
  slotBricks = storageBrickGrid(dims, B);
}

Status Renderer::Gl::setPartition(const Partition &p) {
  // The shader addresses a weight by the storage voxel it lies in (voxel + 0/1 per axis) and its
  // point type; the shared storage guarantees that layout.
  std::vector<GLint> table(static_cast<std::size_t>(p.tetCount()) * kCubicCount);
  for (int h = 0; h < p.tetCount(); ++h)
    for (int a = 0; a < kCubicCount; ++a) {
      const PointRef &ref = p.pointRef(h, a);
      if ((ref.voxelOffset.array() < 0).any() || (ref.voxelOffset.array() > 1).any())
        return makeError("render: partition point outside the voxel's storage neighbourhood");
      table[static_cast<std::size_t>(h * kCubicCount + a)] =
          ref.type * 8 + ref.voxelOffset[0] + 2 * ref.voxelOffset[1] + 4 * ref.voxelOffset[2];
    }
  // For the cull, after the tetrahedra's codes: the distinct codes a voxel reads (their count,
  // then the codes), and per tetrahedron and multi-index the place of its code among them.
  {
    const std::size_t codes = table.size();
    std::vector<GLint> distinct(table.begin(), table.end());
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    if (cullPerVoxel && (distinct.size() > kMaxVoxelCodes || p.tetCount() > kMaxVoxelTets))
      return makeError("render: the partition's voxels have more tetrahedra or weights than the "
                       "cull per voxel holds");
    table.push_back(static_cast<GLint>(distinct.size()));
    table.insert(table.end(), distinct.begin(), distinct.end());
    for (std::size_t i = 0; i < codes; ++i)
      table.push_back(static_cast<GLint>(
          std::lower_bound(distinct.begin(), distinct.end(), table[i]) - distinct.begin()));
  }
  std::vector<float> geom(static_cast<std::size_t>(p.tetCount()) * 8 * 4, 0.0f);
  for (int h = 0; h < p.tetCount(); ++h) {
    const auto &G = p.baryGradient(h);
    for (int i = 0; i < 4; ++i)
      for (int c = 0; c < 3; ++c) {
        geom[static_cast<std::size_t>((h * 8 + i) * 4 + c)] =
            static_cast<float>(p.tet(h)[i][c]) / 6.0f;
        geom[static_cast<std::size_t>((h * 8 + 4 + i) * 4 + c)] = static_cast<float>(G(i, c));
      }
  }
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, gather);
  glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(table.size() * 4), table.data(),
               GL_STATIC_DRAW);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, geometry);
  glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(geom.size() * 4), geom.data(),
               GL_STATIC_DRAW);
  partitionTableBytes = (table.size() + geom.size()) * 4;
  return Ok{};
}

CullOutput *Renderer::Gl::culled(float iso) const {
  for (const auto &c : culls)
    if (c->complete && c->iso == iso)
      return c.get();
  return nullptr;
}

CullOutput &Renderer::Gl::output(float iso) {
  for (const auto &c : culls)
    if (c->iso == iso)
      return *c;
  auto made = std::make_unique<CullOutput>();
  made->iso = iso;
  glGenBuffers(1, &made->buffer);
  culls.push_back(std::move(made));
  return *culls.back();
}

void Renderer::Gl::trimCulls() {
  auto drawnByAPass = [&](const CullOutput &c) {
    return std::any_of(passes.begin(), passes.end(), [&](const auto &p) {
      const std::vector<float> &isos = p.second.isovalues;
      return std::find(isos.begin(), isos.end(), c.iso) != isos.end();
    });
  };
  // The spares: the outputs no pass draws, most recently used first.
  std::vector<CullOutput *> spare;
  for (const auto &c : culls)
    if (!drawnByAPass(*c))
      spare.push_back(c.get());
  if (spare.size() <= kSpareCulls)
    return;
  std::sort(spare.begin(), spare.end(),
            [](const CullOutput *a, const CullOutput *b) { return a->used > b->used; });
  spare.erase(spare.begin(), spare.begin() + static_cast<std::ptrdiff_t>(kSpareCulls));
  std::erase_if(culls, [&](const std::unique_ptr<CullOutput> &c) {
    if (std::find(spare.begin(), spare.end(), c.get()) == spare.end())
      return false;
    glDeleteBuffers(1, &c->buffer);
    return true;
  });
}

void Renderer::Gl::dropCulls() {
  for (const auto &c : culls)
    glDeleteBuffers(1, &c->buffer);
  culls.clear();
  for (auto &p : passes) {
    p.second.lastFrame.reset();
    p.second.isovalues.clear();
  }
}

Result<ViewPass *> Renderer::Gl::pass(int id) {
  if (auto it = passes.find(id); it != passes.end())
    return &it->second;
  auto gbuffer = GBuffer::create();
  if (!gbuffer)
    return gbuffer.error();
  ViewPass &made = passes[id];
  made.gbuffer = std::move(gbuffer).value();
  return &made;
}

void Renderer::Gl::drawRays(std::size_t first, std::size_t count, std::size_t part) const {
  if (part == 0)
    part = software ? kSoftwareRayPart : count;
  if (part >= count) {
    glDrawArrays(GL_POINTS, static_cast<GLint>(first), static_cast<GLsizei>(count));
    return;
  }
  // At most kRayDrawsQueued draws queued: the next waits for the oldest.
  GLsync queued[kRayDrawsQueued] = {};
  for (std::size_t done = 0, i = 0; done < count; ++i) {
    const std::size_t n = std::min(part, count - done);
    GLsync &slot = queued[i % kRayDrawsQueued];
    if (slot) {
      glClientWaitSync(slot, GL_SYNC_FLUSH_COMMANDS_BIT, GL_TIMEOUT_IGNORED);
      glDeleteSync(slot);
    }
    glDrawArrays(GL_POINTS, static_cast<GLint>(first + done), static_cast<GLsizei>(n));
    slot = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    done += n;
  }
  for (GLsync s : queued)
    if (s)
      glDeleteSync(s);
}

Result<std::unique_ptr<Renderer>> Renderer::create(CullPass pass) {
  std::unique_ptr<Renderer> r(new Renderer);
  r->m_gl = std::make_unique<Gl>();
  Gl &g = *r->m_gl;
  g.software = isSoftwareRenderer(currentContextDescription());
  g.cullPerVoxel = pass == CullPass::PerVoxel || (pass == CullPass::ForTheDriver && g.software);
  auto cull = program({{GL_VERTEX_SHADER, "cull.vert"}, {GL_GEOMETRY_SHADER, "cull.geom"}}, "tetId",
                      g.cullPerVoxel
                          ? "#define BTV_CULL_PER_VOXEL\n#define BTV_MAX_VOXEL_CODES " +
                                std::to_string(kMaxVoxelCodes) + "\n#define BTV_MAX_VOXEL_TETS " +
                                std::to_string(kMaxVoxelTets) + "\n"
                          : std::string{});
  if (!cull)
    return cull.error();
  g.cullProgram = cull.value();
  auto ray = program({{GL_VERTEX_SHADER, "ray.vert"},
                      {GL_GEOMETRY_SHADER, "ray.geom"},
                      {GL_FRAGMENT_SHADER, "ray.frag"}});
  if (!ray)
    return ray.error();
  g.rayProgram = ray.value();
  glGenVertexArrays(1, &g.vao);
  glGenVertexArrays(1, &g.rayVao);
  glGenTransformFeedbacks(1, &g.tf);
  glGenQueries(2, g.query);
  glGenRenderbuffers(1, &g.cullColor);
  glBindRenderbuffer(GL_RENDERBUFFER, g.cullColor);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 1, 1);
  glGenFramebuffers(1, &g.cullFbo);
  glBindFramebuffer(GL_FRAMEBUFFER, g.cullFbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.cullColor);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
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
  glDeleteVertexArrays(1, &g.vao);
  glDeleteVertexArrays(1, &g.rayVao);
  GLuint bufs[4] = {g.gather, g.geometry, g.brickOffsets, g.activeBricks};
  glDeleteBuffers(4, bufs);
  glDeleteBuffers(kMaxWeightChunks, g.weights);
  g.dropCulls();
  g.passes.clear();
  glDeleteFramebuffers(1, &g.cullFbo);
  glDeleteRenderbuffers(1, &g.cullColor);
  glDeleteTransformFeedbacks(1, &g.tf);
  glDeleteQueries(2, g.query);
}

std::uint64_t Renderer::gpuBytes() const {
  std::uint64_t feedback = 0;
  for (const auto &c : m_gl->culls)
    feedback += c->capacity * 4;
  return m_gl->weightBytes + m_gl->tableBytes + feedback;
}

std::size_t Renderer::cullOutputs() const {
  return m_gl->culls.size();
}

std::vector<int> Renderer::passIds() const {
  std::vector<int> ids;
  for (const auto &p : m_gl->passes)
    ids.push_back(p.first);
  return ids;
}

void Renderer::releasePass(int id) {
  if (m_gl->passes.erase(id) > 0)
    m_gl->trimCulls();
}

const UploadStats &Renderer::uploadStats() const {
  return m_gl->stats;
}

bool Renderer::canDraw(float iso) const {
  const UploadStats &st = m_gl->stats;
  if (!st.activeFor.empty())
    return m_gl->tetTotal > 0 &&
           std::find(st.activeFor.begin(), st.activeFor.end(), iso) != st.activeFor.end();
  return m_gl->tetTotal > 0 && (!st.pruned || iso > st.background + st.epsilon);
}

Result<bool> uploadFor(Renderer &renderer, const BTVolume &volume, float lowestIso,
                       const UploadOptions &options) {
  if (auto s = renderer.upload(volume, options); !s)
    return s.error();
  // An active set (on demand) draws its isovalues only; no unpruned upload draws others.
  if (renderer.canDraw(lowestIso) || !renderer.uploadStats().activeFor.empty())
    return false;
  UploadOptions full = options;
  full.prune = false;
  if (auto s = renderer.upload(volume, full); !s)
    return s.error();
  return true;
}

Result<RenderedImage> Renderer::render(const Camera &camera, const RenderOptions &o,
                                       const CancelToken * /*cancel: a GPU frame runs whole*/) {
  Gl &g = *m_gl;
  if (o.width < 1 || o.height < 1 || o.width > 16384 || o.height > 16384)
    return makeError("render: image size " + std::to_string(o.width) + "x" +
                     std::to_string(o.height) + " is outside 1..16384");
  if (o.surfaces.empty() || o.surfaces.size() > static_cast<std::size_t>(kMaxSurfaces))
    return makeError("render: give 1 to " + std::to_string(kMaxSurfaces) + " isosurfaces");
  const PixelRect tile = o.tile.empty() ? PixelRect{0, 0, o.width, o.height} : o.tile;
  if (tile.x < 0 || tile.y < 0 || tile.x + tile.width > o.width || tile.y + tile.height > o.height)
    return makeError("render: tile " + std::to_string(tile.width) + "x" +
                     std::to_string(tile.height) + "+" + std::to_string(tile.x) + "+" +
                     std::to_string(tile.y) + " lies outside the " + std::to_string(o.width) + "x" +
                     std::to_string(o.height) + " image");
  const int count = static_cast<int>(o.surfaces.size());
  auto made = g.pass(o.pass);
  if (!made)
    return made.error();
  ViewPass &vp = *made.value();
  RenderedImage img;
  auto isoOf = [&](int k) { return o.surfaces[static_cast<std::size_t>(k)].value; };
  // A refined frame culls the isovalues not culled yet chunk by chunk, ray-casting each
  // chunk's survivors as they come (below).
  auto cached = [&](int k) { return g.culled(isoOf(k)) != nullptr; };
  for (int k = 0; k < count; ++k) {
    if (o.onRefine && !cached(k)) {
      img.survivors.push_back(0);
      continue;
    }
    auto n = cull(isoOf(k));
    if (!n)
      return n.error();
    img.survivors.push_back(n.value());
  }
  // The cull outputs this frame draws; none is freed before the frame ends (trimCulls runs
  // after it).
  std::array<CullOutput *, kMaxSurfaces> outs{};
  for (int k = 0; k < count; ++k) {
    outs[static_cast<std::size_t>(k)] = &g.output(isoOf(k));
    outs[static_cast<std::size_t>(k)]->used = ++g.useCounter;
  }
  auto out = [&](int k) -> CullOutput & { return *outs[static_cast<std::size_t>(k)]; };
  const int w = tile.width, h = tile.height;
  GBuffer &gb = *vp.gbuffer;
  gb.ensure(w, h);

  ViewMatrices vm = viewMatrices(camera, g.model, o.width, o.height);
  if (!o.tile.empty())
    vm = cropToTile(vm, o.width, o.height, tile);
  const glm::mat4 l2c(vm.latticeToClip);
  const glm::mat4 c2l(glm::inverse(vm.latticeToClip));
  const glm::mat3 n2e(normalToEye(vm));
  const glm::vec3 dir(vm.directionLattice);
  const glm::vec3 eyeL(vm.eyeLattice);

  const std::vector<Eigen::Vector4d> clipPlanes = o.clipping.latticeHalfSpaces(g.model);
  // The cut faces, found on the CPU as the CPU backend finds them (Capper), for every shading of
  // this frame (the refined ones too).
  if (Capper::wanted(g.source.get(), o)) {
    std::vector<float> value, distance;
    Capper(g.source, g.dims, g.model, o.clipping).layer(vm, w, h, value, distance);
    gb.setCaps(value, distance, static_cast<float>(o.clipping.capWidth),
               static_cast<float>(o.clipping.capLevel));
  } else {
    gb.clearCaps();
  }
  // What the G-buffer will hold: a later frame of the same geometry continues it.
  const FrameSpec key = FrameSpec::of(camera, o);
  bool continuing = o.continueFrame && vp.lastFrame && vp.lastFrame->sameGeometry(key);
  for (int k = 0; k < count && continuing; ++k)
    continuing = cached(k) && vp.drawn[k] <= out(k).survivors;
  vp.lastFrame.reset(); // until this frame is drawn whole

  // Pass 2: ray casting, one G-buffer per isosurface.
  auto beginRays = [&] {
    glViewport(0, 0, w, h);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    // Faces are wound outward in voxel coordinates; a mirroring placement (negative
    // determinant) flips which of them face the camera.
    glFrontFace(glm::determinant(glm::dmat3(vm.latticeToEye)) >= 0 ? GL_CCW : GL_CW);
    g.setCommon(g.rayProgram);
    const GLuint rp = g.rayProgram;
    glUniformMatrix4fv(glGetUniformLocation(rp, "uLatticeToClip"), 1, GL_FALSE,
                       glm::value_ptr(l2c));
    glUniformMatrix4fv(glGetUniformLocation(rp, "uClipToLattice"), 1, GL_FALSE,
                       glm::value_ptr(c2l));
    glUniformMatrix3fv(glGetUniformLocation(rp, "uNormalToEye"), 1, GL_FALSE, glm::value_ptr(n2e));
    glUniform3fv(glGetUniformLocation(rp, "uRayDirLattice"), 1, glm::value_ptr(dir));
    glUniform3fv(glGetUniformLocation(rp, "uEyeLattice"), 1, glm::value_ptr(eyeL));
    glUniform1i(glGetUniformLocation(rp, "uPerspective"), camera.perspective ? 1 : 0);
    glUniform2f(glGetUniformLocation(rp, "uViewport"), static_cast<float>(w),
                static_cast<float>(h));
    std::array<glm::vec4, kMaxClipPlanes> clip{};
    for (std::size_t i = 0; i < clipPlanes.size() && i < clip.size(); ++i)
      clip[i] =
          glm::vec4(clipPlanes[i].x(), clipPlanes[i].y(), clipPlanes[i].z(), clipPlanes[i].w());
    glUniform4fv(glGetUniformLocation(rp, "uClip"), kMaxClipPlanes, glm::value_ptr(clip[0]));
    glUniform1i(glGetUniformLocation(rp, "uClipCount"),
                static_cast<int>(std::min<std::size_t>(clipPlanes.size(), kMaxClipPlanes)));
    glBindVertexArray(g.rayVao);
    glEnableVertexAttribArray(0);
  };
  auto surfaceRays = [&](int k) {
    glUniform1f(glGetUniformLocation(g.rayProgram, "uIso"), isoOf(k));
    glBindBuffer(GL_ARRAY_BUFFER, out(k).buffer);
    glVertexAttribIPointer(0, 1, GL_UNSIGNED_INT, 4, nullptr);
  };
  auto endRays = [] {
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
  };
  // Leaves the shaded image in `out`: a texture of the share group, or read back.
  auto take = [&](RenderedImage &image, bool withDistance) {
    image.width = w;
    image.height = h;
    if (o.toTexture) {
      gb.copyColor(image.texture, image.fence);
    } else {
      image.rgba.resize(static_cast<std::size_t>(w) * h * 4);
      gb.readColor(image.rgba.data());
      if (withDistance) {
        image.distance.resize(static_cast<std::size_t>(w) * h);
        gb.readDistance(0, image.distance.data());
      }
    }
  };
  beginRays();
  img.continued = continuing;
  if (continuing) {
    // Only the survivors that appended bricks added since the last frame.
    for (int k = 0; k < count; ++k) {
      gb.continueSurface(k);
      surfaceRays(k);
      g.drawRays(vp.drawn[k], out(k).survivors - vp.drawn[k], o.rayDrawPart);
      img.survivors[static_cast<std::size_t>(k)] = out(k).survivors;
    }
  } else if (!o.onRefine) {
    for (int k = 0; k < count; ++k) {
      gb.beginSurface(k);
      surfaceRays(k);
      g.drawRays(0, out(k).survivors, o.rayDrawPart);
    }
  } else {
    // In chunks that each take about kChunkMs (measured: glFinish after each), nearest the
    // camera first: the cull keeps brick order, z slowest. An isovalue not culled yet is culled
    // chunk by chunk of its active bricks, each chunk's survivors ray-cast at once, so that the
    // first partial image does not wait for the whole cull.
    constexpr double kChunkMs = 100.0;
    using Clock = std::chrono::steady_clock;
    auto msSince = [](Clock::time_point t) {
      return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
    };
    auto adapt = [](std::size_t &chunk, std::size_t part, double ms, std::size_t least) {
      if (ms <= 0.0 || part != chunk)
        return;
      const std::size_t lo = std::max(least, chunk / 4);
      chunk = std::clamp(static_cast<std::size_t>(static_cast<double>(chunk) * kChunkMs / ms), lo,
                         std::max(lo, chunk * 4));
    };
    const bool fromTheEnd = looksDownZ(vm); // the last bricks are nearest
    const std::size_t brickTets = static_cast<std::size_t>(g.tetCount) << (3 * g.brickShift);
    for (int k = 0; k < count; ++k)
      gb.beginSurface(k); // partial images read every slot
    std::size_t chunk = o.refineFirstChunk > 0     ? o.refineFirstChunk
                        : vp.survivorsPerChunk > 0 ? vp.survivorsPerChunk
                                                   : std::size_t{1} << 16;
    std::size_t bricksPerChunk = o.refineFirstChunk > 0
                                     ? std::max<std::size_t>(1, o.refineFirstChunk / brickTets)
                                 : vp.bricksPerChunk > 0 ? vp.bricksPerChunk
                                                         : 256;
    Clock::time_point shown = Clock::now();
    // After a chunk of surface k, `fraction` of it drawn: the image so far, about every
    // refineEveryMs. False when onRefine stops the frame.
    auto showSoFar = [&](int k, double fraction) -> Result<bool> {
      if (msSince(shown) < o.refineEveryMs)
        return true;
      endRays();
      gb.shade(o.surfaces, o.background, o.phong, o.underlay);
      RenderedImage partial;
      partial.survivors = img.survivors;
      partial.refined = (k + fraction) / count;
      take(partial, false);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      if (auto st = glStatus("render"); !st) {
        releaseFrameTexture(partial.texture, partial.fence);
        return st.error();
      }
      vp.survivorsPerChunk = chunk;
      vp.bricksPerChunk = bricksPerChunk;
      if (!o.onRefine(std::move(partial)))
        return false;
      shown = Clock::now();
      beginRays();
      gb.continueSurface(k);
      surfaceRays(k);
      return true;
    };
    for (int k = 0; k < count; ++k) {
      const bool lastSurface = k + 1 == count;
      gb.beginSurface(k);
      surfaceRays(k);
      Result<bool> goOn = true;
      if (cached(k)) {
        const std::size_t n = out(k).survivors;
        for (std::size_t drawn = 0; drawn < n && goOn && goOn.value();) {
          const std::size_t part = std::min(chunk, n - drawn);
          const std::size_t first = fromTheEnd ? n - drawn - part : drawn;
          const Clock::time_point start = Clock::now();
          glDrawArrays(GL_POINTS, static_cast<GLint>(first), static_cast<GLsizei>(part));
          glFinish();
          adapt(chunk, part, msSince(start), 256);
          drawn += part;
          if (drawn < n || !lastSurface)
            goOn = showSoFar(k, static_cast<double>(drawn) / static_cast<double>(n));
        }
      } else {
        auto active = beginCull(isoOf(k));
        if (!active)
          return active.error();
        const std::size_t bricks = active.value();
        std::size_t written = 0;
        for (std::size_t done = 0; done < bricks && goOn && goOn.value();) {
          const std::size_t part = std::min(bricksPerChunk, bricks - done);
          const std::size_t first = fromTheEnd ? bricks - done - part : done;
          const Clock::time_point start = Clock::now();
          auto n = cullBricks(out(k), first, part, written);
          if (!n)
            return n.error();
          beginRays();
          gb.continueSurface(k);
          surfaceRays(k); // the cull output may have grown into a new buffer
          glDrawArrays(GL_POINTS, static_cast<GLint>(written), static_cast<GLsizei>(n.value()));
          glFinish();
          adapt(bricksPerChunk, part, msSince(start), 1);
          written += n.value();
          out(k).survivors = written;
          done += part;
          img.survivors[static_cast<std::size_t>(k)] = written;
          if (done < bricks || !lastSurface)
            goOn = showSoFar(k, static_cast<double>(done) / static_cast<double>(bricks));
        }
        if (goOn && goOn.value())
          out(k).complete = true;
      }
      if (!goOn)
        return goOn.error();
      if (!goOn.value()) {
        RenderedImage stopped;
        stopped.survivors = img.survivors;
        stopped.refined = 0.0; // not shown: a newer frame replaces it
        return stopped;
      }
    }
    vp.survivorsPerChunk = chunk;
    vp.bricksPerChunk = bricksPerChunk;
  }
  endRays();
  vp.lastFrame = key;
  vp.isovalues.clear();
  for (int k = 0; k < count; ++k) {
    vp.drawn[k] = img.survivors[static_cast<std::size_t>(k)];
    vp.isovalues.push_back(isoOf(k));
  }
  g.trimCulls();

  // Pass 3: shading and compositing.
  gb.shade(o.surfaces, o.background, o.phong, o.partialVolume ? o.underlay : 0u);

  take(img, true);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (auto s = glStatus("render"); !s) {
    releaseFrameTexture(img.texture, img.fence);
    return s.error();
  }
  return img;
}

std::uint64_t weightCapacityBytes() {
  GLint64 maxBlock = 0;
  glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &maxBlock);
  if (maxBlock <= 0)
    return 0;
  std::uint64_t bytes = static_cast<std::uint64_t>(maxBlock) * kMaxWeightChunks;
  if (const std::uint64_t free = freeVideoBytes(); free > 0)
    bytes = std::min(bytes, free);
  return bytes;
}

} // namespace btv
