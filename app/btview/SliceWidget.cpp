#include "SliceWidget.h"

#include "Threads.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace btview {

SliceWidget::SliceWidget(WorkstationModel *model, int view, QWidget *parent)
    : QOpenGLWidget(parent), m_model(model), m_view(view) {
  // slice-axial, slice-coronal, slice-sagittal for the first view of each axis, then
  // slice-axial-3 and so on.
  const QString name = QString::fromLatin1(btv::sliceAxisName(axis()));
  const bool first = std::find(std::begin(kSliceViewAxes), std::begin(kSliceViewAxes) + view,
                               axis()) == std::begin(kSliceViewAxes) + view;
  setObjectName(first ? QStringLiteral("slice-%1").arg(name)
                      : QStringLiteral("slice-%1-%2").arg(name).arg(view));
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(64, 64);
  setMouseTracking(true); // the pointer over the crop box's edges
  connect(&m_watcher, &QFutureWatcherBase::finished, this, &SliceWidget::onRendered);
  connect(m_model, &WorkstationModel::sliceChanged, this, [this](int) { invalidate(); });
  connect(m_model, &WorkstationModel::viewChanged, this, [this](int index, const ViewChange &) {
    if (index == 0)
      invalidate(); // its volume and isosurfaces are the contours'
  });
  connect(m_model, &WorkstationModel::scanAdopted, this, &SliceWidget::invalidate);
}

SliceWidget::~SliceWidget() {
  m_watcher.waitForFinished();
}

void SliceWidget::invalidate() {
  if (!isVisible())
    return;
  if (m_watcher.isRunning()) {
    m_dirty = true; // the latest wins: drawn once this one is done
    return;
  }
  m_dirty = false;
  const QSize size = this->size() * devicePixelRatioF();
  m_watcher.setFuture(threads::runInPool(
      &m_watcher, [scene = m_model->sliceScene(m_view), state = m_model->slice(m_view), size] {
        // The scan and volume were published complete by the thread that made them.
        if (scene.scan)
          threads::acquire(scene.scan.get());
        if (scene.volume)
          threads::acquire(scene.volume.get());
        return renderSlice(scene, state, size, true);
      }));
}

void SliceWidget::onRendered() {
  m_frame = threads::takeResult(m_watcher);
  ++m_frames;
  update();
  emit frameRendered(this);
  if (m_dirty)
    invalidate();
}

void SliceWidget::paintGL() {
  QPainter p(this);
  if (m_frame.image.isNull()) {
    p.fillRect(rect(), Qt::black);
    return;
  }
  p.drawImage(rect(), m_frame.image);
}

void SliceWidget::resizeGL(int, int) {
  invalidate();
}

void SliceWidget::showEvent(QShowEvent *event) {
  QOpenGLWidget::showEvent(event);
  invalidate();
}

std::optional<Eigen::Vector3d> SliceWidget::patientAt(QPointF pos) const {
  if (m_frame.image.isNull() || m_frame.geometry.width == 0)
    return std::nullopt;
  bool invertible = false;
  const QPointF px = m_frame.toView.inverted(&invertible).map(pos * devicePixelRatioF());
  if (!invertible)
    return std::nullopt;
  return m_frame.geometry.patient(px.x(), px.y());
}

std::optional<QPointF> SliceWidget::viewPoint(const Eigen::Vector3d &patient) const {
  if (m_frame.image.isNull() || m_frame.geometry.width == 0)
    return std::nullopt;
  const Eigen::Vector2d px = m_frame.geometry.pixel(patient);
  return m_frame.toView.map(QPointF(px.x(), px.y())) / devicePixelRatioF();
}

std::optional<CropEdge> SliceWidget::cropEdgeAt(QPointF pos) const {
  const auto &box = m_model->clipping().box;
  if (!box || m_frame.geometry.width == 0)
    return std::nullopt;
  std::optional<CropEdge> best;
  double nearest = 6.0; // pixels
  for (const CropEdge &e : cropBoxEdges(*box, m_frame.geometry)) {
    const auto a = viewPoint(e.a), b = viewPoint(e.b);
    if (!a || !b)
      continue;
    // The distance from pos to the segment a–b.
    const QPointF ab = *b - *a;
    const double len2 = QPointF::dotProduct(ab, ab);
    const double t =
        len2 > 0.0 ? std::clamp(QPointF::dotProduct(pos - *a, ab) / len2, 0.0, 1.0) : 0.0;
    const QPointF d = pos - (*a + t * ab);
    const double dist = std::hypot(d.x(), d.y());
    if (dist < nearest) {
      nearest = dist;
      best = e;
    }
  }
  return best;
}

void SliceWidget::focusInEvent(QFocusEvent *event) {
  QOpenGLWidget::focusInEvent(event);
  emit activated(m_view);
}

void SliceWidget::mousePressEvent(QMouseEvent *event) {
  emit activated(m_view);
  m_button = event->button();
  if (m_button == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier))
    m_button = Qt::MiddleButton;
  m_lastPos = m_pressPos = event->position().toPoint();
  m_windowAtPress = m_model->window();
  m_boxEdge.reset();
  if (m_button == Qt::LeftButton && m_model->measureTool() == MeasureTool::None)
    if ((m_boxEdge = cropEdgeAt(event->position()))) {
      m_clippingAtPress = m_model->clipping();
      return;
    }
  if (m_button == Qt::LeftButton)
    if (auto p = patientAt(event->position())) {
      m_model->setCursor(p);
      m_model->addMeasurePoint(*p); // when a measurement is being made
    }
}

void SliceWidget::mouseMoveEvent(QMouseEvent *event) {
  const QPoint pos = event->position().toPoint();
  const QPoint d = pos - m_lastPos;
  m_lastPos = pos;
  if (m_button == Qt::NoButton) {
    // Over an edge of the crop box, the pointer says it can be dragged.
    if (const auto e = cropEdgeAt(event->position())) {
      const auto a = viewPoint(e->a), b = viewPoint(e->b);
      const bool vertical = a && b && std::abs(a->x() - b->x()) < std::abs(a->y() - b->y());
      setCursor(vertical ? Qt::SizeHorCursor : Qt::SizeVerCursor);
    } else {
      unsetCursor();
    }
  } else if (m_button == Qt::LeftButton && m_boxEdge) {
    // The face follows the pointer, at least 1 mm from the opposite one.
    if (auto p = patientAt(event->position())) {
      btv::Clipping c = m_model->clipping();
      if (c.box) {
        moveCropFace(*c.box, m_boxEdge->axis, m_boxEdge->high, (*p)[m_boxEdge->axis]);
        m_model->setClipping(c, true);
      }
    }
  } else if (m_button == Qt::LeftButton) {
    if (auto p = patientAt(event->position()))
      m_model->setCursor(p);
  } else if (m_button == Qt::RightButton) {
    // Across: the width, up and down: the level, by a part of the window per pixel.
    btv::Window w = m_model->window();
    const double step = std::max(w.width, 1.0) / 200.0;
    w.width = std::max(1.0, w.width + d.x() * step);
    w.level -= d.y() * step;
    m_model->setWindow(w);
  } else if (m_button == Qt::MiddleButton) {
    SliceViewState s = m_model->slice(m_view);
    s.pan += QPointF(d) * devicePixelRatioF();
    m_model->setSlice(m_view, s);
  }
}

void SliceWidget::mouseReleaseEvent(QMouseEvent *) {
  if (m_button == Qt::RightButton) // one undo step for the drag
    m_model->editWindow(m_windowAtPress, m_model->window());
  if (m_button == Qt::LeftButton && m_boxEdge && !(m_model->clipping() == m_clippingAtPress))
    m_model->editClipping(m_clippingAtPress, m_model->clipping());
  m_boxEdge.reset();
  m_button = Qt::NoButton;
}

void SliceWidget::mouseDoubleClickEvent(QMouseEvent *) {
  SliceViewState s = m_model->slice(m_view);
  s.zoom = 1.0;
  s.pan = {};
  m_model->setSlice(m_view, s);
}

void SliceWidget::wheelEvent(QWheelEvent *event) {
  const int steps = event->angleDelta().y() / 120;
  if (steps == 0)
    return;
  if (event->modifiers() & Qt::ControlModifier) {
    SliceViewState s = m_model->slice(m_view);
    s.zoom = std::clamp(s.zoom * std::pow(1.15, steps), 0.25, 32.0);
    m_model->setSlice(m_view, s);
  } else {
    m_model->scrollSlice(m_view, steps);
  }
  event->accept();
}

void SliceWidget::keyPressEvent(QKeyEvent *event) {
  switch (event->key()) {
  case Qt::Key_Up:
    m_model->scrollSlice(m_view, 1);
    break;
  case Qt::Key_Down:
    m_model->scrollSlice(m_view, -1);
    break;
  case Qt::Key_PageUp:
    m_model->scrollSlice(m_view, 10);
    break;
  case Qt::Key_PageDown:
    m_model->scrollSlice(m_view, -10);
    break;
  case Qt::Key_Home:
    m_model->scrollSlice(m_view, -(1 << 20));
    break;
  case Qt::Key_End:
    m_model->scrollSlice(m_view, 1 << 20);
    break;
  case Qt::Key_R:
    m_model->setSliceReconstruction(m_view, !m_model->slice(m_view).reconstruction);
    break;
  default:
    QOpenGLWidget::keyPressEvent(event);
  }
}

} // namespace btview
