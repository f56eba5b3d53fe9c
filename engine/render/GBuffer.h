#pragma once
/// @file GBuffer.h
/// @brief The G-buffer of the isosurface passes and the deferred shading pass (pass 3) that
/// composites it. Per isosurface slot: the eye-space normal (w = 1 marks a hit) and a distance
/// that orders hits along the pixel's ray, over its own depth buffer; then one colour target.
/// The renderer's ray pass and the marching-cubes mesh pass (MeshRenderer) write the same
/// G-buffer, so both are shaded alike (shaders/shade.frag). Private to engine/render.
///
/// Usage (a current OpenGL 4.3 context):
/// @code
///   auto gb = GBuffer::create();
///   gb.value()->ensure(w, h);
///   for (int k = 0; k < n; ++k) { gb.value()->beginSurface(k); /* draw surface k */ }
///   gb.value()->shade(surfaces, background, phong);
///   gb.value()->readColor(rgba.data());
/// @endcode

#include "core/Result.h"
#include "render/Renderer.h"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <vector>

namespace btv {

class GBuffer {
public:
  /// Compiles the shading program.
  static Result<std::unique_ptr<GBuffer>> create();
  ~GBuffer();
  GBuffer(const GBuffer &) = delete;
  GBuffer &operator=(const GBuffer &) = delete;

  /// Allocates the targets for width x height (nothing to do when they already have that size).
  void ensure(int width, int height);
  [[nodiscard]] bool allocated() const;
  /// Binds slot k's framebuffer and clears it: normal 0, distance NaN, depth 1.
  void beginSurface(int k);
  /// Binds slot k's framebuffer as it is, to draw more of the surface it holds (each slot keeps
  /// its own depth, so any slot can be continued after others were drawn).
  void continueSurface(int k);
  /// Composites slots 0 .. surfaces.size() - 1 front to back with each surface's colour and
  /// opacity, under Gooch or Phong lighting, into the colour target, and leaves it bound. With
  /// an `underlay` texture, it shows where no surface is hit instead of the background.
  void shade(const std::vector<IsoSurface> &surfaces, const Eigen::Vector4f &background, bool phong,
             unsigned underlay = 0);
  /// The cut faces of the next shade() (Capper::layer): per pixel of the targets' size, rows
  /// from the top, the scan's value where the ray enters through a clip plane and that entry's
  /// distance (NaN: none); `width` and `level` grey them. A surface whose isovalue the value
  /// reaches shows it there, flat, instead of its hit.
  void setCaps(const std::vector<float> &value, const std::vector<float> &distance, float width,
               float level);
  /// No cut faces in the next shade().
  void clearCaps();
  /// Binds the colour target as the framebuffer.
  void bindColor() const;
  /// Reads the shaded colour target, RGBA8 rows from the top, into `out` (width x height x 4).
  /// The one readback of both renderers.
  void readColor(std::uint8_t *out) const;
  /// Copies the shaded colour target into a new texture (linear filtering, rows from the
  /// bottom) and returns it with a fence that signals when the copy is done (see
  /// RenderedImage::texture). The commands are flushed, so that another context of the share
  /// group can wait for the fence.
  void copyColor(unsigned &texture, void *&fence) const;
  /// Reads slot k's distance, rows from the top, into `out` (width x height floats).
  void readDistance(int k, float *out) const;

private:
  GBuffer() = default;
  struct Gl;
  std::unique_ptr<Gl> m_gl;
};

} // namespace btv
