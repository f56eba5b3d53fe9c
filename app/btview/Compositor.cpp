#include "Compositor.h"

#include "OrientationMarker.h"
#include "SceneRender.h"

#include <QCoreApplication>
#include <QFont>
#include <QFontMetrics>
#include <QPainter>
#include <QStringList>

#include <algorithm>

namespace btview {

QRect Compositor::tile(int index, int views, QSize size) {
  const int cols = views == 1 ? 1 : 2, rows = views == 4 ? 2 : 1;
  const int c = index % cols, r = index / cols;
  const int x0 = c * size.width() / cols, x1 = (c + 1) * size.width() / cols;
  const int y0 = r * size.height() / rows, y1 = (r + 1) * size.height() / rows;
  return {x0, y0, x1 - x0, y1 - y0};
}

QString Compositor::caption(const ViewConfig &config) {
  return config.marchingCubes ? QCoreApplication::translate("btview::Compositor",
                                                            "Marching cubes (VTK flying edges)")
                              : FilterChoice(config.choice).caption();
}

QImage Compositor::compose(QSize size, const QColor &background,
                           const std::vector<ComposedView> &views) {
  QImage out(size, QImage::Format_RGBA8888);
  out.fill(background);
  QPainter p(&out);
  const int n = static_cast<int>(views.size());
  for (int i = 0; i < n; ++i) {
    const ComposedView &v = views[static_cast<std::size_t>(i)];
    const QRect t = tile(i, n, size);
    p.setCompositionMode(QPainter::CompositionMode_Source);
    p.drawImage(t.topLeft(), v.image);
    p.setCompositionMode(QPainter::CompositionMode_SourceOver);
    QFont font = p.font();
    font.setPixelSize(std::max(10, t.height() / 28));
    p.setFont(font);
    const int captionHeight = n > 1 ? QFontMetrics(font).height() + 6 : 0;
    OrientationMarker::paint(p, t, v.camera, captionHeight,
                             OrientationMarker::exportScale(t.size()));
    if (n > 1) {
      p.setPen(Qt::white);
      p.drawText(t.adjusted(8, 6, -8, -6), Qt::AlignLeft | Qt::AlignTop, caption(v.config));
    }
  }
  p.end();
  return out;
}

std::map<QString, QString>
Compositor::metadata(const QString &scan, const std::vector<ComposedView> &views, int active) {
  if (views.empty())
    return {};
  const ComposedView &a =
      views[static_cast<std::size_t>(std::clamp(active, 0, static_cast<int>(views.size()) - 1))];
  auto text = SceneRender::metadata(scan, a.config, a.camera);
  if (views.size() > 1) {
    QStringList ids;
    for (const ComposedView &v : views)
      ids << (v.config.marchingCubes ? QStringLiteral("marching-cubes") : FilterChoice(v.config.choice).id());
    text[QStringLiteral("Layout")] =
        views.size() == 2 ? QStringLiteral("1x2") : QStringLiteral("2x2");
    text[QStringLiteral("Filters")] = ids.join(QLatin1Char(','));
  }
  return text;
}

} // namespace btview
