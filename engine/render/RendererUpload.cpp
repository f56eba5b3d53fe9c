// The upload of a whole or on-demand volume: its weights in chunks of storage blocks, its
// per-brick ranges and the pruning, within the GPU's memory (Renderer::upload).
#include "render/Renderer.h"

#include "render/GlProgram.h"
#include "render/RendererGl.h"

#include "core/Bricks.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

namespace btv {

Status Renderer::upload(const BTVolume &v, const UploadOptions &opt) {
  Gl &g = *m_gl;
  const Partition &p = v.partition();
  const std::uint64_t tetTotal = static_cast<std::uint64_t>(v.voxelCount()) * p.tetCount();
  if (auto s = checkDrawable(v, 1); !s)
    return s;
  // An on-demand volume brings its bricks and the isovalues it was converted for.
  const BTVolume::Coverage *cov = v.coverage && !opt.present ? &*v.coverage : nullptr;
  const std::shared_ptr<const std::vector<std::uint8_t>> present =
      cov != nullptr ? cov->present : opt.present;
  const std::vector<float> activeFor =
      !opt.activeFor.empty() || cov == nullptr ? opt.activeFor : cov->isovalues;
  const int B = cov != nullptr ? cov->brickSize : opt.brickSize;
  if (auto s = checkDrawable(v, B); !s)
    return s;
  // Bricks: ranges for culling, and near-background pruning.
  // An on-demand volume's unconverted bricks hold zeros: only the converted ones are read.
  if (const auto bricks = static_cast<std::size_t>(brickGrid(v.dims(), B).prod());
      present && present->size() != bricks)
    return makeError("render: the converted-brick table has " + std::to_string(present->size()) +
                     " entries for " + std::to_string(bricks) + " bricks of " + std::to_string(B) +
                     "³");
  BrickRanges ranges = brickRanges(v, B, present.get());
  UploadStats st;
  st.bricks = ranges.count();
  st.tetrahedra = tetTotal;
  st.pruned = opt.prune;
  st.background = opt.background.value_or(defaultBackground(v, ranges));
  st.epsilon = opt.epsilon.value_or(0.01f * (ranges.volumeHi - ranges.volumeLo));
  if (ranges.count() * static_cast<std::uint64_t>(B) * B * B * p.tetCount() > 0x7fffffffull)
    return makeError("render: the bricked volume has more tetrahedra than one draw call can "
                     "address; crop or downsample the scan");
  std::vector<std::uint8_t> keep(ranges.count(), 1);
  if (opt.prune)
    keep = pruneBackground(ranges, st.background, st.epsilon).keep;
  st.presentBricks = ranges.count();
  if (present && activeFor.empty())
    return makeError("render: an on-demand volume holds only the bricks of the isovalues it was "
                     "converted for; name them (UploadOptions::activeFor)");
  if (present) {
    st.presentBricks = 0;
    for (std::size_t i = 0; i < keep.size(); ++i) {
      st.presentBricks += (*present)[i] != 0 ? 1 : 0;
      keep[i] = keep[i] != 0 && (*present)[i] != 0 ? 1 : 0;
    }
  }
  st.activeFor = activeFor;
  if (!activeFor.empty())
    for (std::size_t i = 0; i < keep.size(); ++i)
      if (keep[i] != 0)
        keep[i] = std::any_of(activeFor.begin(), activeFor.end(),
                              [&](float iso) { return ranges.lo[i] <= iso && iso <= ranges.hi[i]; })
                      ? 1
                      : 0;
  const IVec3 dims = v.dims();
  const IVec3 vb = ranges.brickDims;
  const IVec3 sb = storageBrickGrid(dims, B);
  // A storage brick is uploaded when a kept voxel brick reads from it: its own, or the ones
  // just below it on any axis (which read their +1 neighbours' shared points).
  const std::size_t sbCount = static_cast<std::size_t>(sb.prod());
  std::vector<std::uint8_t> stored(sbCount, 0);
  std::vector<std::uint32_t> reads;
  for (int z = 0; z < vb[2]; ++z)
    for (int y = 0; y < vb[1]; ++y)
      for (int x = 0; x < vb[0]; ++x) {
        if (keep[ranges.index({x, y, z})] == 0)
          continue;
        ++st.keptBricks;
        const std::uint64_t nx = std::min(B, dims[0] - x * B), ny = std::min(B, dims[1] - y * B),
                            nz = std::min(B, dims[2] - z * B);
        st.keptTetrahedra += nx * ny * nz * static_cast<std::uint64_t>(p.tetCount());
        reads.clear();
        storageBricksOf({x, y, z}, sb, reads);
        for (std::uint32_t s : reads)
          stored[s] = 1;
      }
  // Only a pruning that dropped something restricts the isovalues that can be drawn.
  st.pruned = opt.prune && st.keptBricks < st.bricks && activeFor.empty() && !present;
  const bool half = v.precision() == Precision::Float16;
  const std::uint64_t elem = half ? 2u : 4u;
  // A brick's offset holds its chunk in the top bits and its first storage voxel in the chunk
  // below.
  const WeightLayout layout = layoutWeights(stored, v, B, opt.maxChunkBytes);
  const std::vector<GLuint> &offsets = layout.offsets;
  const std::vector<std::uint64_t> &chunkFill = layout.chunkFill;
  st.denseWeightBytes = v.weightCount() * elem;
  st.weightBytes = layout.bytes();
  st.weightChunks = chunkFill.size();

  // GPU memory budget: refuse before uploading what the driver cannot hold.
  const std::uint64_t cullBytes = std::max<std::uint64_t>(1u << 16, st.keptTetrahedra / 8) * 4u;
  const std::uint64_t need = st.weightBytes + cullBytes + sbCount * 4u;
  auto mib = [](std::uint64_t b) { return std::to_string((b + (1u << 20) - 1) >> 20) + " MiB"; };
  std::string advice = half ? "" : "convert with --fp16 (half the size), ";
  advice += opt.prune ? "raise the pruning epsilon or crop the scan"
                      : "enable near-background pruning or crop the scan";
  if (chunkFill.size() > static_cast<std::size_t>(kMaxWeightChunks))
    return makeError("render: the weights need " + mib(st.weightBytes) + " (" +
                     std::to_string(st.keptBricks) + " of " + std::to_string(st.bricks) +
                     " bricks) but this GPU allows " + std::to_string(kMaxWeightChunks) +
                     " shader buffers of " + mib(layout.chunkBytes) + "; " + advice);
  if (const std::uint64_t free = freeVideoBytes(); free > 0 && need > free)
    return makeError("render: the volume needs about " + mib(need) + " of GPU memory but " +
                     mib(free) + " are free; " + advice);

  // Pack the stored bricks: brick after brick, storage voxels X fastest inside each, all types;
  // fp16 weights two to a 32-bit word, the first in the low half (unpackHalf2x16's x).
  // The weights are written straight into the buffers, mapped (on software GL that is the
  // buffer's own memory: no staging copy of the whole active set beside it), or into a staging
  // copy where the driver does not map.
  g.ensureBuffers();
  // From here until the weights are in, the renderer holds no drawable volume: a failure
  // leaves it empty (cull and render refuse), not half the new volume's state.
  g.tetTotal = 0;
  g.dropCulls();
  g.streamOffsets.clear();
  g.streamArrived.clear();
  std::vector<std::uint32_t *> dst(chunkFill.size(), nullptr);
  std::vector<std::vector<std::uint32_t>> staging(chunkFill.size());
  // Unmaps every mapped chunk and sends the staged ones; false when a mapping was lost.
  auto finish = [&](bool send) {
    bool kept = true;
    for (std::size_t c = 0; c < dst.size(); ++c) {
      if (dst[c] == nullptr)
        continue;
      glBindBuffer(GL_SHADER_STORAGE_BUFFER, g.weights[c]);
      if (staging[c].empty())
        kept = glUnmapBuffer(GL_SHADER_STORAGE_BUFFER) == GL_TRUE && kept;
      else if (send)
        glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, static_cast<GLsizeiptr>(staging[c].size() * 4),
                        staging[c].data());
    }
    staging.clear();
    return kept;
  };
  try {
    for (std::size_t c = 0; c < dst.size(); ++c) {
      const std::uint64_t words = layout.words(c);
      glBindBuffer(GL_SHADER_STORAGE_BUFFER, g.weights[c]);
      glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(words * 4), nullptr,
                   GL_STATIC_DRAW);
      dst[c] = static_cast<std::uint32_t *>(
          glMapBufferRange(GL_SHADER_STORAGE_BUFFER, 0, static_cast<GLsizeiptr>(words * 4),
                           GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT));
      if (dst[c] == nullptr) {
        while (glGetError() != GL_NO_ERROR) {
        } // the failed mapping's error: the staging copy below stands in
        staging[c].assign(words, 0u);
        dst[c] = staging[c].data();
      }
      dst[c][words - 1] = 0; // the padding after an odd count of fp16 weights
    }
  } catch (const std::bad_alloc &) {
    finish(false);
    return makeError("render: no memory for the staging copy of the weights (" + mib(need) + ")");
  }
  const std::int64_t sbTotal = static_cast<std::int64_t>(sbCount);
#pragma omp parallel for schedule(dynamic, 8)
  for (std::int64_t i = 0; i < sbTotal; ++i) {
    const GLuint off = offsets[static_cast<std::size_t>(i)];
    if (off == 0xffffffffu)
      continue;
    copyStorageBrick(v, B, static_cast<std::size_t>(i),
                     reinterpret_cast<std::uint8_t *>(dst[off >> kChunkShift]) +
                         (off & kChunkVoxelMask) * layout.voxelBytes);
  }
  if (!finish(true))
    return makeError("render: the weights' buffer was lost while it was written (the display "
                     "changed mode); upload again");

  g.tetTotal = tetTotal;
  g.setVolume(v, B);
  g.brickLo = std::move(ranges.lo);
  g.brickHi = std::move(ranges.hi);
  g.brickKeep = std::move(keep);
  g.brickCull = opt.brickCull;
  for (std::size_t c = dst.size(); c < static_cast<std::size_t>(kMaxWeightChunks); ++c) {
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, g.weights[c]); // unused: a word, so every binding
    glBufferData(GL_SHADER_STORAGE_BUFFER, 4, nullptr, GL_STATIC_DRAW); // has a buffer
  }
  g.weightBytes = st.weightBytes;
  if (auto t = g.setPartition(p); !t)
    return t;
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, g.brickOffsets);
  glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(offsets.size() * 4),
               offsets.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, g.activeBricks);
  glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(g.brickKeep.size() * 4), nullptr,
               GL_DYNAMIC_DRAW);
  g.tableBytes = g.partitionTableBytes + (offsets.size() + g.brickKeep.size()) * 4;
  st.tableBytes = g.tableBytes;
  g.stats = st;
  return glStatus("upload");
}

} // namespace btv
