#include "PacsLink.h"

#include <QDir>
#include <QPainter>
#include <QSettings>
#include <QStandardPaths>

#include <algorithm>
#include <cstdio>

namespace btview {

namespace {

btv::DicomNode readNode(QSettings &s, const btv::DicomNode &fallback) {
  btv::DicomNode n;
  n.calledAeTitle =
      s.value(QStringLiteral("aeTitle"), QString::fromStdString(fallback.calledAeTitle))
          .toString()
          .toStdString();
  n.host = s.value(QStringLiteral("host"), QString::fromStdString(fallback.host))
               .toString()
               .toStdString();
  n.port = s.value(QStringLiteral("port"), fallback.port).toInt();
  n.callingAeTitle =
      s.value(QStringLiteral("ourAeTitle"), QString::fromStdString(fallback.callingAeTitle))
          .toString()
          .toStdString();
  return n;
}

void writeNode(QSettings &s, const btv::DicomNode &n) {
  s.setValue(QStringLiteral("aeTitle"), QString::fromStdString(n.calledAeTitle));
  s.setValue(QStringLiteral("host"), QString::fromStdString(n.host));
  s.setValue(QStringLiteral("port"), n.port);
  s.setValue(QStringLiteral("ourAeTitle"), QString::fromStdString(n.callingAeTitle));
}

} // namespace

PacsSettings PacsSettings::load() {
  QSettings s;
  PacsSettings p;
  s.beginGroup(QStringLiteral("pacs"));
  p.node = readNode(s, p.node); // the node in use
  const int n = s.beginReadArray(QStringLiteral("nodes"));
  for (int i = 0; i < n; ++i) {
    s.setArrayIndex(i);
    p.nodes.push_back(readNode(s, p.node));
  }
  s.endArray();
  s.endGroup();
  if (std::find(p.nodes.begin(), p.nodes.end(), p.node) == p.nodes.end())
    p.nodes.insert(p.nodes.begin(), p.node);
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
  s.beginGroup(QStringLiteral("pacs"));
  writeNode(s, node);
  s.remove(QStringLiteral("nodes"));
  s.beginWriteArray(QStringLiteral("nodes"), static_cast<int>(nodes.size()));
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    s.setArrayIndex(static_cast<int>(i));
    writeNode(s, nodes[i]);
  }
  s.endArray();
  s.endGroup();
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
