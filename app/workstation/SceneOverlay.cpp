#include "SceneOverlay.h"

#include "SliceRender.h"

#include <QPen>
#include <QPolygonF>

#include <algorithm>
#include <glm/glm.hpp>

namespace btview {

std::vector<PlaneOutline> planeOutlines(const Eigen::Vector3i &dims,
                                        const btv::Placement &placement,
                                        const std::vector<SlicePlane> &planes) {
  std::vector<PlaneOutline> out;
  for (const SlicePlane &p : planes) {
    const btv::SliceGeometry g = btv::SliceGeometry::of(dims, placement, p.axis, p.index);
    const double w = g.width - 0.5, h = g.height - 0.5;
    out.push_back(PlaneOutline{
        p.axis,
        {g.patient(-0.5, -0.5), g.patient(w, -0.5), g.patient(w, h), g.patient(-0.5, h)},
        p.color.isValid() ? p.color : sliceColor(p.axis)});
  }
  return out;
}

std::optional<QPointF> projectToView(const btv::Camera &camera, const btv::BTVolume &volume,
                                     QSize size, const Eigen::Vector3d &patient) {
  const btv::ViewMatrices vm = btv::viewMatrices(camera, volume, size.width(), size.height());
  const glm::dvec4 lattice =
      glm::inverse(vm.latticeToPatient) * glm::dvec4(patient[0], patient[1], patient[2], 1.0);
  const glm::dvec4 clip = vm.latticeToClip * lattice;
  if (clip.w <= 0.0)
    return std::nullopt;
  return QPointF((clip.x / clip.w + 1.0) * 0.5 * size.width(),
                 (1.0 - clip.y / clip.w) * 0.5 * size.height());
}

std::vector<CropFace> cropFaces(const std::pair<Eigen::Vector3d, Eigen::Vector3d> &box) {
  const auto &[lo, hi] = box;
  std::vector<CropFace> out;
  for (int a = 0; a < 3; ++a)
    for (const bool high : {false, true}) {
      Eigen::Vector3d c = 0.5 * (lo + hi);
      c[a] = high ? hi[a] : lo[a];
      out.push_back(CropFace{a, high, c});
    }
  return out;
}

void moveCropFace(std::pair<Eigen::Vector3d, Eigen::Vector3d> &box, int axis, bool high,
                  double to) {
  auto &[lo, hi] = box;
  if (high)
    hi[axis] = std::max(to, lo[axis] + 1.0);
  else
    lo[axis] = std::min(to, hi[axis] - 1.0);
}

void drawSceneOverlay(QPainter &painter, const btv::Camera &camera, const btv::BTVolume &volume,
                      QSize size, const SceneOverlay &overlay) {
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing);
  const auto project = [&](const Eigen::Vector3d &p) {
    return projectToView(camera, volume, size, p);
  };
  if (overlay.cropBox) {
    // The box's twelve edges, dashed, and a square handle at each face's centre.
    const auto &[lo, hi] = *overlay.cropBox;
    const auto corner = [&](int i) {
      return Eigen::Vector3d((i & 1) ? hi[0] : lo[0], (i & 2) ? hi[1] : lo[1],
                             (i & 4) ? hi[2] : lo[2]);
    };
    painter.setPen(QPen(cropBoxColor(), 1.2, Qt::DashLine));
    for (int i = 0; i < 8; ++i)
      for (int bit = 1; bit < 8; bit <<= 1)
        if (!(i & bit))
          if (auto a = project(corner(i)), b = project(corner(i | bit)); a && b)
            painter.drawLine(*a, *b);
    for (const CropFace &f : cropFaces(*overlay.cropBox))
      if (auto at = project(f.centre))
        painter.fillRect(QRectF(*at - QPointF(3.5, 3.5), QSizeF(7, 7)), cropBoxColor());
  }
  for (const PlaneOutline &plane : overlay.planes) {
    QPolygonF outline;
    for (const Eigen::Vector3d &c : plane.corners)
      if (auto at = project(c))
        outline << *at;
    if (outline.size() != 4)
      continue;
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(plane.color.isValid() ? plane.color : sliceColor(plane.axis), 1.5));
    painter.drawPolygon(outline);
  }
  for (const Measurement &m : overlay.measurements) {
    QPolygonF line;
    for (const Eigen::Vector3d &p : m.points)
      if (auto at = project(p))
        line << *at;
    if (line.size() == static_cast<int>(m.points.size()))
      drawMeasurement(painter, line, m, true);
  }
  if (const auto at = overlay.cursor ? project(*overlay.cursor) : std::nullopt) {
    painter.setBrush(Qt::NoBrush);
    for (const auto &[colour, width] :
         {std::pair{QColor(0, 0, 0, 160), 4.0}, std::pair{QColor(255, 230, 0), 1.5}}) {
      painter.setPen(QPen(colour, width));
      painter.drawEllipse(*at, 6.0, 6.0);
      painter.drawLine(*at - QPointF(12, 0), *at - QPointF(7, 0));
      painter.drawLine(*at + QPointF(7, 0), *at + QPointF(12, 0));
      painter.drawLine(*at - QPointF(0, 12), *at - QPointF(0, 7));
      painter.drawLine(*at + QPointF(0, 7), *at + QPointF(0, 12));
    }
  }
  painter.restore();
}

} // namespace btview
