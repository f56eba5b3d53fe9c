#pragma once
/// @file MarchingCubes.h
/// @brief The marching-cubes reference: VTK's vtkFlyingEdges3D on the scan's own samples.

#include "render/MeshRenderer.h"

#include "core/ScalarVolume.h"
#include "render/Renderer.h"

#include <array>
#include <memory>
#include <vector>

namespace btview {

/// @brief Extracts the isosurface of the trilinear interpolation of a scan's samples, as
/// conventional viewers show it, so that a view can compare it with the BT volume's exact
/// surface of the same scan and isovalue.
///
/// Usage:
/// @code
///   btv::MeshRenderer::Mesh m = MarchingCubes::extract(scan, 300.0f);
///   renderer->setMesh(0, m);
/// @endcode
class MarchingCubes {
public:
  /// Positions in lattice coordinates (sample (i,j,k) at (i,j,k)), unit normals along the
  /// gradient in lattice units. Empty when the isovalue is outside the data.
  static btv::MeshRenderer::Mesh extract(const btv::ScalarVolume &scan, float isovalue);
};

/// @brief A scan's marching-cubes meshes on the GPU, one slot per isosurface, kept between
/// frames: only a surface whose isovalue changed is extracted again. Used by the render
/// thread (the reference views and the previews) and by batch mode alike. Its context must be
/// current.
///
/// Usage:
/// @code
///   ScanMeshes meshes;
///   auto triangles = meshes.prepare(scan, config.renderSurfaces());
///   if (triangles) SceneRender::renderMesh(meshes.renderer(), volume, camera, config, w, h, bg);
/// @endcode
class ScanMeshes {
public:
  /// Makes the meshes of `surfaces` of `scan` resident; returns each one's triangle count.
  btv::Result<std::vector<std::size_t>>
  prepare(const std::shared_ptr<const btv::ScalarVolume> &scan,
          const std::vector<btv::IsoSurface> &surfaces);
  /// The renderer holding the meshes (after a successful prepare()).
  [[nodiscard]] btv::MeshRenderer &renderer() { return *m_renderer; }
  /// Frees the meshes (and the renderer).
  void reset();
  /// Whether meshes are held, and of a scan that is still alive.
  [[nodiscard]] bool holds() const { return m_renderer && !m_scan.expired(); }
  [[nodiscard]] bool empty() const { return !m_renderer; }
  [[nodiscard]] std::uint64_t gpuBytes() const { return m_renderer ? m_renderer->gpuBytes() : 0; }

private:
  std::unique_ptr<btv::MeshRenderer> m_renderer;
  std::weak_ptr<const btv::ScalarVolume> m_scan;
  std::array<float, btv::kMaxSurfaces> m_iso{};
  std::array<std::size_t, btv::kMaxSurfaces> m_triangles{};
  int m_slots = 0; ///< slots holding meshes of m_iso
};

} // namespace btview
