#include "PacsLink.h"

#include <QDir>
#include <QPainter>
#include <QSettings>
#include <QStandardPaths>

#include <cstdio>

namespace btview {

PacsSettings PacsSettings::load() {
  QSettings s;
  PacsSettings p;
  p.node.calledAeTitle =
      s.value(QStringLiteral("pacs/aeTitle"), QString::fromStdString(p.node.calledAeTitle))
          .toString()
          .toStdString();
  p.node.host = s.value(QStringLiteral("pacs/host"), QString::fromStdString(p.node.host))
                    .toString()
                    .toStdString();
  p.node.port = s.value(QStringLiteral("pacs/port"), p.node.port).toInt();
  p.node.callingAeTitle =
      s.value(QStringLiteral("pacs/ourAeTitle"), QString::fromStdString(p.node.callingAeTitle))
          .toString()
          .toStdString();
  const QString cache = QStandardPaths::writableLocation(QStandardPaths::CacheLocation);
  p.cacheFolder =
      s.value(QStringLiteral("pacs/cacheFolder"), cache + QStringLiteral("/pacs")).toString();
  p.cacheMiB = s.value(QStringLiteral("pacs/cacheMiB"), p.cacheMiB).toLongLong();
  p.movePort = s.value(QStringLiteral("pacs/movePort"), 0).toInt();
  const QString data = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  p.sentFolder =
      s.value(QStringLiteral("pacs/sentFolder"), data + QStringLiteral("/sent")).toString();
  return p;
}

void PacsSettings::save() const {
  QSettings s;
  s.setValue(QStringLiteral("pacs/aeTitle"), QString::fromStdString(node.calledAeTitle));
  s.setValue(QStringLiteral("pacs/host"), QString::fromStdString(node.host));
  s.setValue(QStringLiteral("pacs/port"), node.port);
  s.setValue(QStringLiteral("pacs/ourAeTitle"), QString::fromStdString(node.callingAeTitle));
  s.setValue(QStringLiteral("pacs/cacheFolder"), cacheFolder);
  s.setValue(QStringLiteral("pacs/cacheMiB"), cacheMiB);
  s.setValue(QStringLiteral("pacs/movePort"), movePort);
  s.setValue(QStringLiteral("pacs/sentFolder"), sentFolder);
}

QString PacsSettings::folderFor(const QString &seriesUid) const {
  return QDir(cacheFolder).filePath(seriesUid);
}

std::pair<std::string, std::string> describeScreenshot(const std::vector<ViewConfig> &views,
                                                       const std::string &units) {
  const std::string unit = units.empty() ? std::string{} : " " + units;
  std::string shortText = "BTView 3D:", longText;
  for (std::size_t v = 0; v < views.size(); ++v) {
    const ViewConfig &c = views[v];
    std::string isos, isosLong;
    for (const btv::Surface &s : c.surfaces) {
      if (!s.visible || s.opacity <= 0.0f)
        continue;
      char value[32], opacity[16];
      std::snprintf(value, sizeof value, "%g", static_cast<double>(s.value));
      std::snprintf(opacity, sizeof opacity, "%.0f %%", 100.0 * static_cast<double>(s.opacity));
      isos += (isos.empty() ? " iso " : ", ") + std::string(value);
      isosLong +=
          (isosLong.empty() ? "" : ", ") + std::string(value) + unit + " (opacity " + opacity + ")";
    }
    const std::string filter =
        c.marchingCubes ? std::string("marching cubes") : FilterChoice(c.choice).id().toStdString();
    if (v == 0)
      shortText += isos + unit + "; " + filter;
    longText += (views.size() > 1 ? "View " + std::to_string(v + 1) + ": " : std::string{}) +
                "isosurfaces " + (isosLong.empty() ? std::string("none") : isosLong) + "; filter " +
                filter + "; " + (c.phong ? "Phong" : "Gooch") + " shading" +
                (c.clipping.empty() ? "" : "; clipped") + ". ";
  }
  if (views.size() > 1)
    shortText += " (+" + std::to_string(views.size() - 1) + " views)";
  if (shortText.size() > 64)
    shortText.resize(64);
  if (!longText.empty())
    longText.pop_back();
  return {shortText, longText};
}

btv::SecondaryCapture secondaryCapture(const QImage &image,
                                       const std::map<std::string, std::string> &metadata,
                                       const std::vector<ViewConfig> &views) {
  QImage rgb(image.size(), QImage::Format_RGB888);
  rgb.fill(Qt::black);
  {
    QPainter p(&rgb);
    p.drawImage(0, 0, image);
  }
  btv::SecondaryCapture sc;
  sc.width = rgb.width();
  sc.height = rgb.height();
  sc.rgb.resize(static_cast<std::size_t>(sc.width) * sc.height * 3);
  for (int y = 0; y < sc.height; ++y)
    std::copy_n(rgb.constScanLine(y), static_cast<std::size_t>(sc.width) * 3,
                sc.rgb.data() + static_cast<std::size_t>(y) * sc.width * 3);
  sc.source = metadata;
  const auto units = metadata.find("units");
  std::tie(sc.seriesDescription, sc.imageComments) =
      describeScreenshot(views, units == metadata.end() ? std::string{} : units->second);
  return sc;
}

} // namespace btview
