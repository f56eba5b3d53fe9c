#include "CommandLine.h"

#include "SurfacePresets.h"

#include <QColor>

namespace btview {

namespace {
const char *const kViewNames[] = {"anterior", "posterior", "left", "right", "superior", "inferior"};
} // namespace

QString CommandLine::viewName(btv::StandardView view) {
  return QString::fromLatin1(kViewNames[static_cast<int>(view)]);
}

std::optional<btv::StandardView> CommandLine::parseView(const QString &text) {
  for (int i = 0; i < 6; ++i)
    if (text.compare(QLatin1String(kViewNames[i]), Qt::CaseInsensitive) == 0)
      return static_cast<btv::StandardView>(i);
  return std::nullopt;
}

std::optional<Surface> CommandLine::parseIso(const QString &text) {
  const QStringList parts = text.split(QLatin1Char(':'));
  if (parts.isEmpty() || parts.size() > 3)
    return std::nullopt;
  bool ok = false;
  Surface s;
  s.value = parts[0].toFloat(&ok);
  if (!ok)
    return std::nullopt;
  s.color = SurfacePresets::kBoneColor;
  if (parts.size() > 1) {
    if (parts[1] == QLatin1String("skin"))
      s.color = SurfacePresets::kSkinColor;
    else if (parts[1] == QLatin1String("bone"))
      s.color = SurfacePresets::kBoneColor;
    else
      s.color = QColor::fromString(parts[1]);
    if (!s.color.isValid())
      return std::nullopt;
  }
  if (parts.size() > 2) {
    s.opacity = parts[2].toFloat(&ok);
    if (!ok || s.opacity < 0.0f || s.opacity > 1.0f)
      return std::nullopt;
  }
  return s;
}

QString CommandLine::usage() {
  return tr(
      "Usage: btview [PATH] [options]\n"
      "  PATH                   a scan: DICOM folder or file, NRRD, MHD, NIfTI, SLC, .btv\n"
      "  --sample               open the bundled sample scan\n"
      "  --series S             DICOM series (1-based index or UID)\n"
      "  --filter F[:P[:C]]     filter (bspline, catmull-rom, gauss0.5, gauss0.6, gauss0.7),\n"
      "                         partition and continuity\n"
      "  --partition P          freudenthal, face-divided, face-centered\n"
      "  --continuity C         c0, c1, c1-soft\n"
      "  --iso V[:COLOR[:OPACITY]]...  up to 4 isosurfaces\n"
      "  --layout 1|1x2|2x2     views side by side\n"
      "  --filters a,b,c,d      one filter per view of the layout; \"mc\" is the\n"
      "                         marching-cubes reference (VTK flying edges of the scan)\n"
      "  --view V               anterior, posterior, left, right, superior, inferior\n"
      "  --azimuth DEG, --elevation DEG, --zoom FACTOR\n"
      "  --perspective, --phong\n"
      "Batch mode (no window):\n"
      "  --screenshot OUT.png   render offscreen, write the PNG and exit\n"
      "  --size WxH             image size (default 800x600, up to 16384x16384)\n"
      "  --transparent          transparent background\n");
}

CommandLine CommandLine::parse(const QStringList &args) {
  CommandLine c;
  QString partition, continuity, filter, filters;
  auto fail = [&](const QString &why) {
    c.error = why;
    return c;
  };
  for (int i = 0; i < args.size(); ++i) {
    const QString &a = args[i];
    auto value = [&](QString &out) {
      if (i + 1 >= args.size())
        return false;
      out = args[++i];
      return true;
    };
    QString v;
    if (a == QLatin1String("-h") || a == QLatin1String("--help")) {
      c.help = true;
    } else if (a == QLatin1String("--version")) {
      c.version = true;
    } else if (a == QLatin1String("--sample")) {
      c.path = QStringLiteral(":sample");
    } else if (a == QLatin1String("--transparent")) {
      c.transparent = true;
    } else if (a == QLatin1String("--phong")) {
      c.phong = true;
    } else if (a == QLatin1String("--perspective")) {
      c.perspective = true;
    } else if (a == QLatin1String("--iso")) {
      int taken = 0;
      while (i + 1 < args.size() && !args[i + 1].startsWith(QLatin1String("--"))) {
        auto s = parseIso(args[i + 1]);
        if (!s) {
          if (taken == 0)
            return fail(tr("--iso takes VALUE[:COLOR[:OPACITY]], not '%1'").arg(args[i + 1]));
          break;
        }
        c.surfaces.push_back(*s);
        ++taken;
        ++i;
      }
      if (taken == 0)
        return fail(tr("--iso needs a value"));
    } else if (a == QLatin1String("--screenshot")) {
      if (!value(c.screenshot))
        return fail(tr("--screenshot needs a file name"));
    } else if (a == QLatin1String("--series")) {
      if (!value(c.series))
        return fail(tr("--series needs a value"));
    } else if (a == QLatin1String("--filter")) {
      if (!value(filter))
        return fail(tr("--filter needs a value"));
    } else if (a == QLatin1String("--filters")) {
      if (!value(filters))
        return fail(tr("--filters needs a value"));
    } else if (a == QLatin1String("--partition")) {
      if (!value(partition))
        return fail(tr("--partition needs a value"));
    } else if (a == QLatin1String("--continuity")) {
      if (!value(continuity))
        return fail(tr("--continuity needs a value"));
    } else if (a == QLatin1String("--size")) {
      const QStringList wh = value(v) ? v.split(QLatin1Char('x')) : QStringList{};
      bool okW = false, okH = false;
      const int w = wh.size() == 2 ? wh[0].toInt(&okW) : 0;
      const int h = wh.size() == 2 ? wh[1].toInt(&okH) : 0;
      if (!okW || !okH || w < 1 || h < 1 || w > 16384 || h > 16384)
        return fail(tr("--size takes WxH (1..16384), not '%1'").arg(v));
      c.size = QSize(w, h);
    } else if (a == QLatin1String("--view")) {
      auto view = value(v) ? parseView(v) : std::nullopt;
      if (!view)
        return fail(tr("--view takes anterior, posterior, left, right, superior or inferior"));
      c.view = *view;
    } else if (a == QLatin1String("--azimuth") || a == QLatin1String("--elevation")) {
      bool ok = false;
      const double d = value(v) ? v.toDouble(&ok) : 0.0;
      if (!ok)
        return fail(tr("%1 takes degrees, not '%2'").arg(a, v));
      (a == QLatin1String("--azimuth") ? c.azimuth : c.elevation) = d;
    } else if (a == QLatin1String("--zoom")) {
      bool ok = false;
      const double z = value(v) ? v.toDouble(&ok) : 0.0;
      if (!ok || z < 0.05 || z > 50.0)
        return fail(tr("--zoom takes a factor between 0.05 and 50, not '%1'").arg(v));
      c.zoom = z;
    } else if (a == QLatin1String("--layout")) {
      if (!value(v))
        return fail(tr("--layout needs a value"));
      if (v == QLatin1String("1"))
        c.layout = 1;
      else if (v == QLatin1String("1x2"))
        c.layout = 2;
      else if (v == QLatin1String("2x2"))
        c.layout = 4;
      else
        return fail(tr("--layout takes 1, 1x2 or 2x2, not '%1'").arg(v));
    } else if (a.startsWith(QLatin1String("-")) && a != QLatin1String("-")) {
      return fail(tr("unknown option '%1'").arg(a));
    } else if (c.path.isEmpty()) {
      c.path = a;
    } else {
      return fail(tr("only one scan can be given, not '%1' and '%2'").arg(c.path, a));
    }
  }
  if (c.surfaces.size() > static_cast<std::size_t>(btv::kMaxSurfaces))
    return fail(tr("at most %1 isosurfaces").arg(btv::kMaxSurfaces));

  FilterChoice defaults;
  if (!partition.isEmpty()) {
    auto p = btv::parsePartition(partition.toStdString());
    if (!p)
      return fail(tr("unknown partition '%1'").arg(partition));
    defaults.partition = *p;
  }
  if (!continuity.isEmpty()) {
    auto k = btv::parseContinuity(continuity.toStdString());
    if (!k)
      return fail(tr("unknown continuity '%1'").arg(continuity));
    defaults.continuity = *k;
  }
  if (!filter.isEmpty() || !partition.isEmpty() || !continuity.isEmpty()) {
    auto f = filter.isEmpty() ? std::optional<FilterChoice>(defaults)
                              : FilterChoice::parse(filter, defaults);
    if (!f)
      return fail(tr("unknown filter '%1'").arg(filter));
    c.filter = *f;
  }
  if (!filters.isEmpty()) {
    for (const QString &part : filters.split(QLatin1Char(','))) {
      if (part == QLatin1String("mc") || part == QLatin1String("marching-cubes")) {
        c.marchingCubesViews.push_back(static_cast<int>(c.filters.size()));
        c.filters.push_back(c.filters.empty() ? c.filter.value_or(defaults) : c.filters.front());
        continue;
      }
      auto f = FilterChoice::parse(part, c.filter.value_or(defaults));
      if (!f)
        return fail(tr("unknown filter '%1' in --filters").arg(part));
      c.filters.push_back(*f);
    }
    if (c.filters.size() > 4)
      return fail(tr("--filters takes at most 4 filters"));
    if (c.layout == 1)
      c.layout = c.filters.size() <= 1 ? 1 : (c.filters.size() == 2 ? 2 : 4);
  }
  return c;
}

} // namespace btview
