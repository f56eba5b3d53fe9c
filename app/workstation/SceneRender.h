#pragma once
/// @file SceneRender.h
/// @brief Turning a view's configuration into renderer options and images, and writing PNG
/// screenshots with their metadata. Shared by the window, the offscreen export and batch mode.

#include "ViewConfig.h"

#include "core/Progress.h"
#include "render/CpuRayCaster.h"
#include "render/Renderer.h"

#include <QImage>
#include <QString>

#include <functional>
#include <map>

namespace btv {
class MeshRenderer;
} // namespace btv

namespace btview {

/// @brief Renders views with an existing btv::Renderer (whose context is current) and describes
/// them in PNG text chunks.
///
/// Usage:
/// @code
///   auto img = SceneRender::render(renderer, camera, config, 1024, 1024, background);
///   QImage png = img.value();
///   SceneRender::setMetadata(png, Compositor::metadata(scanName, config, camera));
///   png.save("view.png");
/// @endcode
/// @brief A frame left on the GPU for a view to draw (btv::RenderOptions::toTexture): a texture
/// of the share group and the fence that signals its completion. No texture when no surface is
/// visible: the view shows its background.
struct GpuFrame {
  unsigned texture = 0;
  void *fence = nullptr;
  int width = 0, height = 0;
  /// The fraction of the surfaces drawn: below 1 for a frame still being refined (or one
  /// stopped before it was complete, which has no texture).
  double refined = 1.0;
};

/// @brief How a slow exact frame shows itself while it is drawn (btv::RenderOptions::onRefine).
struct Refinement {
  /// Receives each partial frame (owning its texture); returns false to stop the frame.
  std::function<bool(GpuFrame partial)> onPartial;
  unsigned underlay = 0;      ///< the preview the partial frames show where nothing is drawn yet
  double everyMs = 1000.0;    ///< about how often a partial frame comes
  std::size_t firstChunk = 0; ///< btv::RenderOptions::refineFirstChunk
  /// btv::RenderOptions::continueFrame: draw only what was appended since the renderer's last
  /// frame, when that frame had the same view.
  bool continueFrame = false;
  /// btv::RenderOptions::partialVolume: bricks still arrive, the underlay shows through where
  /// nothing is drawn yet (without `onPartial` too).
  bool partialVolume = false;
  /// btv::RenderOptions::pass: the view's pass on the GPU renderer.
  int pass = 0;
};

class SceneRender {
public:
  /// The error message of a tiled render that was cancelled.
  static constexpr const char *kCancelled = "screenshot: cancelled";

  /// The one translation of a view's settings into a frame's options: its visible surfaces,
  /// lighting and clipping (ViewSettings::applyTo), the size and the background.
  static btv::RenderOptions options(const ViewConfig &config, int width, int height,
                                    const QColor &background);
  /// The frame a view with `config` and `camera` shows at that size on that background: what
  /// every "same frame" comparison of the workstation compares.
  static btv::FrameSpec frame(const btv::Camera &camera, const ViewConfig &config, int width,
                              int height, const QColor &background) {
    return btv::FrameSpec::of(camera, options(config, width, height, background));
  }

  /// Renders the visible surfaces of `config` with either backend (btv::FrameRenderer: the
  /// GPU's passes or the CPU ray caster, the same image); with none visible the image is the
  /// background. `survivors`, when given, receives the renderer's solved tetrahedra per surface.
  /// With a `tile`, only that part of the width x height image is rendered (and returned).
  /// `cancel` stops a backend that can stop midway (the CPU, between rows). `pass` is the view's
  /// pass on the GPU renderer (btv::RenderOptions::pass).
  static btv::Result<QImage> render(btv::FrameRenderer &renderer, const btv::Camera &camera,
                                    const ViewConfig &config, int width, int height,
                                    const QColor &background,
                                    std::vector<std::size_t> *survivors = nullptr,
                                    const btv::PixelRect &tile = {},
                                    const btv::CancelToken *cancel = nullptr, int pass = 0);

  /// Renders like render(), in tiles of at most `maxTile` pixels a side when the image is larger
  /// (the G-buffers stay bounded whatever its size). Reports the fraction of tiles done to
  /// `progress` and stops between tiles when it is cancelled.
  static btv::Result<QImage> renderTiled(btv::FrameRenderer &renderer, const btv::Camera &camera,
                                         const ViewConfig &config, int width, int height,
                                         const QColor &background, int maxTile,
                                         std::vector<std::size_t> *survivors = nullptr,
                                         const btv::ProgressSink &progress = {}, int pass = 0);

  /// Renders the visible surfaces of `config` from the meshes in `meshes` (slot k holds surface
  /// k, in the scan's lattice coordinates), in the same framing and shading as a BT view of
  /// `volume`.
  static btv::Result<QImage> renderMesh(btv::MeshRenderer &meshes, const btv::BTVolume &volume,
                                        const btv::Camera &camera, const ViewConfig &config,
                                        int width, int height, const QColor &background);

  /// Renders like render() (one tile) or renderMesh() (with `meshes`), leaving the image in a
  /// texture: the interactive views' path, with no readback.
  static btv::Result<GpuFrame> renderToTexture(btv::Renderer &renderer, const btv::Camera &camera,
                                               const ViewConfig &config, int width, int height,
                                               const QColor &background,
                                               std::vector<std::size_t> *survivors = nullptr,
                                               const Refinement *refine = nullptr);
  static btv::Result<GpuFrame> renderMeshToTexture(btv::MeshRenderer &meshes,
                                                   const btv::BTVolume &volume,
                                                   const btv::Camera &camera,
                                                   const ViewConfig &config, int width, int height,
                                                   const QColor &background);

  /// The CPU backend's frame moved into a texture of the current context, as renderToTexture
  /// leaves the GPU's. With `refine`, progressive: a quarter-resolution frame first, then bands
  /// of full-resolution rows about every refine->everyMs, each complete with every surface.
  static btv::Result<GpuFrame> renderCpuToTexture(const btv::CpuRayCaster &caster,
                                                  const btv::Camera &camera,
                                                  const ViewConfig &config, int width, int height,
                                                  const QColor &background,
                                                  std::vector<std::size_t> *survivors = nullptr,
                                                  const Refinement *refine = nullptr);

  /// The renderer's RGBA rows (top-down, straight alpha) as a QImage that owns its pixels.
  static QImage toImage(const btv::RenderedImage &image);
  /// Rows of width x height RGBA pixels (top-down) as a QImage that owns its pixels.
  static QImage toImage(int width, int height, const std::vector<std::uint8_t> &rgba);

  static void setMetadata(QImage &image, const std::map<QString, QString> &text);
};

} // namespace btview
