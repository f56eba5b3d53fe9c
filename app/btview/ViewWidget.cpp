#include "ViewWidget.h"

#include "Compositor.h"

#include <QCoreApplication>
#include <QLocale>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QPainter>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace btview {

ViewWidget::ViewWidget(RenderWorker *worker, btv::ViewState &state, ViewContent &content,
                       QWidget *parent)
    : QOpenGLWidget(parent), m_worker(worker), m_client(worker->addClient()), m_content(content),
      m_state(state) {
  setMinimumSize(64, 64);
  setFocusPolicy(Qt::ClickFocus);
  m_settle.setSingleShot(true);
  m_settle.setInterval(300);
  connect(&m_settle, &QTimer::timeout, this, [this] {
    m_interacting = false;
    invalidate(); // the full-resolution frame
  });
  connect(worker, &RenderWorker::frameReady, this, &ViewWidget::onFrame);
  // The volume shown gained bricks (streamed while it converts): draw them.
  connect(worker, &RenderWorker::streamAdvanced, this, [this](const btv::BTVolume *volume) {
    if (m_content.volume.get() == volume)
      invalidate();
  });
  connect(worker, &RenderWorker::failed, this, [this](const QString &message) {
    m_error = message;
    emit renderError(message);
    update();
  });
}

void ViewWidget::configureOpenGl() {
  QSurfaceFormat format;
  format.setVersion(4, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  QSurfaceFormat::setDefaultFormat(format);
  QCoreApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
}

ViewWidget::~ViewWidget() {
  dropImage();
  if (context()) {
    makeCurrent();
    m_presenter.reset();
    doneCurrent();
  }
  if (m_worker)
    m_worker->removeClient(m_client);
}

void ViewWidget::beginInteraction() {
  m_interacting = true;
  m_settle.start();
}

FrameIdentity ViewWidget::identity() const {
  FrameIdentity id;
  id.scanId = m_content.scanId;
  id.scanName = m_content.scanName;
  id.volumeGeneration = m_volumeGeneration;
  id.choice = m_content.choice;
  id.marchingCubes = m_state.settings.marchingCubes;
  return id;
}

FrameRequest ViewWidget::request(int width, int height, const QColor &background) const {
  FrameRequest q;
  q.identity = identity();
  q.client = m_client;
  q.volume = m_content.volume;
  q.scan = m_content.scan;
  q.view = m_state;
  q.upload = m_upload;
  q.width = width;
  q.height = height;
  q.background = background;
  return q;
}

void ViewWidget::invalidate() {
  update();
  // Hidden views render when they are shown again.
  if (!m_content.volume || !isVisible() || !m_worker)
    return;
  const qreal dpr = devicePixelRatioF();
  // While interacting, a slow view draws the preview, both at a resolution for about 40 ms; on
  // the CPU backend it draws exact frames at that resolution instead.
  const bool preview = canPreview() && !(m_interacting && m_worker->cpuBackend());
  const FramePacing::Next next = m_pacing.next(m_interacting, preview);
  FrameRequest q = request(std::max(1, static_cast<int>(std::lround(width() * dpr * next.scale))),
                           std::max(1, static_cast<int>(std::lround(height() * dpr * next.scale))),
                           m_background);
  q.scale = next.scale;
  q.proxy = next.proxy;
  q.previewFirst = next.previewFirst;
  q.serial = ++m_serial;
  m_worker->submit(std::move(q));
}

void ViewWidget::releaseFrame(const GpuFrame &frame) {
  if (frame.texture == 0 && frame.fence == nullptr)
    return;
  if (context()) {
    // In this context, after its own draws of the texture.
    makeCurrent();
    btv::releaseFrameTexture(frame.texture, frame.fence);
    doneCurrent();
  } else if (m_worker) {
    m_worker->discard(frame); // never drawn here
  }
}

void ViewWidget::dropImage() {
  releaseFrame(m_frame);
  m_frame = GpuFrame{};
  m_hasFrame = false;
  m_frameSize = QSize();
  m_shown = FrameResult{};
  m_frameScale = 1.0;
}

void ViewWidget::onFrame(const FrameResult &result) {
  if (result.client != m_client)
    return; // another view's
  if (!(result.identity == identity())) {
    // Rendered for a scan, volume or filter the view no longer names: never shown. The frame
    // of what it names now is queued behind it.
    releaseFrame(result.frame);
    ++m_stats.dropped;
    return;
  }
  if (m_holdPartials) {
    if (result.ok && !result.proxy && result.refined < 1.0 && result.refined <= m_shown.refined &&
        m_hasFrame && !m_shown.proxy && result.view == m_shown.view &&
        QSize(result.frame.width, result.frame.height) == m_frameSize) {
      // The finished volume of a stream drawn again whole (its first frame could not continue
      // the streamed one): the image on screen, as complete, stays until the complete frame.
      releaseFrame(result.frame);
      return;
    }
    m_holdPartials = false;
  }
  m_shownSerial = result.serial;
  if (!result.note.isEmpty())
    emit renderNote(result.note);
  if (!result.ok) {
    // Failures are shown, not retried in a loop; the next change tries again. The previous
    // frame goes: the message is about what the view names now.
    dropImage();
    m_error = result.error;
    emit renderError(m_error);
  } else {
    releaseFrame(m_frame);
    m_frame = result.frame;
    m_hasFrame = true;
    m_frameSize = QSize(result.frame.width, result.frame.height);
    m_shown = result;
    m_shown.frame = GpuFrame{};
    m_frameScale = result.scale;
    if (result.refined < 1.0) {
      ++m_stats.partials; // the exact frame, part drawn: its time and survivors come with it
    } else {
      m_stats.survivors = result.survivors;
      m_stats.milliseconds = result.milliseconds;
    }
    m_pacing.shown(result.proxy, result.refined, result.milliseconds, result.scale);
    if (result.proxy)
      ++m_stats.proxies;
    ++m_stats.frames;
    m_error.clear();
  }
  update();
  emit frameRendered(this);
}

void ViewWidget::initializeGL() {
  auto presenter = btv::FramePresenter::create();
  if (!presenter) {
    m_presenterError = QString::fromStdString(presenter.error().message);
    return;
  }
  m_presenter = std::move(presenter).value();
  // Qt makes a new context when the widget moves to another window: the presenter's program
  // goes with the old one and initializeGL() runs again. The frame's texture belongs to the
  // share group and stays.
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
    makeCurrent();
    m_presenter.reset();
    doneCurrent();
  });
}

void ViewWidget::resizeGL(int, int) {
  invalidate();
}

void ViewWidget::paintGL() {
  // Only a frame of what the view names now is drawn (onFrame drops the others, and a new scan,
  // volume or filter forgets the frame on screen; this is the last guard).
  const bool drawn = m_content.volume && m_hasFrame && m_shown.identity == identity();
  if (m_presenter) {
    // The render thread flushed its commands; this context's GPU queue waits for them, the GUI
    // thread does not. The last frame stays up, scaled to the view, until the next one arrives.
    void *noFence = nullptr;
    m_presenter->present(drawn ? m_frame.texture : 0, drawn ? m_frame.fence : noFence,
                         {static_cast<float>(m_background.redF()),
                          static_cast<float>(m_background.greenF()),
                          static_cast<float>(m_background.blueF())});
  }
  paintOverlay();
}

QImage ViewWidget::readFrame() {
  if (!m_hasFrame || !context())
    return {};
  if (m_frame.texture == 0) { // a blank frame: the background alone
    QImage blank(m_frameSize, QImage::Format_RGBA8888);
    blank.fill(m_background);
    return blank;
  }
  makeCurrent();
  btv::waitForFrame(m_frame.fence);
  QImage image(m_frameSize, QImage::Format_RGBA8888);
  btv::readFrameTexture(m_frame.texture, m_frameSize.width(), m_frameSize.height(), image.bits());
  doneCurrent();
  return image;
}

void ViewWidget::paintOverlay() {
  QPainter painter(this);
  if (!m_presenter)
    painter.fillRect(rect(), m_background); // nothing cleared the framebuffer
  const bool drawn =
      m_content.volume && m_hasFrame && m_shown.identity == identity() && m_presenter;
  const int captionHeight =
      m_caption.isEmpty() ? 0 : painter.fontMetrics().height() * (m_caption.count('\n') + 1) + 4;
  // The letters follow the pose of the frame on screen, not the camera it is moving to.
  if (drawn) {
    QtCanvas canvas(painter);
    btv::OrientationMarker::paint(canvas, {0, 0, width(), height()}, m_shown.view.camera,
                                  captionHeight, 1.0, m_content.volume->placement.assumed);
  }
  painter.setPen(QColor(220, 220, 220));
  if (!m_caption.isEmpty())
    painter.drawText(rect().adjusted(8, 6, -8, -6), Qt::AlignLeft | Qt::AlignTop, m_caption);
  if (drawn) {
    // The scan the frame was rendered from, from the frame itself.
    const QRect corner = rect().adjusted(8, 6, -8, -6);
    painter.drawText(corner, Qt::AlignLeft | Qt::AlignBottom, m_shown.identity.scanName);
    QStringList badges;
    if (m_shown.refined < 1.0)
      badges << tr("Refining: %1 % drawn")
                    .arg(QLocale().toString(std::floor(100.0 * m_shown.refined), 'f', 0));
    if (m_shown.proxy)
      badges << (m_shown.awaitingBricks && !m_converting
                     ? tr("Preview (flying edges); its bricks are not converted")
                 : m_shown.exactFollows
                     ? tr("Preview (flying edges); the exact image follows")
                     : tr("Preview (flying edges); exact image when you let go"));
    if (!(m_shown.view.settings.surfaces == m_state.settings.surfaces) || m_serial != m_shownSerial)
      badges << tr("Updating…");
    if (!badges.isEmpty()) {
      painter.setPen(QColor(255, 210, 120));
      painter.drawText(corner, Qt::AlignRight | Qt::AlignBottom, badges.join(QLatin1Char('\n')));
      painter.setPen(QColor(220, 220, 220));
    }
  }
  QString waiting = m_placeholder;
  if (!m_content.scanName.isEmpty()) // named, but its conversion has not arrived yet
    waiting = tr("Converting %1 (%2)…").arg(m_content.scanName, m_content.choice.caption());
  QString message = !m_error.isEmpty() ? m_error : (m_content.volume ? QString() : waiting);
  if (!m_presenterError.isEmpty())
    message = tr("This view cannot draw: %1").arg(m_presenterError);
  if (!message.isEmpty())
    painter.drawText(rect().adjusted(16, 16, -16, -16), Qt::AlignCenter | Qt::TextWordWrap,
                     message);
  if (m_content.volume && !drawn && m_error.isEmpty() && m_presenterError.isEmpty())
    painter.drawText(rect().adjusted(16, 16, -16, -16), Qt::AlignCenter | Qt::TextWordWrap,
                     m_content.scanName.isEmpty() ? tr("Rendering…")
                                                  : tr("Rendering %1…").arg(m_content.scanName));
  // The crop box, the slice views' planes, the measurements and the cursor, where they lie in
  // the frame.
  if (drawn && m_content.volume && m_hasFrame)
    drawSceneOverlay(painter, m_shown.view.camera, *m_content.volume, size(), overlay());
  if (m_active) {
    painter.setPen(QPen(palette().highlight().color(), 2));
    painter.drawRect(rect().adjusted(1, 1, -1, -1));
  }
}

void ViewWidget::showEvent(QShowEvent *event) {
  QOpenGLWidget::showEvent(event);
  if (m_released || m_shownSerial != m_serial || !m_hasFrame) {
    m_released = false;
    invalidate();
  }
}

void ViewWidget::hideEvent(QHideEvent *event) {
  QOpenGLWidget::hideEvent(event);
  // A view hidden by the layout (not a minimised window) gives its GPU buffers back; showing it
  // again uploads anew.
  if (event->spontaneous() || !m_content.volume)
    return;
  if (m_worker)
    m_worker->release(m_client);
  m_released = true;
}

void ViewWidget::setContent(ViewContent content, const ViewConfig &config, bool reset,
                            bool continues) {
  apply(assignContent(m_content, m_state, std::move(content), config, reset, continues));
}

void ViewWidget::setConfig(const ViewConfig &config) {
  if (config == m_state.settings)
    return;
  ViewChange change;
  change.kindChanged = config.marchingCubes != m_state.settings.marchingCubes;
  m_state.settings = config;
  apply(change);
}

void ViewWidget::apply(const ViewChange &change) {
  if (change.content) {
    if (change.other)
      ++m_volumeGeneration;
    m_holdPartials = !change.other && (m_holdPartials || (change.continues && m_hasFrame));
    if (change.other) {
      // Nothing of what the view showed before stays on screen.
      dropImage();
      m_error.clear();
      // Where exact frames are slow, the new content shows its preview first.
      m_pacing.newContent(m_worker && m_worker->softwareRendering(), canPreview());
    }
    if (change.resetCamera) {
      resetCamera(); // also queues the frame
      return;
    }
  } else if (change.kindChanged) {
    dropImage(); // the other kind of view: its frame is not this one's
  }
  if (change.interacting)
    beginInteraction(); // a linked view follows a drag at the same reduced resolution
  invalidate();
}

void ViewWidget::setUploadOptions(const btv::UploadOptions &options) {
  if (options == m_upload)
    return;
  m_upload = options;
  invalidate();
}

void ViewWidget::setCamera(const btv::Camera &camera) {
  m_state.camera = camera;
  invalidate();
}

void ViewWidget::setStandardView(btv::StandardView view, double azimuth, double elevation,
                                 double zoom) {
  m_state.home = btv::CameraHome{view, azimuth, elevation, zoom};
  resetCamera();
}

void ViewWidget::resetCamera() {
  if (m_content.volume)
    m_state.resetCamera(*m_content.volume);
  invalidate();
}

void ViewWidget::setPerspective(bool perspective) {
  if (perspective == m_state.camera.perspective)
    return;
  m_state.camera.perspective = perspective;
  invalidate();
}

void ViewWidget::setConverting(bool converting) {
  if (converting == m_converting)
    return;
  m_converting = converting;
  update();
}

void ViewWidget::setActive(bool active) {
  m_active = active;
  update();
}

void ViewWidget::setCaption(const QString &caption) {
  m_caption = caption;
  update();
}

void ViewWidget::setPlaceholder(const QString &text) {
  m_placeholder = text;
  update();
}

void ViewWidget::setBackground(const QColor &color) {
  m_background = color;
  invalidate();
}

btv::Result<QImage> ViewWidget::renderOffscreen(int width, int height, const QColor &background,
                                                int maxTile,
                                                const std::function<bool(double)> &poll) {
  if (!m_content.volume)
    return btv::makeError(tr("screenshot: no volume is shown").toStdString());
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    return btv::makeError(
        tr("screenshot: %1x%2 is outside 1..16384").arg(width).arg(height).toStdString());
  FrameRequest q = request(width, height, background);
  q.maxTile = maxTile;
  if (!m_worker)
    return btv::makeError(tr("screenshot: the renderer has stopped").toStdString());
  return m_worker->renderAndWait(std::move(q), poll);
}

std::optional<CropFace> ViewWidget::cropFaceAt(QPointF pos) const {
  const auto &box = m_state.settings.clipping.box;
  if (!box)
    return std::nullopt;
  std::optional<CropFace> best;
  double nearest = 7.0; // pixels
  for (const CropFace &f : cropFaces(*box))
    if (const auto at = screenPoint(f.centre)) {
      const double d = std::hypot(at->x() - pos.x(), at->y() - pos.y());
      if (d < nearest) {
        nearest = d;
        best = f;
      }
    }
  return best;
}

void ViewWidget::mousePressEvent(QMouseEvent *event) {
  m_lastPos = event->position().toPoint();
  m_pressPos = m_lastPos;
  m_moved = false;
  m_boxFace.reset();
  if (event->button() == Qt::LeftButton && event->modifiers() == Qt::NoModifier)
    if ((m_boxFace = cropFaceAt(event->position())))
      m_clipAtPress = m_state.settings.clipping;
  emit activated(this);
}

void ViewWidget::mouseReleaseEvent(QMouseEvent *event) {
  if (m_boxFace) {
    m_boxFace.reset();
    if (!(m_state.settings.clipping == m_clipAtPress))
      emit clippingDragEnded(m_clipAtPress, m_state.settings.clipping);
    return;
  }
  // A click, not a drag, puts the cursor on the surface under it.
  if (event->button() == Qt::LeftButton && !m_moved && event->modifiers() == Qt::NoModifier &&
      !m_state.settings.marchingCubes)
    pickAt(event->position());
}

void ViewWidget::pickAt(QPointF pos) {
  if (!m_content.volume || !m_worker)
    return;
  const qreal dpr = devicePixelRatioF();
  const int w = std::max(1, static_cast<int>(std::lround(width() * dpr)));
  const int h = std::max(1, static_cast<int>(std::lround(height() * dpr)));
  const QPoint pixel(std::clamp(static_cast<int>(pos.x() * dpr), 0, w - 1),
                     std::clamp(static_cast<int>(pos.y() * dpr), 0, h - 1));
  QPointer<ViewWidget> self(this);
  m_worker->pick(m_content.volume, m_state, w, h, pixel, [self](const PickResult &r) {
    if (self)
      emit self->picked(self, r);
  });
}

void ViewWidget::setCursorPoint(const std::optional<Eigen::Vector3d> &patient) {
  m_cursor = patient;
  update();
}

std::optional<QPointF> ViewWidget::cursorOnScreen() const {
  return m_cursor ? screenPoint(*m_cursor) : std::nullopt;
}

std::optional<QPointF> ViewWidget::screenPoint(const Eigen::Vector3d &patient) const {
  if (!m_content.volume || !m_hasFrame)
    return std::nullopt;
  // The pose of the frame on screen, as the letters.
  return projectToView(m_shown.view.camera, *m_content.volume, size(), patient);
}

void ViewWidget::mouseMoveEvent(QMouseEvent *event) {
  if (!m_content.volume)
    return;
  const QPoint pos = event->position().toPoint();
  const QPoint d = pos - m_lastPos;
  m_lastPos = pos;
  m_moved = m_moved || (pos - m_pressPos).manhattanLength() > 3;
  if (m_boxFace && (event->buttons() & Qt::LeftButton)) {
    // The face follows the pointer along its normal as the screen shows it, at least 1 mm from
    // the opposite face.
    m_moved = true;
    const Eigen::Vector3d c = m_boxFace->centre;
    const auto p0 = screenPoint(c), p1 = screenPoint(c + Eigen::Vector3d::Unit(m_boxFace->axis));
    if (!p0 || !p1 || !m_clipAtPress.box)
      return;
    const QPointF along = *p1 - *p0; // pixels per mm
    const double len2 = QPointF::dotProduct(along, along);
    if (len2 < 1e-6)
      return; // the normal points at the viewer: no direction to drag it in
    const double mm = QPointF::dotProduct(QPointF(pos - m_pressPos), along) / len2;
    btv::Clipping clip = m_clipAtPress;
    moveCropFace(*clip.box, m_boxFace->axis, m_boxFace->high,
                 m_boxFace->centre[m_boxFace->axis] + mm);
    emit clippingDragged(clip);
    return;
  }
  const bool pan =
      (event->buttons() & (Qt::RightButton | Qt::MiddleButton)) ||
      ((event->buttons() & Qt::LeftButton) && (event->modifiers() & Qt::ShiftModifier));
  if (pan) {
    m_state.drag(btv::Manipulator::Pan, d.x(), d.y(), height());
  } else if (event->buttons() & Qt::LeftButton) {
    m_state.drag(btv::Manipulator::Orbit, d.x(), d.y(), height());
  } else {
    return;
  }
  beginInteraction();
  invalidate();
  emit cameraEdited(this);
}

void ViewWidget::mouseDoubleClickEvent(QMouseEvent *) {
  resetCamera();
  emit cameraEdited(this);
}

void ViewWidget::wheelEvent(QWheelEvent *event) {
  if (!m_content.volume)
    return;
  m_state.wheel(event->angleDelta().y() / 120.0);
  beginInteraction();
  invalidate();
  emit cameraEdited(this);
}

} // namespace btview
