#pragma once
/// @file RendererGl.h
/// @brief The renderer's OpenGL state (Renderer::Gl), shared by its upload and frames
/// (Renderer.cpp) and its cull pass (RendererCull.cpp). Private to engine/render.

#include "render/GBuffer.h"
#include "render/Renderer.h"

#include <Eigen/Core>
#include <epoxy/gl.h>
#include <glm/mat4x4.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace btv {

// Weight chunks: a brick offset is chunk << kChunkShift | first storage voxel in the chunk.
inline constexpr int kMaxWeightChunks = 8;
inline constexpr int kChunkShift = 28;
inline constexpr std::uint64_t kChunkVoxelMask = (1ull << kChunkShift) - 1;
// Ray-cast draws in flight at once when a frame is drawn in parts (Gl::drawRays). Measured on
// CThead's two surfaces on llvmpipe, 2 cores (btvol render --ray-draw-part, three runs each):
// parts of 65536, 4 queued, cast 3 % slower than one draw per surface with a peak of 1080 MiB
// instead of 2070 MiB; parts of 32768 were 7 % slower (930 MiB), and 2 queued slower still.
inline constexpr int kRayDrawsQueued = 4;
// The cull per voxel: most distinct weights one voxel's tetrahedra read, and most tetrahedra
// per voxel (cull.geom's BTV_MAX_VOXEL_CODES and BTV_MAX_VOXEL_TETS, its max_vertices).
inline constexpr std::size_t kMaxVoxelCodes = 256;
inline constexpr int kMaxVoxelTets = 24;

/// @brief One isovalue's cull output: the ids of the tetrahedra that straddle it. Shared by
/// every view pass that draws the isovalue, and grown by the bricks a stream appends.
struct CullOutput {
  float iso = 0.0f;
  GLuint buffer = 0;
  std::uint64_t capacity = 0; ///< tetrahedra the buffer holds
  std::size_t survivors = 0;
  /// Every active brick culled (a refined frame stopped midway leaves it incomplete: the next
  /// frame culls it again).
  bool complete = false;
  std::uint64_t used = 0; ///< Gl::useCounter when a frame last drew it
};

/// @brief A view's pass: its G-buffer and the frame it holds. Views of one volume each have
/// theirs (RenderOptions::pass), so that one view's frame never disturbs another's.
struct ViewPass {
  std::unique_ptr<GBuffer> gbuffer;
  /// The frame the G-buffer holds, drawn whole: a frame of the same geometry
  /// (FrameSpec::sameGeometry) continues it (RenderOptions::continueFrame), drawing only the
  /// survivors beyond `drawn` of each surface.
  std::optional<FrameSpec> lastFrame;
  std::size_t drawn[kMaxSurfaces] = {};
  std::vector<float> isovalues; ///< what the last frame drew: its cull outputs are kept
  // Refinement: the survivors (and, culling as it draws, the active bricks) a chunk of about
  // 100 ms held in this pass's last refined frame.
  std::size_t survivorsPerChunk = 0, bricksPerChunk = 0;
};

/// @brief Where the weights of the stored storage bricks go: up to kMaxWeightChunks shader
/// storage buffers, whole bricks each, so that a volume larger than one buffer may hold
/// (llvmpipe: 128 MiB) still renders.
struct WeightLayout {
  /// Per storage brick: its chunk << kChunkShift | its first storage voxel in the chunk
  /// (0xffffffff: not stored).
  std::vector<GLuint> offsets;
  std::vector<std::uint64_t> chunkFill; ///< storage voxels per chunk
  std::uint64_t chunkBytes = 0;         ///< the largest chunk the driver allows
  std::uint64_t voxelBytes = 0;         ///< bytes of one storage voxel's weights
  /// 32-bit words of chunk c (at least one; fp16 weights two to a word).
  [[nodiscard]] std::uint64_t words(std::size_t c) const {
    return std::max<std::uint64_t>((chunkFill[c] * voxelBytes + 3) / 4, 1);
  }
  /// Bytes of all chunks.
  [[nodiscard]] std::uint64_t bytes() const {
    std::uint64_t total = 0;
    for (std::uint64_t f : chunkFill)
      total += (f * voxelBytes + 3) / 4 * 4;
    return total;
  }
};
/// Places the storage bricks of `volume` marked in `stored` (of B³ storage voxels, X fastest
/// over storageBrickGrid) one after the other in chunks of at most the driver's largest shader
/// storage block (and `maxChunkBytes` when that is not 0), in the current context.
WeightLayout layoutWeights(const std::vector<std::uint8_t> &stored, const BTVolume &volume, int B,
                           std::uint64_t maxChunkBytes);

/// Refuses volumes the renderer cannot draw: empty, more tetrahedra than a draw call addresses,
/// or bricks of `B`³ that are not a power of two in 1..16.
Status checkDrawable(const BTVolume &volume, int B);
/// The free video memory where the driver says (GL_NVX_gpu_memory_info), else 0.
std::uint64_t freeVideoBytes();

struct Renderer::Gl {
  GLuint cullProgram = 0, rayProgram = 0;
  // The cull's framebuffer (one pixel: drawing needs a complete one even with rasterization
  // off, and surfaceless contexts have no default one).
  GLuint cullFbo = 0, cullColor = 0;
  GLuint vao = 0, rayVao = 0;
  GLuint weights[kMaxWeightChunks] = {};
  GLuint gather = 0, geometry = 0, brickOffsets = 0, activeBricks = 0, tf = 0, query[2] = {0, 0};
  // Bricks: the voxel-brick and storage-brick grids, per voxel brick its weight range and
  // whether it was kept by pruning.
  int brickShift = 2;
  Eigen::Vector3i voxelBricks = Eigen::Vector3i::Zero(), slotBricks = Eigen::Vector3i::Zero();
  std::vector<float> brickLo, brickHi;
  std::vector<std::uint8_t> brickKeep;
  std::vector<GLuint> active;
  float activeIso = 0.0f; // what `active` was chosen for
  bool brickCull = true;
  // A software renderer (llvmpipe): its queued draws are this process's memory.
  bool software = false;
  bool cullPerVoxel = false; // CullPass::PerVoxel
  UploadStats stats;
  // The residency's cull outputs, one per isovalue (stable addresses), and the views' passes.
  std::vector<std::unique_ptr<CullOutput>> culls;
  std::map<int, ViewPass> passes;
  std::uint64_t useCounter = 0;
  std::uint64_t weightBytes = 0, tableBytes = 0;
  std::uint64_t tetTotal = 0;
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();
  int tetCount = 0, typeCount = 0;
  bool half = false;
  glm::dmat4 model{1.0};
  std::shared_ptr<const ScalarVolume> source; ///< BTVolume::source: the cut faces' values
  std::uint64_t partitionTableBytes = 0;
  // A streamed upload (beginStream): every storage brick's place, reserved for the plan.
  std::vector<GLuint> streamOffsets;
  std::vector<std::uint8_t> streamArrived; // per voxel brick: appended already

  /// Draws `count` survivors from `first` with the bound ray program, in draw calls of `part`
  /// survivors (0: RenderOptions::rayDrawPart's default), at most kRayDrawsQueued of them
  /// queued. Where the driver bins draws in this process's memory (llvmpipe), that bounds what
  /// it holds.
  void drawRays(std::size_t first, std::size_t count, std::size_t part) const;
  /// Creates the buffers the first upload needs.
  void ensureBuffers();
  /// The volume's size, partition, precision and placement, in bricks of `B`³.
  void setVolume(const BTVolume &v, int B);
  /// Uploads the partition's tables (the gather map and the tetrahedra's geometry).
  Status setPartition(const Partition &p);

  /// The complete cull output of `iso`, or null.
  [[nodiscard]] CullOutput *culled(float iso) const;
  /// The cull output of `iso`, made (empty, incomplete) when there is none.
  CullOutput &output(float iso);
  /// Frees the cull outputs that no pass's last frame draws, but the kSpareCulls used last.
  void trimCulls();
  /// Frees every cull output, and forgets every pass's last frame (a new upload).
  void dropCulls();
  /// The pass `id`, made when there is none (its G-buffer compiled then).
  Result<ViewPass *> pass(int id);

  void setCommon(GLuint prog) const {
    glUseProgram(prog);
    glUniform3i(glGetUniformLocation(prog, "uDims"), dims[0], dims[1], dims[2]);
    glUniform1i(glGetUniformLocation(prog, "uTetCount"), tetCount);
    glUniform1i(glGetUniformLocation(prog, "uTypeCount"), typeCount);
    glUniform1i(glGetUniformLocation(prog, "uHalf"), half ? 1 : 0);
    for (int c = 0; c < kMaxWeightChunks; ++c)
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, static_cast<GLuint>(6 + c), weights[c]);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, gather);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, geometry);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, brickOffsets);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, activeBricks);
    glUniform1i(glGetUniformLocation(prog, "uBrickShift"), brickShift);
    glUniform3i(glGetUniformLocation(prog, "uVoxelBricks"), voxelBricks[0], voxelBricks[1],
                voxelBricks[2]);
    glUniform3i(glGetUniformLocation(prog, "uSlotBricks"), slotBricks[0], slotBricks[1],
                slotBricks[2]);
  }
};

} // namespace btv
