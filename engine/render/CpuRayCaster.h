#pragma once
/// @file CpuRayCaster.h
/// @brief Exact isosurfaces of a BT volume without a GPU: each pixel's ray walks the volume in
/// image order, skips bricks whose weight range holds no isovalue, crosses the partition's
/// tetrahedra voxel by voxel (entry and exit by the faces' planes) and intersects the cubic
/// exactly, with the root method of the GPU's ray pass (Bernstein subdivision and bisection), in
/// double precision. Shading and compositing are those of the GPU's deferred pass (Gooch or
/// Phong, up to kMaxSurfaces surfaces in depth order), so the two backends draw the same image.
/// GL-free: it needs no context and uploads nothing; it reads the volume in memory, dense or on
/// demand, fp32 or fp16.
///
/// Usage:
/// @code
///   CpuRayCaster caster(volume);                   // the bricks' ranges, once
///   RenderOptions o;  o.surfaces = {IsoSurface{500.0f}};
///   Result<RenderedImage> image = caster.render(camera, o);
///   std::optional<SurfaceHit> hit = caster.firstHit(pixelRay(vm, x, y, w, h), 500.0f);
/// @endcode

#include "core/BTVolume.h"
#include "core/Bricks.h"
#include "core/Progress.h"
#include "core/Result.h"
#include "render/Camera.h"
#include "render/Caps.h"
#include "render/Frame.h"
#include "render/Renderer.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace btv {

/// @brief Where a ray first meets an isosurface.
struct SurfaceHit {
  double distance = 0.0;    ///< along the ray from its origin, in voxel units
  Eigen::Vector3d gradient; ///< the cubic's exact gradient there, per voxel unit
  IVec3 voxel = IVec3::Zero();
  int tet = 0; ///< the partition's tetrahedron within that voxel
};

/// Puts the cut face that `capper` finds on `ray` into `hits` (one per value of `isovalues`):
/// each surface whose solid the plane opens there (the scan's value at or above its isovalue)
/// is hit at the plane, nearer than any hit of it behind. The frames draw it so, and a pick
/// finds it there. Returns the cut face (none: the ray meets none); `capped`, when given (as
/// many as `hits`), marks the surfaces it replaced.
std::optional<CapHit> putCutFace(const Capper &capper, const PixelRay &ray,
                                 const std::vector<float> &isovalues,
                                 std::vector<std::optional<SurfaceHit>> &hits,
                                 bool *capped = nullptr);

/// The smallest root in [0, 1] of the cubic with Bernstein coefficients `c`, or a negative value
/// where there is none: the GPU ray pass's method (Descartes' rule of signs on subdivided
/// Bernstein coefficients, then bisection on an interval with exactly one root), so that double
/// and grazing roots are found or missed alike. A tangency narrower than 1e-9 counts as a root
/// only where its end values differ in sign.
double firstBernsteinRoot(const std::array<double, 4> &c);

/// @brief Ray-casts a BT volume on the CPU, on every core (OpenMP over rows).
class CpuRayCaster final : public FrameRenderer {
public:
  /// Keeps a reference to `volume`, which must outlive the caster. `brickSize`: the bricks whose
  /// ranges skip empty space (a power of two, 1 to 64). An on-demand volume skips with its own
  /// bricks (Coverage::brickSize) and reads only those converted; the others hold no surface.
  explicit CpuRayCaster(const BTVolume &volume, int brickSize = 4);
  /// For an on-demand extension of `earlier`'s volume that shares its weights
  /// (BTVolume::shareWeights): the kept bricks' ranges are taken from `earlier`, only the new
  /// bricks' are computed (otherwise as the constructor above). `earlier`'s volume must be alive
  /// while this constructor runs.
  CpuRayCaster(const BTVolume &volume, const CpuRayCaster &earlier);
  /// The volume it draws.
  [[nodiscard]] const BTVolume &volume() const { return m_volume; }

  /// The exact first hit of `ray` (voxel coordinates, PixelRay) with the isosurface at `iso`
  /// within [0, ray.length], or nullopt.
  /// `clip`: half-spaces of voxel coordinates that stay (Clipping::latticeHalfSpaces of
  /// latticeToPatient(volume)); the ray's interval is bounded by them before the roots.
  [[nodiscard]] std::optional<SurfaceHit>
  firstHit(const PixelRay &ray, float iso, const std::vector<Eigen::Vector4d> &clip = {}) const;
  /// The first hit of `ray` with each of `isovalues`, in one walk (a miss: nullopt).
  [[nodiscard]] std::vector<std::optional<SurfaceHit>>
  firstHits(const PixelRay &ray, const std::vector<float> &isovalues,
            const std::vector<Eigen::Vector4d> &clip = {}) const;

  /// Renders the image that Renderer::render draws for the same camera and options: the same
  /// rays (pixelRay), first-hit distances (RenderedImage::distance, the first surface's), normals,
  /// shading and compositing, RenderOptions::tile included. `survivors`: per surface, the
  /// tetrahedra whose cubic was solved. Stops between rows when `cancel` is set and returns an
  /// error. `toTexture` is refused and the underlay ignored (a GL renderer's).
  ///
  /// With RenderOptions::onRefine the frame is progressive: a quarter-resolution image first
  /// (every fourth pixel of every fourth row, each drawn over its 4×4 block; `refined` 1/16),
  /// then bands of 16 full-resolution rows; as on the GPU, the image so far goes to onRefine
  /// after a pass or band only once `refineEveryMs` have passed since the last. Each partial
  /// image has every surface, so none shows less than the one before. When onRefine returns
  /// false the frame stops: an image with no pixels and `refined` below 1 is returned, as the
  /// GL renderer does. The last image is the one drawn at once, byte for byte.
  [[nodiscard]] Result<RenderedImage> render(const Camera &camera, const RenderOptions &options,
                                             const CancelToken *cancel = nullptr) const;
  /// The FrameRenderer's frame: the same as the const render().
  Result<RenderedImage> render(const Camera &camera, const RenderOptions &options,
                               const CancelToken *cancel = nullptr) override {
    return static_cast<const CpuRayCaster &>(*this).render(camera, options, cancel);
  }
  [[nodiscard]] RenderBackend backend() const override { return RenderBackend::Cpu; }

  [[nodiscard]] const BrickRanges &ranges() const { return m_ranges; }

private:
  /// One frame's view: the options, matrices and isovalues every pixel shares.
  struct Frame {
    const RenderOptions *options = nullptr;
    ViewMatrices vm;
    glm::dmat3 toEye{1.0};
    std::vector<float> isovalues;
    std::vector<Eigen::Vector4d> clip; ///< RenderOptions::clipping in voxel coordinates
    const Capper *capper = nullptr;    ///< the cut faces (Clipping::caps), where drawn
  };
  /// Pixel (x, y) of the whole image: its RGBA and first surface's distance.
  void shadePixel(const Frame &f, int x, int y, std::vector<std::optional<SurfaceHit>> &hits,
                  std::size_t *solved, std::uint8_t *px, float *distance) const;
  void walk(const PixelRay &ray, const std::vector<float> &isovalues,
            std::vector<std::optional<SurfaceHit>> &hits, std::size_t *solved,
            const std::vector<Eigen::Vector4d> &clip) const;

  const BTVolume &m_volume;
  BrickRanges m_ranges;
};

/// The colour the GPU's deferred pass gives a surface of `base` colour with eye-space unit normal
/// `normal` (two-sided; Gooch cool-to-warm, or Phong with `phong`).
Eigen::Vector3f shadeSurface(Eigen::Vector3f normal, const Eigen::Vector3f &base, bool phong);

} // namespace btv
