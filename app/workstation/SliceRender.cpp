#include "SliceRender.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace btview {

QColor sliceColor(btv::SliceAxis axis) {
  switch (axis) {
  case btv::SliceAxis::Axial:
    return {240, 80, 70};
  case btv::SliceAxis::Sagittal:
    return {240, 210, 60};
  case btv::SliceAxis::Coronal:
    return {90, 200, 90};
  }
  return {200, 200, 200};
}

QColor sliceViewColor(int view) {
  if (view >= 0 && view < 3)
    return sliceColor(kSliceViewAxes[view]);
  return {200, 110, 240};
}

std::vector<SlicePlane> shownSlicePlanes(const btv::ScalarVolume &scan, const Layout &layout,
                                         const std::vector<SliceViewState> &slices) {
  std::vector<SlicePlane> planes;
  for (std::size_t i = 0; i < slices.size(); ++i) {
    if (!layout.showsSliceView(static_cast<int>(i)))
      continue;
    const SlicePlane plane{slices[i].axis, sliceGeometry(scan, slices[i]).index,
                           sliceViewColor(static_cast<int>(i))};
    const bool drawn = std::any_of(planes.begin(), planes.end(), [&](const SlicePlane &p) {
      return p.axis == plane.axis && p.index == plane.index;
    });
    if (!drawn)
      planes.push_back(plane);
  }
  return planes;
}

void drawMeasurement(QPainter &p, const QPolygonF &at, const Measurement &m, bool solid) {
  p.setPen(QPen(QColor(80, 230, 255), 1.5, solid ? Qt::SolidLine : Qt::DashLine));
  p.setBrush(Qt::NoBrush);
  p.drawPolyline(at);
  for (const QPointF &q : at)
    p.drawEllipse(q, 3.0, 3.0);
  if (m.points.size() >= 2)
    p.drawText(at[m.isAngle() ? 1 : 0] + QPointF(6, -6), m.text());
}

btv::SliceGeometry sliceGeometry(const btv::ScalarVolume &scan, const SliceViewState &state) {
  const btv::SliceGeometry first = btv::SliceGeometry::of(scan.dims, scan.placement, state.axis, 0);
  return btv::SliceGeometry::of(scan.dims, scan.placement, state.axis,
                                state.index < 0 ? first.count / 2 : state.index);
}

QTransform sliceToView(const btv::SliceGeometry &g, QSize size, const SliceViewState &state) {
  // Pixel centres 0 … width-1: the plane spans width × height pixels, each pixelMm square.
  const double scale = std::min(size.width() / static_cast<double>(g.width),
                                size.height() / static_cast<double>(g.height)) *
                       state.zoom;
  QTransform t;
  t.translate(size.width() / 2.0 + state.pan.x(), size.height() / 2.0 + state.pan.y());
  t.scale(scale, scale);
  t.translate(-(g.width - 1) / 2.0, -(g.height - 1) / 2.0);
  return t;
}

QColor cropBoxColor() {
  return {80, 200, 255};
}

std::vector<CropEdge> cropBoxEdges(const std::pair<Eigen::Vector3d, Eigen::Vector3d> &box,
                                   const btv::SliceGeometry &g) {
  // The slice planes are the patient's: its normal is one patient axis, the other two lie in it.
  int n = 0;
  g.normal.cwiseAbs().maxCoeff(&n);
  const auto &[lo, hi] = box;
  const double at = g.position() / g.normal[n];
  if (at < lo[n] || at > hi[n])
    return {};
  const int u = (n + 1) % 3, v = (n + 2) % 3;
  const auto point = [&](double pu, double pv) {
    Eigen::Vector3d p;
    p[n] = at;
    p[u] = pu;
    p[v] = pv;
    return p;
  };
  return {CropEdge{u, false, point(lo[u], lo[v]), point(lo[u], hi[v])},
          CropEdge{u, true, point(hi[u], lo[v]), point(hi[u], hi[v])},
          CropEdge{v, false, point(lo[u], lo[v]), point(hi[u], lo[v])},
          CropEdge{v, true, point(lo[u], hi[v]), point(hi[u], hi[v])}};
}

std::vector<SliceViewState> initialSliceViews() {
  std::vector<SliceViewState> slices;
  for (const btv::SliceAxis axis : kSliceViewAxes)
    slices.push_back(SliceViewState{axis});
  for (const Layout &l : layouts())
    for (const LayoutView &v : l.views)
      if (v.kind != ViewKind::Volume && v.reconstruction)
        slices.at(static_cast<std::size_t>(v.index)).reconstruction = true;
  return slices;
}

SliceFrame renderSlice(const SliceScene &scene, const SliceViewState &state, QSize size,
                       bool annotate) {
  QElapsedTimer timer;
  timer.start();
  SliceFrame frame;
  frame.image = QImage(size, QImage::Format_RGB32);
  frame.image.fill(Qt::black);
  if (!scene.scan || size.isEmpty())
    return frame;
  const btv::ScalarVolume &scan = *scene.scan;
  const btv::SliceGeometry g = sliceGeometry(scan, state);
  frame.geometry = g;
  frame.toView = sliceToView(g, size, state);

  // The grey values: the samples, or the BT reconstruction where there is a volume.
  const bool bt = state.reconstruction && scene.volume;
  frame.reconstruction = bt;
  std::vector<float> reconstruction;
  if (scene.volume && (bt || !scene.surfaces.empty()))
    reconstruction = btv::sliceReconstruction(*scene.volume, g);
  std::vector<float> values = btv::sliceSamples(scan, g);
  // An on-demand volume holds the reconstruction only in its converted bricks (about the
  // isosurfaces): elsewhere the samples show, dimmed, and the caption says so.
  std::vector<bool> unconverted;
  if (bt) {
    unconverted.assign(values.size(), false);
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (std::isnan(reconstruction[i]))
        unconverted[i] = true;
      else
        values[i] = reconstruction[i];
    }
    frame.unconverted = std::count(unconverted.begin(), unconverted.end(), true) > 0;
  }
  std::vector<std::uint8_t> grey = btv::windowed(values, scene.window);
  for (std::size_t i = 0; i < unconverted.size(); ++i)
    if (unconverted[i])
      grey[i] = static_cast<std::uint8_t>(grey[i] / 2);
  QImage plane(g.width, g.height, QImage::Format_Grayscale8);
  for (int r = 0; r < g.height; ++r)
    std::copy_n(grey.data() + static_cast<std::size_t>(r) * g.width, g.width, plane.scanLine(r));

  QPainter p(&frame.image);
  p.setRenderHint(QPainter::SmoothPixmapTransform, true);
  p.setRenderHint(QPainter::Antialiasing, true);
  // The image's pixel (c, r) is centred at slice pixel (c, r): its square spans ±0.5.
  p.setTransform(QTransform::fromTranslate(-0.5, -0.5) * frame.toView);
  p.drawImage(QPointF(0, 0), plane);
  p.setTransform(frame.toView);

  // The isosurfaces' exact contours, in their colours.
  if (scene.volume)
    for (const Surface &s : scene.surfaces) {
      if (!s.visible)
        continue;
      const std::vector<btv::ContourSegment> segments =
          btv::contours(*scene.volume, g, s.value, &reconstruction);
      frame.contourSegments += segments.size();
      QPainterPath path;
      for (const btv::ContourSegment &c : segments) {
        path.moveTo(c.a.x(), c.a.y());
        path.lineTo(c.b.x(), c.b.y());
      }
      QPen pen(toQColor(s.color), 1.5);
      pen.setCosmetic(true);
      p.strokePath(path, pen);
    }

  // The other slice views' planes, and the cursor.
  const auto line = [&](const btv::SliceGeometry &other, const QColor &color) {
    // The plane normal·x = position meets this plane in a line; both are patient axis planes.
    const Eigen::Vector3d o = g.origin;
    const double along = (other.position() - other.normal.dot(o));
    QPen pen(color, 1.0);
    pen.setCosmetic(true);
    p.setPen(pen);
    if (std::abs(other.normal.dot(g.right)) > 1e-9) {
      const double c = along / other.normal.dot(g.right);
      p.drawLine(QPointF(c, -0.5), QPointF(c, g.height - 0.5));
    } else if (std::abs(other.normal.dot(g.down)) > 1e-9) {
      const double r = along / other.normal.dot(g.down);
      p.drawLine(QPointF(-0.5, r), QPointF(g.width - 0.5, r));
    }
  };
  for (const SlicePlane &other : scene.planes)
    if (other.axis != state.axis)
      line(sliceGeometry(scan, SliceViewState{other.axis, other.index}),
           other.color.isValid() ? other.color : sliceColor(other.axis));
  if (scene.cropBox) {
    // The crop box's section: dashed, a square handle at the middle of each edge.
    p.resetTransform();
    QPen pen(cropBoxColor(), 1.5, Qt::DashLine);
    p.setBrush(Qt::NoBrush);
    for (const CropEdge &e : cropBoxEdges(*scene.cropBox, g)) {
      const Eigen::Vector2d a = g.pixel(e.a), b = g.pixel(e.b);
      const QPointF va = frame.toView.map(QPointF(a.x(), a.y()));
      const QPointF vb = frame.toView.map(QPointF(b.x(), b.y()));
      p.setPen(pen);
      p.drawLine(va, vb);
      p.setPen(QPen(cropBoxColor(), 1.0));
      p.fillRect(QRectF(0.5 * (va + vb) - QPointF(3, 3), QSizeF(6, 6)), cropBoxColor());
    }
    p.setTransform(frame.toView);
  }
  for (const Measurement &m : scene.measurements) {
    QPolygonF line;
    bool near = true;
    for (const Eigen::Vector3d &pt : m.points) {
      const Eigen::Vector2d px = g.pixel(pt);
      line << frame.toView.map(QPointF(px.x(), px.y()));
      near = near && std::abs(g.normal.dot(pt) - g.position()) <= g.spacingMm;
    }
    p.resetTransform();
    drawMeasurement(p, line, m, near);
    p.setTransform(frame.toView);
  }
  if (scene.cursor) {
    const Eigen::Vector2d c = g.pixel(*scene.cursor);
    p.resetTransform();
    const QPointF at = frame.toView.map(QPointF(c.x(), c.y()));
    QPen pen(QColor(255, 255, 255), 1.5);
    p.setPen(pen);
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(at, 5.0, 5.0);
    p.drawLine(at + QPointF(-12, 0), at + QPointF(-6, 0));
    p.drawLine(at + QPointF(6, 0), at + QPointF(12, 0));
    p.drawLine(at + QPointF(0, -12), at + QPointF(0, -6));
    p.drawLine(at + QPointF(0, 6), at + QPointF(0, 12));
  }
  p.resetTransform();

  if (annotate) {
    // The letters at the edges: yellow, or grey with "?" where the orientation is a guess.
    QFont f = p.font();
    f.setBold(true);
    f.setPixelSize(std::clamp(size.height() / 22, 10, 18));
    p.setFont(f);
    p.setPen(g.assumed ? QColor(170, 170, 170) : QColor(255, 230, 120));
    const QString q = g.assumed ? QStringLiteral("?") : QString();
    const QRect area = QRect(QPoint(0, 0), size).adjusted(4, 4, -4, -4);
    p.drawText(area, Qt::AlignLeft | Qt::AlignVCenter, QChar(g.letters[0]) + q);
    p.drawText(area, Qt::AlignRight | Qt::AlignVCenter, QChar(g.letters[1]) + q);
    p.drawText(area, Qt::AlignHCenter | Qt::AlignTop, QChar(g.letters[2]) + q);
    p.drawText(area, Qt::AlignHCenter | Qt::AlignBottom, QChar(g.letters[3]) + q);
    // Which plane, and where: "Axial 137/275  S −542.8 mm", in the view's colour.
    f.setBold(false);
    f.setPixelSize(std::clamp(size.height() / 28, 9, 14));
    p.setFont(f);
    const QColor own = scene.color.isValid() ? scene.color : sliceColor(state.axis);
    p.setPen(own);
    static const char *const names[] = {QT_TRANSLATE_NOOP("btview::SliceRender", "Axial"),
                                        QT_TRANSLATE_NOOP("btview::SliceRender", "Coronal"),
                                        QT_TRANSLATE_NOOP("btview::SliceRender", "Sagittal")};
    // "Axial 137/275", and what the grey values are where they are the BT reconstruction
    // (asked for without a volume, the samples show, and say nothing).
    p.drawText(
        area, Qt::AlignLeft | Qt::AlignTop,
        QStringLiteral("%1 %2/%3%4")
            .arg(QCoreApplication::translate("btview::SliceRender",
                                             names[static_cast<int>(state.axis)]))
            .arg(g.index + 1)
            .arg(g.count)
            .arg(!bt ? QString()
                 : frame.unconverted
                     ? QStringLiteral("\n") +
                           QCoreApplication::translate(
                               "btview::SliceRender",
                               "BT reconstruction (dimmed: samples, not converted)")
                     : QStringLiteral("\n") + QCoreApplication::translate("btview::SliceRender",
                                                                          "BT reconstruction")));
    // The frame in the view's colour.
    QPen frame(own, 2.0);
    p.setPen(frame);
    p.setBrush(Qt::NoBrush);
    p.drawRect(QRectF(1, 1, size.width() - 2, size.height() - 2));
  }
  p.end();
  frame.milliseconds = static_cast<double>(timer.nsecsElapsed()) / 1e6;
  return frame;
}

QImage composeLayout(const Layout &layout, QSize size, const QColor &background,
                     const std::vector<ComposedView> &volumes, const std::vector<MprSlice> &slices,
                     bool annotate, QStringList *names) {
  QImage whole(size, QImage::Format_RGBA8888);
  whole.fill(background);
  QPainter p(&whole);
  for (const LayoutView &v : layout.views) {
    const QRect cell = layout.cell(v, size);
    if (v.kind != ViewKind::Volume) {
      if (v.index < 0 || static_cast<std::size_t>(v.index) >= slices.size())
        continue;
      const MprSlice &s = slices[static_cast<std::size_t>(v.index)];
      const SliceFrame f = renderSlice(s.scene, s.state, cell.size(), annotate);
      p.drawImage(cell.topLeft(), f.image);
      if (names)
        *names << QStringLiteral("%1 %2/%3%4")
                      .arg(QString::fromLatin1(btv::sliceAxisName(s.state.axis)))
                      .arg(f.geometry.index)
                      .arg(f.geometry.count)
                      .arg(f.reconstruction ? QStringLiteral(" reconstruction") : QString());
    } else if (static_cast<std::size_t>(v.index) < volumes.size()) {
      p.drawImage(cell.topLeft(),
                  Compositor::compose(cell.size(), background,
                                      {volumes[static_cast<std::size_t>(v.index)]}, annotate));
    }
  }
  p.end();
  return whole;
}

} // namespace btview
