#pragma once
/// @file RenderWorker.h
/// @brief A view's render thread. It owns a headless OpenGL context, the view's btv::Renderer
/// (or marching-cubes btv::MeshRenderer) and their uploads, so that uploads, cull passes and
/// frames, however slow the GPU, never block the GUI thread.

#include "Threads.h"
#include "ViewConfig.h"

#include "core/BTVolume.h"
#include "core/Progress.h"
#include "core/ScalarVolume.h"
#include "render/Renderer.h"

#include <QColor>
#include <QImage>
#include <QMetaType>
#include <QObject>
#include <QString>
#include <QThread>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace btview {

/// @brief What a frame shows: the scan, the converted volume and the filter it was rendered
/// from. A view draws a frame only when its identity is the one the view names now (see
/// ViewWidget::matches), so a frame of a previous scan can never be shown under a new one.
struct FrameIdentity {
  std::uint64_t scanId = 0;           ///< the window's serial of the loaded scan (0: none)
  QString scanName;                   ///< as the window names it (drawn on the view with the frame)
  std::uint64_t volumeGeneration = 0; ///< the view's generation of the volume it shows
  FilterChoice choice;
  bool marchingCubes = false;
  bool operator==(const FrameIdentity &) const = default;
};

/// @brief One frame to render: everything the render thread needs, copied (the volumes are
/// shared and immutable).
struct FrameRequest {
  FrameIdentity identity;
  std::shared_ptr<const btv::BTVolume> volume;
  /// Generations rather than pointers identify what the GPU holds: a freed volume's address can
  /// come back for the next one.
  std::uint64_t volumeGeneration = 0;
  std::shared_ptr<const btv::ScalarVolume> scan; ///< for the marching-cubes reference
  std::uint64_t scanGeneration = 0;
  ViewConfig config;
  btv::Camera camera;
  int width = 1, height = 1;
  QColor background{0, 0, 0};
  /// Images larger than this many pixels a side are rendered in tiles (bounded G-buffers).
  int maxTile = 2048;
  double scale = 1.0; ///< the frame's resolution relative to its view (reduced while dragging)
  std::uint64_t serial = 0;
  /// An interactive preview: the flying-edges mesh of the scan at the same isovalues instead of
  /// the exact ray-cast (drawn while a drag outpaces the exact frames).
  bool proxy = false;
  /// Screenshots: the fraction of tiles rendered so far, and a token that stops between tiles.
  std::shared_ptr<std::atomic<double>> progress;
  std::shared_ptr<btv::CancelToken> cancel;
};

/// @brief A rendered frame (or why there is none).
struct FrameResult {
  FrameIdentity identity; ///< what the frame shows, copied from its request
  btv::Camera camera;     ///< the pose it was rendered in (the orientation letters follow it)
  ViewConfig config;      ///< the surfaces it was rendered with
  bool proxy = false;
  std::uint64_t serial = 0;
  double scale = 1.0;
  QImage image; ///< null when rendering failed
  QString error;
  std::vector<std::size_t> survivors; ///< surviving tetrahedra (or triangles) per surface
  double milliseconds = 0.0;          ///< render time on the render thread
  std::uint64_t gpuBytes = 0;
};

/// @brief Renders frames on a thread of its own.
///
/// Only the newest frame counts: a frame submitted while another waits replaces it, so a fast
/// drag on a slow GPU renders the latest camera rather than a backlog. Results arrive in the
/// GUI thread through frameReady().
///
/// Usage:
/// @code
///   auto *worker = new RenderWorker(this);
///   connect(worker, &RenderWorker::frameReady, this, &View::onFrame);
///   worker->submit(request);                       // returns at once
///   btv::Result<QImage> shot = worker->renderAndWait(big); // screenshots
/// @endcode
class RenderWorker : public QObject {
  Q_OBJECT

public:
  explicit RenderWorker(QObject *parent = nullptr);
  /// Frees the GL objects and the context on the render thread, then stops it (waiting for a
  /// frame in progress).
  ~RenderWorker() override;
  RenderWorker(const RenderWorker &) = delete;
  RenderWorker &operator=(const RenderWorker &) = delete;

  /// Queues a frame, replacing one that has not started yet.
  void submit(FrameRequest request);
  /// Renders a frame after the queued ones and waits for it (screenshots). Meanwhile `poll`, when
  /// given, is called every few milliseconds with the fraction done: it processes events and
  /// returns false to cancel. Without it, events other than user input are processed, so that
  /// the window keeps painting.
  btv::Result<QImage> renderAndWait(FrameRequest request,
                                    const std::function<bool(double)> &poll = {});
  /// Frees the GPU buffers (for a hidden view); the next frame uploads again.
  void release();
  /// The context's GL_VERSION and GL_RENDERER, once created (empty before; thread-safe).
  [[nodiscard]] QString glDescription() const;
  /// True while a frame is queued or being rendered.
  [[nodiscard]] bool busy() const;
  /// The most weight bytes one upload can hold on this context's GPU (0 until the context
  /// exists; see btv::weightCapacityBytes).
  [[nodiscard]] std::uint64_t weightCapacity() const { return m_weightCapacity.load(); }
  /// Bytes of GPU buffers the render thread holds (after its last frame or release).
  [[nodiscard]] std::uint64_t gpuBytes() const { return m_gpuBytes.load(); }

signals:
  void frameReady(const btview::FrameResult &result);
  /// The context could not be created or the renderer not compiled.
  void failed(const QString &message);

private:
  class Engine; // lives on the render thread
  void renderPending();

  QThread m_thread;
  threads::Mailbox *m_context = nullptr; ///< the render thread's work (lives there)
  threads::Mailbox m_inbox;              ///< frames and errors back to the GUI thread
  std::unique_ptr<Engine> m_engine;
  mutable std::mutex m_mutex;
  std::optional<FrameRequest> m_pending;
  bool m_scheduled = false, m_rendering = false;
  QString m_glDescription;
  std::atomic<std::uint64_t> m_gpuBytes{0};
  std::atomic<std::uint64_t> m_weightCapacity{0};
};

} // namespace btview

Q_DECLARE_METATYPE(btview::FrameResult)
