#include "HistogramWidget.h"

#include <QLocale>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace btview {

HistogramWidget::HistogramWidget(QWidget *parent) : QWidget(parent) {
  setMinimumHeight(70);
  setMouseTracking(false);
  setToolTip(tr("Drag a marker to move its isovalue"));
}

void HistogramWidget::setStats(std::shared_ptr<const ScanStats> stats) {
  m_stats = std::move(stats);
  update();
}

void HistogramWidget::setSurfaces(const std::vector<Surface> &surfaces) {
  m_surfaces = surfaces;
  update();
}

QRectF HistogramWidget::plotRect() const {
  return QRectF(rect()).adjusted(4, 4, -4, -16);
}

float HistogramWidget::valueAt(double x) const {
  if (!m_stats)
    return 0.0f;
  const QRectF r = plotRect();
  const double t = std::clamp((x - r.left()) / r.width(), 0.0, 1.0);
  return static_cast<float>(m_stats->minimum + t * (m_stats->maximum - m_stats->minimum));
}

double HistogramWidget::xOf(float value) const {
  const QRectF r = plotRect();
  if (!m_stats)
    return r.left();
  return r.left() + r.width() * (value - m_stats->minimum) / (m_stats->maximum - m_stats->minimum);
}

void HistogramWidget::paintEvent(QPaintEvent *) {
  QPainter p(this);
  p.fillRect(rect(), palette().base());
  const QRectF r = plotRect();
  if (!m_stats) {
    p.setPen(palette().placeholderText().color());
    p.drawText(rect(), Qt::AlignCenter, tr("No scan"));
    return;
  }
  double top = 1.0;
  for (double b : m_stats->bins)
    top = std::max(top, std::log1p(b));
  QPainterPath path(r.bottomLeft());
  const int n = static_cast<int>(m_stats->bins.size());
  for (int i = 0; i < n; ++i) {
    const double h = std::log1p(m_stats->bins[static_cast<std::size_t>(i)]) / top * r.height();
    path.lineTo(r.left() + r.width() * i / n, r.bottom() - h);
    path.lineTo(r.left() + r.width() * (i + 1) / n, r.bottom() - h);
  }
  path.lineTo(r.bottomRight());
  p.fillPath(path, palette().mid());
  p.setPen(palette().text().color());
  p.drawText(QRectF(r.left(), r.bottom(), r.width(), 16), Qt::AlignLeft | Qt::AlignVCenter,
             QLocale().toString(m_stats->minimum, 'g', 5));
  p.drawText(QRectF(r.left(), r.bottom(), r.width(), 16), Qt::AlignRight | Qt::AlignVCenter,
             QLocale().toString(m_stats->maximum, 'g', 5));
  for (std::size_t i = 0; i < m_surfaces.size(); ++i) {
    const Surface &s = m_surfaces[i];
    const double x = xOf(s.value);
    p.setPen(QPen(s.visible ? toQColor(s.color) : palette().mid().color(), s.visible ? 3 : 1,
                  s.visible ? Qt::SolidLine : Qt::DashLine));
    p.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
    p.drawText(QRectF(x - 10, r.top(), 20, 14), Qt::AlignCenter, QString::number(i + 1));
  }
}

void HistogramWidget::mousePressEvent(QMouseEvent *event) {
  m_dragging = -1;
  double best = 8.0;
  for (std::size_t i = 0; i < m_surfaces.size(); ++i) {
    const double d = std::abs(xOf(m_surfaces[i].value) - event->position().x());
    if (d < best) {
      best = d;
      m_dragging = static_cast<int>(i);
    }
  }
}

void HistogramWidget::mouseMoveEvent(QMouseEvent *event) {
  if (m_dragging < 0 || !m_stats)
    return;
  const float v = valueAt(event->position().x());
  m_surfaces[static_cast<std::size_t>(m_dragging)].value = v;
  update();
  emit isoDragged(m_dragging, v);
}

void HistogramWidget::mouseReleaseEvent(QMouseEvent *) {
  m_dragging = -1;
}

} // namespace btview
