#include "Measurement.h"

#include <QLocale>

#include <algorithm>
#include <cmath>

namespace btview {

double Measurement::value() const {
  if (points.size() == 2)
    return (points[1] - points[0]).norm();
  if (points.size() == 3) {
    const Eigen::Vector3d a = points[0] - points[1], b = points[2] - points[1];
    const double n = a.norm() * b.norm();
    if (n == 0.0)
      return 0.0;
    return std::acos(std::clamp(a.dot(b) / n, -1.0, 1.0)) * 180.0 / M_PI;
  }
  return 0.0;
}

QString Measurement::text() const {
  return isAngle() ? QStringLiteral("%1°").arg(QLocale().toString(value(), 'f', 1))
                   : QStringLiteral("%1 mm").arg(QLocale().toString(value(), 'f', 2));
}

} // namespace btview
