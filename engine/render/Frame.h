#pragma once
/// @file Frame.h
/// @brief What a frame is, for both backends and the scene model, without GL: the isosurfaces
/// and the options of a frame (RenderOptions), the image it gives (RenderedImage), and the
/// interface the two backends draw it through (FrameRenderer: the GL Renderer, the
/// CpuRayCaster). btvol, batch mode and the workstation choose a backend and draw through it.
///
/// Usage:
/// @code
///   std::unique_ptr<FrameRenderer> r = cpu ? std::make_unique<CpuRayCaster>(volume) : gl();
///   RenderOptions o;
///   o.surfaces = {IsoSurface{-500.0f, skin, 0.3f}, IsoSurface{300.0f}};
///   auto image = r->render(Camera::standard(volume, StandardView::Anterior), o);
/// @endcode

#include "core/Progress.h"
#include "core/Result.h"
#include "render/Camera.h"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

namespace btv {

/// @brief The renderer a frame is drawn by.
enum class RenderBackend {
  Gl, ///< the GPU's three passes (Renderer): the volume's upload must fit the GPU's buffers
  Cpu ///< the CPU ray caster (CpuRayCaster): it reads the volume in memory
};

/// Most isosurfaces one render composites.
inline constexpr int kMaxSurfaces = 4;

/// @brief One isosurface: its value, colour and opacity.
struct IsoSurface {
  float value = 0.5f;
  Eigen::Vector3f color{0.9f, 0.85f, 0.75f};
  float opacity = 1.0f;
  bool operator==(const IsoSurface &) const = default;
};

/// @brief A half-space of patient space (LPS, mm) that stays: the points x with
/// normal · x ≤ offset.
struct ClipPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); ///< unit, towards what is cut away
  double offset = 0.0;
  bool operator==(const ClipPlane &) const = default;
};

/// @brief What a frame keeps of the volume: a box of patient space (a crop box) and one free
/// plane. Each ray's interval is bounded by them before its root is sought, so a clipped
/// surface ends exactly at a plane, in both backends; moving them runs no cull.
struct Clipping {
  /// The crop box, lo and hi corners in patient space (mm); none: no box.
  std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> box;
  std::optional<ClipPlane> plane;
  /// Fill the cuts: where a plane opens a surface (the ray enters the kept region through a
  /// plane, inside the surface's solid: the scan's value there at or above its isovalue), the
  /// cut face shows the scan's values on the plane, greyed by this window (width, level), in
  /// both backends. Only for a volume that knows its scan (BTVolume::source).
  bool caps = false;
  double capWidth = 400.0, capLevel = 40.0;
  bool operator==(const Clipping &) const = default;
  [[nodiscard]] bool empty() const { return !box && !plane; }
  /// The box's six planes and the free one.
  [[nodiscard]] std::vector<ClipPlane> planes() const;
  /// Whether `patient` stays (within `tolerance` mm of a plane counts as kept).
  [[nodiscard]] bool keeps(const Eigen::Vector3d &patient, double tolerance = 0.0) const;
  /// The planes in a lattice whose points map to patient space by `latticeToPatient`: rows
  /// (a, b) with a · v + b ≥ 0 for the points v that stay.
  [[nodiscard]] std::vector<Eigen::Vector4d>
  latticeHalfSpaces(const glm::dmat4 &latticeToPatient) const;
  /// The clipping of the command lines' `--clip-box X0 X1 Y0 Y1 Z0 Z1` (empty: none) and
  /// `--clip-plane NX NY NZ D` (keeps NX·x + NY·y + NZ·z ≤ D; empty: none), in LPS mm.
  static Result<Clipping> fromArguments(const std::vector<double> &box,
                                        const std::vector<double> &plane);
};

/// The most clip planes a frame takes (a box and one plane).
inline constexpr int kMaxClipPlanes = 7;

/// The part of [t0, t1] where the ray o + t·d lies inside the box [lo, hi]: empty when the
/// result's first is above its second.
std::pair<double, double> segmentInBox(const glm::dvec3 &o, const glm::dvec3 &d,
                                       const glm::dvec3 &lo, const glm::dvec3 &hi, double t0,
                                       double t1);
/// The part of [c0, c1] where the ray o + t·d stays in the half spaces `clip` (rows (a, b)
/// keeping a · v + b ≥ 0, as Clipping::latticeHalfSpaces gives them): a plane the ray enters
/// the kept region through raises c0 to it, one it leaves through lowers c1. None where the ray
/// runs parallel to a plane, outside it. Both backends bound their rays by it, and the cut
/// faces are where it raised c0.
std::optional<std::pair<double, double>> keptInterval(const glm::dvec3 &o, const glm::dvec3 &d,
                                                      const std::vector<Eigen::Vector4d> &clip,
                                                      double c0, double c1);

struct RenderedImage;

/// @brief What to draw.
struct RenderOptions {
  int width = 256, height = 256;
  /// Renders only this tile of the width x height image (empty: all of it). The result is the
  /// tile's size and has, up to rounding, the pixels of the whole image at those places. Large
  /// screenshots are rendered tile by tile, and the workstation refines a frame in tiles between
  /// events.
  PixelRect tile;
  /// Up to kMaxSurfaces isosurfaces; each one's first hit is composited in depth order.
  std::vector<IsoSurface> surfaces{IsoSurface{}};
  /// What of the volume the rays see (none: all of it).
  Clipping clipping;
  Eigen::Vector4f background{0.0f, 0.0f, 0.0f, 1.0f}; ///< alpha 0: transparent
  bool phong = false;
  /// Leave the shaded image in a new texture of the context's share group (RenderedImage::
  /// texture, with a fence) instead of reading it back: the interactive views draw it directly.
  bool toTexture = false;
  /// Refinement, for frames that take seconds (a full-size scan on a slow GPU): with `onRefine`
  /// set, each surface's survivors are ray-cast in chunks, nearest the camera first (the cull
  /// keeps them in brick order, slab by slab along z), and about every `refineEveryMs` the
  /// image so far goes to `onRefine` (shaded like the final one, with RenderedImage::refined
  /// the fraction of the survivors drawn, and `underlay` where nothing is drawn yet). It returns
  /// false to stop: render() then returns an image with no pixels and `refined` below 1. The
  /// final image is the same as without refinement.
  std::function<bool(RenderedImage &&partial)> onRefine;
  double refineEveryMs = 1000.0;
  /// The survivors of the first chunk (0: about 100 ms by the last refined frame's measure,
  /// 65536 before any); later chunks follow the time each one took.
  std::size_t refineFirstChunk = 0;
  /// A texture of the image's size (0: none) that partial images show where no surface is drawn
  /// yet, instead of the background: a preview of the frame that refines over it.
  unsigned underlay = 0;
  /// The G-buffer still holds this renderer's last frame, if it had the same camera, size, tile
  /// and isovalues and was drawn whole: draw only the survivors that bricks appended since
  /// (append) added, then shade. The image is the same as a frame drawn whole. Otherwise the
  /// frame is drawn whole.
  bool continueFrame = false;
  /// The volume is still arriving (a stream, beginStream): the underlay shows where no surface
  /// is drawn yet in the finished image too.
  bool partialVolume = false;
  /// Survivors per ray-cast draw call, when a frame is not refined (0: the renderer's choice,
  /// one draw per surface on a GPU and kSoftwareRayPart on a software renderer, whose binning
  /// of a whole surface would hold gigabytes). The image is the same for any value; a GPU
  /// whose driver stops long draws may want parts too.
  std::size_t rayDrawPart = 0;
  /// The GPU renderer's view pass that draws the frame: its G-buffer and the frame it continues
  /// (continueFrame). The volume's upload and its cull outputs are shared by all passes; each
  /// view of one volume draws in a pass of its own, so that its frames never disturb another
  /// view's. Not part of the picture (FrameSpec); the CPU ray caster has no passes.
  int pass = 0;
};

/// @brief What defines a frame's picture of a volume, as one comparable value: the camera, the
/// image's size and tile, and the options that change its pixels (the isosurfaces, the
/// clipping, the background, the lighting). Every "is it the same frame" test compares these, so
/// that a field added here cannot be forgotten by one of them: the GPU renderer's G-buffer
/// (continued only for the same geometry), the workstation's stream underlay and its queue of
/// frames.
struct FrameSpec {
  Camera camera;
  int width = 0, height = 0;
  PixelRect tile;
  std::vector<IsoSurface> surfaces;
  Clipping clipping;
  Eigen::Vector4f background = Eigen::Vector4f::Zero();
  bool phong = false;

  /// The frame `options` asks for of `camera` (its tile empty: the whole image).
  static FrameSpec of(const Camera &camera, const RenderOptions &options);
  bool operator==(const FrameSpec &) const = default;
  /// Whether the two frames hit the same surfaces at the same pixels: the camera, the size and
  /// the tile, the isovalues and the clipping agree. Their shading (colours, opacities, the
  /// background, the lighting, the caps' window) may differ: that is what a G-buffer holds.
  [[nodiscard]] bool sameGeometry(const FrameSpec &o) const;
};

/// @brief A rendered image: RGBA8 rows from the top, and the first isosurface's first-hit
/// distance per pixel (lattice units along the view ray from the near plane; NaN where the ray
/// misses).
struct RenderedImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
  std::vector<float> distance;
  std::vector<std::size_t> survivors; ///< tetrahedra that passed the cull, per isosurface
  /// With RenderOptions::toTexture: an RGBA8 texture (rows from the bottom, as GL stores them)
  /// holding the image, and a fence (a GLsync) that signals when it is complete; `rgba` and
  /// `distance` stay empty. The caller owns both: releaseFrameTexture() in any context of the
  /// share group.
  unsigned texture = 0;
  void *fence = nullptr;
  /// The fraction of the survivors drawn (RenderOptions::onRefine): 1 for a complete image.
  double refined = 1.0;
  /// The frame continued its pass's last one (RenderOptions::continueFrame): only the survivors
  /// appended since were ray-cast. Always false for the CPU ray caster, which keeps no frame.
  bool continued = false;
};

/// @brief The frame contract both backends keep: the same camera and RenderOptions give the
/// same RenderedImage (RGBA, first-hit distances, survivors per surface), with the same rays,
/// roots, shading and compositing. What each draws from is its own: the GL Renderer its upload,
/// the CpuRayCaster the volume in memory.
class FrameRenderer {
public:
  FrameRenderer() = default;
  FrameRenderer(const FrameRenderer &) = delete;
  FrameRenderer &operator=(const FrameRenderer &) = delete;
  virtual ~FrameRenderer() = default;
  /// Draws the isosurfaces of `options` as `camera` sees them. `cancel`, where the backend can
  /// stop between parts of a frame (the CPU between rows), ends it with an error.
  virtual Result<RenderedImage> render(const Camera &camera, const RenderOptions &options,
                                       const CancelToken *cancel = nullptr) = 0;
  [[nodiscard]] virtual RenderBackend backend() const = 0;
};

} // namespace btv
