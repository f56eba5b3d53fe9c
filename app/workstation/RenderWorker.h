#pragma once
/// @file RenderWorker.h
/// @brief The window's render thread. It owns an OpenGL context in the views' share group, one
/// btv::Renderer and upload per volume shown (whichever views show it) and the marching-cubes
/// btv::MeshRenderer, so that uploads, cull passes and frames, however slow the GPU, never block
/// the GUI thread. Frames stay on the GPU: each is a texture that the view's QOpenGLWidget draws.

#include "SceneRender.h"
#include "Threads.h"
#include "ViewConfig.h"

#include "core/BTVolume.h"
#include "core/Progress.h"
#include "core/ScalarVolume.h"
#include "render/Renderer.h"
#include "scene/BrickStream.h"

#include <QColor>
#include <QImage>
#include <QMetaType>
#include <QObject>
#include <QSet>
#include <QString>
#include <QThread>

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

class QOffscreenSurface;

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
  int client = 0; ///< the view it is for (RenderWorker::addClient)
  FrameIdentity identity;
  /// The volume and scan, shared: the render thread keeps one upload per volume, whichever
  /// views show it, for as long as one of them does.
  std::shared_ptr<const btv::BTVolume> volume;
  std::shared_ptr<const btv::ScalarVolume> scan; ///< for the marching-cubes reference
  btv::ViewState view;                           ///< the settings and the camera to render with
  /// How the volume is uploaded (the window's pruning): a change uploads it again.
  btv::UploadOptions upload;
  int width = 1, height = 1;
  QColor background{0, 0, 0};
  /// Images larger than this many pixels a side are rendered in tiles (bounded G-buffers).
  int maxTile = 2048;
  double scale = 1.0; ///< the frame's resolution relative to its view (reduced while dragging)
  std::uint64_t serial = 0;
  /// An interactive preview: the flying-edges mesh of the scan at the same isovalues instead of
  /// the exact ray-cast (drawn while a drag outpaces the exact frames).
  bool proxy = false;
  /// A new scan or filter on a slow view: the preview first, at once, then the exact frame in
  /// the same turn (unless the view has queued a newer frame meanwhile).
  bool previewFirst = false;
  /// Screenshots: the fraction of tiles rendered so far, and a token that stops between tiles.
  std::shared_ptr<std::atomic<double>> progress;
  std::shared_ptr<btv::CancelToken> cancel;
};

/// @brief A rendered frame (or why there is none).
struct FrameResult {
  int client = 0;
  FrameIdentity identity; ///< what the frame shows, copied from its request
  /// The settings and the pose it was rendered with (the orientation letters follow the pose).
  btv::ViewState view;
  bool proxy = false;
  bool exactFollows = false; ///< a preview or partial frame whose exact frame is being rendered
  /// The fraction of the exact frame's surfaces drawn (below 1: a partial frame, refined further
  /// by the frames that follow it).
  double refined = 1.0;
  /// A preview standing in for isovalues the volume has no bricks for (converted, if at all,
  /// by the window).
  bool awaitingBricks = false;
  std::uint64_t serial = 0;
  double scale = 1.0;
  bool ok = false;
  /// The image, on the GPU (interactive frames; owned by whoever receives the result: the view
  /// draws it, then releases it in its context, or hands it back with RenderWorker::discard).
  GpuFrame frame;
  QImage image; ///< screenshots (RenderWorker::renderAndWait) read the image back instead
  QString error;
  /// For the log, once: how the frame was drawn where that was not the asked way (the GPU
  /// refused the volume and the CPU ray caster drew it).
  QString note;
  std::vector<std::size_t> survivors; ///< surviving tetrahedra (or triangles) per surface
  double milliseconds = 0.0;          ///< render time on the render thread
};

/// @brief The exact point of a surface under a pixel of a view (RenderWorker::pick).
struct PickResult {
  bool hit = false;
  Eigen::Vector3d patient = Eigen::Vector3d::Zero(); ///< the point, patient coordinates (LPS, mm)
  Eigen::Vector3d lattice = Eigen::Vector3d::Zero(); ///< the same, the volume's voxel coordinates
  int surface = -1;                                  ///< the view's surface slot it lies on
  float value = 0.0f;                                ///< that surface's isovalue
  QString error; ///< why there is no answer (not a miss: a miss has no error)
};

/// @brief Renders the frames of all views on one thread, in one OpenGL context of the
/// application's share group (Qt::AA_ShareOpenGLContexts), so that the views draw its textures.
///
/// Only the newest frame of each view counts: a frame submitted while another of the same view
/// waits replaces it, so a fast drag on a slow GPU renders the latest camera rather than a
/// backlog. Views take turns. Results arrive in the GUI thread through frameReady().
///
/// A volume is uploaded once, whichever views show it, and freed when no view shows it any more
/// (or the views that did were hidden: release()).
///
/// Usage:
/// @code
///   auto *worker = new RenderWorker(window);        // before any view is shown
///   const int client = worker->addClient();
///   connect(worker, &RenderWorker::frameReady, view, &View::onFrame); // filters by client
///   worker->submit(request);                        // request.client = client; returns at once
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

  /// A new view: the id its requests carry.
  int addClient();
  /// A view goes: its queued frame is dropped, what only it showed is freed, and frames still
  /// on their way to it are discarded.
  void removeClient(int client);

  /// Queues a frame, replacing one of the same view that has not started yet.
  void submit(FrameRequest request);
  /// Renders a frame after the queued ones and waits for it, reading it back (screenshots).
  /// Meanwhile `poll`, when given, is called every few milliseconds with the fraction done: it
  /// processes events and returns false to cancel. Without it, events other than user input
  /// are processed, so that the window keeps painting.
  btv::Result<QImage> renderAndWait(FrameRequest request,
                                    const std::function<bool(double)> &poll = {});
  /// The view is hidden: what only it showed leaves the GPU; its next frame uploads again.
  void release(int client);
  /// Deletes a frame's texture on the render thread (a view that never drew it).
  void discard(const GpuFrame &frame);
  /// The exact first hit of the ray of `pixel` (device pixels from the top left of a
  /// `width` x `height` frame) with the visible surfaces of `view`, whichever backend draws: the
  /// CPU ray caster's root of the cubic (btv::CpuRayCaster::firstHits), on the render thread
  /// with the ranges it keeps per volume. The hit is the nearest opaque surface's where the ray
  /// meets one, else the nearest translucent one's (what the user sees through a veil of skin).
  /// An on-demand volume answers for the isovalues its bricks cover. `done` runs on the GUI
  /// thread.
  void pick(std::shared_ptr<const btv::BTVolume> volume, const btv::ViewState &view, int width,
            int height, QPoint pixel, std::function<void(const PickResult &)> done);
  /// The context's GL_VERSION and GL_RENDERER, once created (empty before; thread-safe).
  [[nodiscard]] QString glDescription() const;
  /// True when the context renders in software (Mesa llvmpipe or softpipe, SwiftShader): exact
  /// frames of clinical scans then take seconds. False while unknown.
  [[nodiscard]] bool softwareRendering() const;
  /// True while a frame of `client` is queued, being rendered, or on its way to the view.
  [[nodiscard]] bool busy(int client) const;
  /// The most weight bytes one upload can hold on this context's GPU (0 until the context
  /// exists; see btv::weightCapacityBytes).
  [[nodiscard]] std::uint64_t weightCapacity() const { return m_weightCapacity.load(); }
  /// Bytes of GPU buffers the render thread holds, each upload counted once.
  [[nodiscard]] std::uint64_t gpuBytes() const;
  /// Bytes of GPU buffers of what `client` shows (shared with the views that show the same).
  [[nodiscard]] std::uint64_t gpuBytes(int client) const;
  /// About how often a slow exact frame shows how far it has come (FrameResult::refined; 1 s by
  /// default). Exact frames expected to take longer than this show their preview first and
  /// refine over it. `firstChunk`: the survivors ray-cast before the first partial frame (0:
  /// about 100 ms' worth, as measured).
  void setRefineInterval(double milliseconds, std::size_t firstChunk = 0) {
    m_refineEveryMs = milliseconds;
    m_refineFirstChunk = firstChunk;
  }
  /// Who draws the exact frames: the GPU's three passes, the CPU ray caster (btv::CpuRayCaster,
  /// which reads the volume in memory and uploads nothing), or the CPU where the context is a
  /// software renderer (Auto, resolved once the context exists). Frames asked for from now on
  /// follow it; previews and the marching-cubes views stay on the GPU.
  enum class Backend { Gl, Cpu, Auto };
  /// Auto (the default): the CPU ray caster where the GL context is a software renderer.
  void setBackend(Backend backend);
  /// "gl", "cpu", "auto"
  static QString backendName(Backend backend);
  /// The backend `name` names (backendName), or none.
  static std::optional<Backend> parseBackend(const QString &name);
  /// Blocks until the render thread has made its context, so that cpuBackend() is resolved
  /// for Auto (conversions are planned for the backend that draws them).
  void waitForContext();
  [[nodiscard]] Backend backend() const { return m_backend.load(); }
  /// Whether exact frames come from the CPU backend now (Auto resolved).
  [[nodiscard]] bool cpuBackend() const;
  /// A slowed renderer, for tests whose claims are about slow frames: every complete exact frame
  /// into a view takes at least `milliseconds` (the render thread waits out the rest), whatever
  /// the GPU's speed. 0, the default: frames take what they take.
  void setMinimumExactMs(double milliseconds);
  /// An on-demand conversion streams its bricks to `placeholder`, the volume the views show
  /// while it converts: the render thread appends them as they come, and the views that show
  /// it draw the bricks arrived so far exactly, over the preview (streamAdvanced).
  void attachStream(std::shared_ptr<const btv::BTVolume> placeholder,
                    std::shared_ptr<btv::BrickStream> stream);
  /// The stream's conversion is done: `finished` takes over its upload, with the bricks no slab
  /// sent appended from it, so that it is not uploaded again. With `finished` null (cancelled,
  /// failed) the stream and its upload are dropped. The placeholder lives until then, whoever
  /// else lets it go.
  void endStream(const std::shared_ptr<btv::BrickStream> &stream,
                 std::shared_ptr<const btv::BTVolume> finished);
  /// Volumes uploaded so far (a second view of the same volume adds none).
  [[nodiscard]] std::uint64_t uploads() const { return m_uploads.load(); }
  /// Cull passes of the uploads held now: views of one volume share its culls, so a view that
  /// shows an isovalue another view shows runs none.
  [[nodiscard]] std::uint64_t cullPasses() const { return m_cullPasses.load(); }

signals:
  void frameReady(const btview::FrameResult &result);
  /// Bricks of a stream (attachStream) reached the GPU: views showing `volume` render again.
  void streamAdvanced(const btv::BTVolume *volume);
  /// The context could not be created or the renderer not compiled.
  void failed(const QString &message);

private:
  class Engine; // lives on the render thread
  void renderNext();
  /// On the render thread: appends the bricks that arrived, then tells the views.
  void drainStreams();
  /// A stream's start (attachStream) or end (endStream), queued under m_mutex with the frames
  /// so that a frame asked for after it is drawn after it.
  struct StreamEvent {
    std::shared_ptr<btv::BrickStream> stream;
    std::shared_ptr<const btv::BTVolume> placeholder, finished;
    bool end = false;
  };
  void queueStreamEvent(StreamEvent event);
  /// On the render thread: attaches the streams begun, hands the ended ones' uploads over.
  void handleStreamEvents(std::vector<StreamEvent> due);
  /// Hands a frame to the GUI thread (its view's, or discarded when the view is gone).
  /// `last`: the request's last result (a preview-first request delivers two).
  void deliver(FrameResult result, bool last);
  /// Delivers a partial frame of `q` (its image so far, `refined` of it drawn).
  void deliverPartial(const FrameRequest &q, const GpuFrame &partial, double refined,
                      double milliseconds);
  /// A frame of `client` stopped for a newer one, nothing of it delivered last.
  void stoppedUnseen(int client);
  /// On the render thread, between the parts of a frame: notes the GPU state and says whether
  /// the view has queued a newer frame (the one in hand is then superseded).
  bool newerQueued(int client);
  /// Whether the view of `q` has queued a frame of something else than `q` asks for (another
  /// camera, size, surface or volume): a streamed frame goes on for one that asks only for the
  /// bricks arrived since.
  bool newerQueuedElsewhere(const FrameRequest &q);
  /// A request of `client` has given its last result (delivered, or stopped unseen); with
  /// m_mutex held.
  void lastResultIn(int client);
  void schedule();     // with m_mutex held
  void noteGpuState(); // on the render thread, with m_mutex held

  QThread m_thread;
  threads::Mailbox *m_context = nullptr; ///< the render thread's work (lives there)
  threads::Mailbox m_inbox;              ///< frames and errors back to the GUI thread
  std::unique_ptr<Engine> m_engine;
  std::unique_ptr<QOffscreenSurface> m_surface; ///< made on the GUI thread, current on the other
  mutable std::mutex m_mutex;
  std::map<int, FrameRequest> m_pending;   ///< the newest frame per view
  std::vector<int> m_turns;                ///< views with a pending frame, oldest first
  std::vector<StreamEvent> m_streamEvents; ///< stream events the render thread has not seen
  bool m_scheduled = false;
  std::map<int, int> m_inFlight; ///< per view: requests taken whose last result is not yet in
  QString m_glDescription;
  std::map<int, std::uint64_t> m_clientBytes;
  std::uint64_t m_totalBytes = 0;
  QSet<int> m_clients; ///< GUI thread only
  /// GUI thread only: each attached stream's placeholder, kept until endStream has reached the
  /// render thread (the views drop it as the finished volume replaces it, before that).
  std::map<const btv::BrickStream *, std::shared_ptr<const btv::BTVolume>> m_streamPlaceholders;
  int m_nextClient = 1;
  std::atomic<std::uint64_t> m_weightCapacity{0};
  std::atomic<std::uint64_t> m_uploads{0};
  std::atomic<std::uint64_t> m_cullPasses{0};
  std::atomic<double> m_refineEveryMs{1000.0};
  std::atomic<Backend> m_backend{Backend::Auto};
  std::atomic<bool> m_contextMade{false}; ///< the render thread's start has run
  std::atomic<std::size_t> m_refineFirstChunk{0};
};

} // namespace btview

Q_DECLARE_METATYPE(btview::FrameResult)
