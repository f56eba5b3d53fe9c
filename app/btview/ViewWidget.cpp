#include "ViewWidget.h"

#include "MarchingCubes.h"
#include "OrientationMarker.h"
#include "SceneRender.h"

#include <QElapsedTimer>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QPainter>
#include <QWheelEvent>

#include <Eigen/Geometry>

#include <cmath>

namespace btview {

ViewWidget::ViewWidget(QWidget *parent) : QOpenGLWidget(parent) {
  setMinimumSize(64, 64);
  setFocusPolicy(Qt::ClickFocus);
  m_settle.setSingleShot(true);
  m_settle.setInterval(300);
  connect(&m_settle, &QTimer::timeout, this, [this] {
    m_interacting = false;
    invalidate(); // the full-resolution frame
  });
}

void ViewWidget::beginInteraction() {
  m_interacting = true;
  m_settle.start();
}

ViewWidget::~ViewWidget() {
  releaseGl();
}

void ViewWidget::releaseGl() {
  if (!m_renderer && !m_meshRenderer)
    return;
  // GL objects must go while their context is current.
  makeCurrent();
  m_renderer.reset();
  m_meshRenderer.reset();
  m_uploadedGeneration = 0;
  m_meshSlots = 0;
  doneCurrent();
}

void ViewWidget::initializeGL() {
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &ViewWidget::releaseGl,
          Qt::DirectConnection);
  auto *f = context()->functions();
  m_glDescription = QStringLiteral("%1, OpenGL %2")
                        .arg(reinterpret_cast<const char *>(f->glGetString(GL_RENDERER)),
                             reinterpret_cast<const char *>(f->glGetString(GL_VERSION)));
  m_failed = false;
  m_dirty = true;
}

bool ViewWidget::prepareRenderer() {
  if (m_failed)
    return false;
  if (!m_renderer) {
    auto r = btv::Renderer::create();
    if (!r) {
      m_failed = true;
      m_error = QString::fromStdString(r.error().message);
      emit renderError(m_error);
      return false;
    }
    m_renderer = std::move(r).value();
    m_uploadedGeneration = 0;
  }
  // Upload a new volume, or upload again without pruning when an isovalue moved into the
  // near-background band.
  const float lowest = m_config.lowestValue();
  if (m_volume && (m_uploadedGeneration != m_volumeGeneration ||
                   (std::isfinite(lowest) && !m_renderer->canDraw(lowest)))) {
    if (auto s = btv::uploadFor(*m_renderer, *m_volume, lowest); !s) {
      m_error = QString::fromStdString(s.error().message);
      m_uploadedGeneration = 0;
      emit renderError(m_error);
      return false;
    }
    m_uploadedGeneration = m_volumeGeneration;
    m_error.clear();
  }
  return m_volume != nullptr && m_uploadedGeneration == m_volumeGeneration;
}

void ViewWidget::paintGL() {
  QPainter painter(this);
  const qreal dpr = devicePixelRatioF();
  // While interacting, aim at about 40 ms a frame: scale the resolution by the square root of
  // the time ratio (pixels scale with its square), down to a quarter.
  constexpr double kInteractiveMs = 40.0;
  double scale = 1.0;
  if (m_interacting && m_fullFrameMs > kInteractiveMs)
    scale = std::clamp(std::sqrt(kInteractiveMs / m_fullFrameMs), 0.25, 1.0);
  const int w = std::max(1, static_cast<int>(std::lround(width() * dpr * scale)));
  const int h = std::max(1, static_cast<int>(std::lround(height() * dpr * scale)));
  if (m_volume && (m_dirty || m_image.size() != QSize(w, h))) {
    painter.beginNativePainting();
    // The renderer binds its own vertex array and framebuffers; Qt's paint engine keeps its own
    // vertex array bound, so hand it back afterwards.
    auto *f = context()->extraFunctions();
    GLint vao = 0;
    f->glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
    QElapsedTimer clock;
    clock.start();
    std::vector<std::size_t> survivors;
    auto img = renderFrame(w, h, m_background, survivors);
    if (img) {
      m_image = std::move(img).value();
      m_image.setDevicePixelRatio(dpr * scale);
      m_frameScale = scale;
      m_stats.survivors = survivors;
      m_stats.milliseconds = static_cast<double>(clock.nsecsElapsed()) / 1e6;
      if (scale == 1.0)
        m_fullFrameMs = m_stats.milliseconds;
      m_stats.gpuBytes = (m_renderer ? m_renderer->gpuBytes() : 0) +
                         (m_meshRenderer ? m_meshRenderer->gpuBytes() : 0);
      ++m_stats.frames;
      m_error.clear();
    } else {
      m_error = QString::fromStdString(img.error().message);
      emit renderError(m_error);
    }
    // Failures are shown, not retried in a loop; the next change tries again.
    m_dirty = false;
    f->glBindVertexArray(static_cast<GLuint>(vao));
    f->glBindFramebuffer(GL_FRAMEBUFFER, defaultFramebufferObject());
    painter.endNativePainting();
  }
  painter.fillRect(rect(), m_background);
  if (m_volume && !m_image.isNull()) {
    painter.setRenderHint(QPainter::SmoothPixmapTransform, m_frameScale < 1.0);
    painter.drawImage(QRectF(rect()), m_image);
  }
  const int captionHeight =
      m_caption.isEmpty() ? 0 : painter.fontMetrics().height() * (m_caption.count('\n') + 1) + 4;
  if (m_volume)
    OrientationMarker::paint(painter, rect(), m_camera, captionHeight);
  painter.setPen(QColor(220, 220, 220));
  if (!m_caption.isEmpty())
    painter.drawText(rect().adjusted(8, 6, -8, -6), Qt::AlignLeft | Qt::AlignTop, m_caption);
  const QString message = !m_error.isEmpty() ? m_error : (m_volume ? QString() : m_placeholder);
  if (!message.isEmpty())
    painter.drawText(rect().adjusted(16, 16, -16, -16), Qt::AlignCenter | Qt::TextWordWrap,
                     message);
  if (m_active) {
    painter.setPen(QPen(palette().highlight().color(), 2));
    painter.drawRect(rect().adjusted(1, 1, -1, -1));
  }
  if (!m_dirty && m_volume)
    emit frameRendered(this);
}

void ViewWidget::resizeGL(int, int) {
  m_dirty = true;
}

void ViewWidget::invalidate() {
  m_dirty = true;
  update();
}

void ViewWidget::setVolume(std::shared_ptr<const btv::BTVolume> volume, bool reset) {
  const bool first = !m_volume;
  if (volume != m_volume)
    ++m_volumeGeneration;
  m_volume = std::move(volume);
  m_error.clear();
  if (m_volume && (reset || first))
    resetCamera();
  invalidate();
}

btv::Result<QImage> ViewWidget::renderFrame(int w, int h, const QColor &background,
                                            std::vector<std::size_t> &survivors) {
  if (m_config.marchingCubes)
    return renderMarchingCubes(w, h, background, survivors);
  if (!prepareRenderer())
    return btv::makeError(m_error.isEmpty() ? std::string("render: no volume")
                                            : m_error.toStdString());
  return SceneRender::render(*m_renderer, m_camera, m_config, w, h, background, &survivors);
}

btv::Result<QImage> ViewWidget::renderMarchingCubes(int w, int h, const QColor &background,
                                                    std::vector<std::size_t> &survivors) {
  if (!m_scan || !m_volume)
    return btv::makeError(
        tr("marching cubes: the reference needs the original scan, not a converted .btv file")
            .toStdString());
  if (!m_meshRenderer) {
    auto r = MeshRenderer::create();
    if (!r)
      return r.error();
    m_meshRenderer = std::move(r).value();
    m_meshSlots = 0;
  }
  const std::vector<btv::IsoSurface> surfaces = m_config.renderSurfaces();
  if (m_meshScanGeneration != m_scanGeneration)
    m_meshSlots = 0;
  m_meshScanGeneration = m_scanGeneration;
  survivors.clear();
  for (std::size_t k = 0; k < surfaces.size(); ++k) {
    // Only a surface whose isovalue changed is extracted again.
    if (static_cast<int>(k) >= m_meshSlots || m_meshIso[k] != surfaces[k].value) {
      const MeshRenderer::Mesh mesh = MarchingCubes::extract(*m_scan, surfaces[k].value);
      m_meshRenderer->setMesh(static_cast<int>(k), mesh);
      m_meshIso[k] = surfaces[k].value;
      m_meshTriangles[k] = mesh.triangles();
    }
    survivors.push_back(m_meshTriangles[k]);
  }
  m_meshSlots = std::max(m_meshSlots, static_cast<int>(surfaces.size()));
  if (surfaces.empty()) {
    QImage empty(w, h, QImage::Format_RGBA8888);
    empty.fill(background);
    return empty;
  }
  btv::Camera cam = m_camera;
  cam.perspective = m_config.perspective;
  const Eigen::Vector4f bg(
      static_cast<float>(background.redF()), static_cast<float>(background.greenF()),
      static_cast<float>(background.blueF()), static_cast<float>(background.alphaF()));
  return m_meshRenderer->render(btv::viewMatrices(cam, *m_volume, w, h),
                                m_volume->latticeOffset().cast<float>(), surfaces, w, h, bg,
                                m_config.phong);
}

void ViewWidget::setScan(std::shared_ptr<const btv::ScalarVolume> scan) {
  if (scan != m_scan)
    ++m_scanGeneration;
  m_scan = std::move(scan);
  if (m_config.marchingCubes)
    invalidate();
}

void ViewWidget::setConfig(const ViewConfig &config) {
  if (config == m_config)
    return;
  m_config = config;
  invalidate();
}

void ViewWidget::setCamera(const btv::Camera &camera) {
  m_camera = camera;
  invalidate();
}

void ViewWidget::setStandardView(btv::StandardView view, double azimuth, double elevation,
                                 double zoom) {
  m_standard = view;
  m_azimuth = azimuth;
  m_elevation = elevation;
  m_zoom = zoom;
  resetCamera();
}

void ViewWidget::resetCamera() {
  if (m_volume) {
    m_camera = btv::Camera::standard(*m_volume, m_standard, m_azimuth, m_elevation);
    m_camera.zoom = m_zoom;
  }
  invalidate();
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

btv::Result<QImage> ViewWidget::renderOffscreen(int width, int height, const QColor &background) {
  if (!m_volume)
    return btv::makeError(tr("screenshot: no volume is shown").toStdString());
  makeCurrent();
  auto *f = context()->extraFunctions();
  GLint vao = 0;
  f->glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
  std::vector<std::size_t> survivors;
  btv::Result<QImage> out = renderFrame(width, height, background, survivors);
  f->glBindVertexArray(static_cast<GLuint>(vao));
  doneCurrent();
  m_dirty = true; // the renderer's targets now have the screenshot's size
  update();
  return out;
}

void ViewWidget::mousePressEvent(QMouseEvent *event) {
  m_lastPos = event->position().toPoint();
  emit activated(this);
}

void ViewWidget::mouseMoveEvent(QMouseEvent *event) {
  if (!m_volume)
    return;
  const QPoint pos = event->position().toPoint();
  const QPoint d = pos - m_lastPos;
  m_lastPos = pos;
  const Eigen::Vector3d f = m_camera.forward.normalized();
  const Eigen::Vector3d right = f.cross(m_camera.up).normalized();
  const Eigen::Vector3d up = right.cross(f);
  const bool pan =
      (event->buttons() & (Qt::RightButton | Qt::MiddleButton)) ||
      ((event->buttons() & Qt::LeftButton) && (event->modifiers() & Qt::ShiftModifier));
  if (pan) {
    const double mmPerPixel = 2.0 * m_camera.halfHeight / m_camera.zoom / std::max(1, height());
    m_camera.target += (-d.x() * right + d.y() * up) * mmPerPixel;
  } else if (event->buttons() & Qt::LeftButton) {
    // Turntable: horizontal motion turns about the image's up axis, vertical about its right axis.
    const double k = M_PI / 360.0;
    const Eigen::AngleAxisd yaw(-d.x() * k, up), pitch(-d.y() * k, right);
    const Eigen::Matrix3d r = (pitch * yaw).toRotationMatrix();
    m_camera.forward = (r * f).normalized();
    m_camera.up = (r * up).normalized();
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
  if (!m_volume)
    return;
  const double steps = event->angleDelta().y() / 120.0;
  m_camera.zoom = std::clamp(m_camera.zoom * std::pow(1.15, steps), 0.05, 50.0);
  beginInteraction();
  invalidate();
  emit cameraEdited(this);
}

} // namespace btview
