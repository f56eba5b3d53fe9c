#include "OrientationMarker.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace btview {

namespace {
// LPS: +x left, +y posterior, +z superior.
QChar axisLetter(int axis, bool positive) {
  static const char pos[] = {'L', 'P', 'S'}, neg[] = {'R', 'A', 'I'};
  return QLatin1Char(positive ? pos[axis] : neg[axis]);
}
} // namespace

QString OrientationMarker::letters(const glm::dvec3 &lps) {
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return std::abs(lps[a]) > std::abs(lps[b]); });
  QString s(axisLetter(order[0], lps[order[0]] > 0));
  if (std::abs(lps[order[1]]) > std::tan(std::numbers::pi / 6.0) * std::abs(lps[order[0]]))
    s += axisLetter(order[1], lps[order[1]] > 0);
  return s;
}

OrientationMarker::Letters OrientationMarker::edgeLetters(const btv::Camera &c) {
  const glm::dvec3 right = c.right(), up = c.imageUp();
  return {letters(-right), letters(right), letters(up), letters(-up)};
}

double OrientationMarker::exportScale(const QSize &size) {
  return std::max(1.0, std::min(size.width(), size.height()) / 800.0);
}

void OrientationMarker::paint(QPainter &p, const QRect &area, const btv::Camera &c, int topMargin,
                              double scale) {
  const glm::dvec3 f = glm::normalize(c.forward), right = c.right(), up = c.imageUp();
  p.save();
  p.setRenderHint(QPainter::Antialiasing);
  QFont font = p.font();
  font.setBold(true);
  font.setPixelSize(std::clamp(area.height() / 22, 10, static_cast<int>(18 * scale)));
  p.setFont(font);
  const QFontMetrics fm(font);

  // Edge letters, centred on each edge.
  const Letters l = edgeLetters(c);
  p.setPen(QColor(255, 230, 120));
  const int m = static_cast<int>(std::lround(4 * scale));
  p.drawText(QRect(area.left() + m, area.top(), fm.horizontalAdvance(l.left) + 2, area.height()),
             Qt::AlignVCenter | Qt::AlignLeft, l.left);
  p.drawText(QRect(area.right() - m - fm.horizontalAdvance(l.right) - 2, area.top(),
                   fm.horizontalAdvance(l.right) + 2, area.height()),
             Qt::AlignVCenter | Qt::AlignRight, l.right);
  p.drawText(QRect(area.left(), area.top() + m + topMargin, area.width(), fm.height()),
             Qt::AlignHCenter, l.top);
  p.drawText(QRect(area.left(), area.bottom() - m - fm.height(), area.width(), fm.height()),
             Qt::AlignHCenter, l.bottom);

  // Axis triad: the L, P and S axes projected onto the image, drawn back to front.
  const int r = std::clamp(area.height() / 12, 14, static_cast<int>(40 * scale));
  const QPointF o(area.left() + r + 2 * m + fm.height(), area.bottom() - r - 2 * m - fm.height());
  struct Axis {
    int index;
    double depth;
  };
  std::array<Axis, 3> axes{};
  for (int i = 0; i < 3; ++i)
    axes[static_cast<std::size_t>(i)] = {i, f[i]};
  std::sort(axes.begin(), axes.end(),
            [](const Axis &a, const Axis &b) { return a.depth > b.depth; });
  static const QColor colors[] = {QColor(230, 80, 80), QColor(90, 200, 90), QColor(90, 140, 240)};
  for (const Axis &a : axes) {
    // The patient axis a.index, projected onto the image's right and up axes.
    const QPointF axis(right[a.index], -up[a.index]);
    const QPointF tip = o + axis * r;
    p.setPen(QPen(colors[a.index], 2.0 * scale));
    p.drawLine(o, tip);
    const QPointF label = o + axis * (r + fm.height() * 0.6);
    p.drawText(QRectF(label.x() - fm.height(), label.y() - fm.height() / 2.0, 2.0 * fm.height(),
                      fm.height()),
               Qt::AlignCenter, QString(axisLetter(a.index, true)));
  }
  p.restore();
}

} // namespace btview
