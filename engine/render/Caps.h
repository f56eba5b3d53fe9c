#pragma once
/// @file Caps.h
/// @brief The cut faces of a clipped frame (Clipping::caps): where a pixel's ray enters the
/// kept region through a clip plane, inside the scan, the scan's value there. A surface whose
/// solid (values at or above its isovalue) the plane opens shows that value, windowed, at the
/// plane instead of the inside of its far wall. Both backends take their caps from here: the CPU
/// ray caster per pixel, the GPU as a layer that the deferred pass composites.

#include "core/BTVolume.h"
#include "core/ScalarVolume.h"
#include "render/Camera.h"
#include "render/Frame.h"

#include <glm/glm.hpp>

#include <memory>
#include <optional>
#include <vector>

namespace btv {

/// @brief Where a ray meets a cut face: its distance along the ray (as SurfaceHit::distance)
/// and the scan's value there (trilinear).
struct CapHit {
  double distance = 0.0;
  float value = 0.0f;
};

/// @brief Finds the cut faces of one frame: a volume, the scan it was convolved from, and the
/// frame's clipping.
class Capper {
public:
  /// Whether a frame with options `o` of a volume convolved from `scan` has cut faces: caps
  /// asked, a plane, a scan.
  static bool wanted(const ScalarVolume *scan, const RenderOptions &o);

  Capper(const BTVolume &volume, const Clipping &clipping)
      : Capper(volume.source, volume.dims(), latticeToPatient(volume), clipping) {}
  /// For a volume of `dims` voxels placed by `latticeToPatient`, convolved from `scan`.
  Capper(std::shared_ptr<const ScalarVolume> scan, const IVec3 &dims,
         const glm::dmat4 &latticeToPatient, const Clipping &clipping);

  /// Where `ray` (voxel coordinates of the volume, PixelRay) enters the kept region through a
  /// clip plane, inside the volume's lattice and the scan: none where it enters through the
  /// lattice's boundary, where no plane keeps it out, or where nothing is kept.
  [[nodiscard]] std::optional<CapHit> at(const PixelRay &ray) const;

  /// The grey level (0 … 1) of `value` under the clipping's window.
  [[nodiscard]] float grey(float value) const;

  /// The layer of a frame whose pixel (x, y) has the ray pixelRay(vm, x, y, width, height):
  /// value and distance per pixel, rows from the top, NaN where there is no cut face.
  void layer(const ViewMatrices &vm, int width, int height, std::vector<float> &value,
             std::vector<float> &distance) const;

private:
  std::shared_ptr<const ScalarVolume> m_scan;
  glm::dvec3 m_dims{0.0};
  glm::dmat4 m_latticeToScan{1.0};
  std::vector<Eigen::Vector4d> m_clip;
  double m_width = 400.0, m_level = 40.0;
};

} // namespace btv
