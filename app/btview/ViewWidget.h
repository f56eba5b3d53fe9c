#pragma once
/// @file ViewWidget.h
/// @brief One 3D view, a QOpenGLWidget: draws the textures that the window's render thread
/// (RenderWorker) renders, with mouse camera control and the orientation overlay.

#include "FramePacing.h"
#include "RenderWorker.h"
#include "SceneOverlay.h"
#include "Session.h"
#include "ViewConfig.h"
#include "WorkstationModel.h"

#include "core/BTVolume.h"
#include "core/ScalarVolume.h"
#include "render/FramePresenter.h"
#include "render/Renderer.h"

#include <QImage>
#include <QOpenGLWidget>
#include <QPoint>
#include <QPointer>
#include <QTimer>

#include <memory>
#include <optional>
#include <vector>

namespace btview {

/// @brief Shows a BT volume's isosurfaces (or the marching-cubes reference), rendered on the
/// window's render thread (RenderWorker) into textures of the application's OpenGL share group,
/// which paintGL() draws under the overlay: no frame is read back to the CPU. The GUI thread
/// never waits for the GPU: a new camera, configuration or size queues a frame, and the last
/// frame of the same scan and filter stays on screen until the new one arrives. Every frame
/// carries the identity of what it was rendered from (FrameIdentity); the view draws it only
/// while that is what the view names, so after a new scan or filter the previous one's frames
/// are never shown: the view says "Rendering…" until its own frame arrives. While a drag
/// outpaces the exact frames (over 100 ms each) the view draws a marked preview, the
/// flying-edges mesh of the scan, and the exact frame once the drag settles. The orientation
/// letters always follow the pose of the frame on screen. Moving an isovalue reruns the cull pass
/// for that surface only (the renderer caches the others). Views of the same volume share its
/// upload.
///
/// Mouse: left drag rotates, right or middle drag (or Shift + left) pans, the wheel zooms,
/// a double click resets the camera.
///
/// Usage:
/// @code
///   auto *view = new ViewWidget(renderWorker, session.viewState(0), session.content(0), parent);
///   view->setContent({volume, scan, scanId, name, choice}, config, true);
///   QImage big = view->renderOffscreen(4096, 4096, Qt::transparent).value();
/// @endcode
class ViewWidget : public QOpenGLWidget {
  Q_OBJECT

public:
  /// Draws `state` and `content` (a Session's view, which must outlive the widget) through
  /// `worker`.
  ViewWidget(RenderWorker *worker, btv::ViewState &state, ViewContent &content,
             QWidget *parent = nullptr);
  /// Before the QApplication exists: OpenGL 4.3 core for every context, and one share group
  /// (Qt::AA_ShareOpenGLContexts), so that the views draw the render thread's textures.
  static void configureOpenGl();
  ~ViewWidget() override;

  /// Shows `content` with `config` in one step (a null volume clears the view). `resetCamera`
  /// frames it from the current standard view. Frames of anything else are dropped from now on.
  /// `continues`: the volume is the finished one of the placeholder shown, of the same scan and
  /// filter, which took the placeholder's streamed upload over: the image stays, the
  /// placeholder's frames still on their way are shown (they are of the same content), and a
  /// frame of the same camera drawn again whole shows no partial image less complete than it.
  void setContent(ViewContent content, const ViewConfig &config, bool resetCamera,
                  bool continues = false);
  [[nodiscard]] const ViewContent &content() const { return m_content; }
  [[nodiscard]] const std::shared_ptr<const btv::BTVolume> &volume() const {
    return m_content.volume;
  }
  void setConfig(const ViewConfig &config);
  /// Draws what changed in the view state and content it shows (WorkstationModel::viewChanged):
  /// the model changed them already.
  void apply(const ViewChange &change);
  [[nodiscard]] const ViewConfig &config() const { return m_state.settings; }
  /// How the volume is uploaded: the window's near-background pruning (shared by its views).
  void setUploadOptions(const btv::UploadOptions &options);
  [[nodiscard]] const btv::UploadOptions &uploadOptions() const { return m_upload; }
  void setCamera(const btv::Camera &camera);
  /// The projection: part of the camera (btv::Camera::perspective), the one place it is kept;
  /// resetting the camera keeps it.
  void setPerspective(bool perspective);
  [[nodiscard]] bool perspective() const { return m_state.camera.perspective; }
  [[nodiscard]] const btv::Camera &camera() const { return m_state.camera; }
  /// Everything the view shows: its settings, its camera and the camera's home.
  [[nodiscard]] const btv::ViewState &state() const { return m_state; }
  /// Frames the volume from a standard view, turned by azimuth and elevation (degrees) and
  /// magnified by zoom; later resets return to this framing.
  void setStandardView(btv::StandardView view, double azimuth = 0.0, double elevation = 0.0,
                       double zoom = 1.0);
  void resetCamera();
  void setActive(bool active);
  /// Whether the window is converting (a preview awaiting bricks says whether they follow).
  void setConverting(bool converting);
  /// A short caption drawn in the top-left corner (the filter, in comparison layouts).
  void setCaption(const QString &caption);
  /// The text shown while there is no volume.
  void setPlaceholder(const QString &text);
  void setBackground(const QColor &color);

  /// Renders the current view at any size (tile by tile above `maxTile` pixels a side) and
  /// waits for it; the window keeps painting meanwhile. `poll` (see RenderWorker::renderAndWait)
  /// can show the progress and cancel.
  btv::Result<QImage> renderOffscreen(int width, int height, const QColor &background,
                                      int maxTile = 2048,
                                      const std::function<bool(double)> &poll = {});
  /// True when a frame of what the view names now is on screen.
  [[nodiscard]] bool hasFrame() const { return m_hasFrame; }
  /// The frame on screen, in pixels (the view's size times its scale).
  [[nodiscard]] QSize frameSize() const { return m_frameSize; }
  /// Reads the frame on screen back from the GPU (without the overlay; null without a frame).
  /// For tests and diagnostics: drawing never reads back.
  [[nodiscard]] QImage readFrame();
  /// What the view names now, and what its frame on screen was rendered from.
  [[nodiscard]] FrameIdentity identity() const;
  [[nodiscard]] const FrameIdentity &shownIdentity() const { return m_shown.identity; }
  /// True when the frame on screen is the interactive preview, not the exact ray-cast.
  [[nodiscard]] bool showingProxy() const { return m_hasFrame && m_shown.proxy; }
  /// The frame on screen is a preview for isovalues whose bricks no conversion is making.
  [[nodiscard]] bool showingUnconvertedPreview() const {
    return showingProxy() && m_shown.awaitingBricks && !m_converting;
  }
  /// The pose of the frame on screen (the orientation letters are drawn for it).
  [[nodiscard]] const btv::Camera &shownCamera() const { return m_shown.view.camera; }
  /// The fraction of the exact frame on screen drawn so far (below 1 while it refines).
  [[nodiscard]] double shownRefined() const { return m_hasFrame ? m_shown.refined : 1.0; }
  /// The serial of the request the frame on screen was rendered for.
  [[nodiscard]] std::uint64_t shownSerial() const { return m_shownSerial; }
  /// The configuration the frame on screen was rendered with.
  [[nodiscard]] const ViewConfig &shownConfig() const { return m_shown.view.settings; }
  /// Drag frames slower than this (exact, full resolution) are replaced by the preview.
  static constexpr double kProxyAboveMs = FramePacing::kProxyAboveMs;

  struct FrameStats {
    std::vector<std::size_t> survivors;
    double milliseconds = 0.0;
    int frames = 0;   ///< frames shown so far
    int dropped = 0;  ///< frames that arrived for something the view no longer names
    int proxies = 0;  ///< preview frames shown
    int partials = 0; ///< partial frames of a slow exact frame shown while it refined
  };
  [[nodiscard]] const FrameStats &stats() const { return m_stats; }
  /// Marks the view as being interacted with (for a while): frames render at reduced resolution.
  void beginInteraction();
  /// The scale of the last frame relative to the widget's size (1 when idle).
  /// The time of the last exact full-resolution frame: what decides whether an interaction is
  /// drawn as a preview (over kProxyAboveMs) or at a reduced resolution.
  [[nodiscard]] double fullFrameMs() const { return m_pacing.fullFrameMs(); }
  [[nodiscard]] double frameScale() const { return m_frameScale; }
  /// True while a frame is queued or being rendered.
  [[nodiscard]] bool rendering() const { return m_worker && m_worker->busy(m_client); }
  /// Bytes of GPU buffers of what this view shows now, shared with the views that show the same
  /// (none once a hidden view has released them).
  [[nodiscard]] std::uint64_t gpuBytes() const {
    return m_worker ? m_worker->gpuBytes(m_client) : 0;
  }

  /// The cursor, in patient coordinates (LPS, mm): a marker drawn where it lies in this view
  /// (none: no marker).
  void setCursorPoint(const std::optional<Eigen::Vector3d> &patient);
  [[nodiscard]] const std::optional<Eigen::Vector3d> &cursorPoint() const { return m_cursor; }
  /// Where the cursor lies in this view's frame on screen, in widget pixels (none: no cursor,
  /// no frame, or behind the camera).
  [[nodiscard]] std::optional<QPointF> cursorOnScreen() const;
  /// Where `patient` lies in this view's frame on screen (widget pixels; none without a frame
  /// or behind the camera).
  [[nodiscard]] std::optional<QPointF> screenPoint(const Eigen::Vector3d &patient) const;
  /// The measurements drawn over the frame (and the points picked so far).
  void setMeasurements(std::vector<Measurement> measurements) {
    m_measurements = std::move(measurements);
    update();
  }
  /// The slice views' planes drawn over the frame in their colours (none: outside the MPR
  /// layout).
  void setSlicePlanes(std::vector<PlaneOutline> planes) {
    if (planes == m_planes)
      return;
    m_planes = std::move(planes);
    update();
  }
  [[nodiscard]] const std::vector<PlaneOutline> &slicePlanes() const { return m_planes; }
  /// What is drawn over the frame: the cursor, the measurements and the slices' planes.
  [[nodiscard]] SceneOverlay overlay() const {
    return {m_cursor, m_measurements, m_planes, m_state.settings.clipping.box};
  }
  /// The crop box's face whose handle lies within a few pixels of `pos` (widget pixels): a left
  /// drag from it moves that face along its normal.
  [[nodiscard]] std::optional<CropFace> cropFaceAt(QPointF pos) const;
  /// Asks for the exact surface point under `pos` (widget pixels), as a click does: `picked`
  /// follows with the answer.
  void pickAt(QPointF pos);

signals:
  void activated(btview::ViewWidget *view);
  /// A click (no drag) on the view found this exact surface point, or none (RenderWorker::pick).
  void picked(btview::ViewWidget *view, const btview::PickResult &result);
  /// A drag of a crop box's face handle: the clipping so far (clippingDragged), then at the
  /// release the clipping the drag began from and the one it ended with.
  void clippingDragged(const btv::Clipping &clipping);
  void clippingDragEnded(const btv::Clipping &before, const btv::Clipping &after);
  /// The user moved the camera (not emitted for setCamera).
  void cameraEdited(btview::ViewWidget *view);
  void frameRendered(btview::ViewWidget *view);
  void renderError(const QString &message);
  /// How a frame was drawn where that was not the asked way (FrameResult::note), for the log.
  void renderNote(const QString &message);

protected:
  void initializeGL() override;
  void paintGL() override;
  void resizeGL(int width, int height) override;
  void showEvent(QShowEvent *event) override;
  void hideEvent(QHideEvent *event) override;
  void mousePressEvent(QMouseEvent *event) override;
  void mouseMoveEvent(QMouseEvent *event) override;
  void mouseReleaseEvent(QMouseEvent *event) override;
  void mouseDoubleClickEvent(QMouseEvent *event) override;
  void wheelEvent(QWheelEvent *event) override;

private:
  /// The scan is at hand and the view is not the marching-cubes one: a preview can stand in.
  [[nodiscard]] bool canPreview() const {
    return m_content.scan && !m_state.settings.marchingCubes;
  }
  FrameRequest request(int width, int height, const QColor &background) const;
  /// Queues a frame of the current state at the view's size (reduced while interacting).
  void invalidate();
  void onFrame(const FrameResult &result);
  /// Forgets the frame on screen (it shows something the view no longer names).
  void dropImage();
  /// Frees a frame's texture: in this view's context where it has one, else on the render thread.
  void releaseFrame(const GpuFrame &frame);
  /// Draws the overlay (caption, letters, scan name, messages) with QPainter.
  void paintOverlay();

  QPointer<RenderWorker> m_worker;
  int m_client = 0;
  ViewContent &m_content; ///< the session's: what this view shows
  std::uint64_t m_volumeGeneration = 1;
  /// After a content continued (setContent's `continues`): a partial frame of the exact image
  /// on screen, no more complete than it, waits for the complete frame instead of replacing it
  /// (a preview on screen gives way to any exact frame).
  bool m_holdPartials = false;
  FrameResult m_shown; ///< what the frame on screen is (its texture is in m_frame)
  /// What the view shows: settings, camera (with its projection) and the camera's home. The
  /// session's; only this widget changes it.
  btv::ViewState &m_state;
  btv::UploadOptions m_upload;
  GpuFrame m_frame; ///< the texture on screen (none for a blank frame)
  bool m_hasFrame = false;
  QSize m_frameSize;
  std::unique_ptr<btv::FramePresenter> m_presenter; ///< draws the frames (in paintGL)
  QString m_presenterError;                      ///< why there is no presenter (shown on the view)
  std::uint64_t m_serial = 0, m_shownSerial = 0; ///< the last frame queued, and shown
  bool m_active = false, m_released = false;
  bool m_converting = false; ///< the window converts: awaited bricks follow
  QString m_caption, m_placeholder, m_error;
  QColor m_background{0, 0, 0};
  QPoint m_lastPos;
  QPoint m_pressPos;                       ///< where the button went down
  bool m_moved = false;                    ///< the pointer moved since: a drag, not a click
  std::optional<Eigen::Vector3d> m_cursor; ///< patient coordinates
  std::vector<Measurement> m_measurements;
  std::vector<PlaneOutline> m_planes;
  std::optional<CropFace> m_boxFace; ///< the crop box face being dragged
  btv::Clipping m_clipAtPress;
  // Interaction (drag, wheel, a linked view's drag): frames are rendered at a reduced resolution
  // chosen from the last full frame's time, so that a slow GPU (or software GL) keeps up; the
  // full resolution follows once the interaction has settled.
  bool m_interacting = false;
  QTimer m_settle;
  FramePacing m_pacing; ///< which frame to ask for next, learnt from those shown
  double m_frameScale = 1.0;
  FrameStats m_stats;
};

} // namespace btview
