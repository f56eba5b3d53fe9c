#include "Compositor.h"

#include "SceneRender.h"

#include <QCoreApplication>
#include <QFontMetrics>
#include <QPen>

#include <cstring>

namespace btview {

namespace {
QColor qcolor(const std::array<int, 3> &rgb) {
  return QColor(rgb[0], rgb[1], rgb[2]);
}

int qtAlign(btv::TextAlign a) {
  switch (a) {
  case btv::TextAlign::TopLeft:
    return Qt::AlignLeft | Qt::AlignTop;
  case btv::TextAlign::TopCentre:
    return Qt::AlignHCenter;
  case btv::TextAlign::Left:
    return Qt::AlignVCenter | Qt::AlignLeft;
  case btv::TextAlign::Right:
    return Qt::AlignVCenter | Qt::AlignRight;
  case btv::TextAlign::Centre:
    return Qt::AlignCenter;
  }
  return Qt::AlignCenter;
}

std::map<QString, QString> toQt(const std::map<std::string, std::string> &text) {
  std::map<QString, QString> out;
  for (const auto &[k, v] : text)
    out[QString::fromStdString(k)] = QString::fromStdString(v);
  return out;
}

btv::ViewState state(const ComposedView &v) {
  btv::ViewState s;
  s.settings = v.config;
  s.camera = v.camera;
  return s;
}
} // namespace

QtCanvas::QtCanvas(QPainter &painter) : m_painter(painter), m_base(painter.font()) {
  m_painter.save();
  m_painter.setRenderHint(QPainter::Antialiasing);
}

QtCanvas::~QtCanvas() {
  m_painter.restore();
}

QFont QtCanvas::font(const btv::TextStyle &style) const {
  QFont f = m_base;
  f.setBold(style.bold);
  f.setPixelSize(style.pixelSize);
  return f;
}

void QtCanvas::text(double x, double y, double w, double h, btv::TextAlign align,
                    const std::string &text, const btv::TextStyle &style,
                    const std::array<int, 3> &rgb) {
  m_painter.setFont(font(style));
  m_painter.setPen(qcolor(rgb));
  m_painter.drawText(QRectF(x, y, w, h), qtAlign(align), QString::fromStdString(text));
}

void QtCanvas::line(const glm::dvec2 &a, const glm::dvec2 &b, double width,
                    const std::array<int, 3> &rgb) {
  m_painter.setPen(QPen(qcolor(rgb), width));
  m_painter.drawLine(QPointF(a.x, a.y), QPointF(b.x, b.y));
}

int QtCanvas::textWidth(const std::string &text, const btv::TextStyle &style) const {
  return QFontMetrics(font(style)).horizontalAdvance(QString::fromStdString(text));
}

int QtCanvas::lineHeight(const btv::TextStyle &style) const {
  return QFontMetrics(font(style)).height();
}

QRect Compositor::tile(int index, int views, QSize size) {
  const btv::PixelRect t = btv::Compositor::tile(index, views, size.width(), size.height());
  return {t.x, t.y, t.width, t.height};
}

QString Compositor::caption(const ViewConfig &config) {
  return config.marchingCubes ? QCoreApplication::translate("btview::Compositor",
                                                            "Marching cubes (VTK flying edges)")
                              : FilterChoice(config.choice).caption();
}

std::string Compositor::software(bool cpu) {
  return cpu ? "BTView " BTV_VERSION " (CPU ray caster)" : "BTView " BTV_VERSION;
}

QImage Compositor::compose(QSize size, const QColor &background,
                           const std::vector<ComposedView> &views, bool annotate) {
  // The views' pixels are read where they are and copied once, into the output.
  std::vector<QImage> images;
  images.reserve(views.size());
  std::vector<btv::ComposedView> parts;
  parts.reserve(views.size());
  for (const ComposedView &v : views) {
    images.push_back(v.image.format() == QImage::Format_RGBA8888
                         ? v.image
                         : v.image.convertToFormat(QImage::Format_RGBA8888));
    const QImage &in = images.back();
    parts.push_back({btv::RgbaView{in.constBits(), in.width(), in.height(),
                                   static_cast<std::size_t>(in.bytesPerLine())},
                     state(v), caption(v.config).toStdString(), v.orientationAssumed});
  }
  const QColor bg = background.toRgb();
  QImage out(size, QImage::Format_RGBA8888);
  btv::Compositor::composeInto(
      out.bits(), size.width(), size.height(), static_cast<std::size_t>(out.bytesPerLine()),
      {static_cast<std::uint8_t>(bg.red()), static_cast<std::uint8_t>(bg.green()),
       static_cast<std::uint8_t>(bg.blue()), static_cast<std::uint8_t>(bg.alpha())},
      parts);
  if (!annotate)
    return out;
  QPainter p(&out);
  {
    QtCanvas canvas(p);
    btv::Compositor::annotate(canvas, size.width(), size.height(), parts);
  }
  p.end();
  return out;
}

std::map<QString, QString> Compositor::metadata(const QString &scan, const ViewConfig &config,
                                                const btv::Camera &camera) {
  btv::ViewState s;
  s.settings = config;
  s.camera = camera;
  return toQt(btv::Compositor::metadata(scan.toStdString(), s, software()));
}

std::map<QString, QString> Compositor::metadata(const QString &scan,
                                                const std::vector<ComposedView> &views, int active,
                                                bool cpu) {
  std::vector<btv::ComposedView> parts;
  parts.reserve(views.size());
  for (const ComposedView &v : views)
    parts.push_back({{}, state(v), {}});
  return toQt(btv::Compositor::metadata(scan.toStdString(), parts, active, software(cpu)));
}

} // namespace btview
