#pragma once
/// @file MeshRenderer.h
/// @brief Draws triangle meshes (the marching-cubes reference) in the BT renderer's style.

#include "core/Result.h"
#include "render/Renderer.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace btv {

/// @brief Renders up to four triangle meshes, one per isosurface, through the same deferred
/// pass as Renderer: each mesh writes its first hit (eye-space normal and depth) into its
/// own G-buffer, and the engine's own shade.frag composites the hits front to back with the same
/// Gooch or Phong lighting. A marching-cubes view and a BT view therefore differ only in their
/// geometry. Needs a current OpenGL 4.3 core context.
///
/// Usage:
/// @code
///   auto r = MeshRenderer::create();
///   r.value()->setMesh(0, MeshRenderer::Mesh{positions, normals, indices});
///   auto img = r.value()->render(matrices, offset, surfaces, 256, 256, background, false);
/// @endcode
class MeshRenderer {
public:
  /// Positions in scan lattice coordinates, normals in lattice units, triangles as indices.
  struct Mesh {
    std::vector<float> positions, normals;
    std::vector<std::uint32_t> indices;
    [[nodiscard]] std::size_t triangles() const { return indices.size() / 3; }
  };

  static Result<std::unique_ptr<MeshRenderer>> create();
  ~MeshRenderer();
  MeshRenderer(const MeshRenderer &) = delete;
  MeshRenderer &operator=(const MeshRenderer &) = delete;

  void setMesh(int slot, const Mesh &mesh);
  /// Renders slots 0..surfaces.size()-1. `matrices` are the BT volume's (viewMatrices), so
  /// positions are shifted by -latticeOffset into its voxel coordinates first. The image has
  /// RGBA rows from the top; `distance` and `survivors` stay empty. With `toTexture` the image
  /// is left in a texture instead (see RenderOptions::toTexture). `clip`: the half-spaces of
  /// voxel coordinates that stay (Clipping::latticeHalfSpaces); triangles are cut at them.
  Result<RenderedImage> render(const ViewMatrices &matrices, const Eigen::Vector3f &latticeOffset,
                               const std::vector<IsoSurface> &surfaces, int width, int height,
                               const Eigen::Vector4f &background, bool phong,
                               bool toTexture = false,
                               const std::vector<Eigen::Vector4d> &clip = {});
  [[nodiscard]] std::uint64_t gpuBytes() const;

private:
  MeshRenderer() = default;
  struct Gl;
  std::unique_ptr<Gl> m_gl;
};

} // namespace btv
