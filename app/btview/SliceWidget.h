#pragma once
/// @file SliceWidget.h
/// @brief One slice view of a layout, a QOpenGLWidget: one of the model's slice views (axial,
/// coronal or sagittal) drawn by renderSlice on a worker thread, with the mouse and keys of a
/// clinical viewer.

#include "SliceRender.h"
#include "WorkstationModel.h"

#include <QFutureWatcher>
#include <QOpenGLWidget>
#include <QPoint>

namespace btview {

/// @brief Shows slice view `view` of a WorkstationModel. The GUI thread never draws a slice
/// itself: each change queues one render (the latest wins) on the thread pool, and the last
/// frame stays on screen until the new one arrives.
///
/// Mouse: a left drag on an edge of the crop box (dashed, with a handle on each edge) moves that
/// face of the box; elsewhere a left click or drag puts the cursor there (the other views jump
/// to it), a right drag
/// sets the window (across: width, up and down: level), a middle drag (or Shift + left) pans,
/// the wheel scrolls through the slices, Ctrl + wheel zooms, a double click resets the framing.
/// Keys: Up/Down and Page Up/Down scroll, Home and End go to the first and last slice, R shows
/// the BT reconstruction or the samples.
///
/// Usage:
/// @code
///   auto *axial = new SliceWidget(&model, 0, parent); // kSliceViewAxes[0]: axial
/// @endcode
class SliceWidget : public QOpenGLWidget {
  Q_OBJECT

public:
  SliceWidget(WorkstationModel *model, int view, QWidget *parent = nullptr);
  ~SliceWidget() override;

  /// The model's slice view it shows.
  [[nodiscard]] int view() const { return m_view; }
  [[nodiscard]] btv::SliceAxis axis() const { return m_model->slice(m_view).axis; }
  /// The frame on screen (its image, geometry and contour count); empty before the first.
  [[nodiscard]] const SliceFrame &frame() const { return m_frame; }
  /// Frames shown so far.
  [[nodiscard]] int frames() const { return m_frames; }
  /// True while a frame is being drawn or queued.
  [[nodiscard]] bool rendering() const { return m_watcher.isRunning() || m_dirty; }
  /// The patient point (LPS, mm) under `pos` (widget pixels) on the slice on screen.
  [[nodiscard]] std::optional<Eigen::Vector3d> patientAt(QPointF pos) const;
  /// Where `patient` lies on the view (widget pixels), projected onto its plane.
  [[nodiscard]] std::optional<QPointF> viewPoint(const Eigen::Vector3d &patient) const;
  /// The crop box's edge within a few pixels of `pos` (widget pixels), which a left drag moves.
  [[nodiscard]] std::optional<CropEdge> cropEdgeAt(QPointF pos) const;

signals:
  void frameRendered(btview::SliceWidget *view);
  /// The user clicked the view or gave it the focus (the window's slice actions act on it).
  void activated(int view);

protected:
  void paintGL() override;
  void resizeGL(int width, int height) override;
  void mousePressEvent(QMouseEvent *event) override;
  void focusInEvent(QFocusEvent *event) override;
  void mouseMoveEvent(QMouseEvent *event) override;
  void mouseReleaseEvent(QMouseEvent *event) override;
  void mouseDoubleClickEvent(QMouseEvent *event) override;
  void wheelEvent(QWheelEvent *event) override;
  void keyPressEvent(QKeyEvent *event) override;
  void showEvent(QShowEvent *event) override;

private:
  /// Queues a render of the model's slice at the view's size.
  void invalidate();
  void onRendered();

  WorkstationModel *m_model;
  int m_view;
  QFutureWatcher<SliceFrame> m_watcher;
  bool m_dirty = false;
  SliceFrame m_frame;
  int m_frames = 0;
  Qt::MouseButton m_button = Qt::NoButton;
  QPoint m_lastPos, m_pressPos;
  btv::Window m_windowAtPress;
  /// The crop box's edge the press took (a drag moves that face of the box), and the clipping
  /// when it began (one undo step at the release).
  std::optional<CropEdge> m_boxEdge;
  btv::Clipping m_clippingAtPress;
};

} // namespace btview
