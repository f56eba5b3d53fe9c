// A streamed upload: an on-demand volume's bricks go to the GPU while the rest convert, into
// room reserved for the whole plan, and each isosurface already culled gains the survivors of
// the bricks that arrive.
#include "render/GlProgram.h"
#include "render/RendererGl.h"

#include "core/Bricks.h"

#include <algorithm>
#include <string>

namespace btv {

bool Renderer::streaming() const {
  return !m_gl->streamOffsets.empty();
}

Status Renderer::beginStream(const BTVolume &v, const StreamOptions &opt) {
  Gl &g = *m_gl;
  const Partition &p = v.partition();
  const std::uint64_t tetTotal = static_cast<std::uint64_t>(v.voxelCount()) * p.tetCount();
  const int B = opt.brickSize;
  if (auto s = checkDrawable(v, B); !s)
    return s;
  const IVec3 dims = v.dims();
  const IVec3 vb = brickGrid(dims, B);
  const IVec3 sb = storageBrickGrid(dims, B);
  const std::size_t bricks = static_cast<std::size_t>(vb.prod());
  if (!opt.planned || opt.planned->size() != bricks)
    return makeError("render: a stream needs the plan's " + std::to_string(bricks) + " bricks of " +
                     std::to_string(B) + "³");
  if (opt.isovalues.empty())
    return makeError("render: a stream needs the isovalues its bricks are converted for");
  // Room for every storage brick a planned voxel brick reads.
  std::vector<std::uint8_t> stored(static_cast<std::size_t>(sb.prod()), 0);
  std::vector<std::uint32_t> reads;
  for (int z = 0; z < vb[2]; ++z)
    for (int y = 0; y < vb[1]; ++y)
      for (int x = 0; x < vb[0]; ++x)
        if ((*opt.planned)[(static_cast<std::size_t>(z) * vb[1] + y) * vb[0] + x] != 0) {
          reads.clear();
          storageBricksOf({x, y, z}, sb, reads);
          for (std::uint32_t s : reads)
            stored[s] = 1;
        }
  WeightLayout layout = layoutWeights(stored, v, B, opt.maxChunkBytes);
  UploadStats st;
  st.bricks = bricks;
  st.tetrahedra = tetTotal;
  st.activeFor = opt.isovalues;
  st.denseWeightBytes = v.weightCount() * (v.precision() == Precision::Float16 ? 2u : 4u);
  st.weightBytes = layout.bytes();
  st.weightChunks = layout.chunkFill.size();
  auto mib = [](std::uint64_t b) { return std::to_string((b + (1u << 20) - 1) >> 20) + " MiB"; };
  if (layout.chunkFill.size() > static_cast<std::size_t>(kMaxWeightChunks))
    return makeError("render: the planned bricks' weights need " + mib(st.weightBytes) +
                     " but this GPU allows " + std::to_string(kMaxWeightChunks) +
                     " shader buffers of " + mib(layout.chunkBytes) +
                     "; convert with fp16, bricks of 2³, a coarser partition or fewer isovalues");
  if (const std::uint64_t free = freeVideoBytes(); free > 0 && st.weightBytes > free)
    return makeError("render: the planned bricks need about " + mib(st.weightBytes) +
                     " of GPU memory but " + mib(free) + " are free");
  g.ensureBuffers();
  g.tetTotal = 0; // nothing drawable until the stream is set up
  g.dropCulls();
  for (std::size_t c = 0; c < static_cast<std::size_t>(kMaxWeightChunks); ++c) {
    // An unused chunk gets a word, so that every binding has a buffer.
    const std::uint64_t words = c < layout.chunkFill.size() ? layout.words(c) : 1;
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, g.weights[c]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(words * 4), nullptr,
                 GL_STATIC_DRAW);
  }
  if (auto t = g.setPartition(p); !t)
    return t;
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, g.brickOffsets);
  glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(layout.offsets.size() * 4),
               layout.offsets.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, g.activeBricks);
  glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(bricks * 4), nullptr,
               GL_DYNAMIC_DRAW);
  g.setVolume(v, B);
  g.brickLo.assign(bricks, 0.0f);
  g.brickHi.assign(bricks, 0.0f);
  g.brickKeep.assign(bricks, 0);
  g.streamArrived.assign(bricks, 0);
  g.brickCull = opt.brickCull;
  g.weightBytes = st.weightBytes;
  g.tableBytes = g.partitionTableBytes + (layout.offsets.size() + bricks) * 4;
  st.tableBytes = g.tableBytes;
  g.stats = st;
  g.streamOffsets = std::move(layout.offsets);
  if (auto s = glStatus("stream"); !s)
    return s;
  g.tetTotal = tetTotal;
  return Ok{};
}

Result<std::size_t> Renderer::append(const BrickBatch &batch) {
  Gl &g = *m_gl;
  if (g.streamOffsets.empty() || g.tetTotal == 0)
    return makeError("render: bricks can only be appended to a stream (beginStream)");
  if (batch.brickSize != 1 << g.brickShift || batch.types != g.typeCount ||
      (batch.precision == Precision::Float16) != g.half)
    return makeError("render: the bricks do not match the stream's brick size, partition or "
                     "precision");
  const IVec3 dims = g.dims;
  const int B = batch.brickSize;
  const std::uint64_t voxelBytes = static_cast<std::uint64_t>(g.typeCount) * (g.half ? 2u : 4u);
  for (std::size_t k = 0; k < batch.storage.size(); ++k) {
    const std::uint32_t s = batch.storage[k];
    if (s >= g.streamOffsets.size() || g.streamOffsets[s] == 0xffffffffu)
      return makeError("render: brick " + std::to_string(s) + " lies outside the stream's plan");
    const GLuint off = g.streamOffsets[s];
    const std::uint64_t end = k + 1 < batch.storage.size() ? batch.start[k + 1] : batch.data.size();
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, g.weights[off >> kChunkShift]);
    glBufferSubData(
        GL_SHADER_STORAGE_BUFFER, static_cast<GLintptr>((off & kChunkVoxelMask) * voxelBytes),
        static_cast<GLsizeiptr>(end - batch.start[k]), batch.data.data() + batch.start[k]);
  }
  // The bricks that arrive: their ranges, and those that hold an isovalue join the kept ones.
  std::vector<std::uint32_t> kept;
  const IVec3 vb = g.voxelBricks;
  for (std::size_t k = 0; k < batch.bricks.size(); ++k) {
    const std::uint32_t b = batch.bricks[k];
    if (b >= g.brickKeep.size())
      return makeError("render: brick " + std::to_string(b) + " lies outside the volume");
    if (g.streamArrived[b] != 0)
      continue; // sent before
    g.streamArrived[b] = 1;
    g.brickLo[b] = batch.lo[k];
    g.brickHi[b] = batch.hi[k];
    ++g.stats.presentBricks;
    if (batch.holds[k] == 0)
      continue;
    g.brickKeep[b] = 1;
    kept.push_back(b);
    const int x = static_cast<int>(b % static_cast<std::uint32_t>(vb[0]));
    const int y = static_cast<int>((b / static_cast<std::uint32_t>(vb[0])) %
                                   static_cast<std::uint32_t>(vb[1]));
    const int z = static_cast<int>(b / (static_cast<std::uint32_t>(vb[0]) * vb[1]));
    ++g.stats.keptBricks;
    g.stats.keptTetrahedra += static_cast<std::uint64_t>(std::min(B, dims[0] - x * B)) *
                              std::min(B, dims[1] - y * B) * std::min(B, dims[2] - z * B) *
                              static_cast<std::uint64_t>(g.tetCount);
  }
  // Each isovalue culled already gains the survivors of the new bricks that hold it, after the
  // ones it has: a frame that continues draws just those, in whichever view pass.
  for (const auto &culled : g.culls) {
    if (kept.empty())
      break;
    CullOutput &out = *culled;
    if (!out.complete)
      continue;
    const float iso = out.iso;
    g.active.clear();
    for (std::uint32_t b : kept)
      if (!g.brickCull || (g.brickLo[b] <= iso && iso <= g.brickHi[b]))
        g.active.push_back(b);
    if (g.active.empty())
      continue;
    g.activeIso = iso;
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, g.activeBricks);
    glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, static_cast<GLsizeiptr>(g.active.size() * 4),
                    g.active.data());
    auto n = cullBricks(out, 0, g.active.size(), out.survivors);
    if (!n) {
      out.complete = false; // culled again, whole, by the next frame
      return n.error();
    }
    out.survivors += n.value();
  }
  if (auto s = glStatus("append"); !s)
    return s.error();
  return kept.size();
}

} // namespace btv
