#pragma once
/// @file Renderer.h
/// @brief The BT volume isosurface renderer: (1) cull by transform feedback, (2) exact ray–cubic
/// intersection in a fragment shader, (3) deferred Gooch or Phong shading. Needs a current
/// OpenGL 4.3 core context (HeadlessContext, on whichever thread renders).
///
/// Usage:
/// @code
///   auto ctx = HeadlessContext::create();
///   auto r = Renderer::create();
///   r.value()->upload(volume);
///   RenderOptions o;  o.iso = 500;
///   auto image = r.value()->render(Camera::standard(volume, StandardView::Anterior), o);
/// @endcode

#include "core/BTVolume.h"
#include "core/Bricks.h"
#include "core/Result.h"
#include "render/Camera.h"
#include "render/Frame.h"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace btv {

/// Deletes a frame's texture and fence (RenderedImage::texture) in the current context.
void releaseFrameTexture(unsigned texture, void *fence);
/// A new texture of the current context's share group holding a copy of the width x height
/// RGBA8 frame texture `texture` (release it with releaseFrameTexture): kept as an underlay
/// (RenderOptions::underlay) after the frame itself has gone to a view.
unsigned copyFrameTexture(unsigned texture, int width, int height);
/// Moves an image drawn in memory (the CPU backend's, CpuRayCaster) into a new frame texture of
/// the current context's share group, as RenderOptions::toTexture leaves the GPU's: `texture`
/// and `fence` are set, `rgba` and `distance` emptied. The caller owns both
/// (releaseFrameTexture).
void frameTextureFromImage(RenderedImage &image);
/// Makes the current context wait on the GPU for a frame's fence (the calling thread does not
/// block), then deletes the fence and sets it to null. Nothing to do for a null fence.
void waitForFrame(void *&fence);
/// Reads a frame's texture (width x height RGBA8) back into `out`, rows from the top. For tests
/// and diagnostics: not counted by readbackCount(), which counts the renderers' own readbacks.
void readFrameTexture(unsigned texture, int width, int height, std::uint8_t *out);
/// "OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (…)": GL_VERSION and GL_RENDERER of the
/// current context.
std::string currentContextDescription();
/// Whether a context description (currentContextDescription) names a software renderer (Mesa
/// llvmpipe or softpipe, SwiftShader): its GPU buffers are then this process's memory.
bool isSoftwareRenderer(std::string_view description);

/// How many images the renderers have read back from the GPU so far (the interactive path
/// reads none).
std::uint64_t readbackCount();

/// Survivors per ray-cast draw call on a software renderer (RenderOptions::rayDrawPart): one
/// draw of a whole surface has llvmpipe bin it all before its threads rasterize it.
inline constexpr std::size_t kSoftwareRayPart = std::size_t{1} << 16;

/// @brief How a BT volume is laid out on the GPU.
///
/// Weights are stored in bricks of brickSize³ storage voxels. With pruning on, bricks whose
/// weights all lie at or below background + epsilon are not uploaded at all (only the storage
/// voxels that kept bricks share with them are); isosurfaces at or below that value are then
/// refused by cull(). Brick culling skips, before the cull pass, the bricks whose weight range
/// does not contain the isovalue.
struct UploadOptions {
  bool prune = true;
  std::optional<float> background; ///< default: defaultBackground() (−1000 for CT, else 0)
  std::optional<float> epsilon;    ///< default: 1% of the volume's weight span
  bool brickCull = true;
  int brickSize = 4; ///< a power of two, 1 to 16
  /// Largest shader storage buffer for the weights (0: the driver's limit). The weights are split
  /// over up to 8 buffers, whole bricks each; tests set this low to exercise the split.
  std::uint64_t maxChunkBytes = 0;
  /// An on-demand volume (ConvolveOptions::bricks): the voxel bricks of `brickSize` that were
  /// converted (nonzero). The others hold no weights and are never uploaded. Null: all.
  std::shared_ptr<const std::vector<std::uint8_t>> present;
  /// Only the active set: upload just the bricks whose weight range contains one of these
  /// isovalues (the rest of the volume cannot show them). Only they can then be drawn. Empty:
  /// every kept brick, for any isovalue.
  std::vector<float> activeFor;
  bool operator==(const UploadOptions &) const = default;
};

/// @brief A streamed upload (Renderer::beginStream): the bricks arrive while they convert.
struct StreamOptions {
  int brickSize = 4;
  /// The voxel bricks that will arrive (the plan's; nonzero), X fastest: the GPU holds room for
  /// them and what they read from the start.
  std::shared_ptr<const std::vector<std::uint8_t>> planned;
  /// The isovalues the bricks are converted for: only bricks whose range contains one are kept.
  std::vector<float> isovalues;
  std::uint64_t maxChunkBytes = 0; ///< as UploadOptions::maxChunkBytes
  bool brickCull = true;
};

/// @brief What the last upload put on the GPU.
struct UploadStats {
  std::uint64_t denseWeightBytes = 0; ///< the weights without pruning
  std::uint64_t weightBytes = 0;      ///< the weights actually uploaded
  std::uint64_t tableBytes = 0;       ///< per-tetrahedron tables, brick offsets and ranges
  std::size_t bricks = 0, keptBricks = 0;
  std::size_t weightChunks = 0; ///< shader storage buffers the weights were split over
  std::uint64_t tetrahedra = 0, keptTetrahedra = 0;
  bool pruned = false;                     ///< pruning was asked for and dropped at least one brick
  float background = 0.0f, epsilon = 0.0f; ///< the pruned band is (−inf, background + epsilon]
  std::vector<float> activeFor;  ///< UploadOptions::activeFor: the only isovalues it can draw
  std::size_t presentBricks = 0; ///< bricks converted (all of them for a dense volume)
};

/// @brief How pass 1 visits the tetrahedra. The survivors are the same, in the same order.
enum class CullPass {
  ForTheDriver,   ///< per voxel on a software renderer, per tetrahedron on a GPU
  PerTetrahedron, ///< one geometry-shader invocation per tetrahedron, its 20 weights gathered
  /// One invocation per voxel, its tetrahedra culled in order from the distinct weights they
  /// read, each fetched once (Freudenthal: 64 fetches for 120 weights, face-centred: 175 for
  /// 480), for renderers (llvmpipe) whose geometry stage runs on one thread.
  PerVoxel
};

/// Cull outputs a renderer keeps beyond those its passes' last frames draw (the most recently
/// used): an isovalue that comes back (undo, a surface shown again, a view that compares) draws
/// without a new cull.
inline constexpr std::size_t kSpareCulls = 4;

struct CullOutput;

class Renderer final : public FrameRenderer {
public:
  /// Compiles the shaders. Fails with the GLSL log if a stage does not compile or link.
  static Result<std::unique_ptr<Renderer>> create(CullPass cull = CullPass::ForTheDriver);
  ~Renderer() override;
  Renderer(const Renderer &) = delete;
  Renderer &operator=(const Renderer &) = delete;

  /// Uploads the shared weights (bricked, near-background bricks pruned) and the per-tetrahedron
  /// tables. Refuses volumes whose tetrahedron ids would not fit 32 bits, and volumes that would
  /// not fit the GPU (with a message that suggests fp16 or pruning).
  Status upload(const BTVolume &volume, const UploadOptions &options = {});
  /// Starts a streamed upload of an on-demand volume of `geometry`'s size, partition and
  /// precision (its weights are not read): room on the GPU for the planned bricks, none of them
  /// drawn yet. Refuses, as upload() does, a plan that would not fit.
  Status beginStream(const BTVolume &geometry, const StreamOptions &options);
  /// Adds converted bricks to a streamed upload: their weights, and for each isovalue already
  /// culled, the survivors of the bricks that hold it (appended to its cull output, which every
  /// view pass drawing it shares; the next frame with continueFrame draws just those). Bricks may
  /// arrive in any order; a storage brick sent again (its neighbours converted since) is
  /// overwritten. With every planned brick appended, frames are the same as those of an upload() of
  /// the finished volume. Returns the bricks kept.
  Result<std::size_t> append(const BrickBatch &batch);
  /// Whether the upload is a stream (beginStream).
  [[nodiscard]] bool streaming() const;
  /// Runs the cull pass for `iso` (only when no complete cull output of it is held) and returns
  /// the survivors. The output belongs to the upload, not to a view: every pass that draws
  /// `iso` shares it. Fails for an isovalue inside the pruned band.
  Result<std::size_t> cull(float iso);
  /// The ids (voxel · tetrahedra per voxel + h) of the survivors of `iso`, in the order the cull
  /// wrote them, read back from the GPU (during a frame culled chunk by chunk, those so far;
  /// none when `iso` has no cull output). For tests and diagnostics.
  [[nodiscard]] std::vector<std::uint32_t> survivorIds(float iso) const;
  /// Cull passes begun since the renderer was made (a frame that only moves the camera or the
  /// clipping, or one of another view at isovalues already culled, runs none).
  [[nodiscard]] std::uint64_t cullPasses() const { return m_cullPasses; }
  /// Cull outputs held: those the passes' last frames draw, and up to kSpareCulls more.
  [[nodiscard]] std::size_t cullOutputs() const;
  /// The view passes held (RenderOptions::pass), in increasing order.
  [[nodiscard]] std::vector<int> passIds() const;
  /// Frees pass `id`'s G-buffer (a view that no longer shows this volume), and the cull
  /// outputs only it drew beyond the spares. Nothing to do for a pass not held.
  void releasePass(int id);
  [[nodiscard]] const UploadStats &uploadStats() const;
  /// Whether an isosurface at `iso` can be drawn from the current upload (false inside the
  /// pruned background band).
  [[nodiscard]] bool canDraw(float iso) const;
  /// Renders the isosurfaces of `options` (FrameRenderer: `cancel` is not checked, a frame of
  /// the GPU's is not stopped midway; RenderOptions::onRefine stops a refined one).
  Result<RenderedImage> render(const Camera &camera, const RenderOptions &options,
                               const CancelToken *cancel = nullptr) override;
  [[nodiscard]] RenderBackend backend() const override { return RenderBackend::Gl; }

  /// Bytes of GPU buffers held for the uploaded volume (weights, tables, cull outputs; the
  /// passes' G-buffers are the views' and not counted).
  [[nodiscard]] std::uint64_t gpuBytes() const;

private:
  Renderer() = default;
  /// The cull pass in parts: the checks and the active bricks of `iso` (their count; `iso`'s
  /// output is incomplete from then on), then the bricks [first, first + count) of them, written
  /// into `out` after `offset` survivors (it grows, keeping what is before `offset`); returns
  /// the survivors written.
  Result<std::size_t> beginCull(float iso);
  Result<std::size_t> cullBricks(CullOutput &out, std::size_t first, std::size_t count,
                                 std::size_t offset);
  struct Gl;
  std::unique_ptr<Gl> m_gl;
  std::uint64_t m_cullPasses = 0;
};

/// Uploads `volume` for isosurfaces no lower than `lowestIso`: with the pruning of `options`,
/// unless `lowestIso` falls in the pruned band, then again without pruning. Call it again when
/// the isovalues move below what the current upload can draw (Renderer::canDraw). The value is
/// true when it fell back to the unpruned upload.
Result<bool> uploadFor(Renderer &renderer, const BTVolume &volume, float lowestIso,
                       const UploadOptions &options = {});

/// @brief The most weight bytes one upload can hold in the current context: kMaxWeightChunks
/// shader storage buffers of GL_MAX_SHADER_STORAGE_BLOCK_SIZE each, and no more than the free
/// video memory where the driver says (GL_NVX_gpu_memory_info). 0 without a context.
std::uint64_t weightCapacityBytes();

} // namespace btv
