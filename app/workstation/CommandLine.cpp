#include "CommandLine.h"

#include "Layout.h"
#include "SurfacePresets.h"

#include "io/LoadScan.h"
#include "scene/IsoSpec.h"

#include <QColor>
#include <QCommandLineOption>
#include <QCommandLineParser>

#include <utility>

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
  // The grammar is btvol's (btv::parseIsoSpec); colours are any Qt colour name or #rrggbb, and
  // the preset's skin and bone.
  const auto spec = btv::parseIsoSpec(text.toStdString());
  if (!spec)
    return std::nullopt;
  Surface s;
  s.value = spec->value;
  s.opacity = spec->opacity;
  s.color = toColor(SurfacePresets::kBoneColor);
  if (!spec->color.empty()) {
    // The same names as btvol's (btv::parseColor).
    const auto c = btv::parseColor(spec->color);
    if (!c)
      return std::nullopt;
    s.color = toColor(QColor((*c)[0], (*c)[1], (*c)[2]));
  }
  return s;
}

namespace {

/// The options, once: parse() reads them and usage() lists them.
struct Options {
  QCommandLineOption sample{QStringLiteral("sample"),
                            CommandLine::tr("Open the bundled sample scan.")};
  QCommandLineOption series{QStringLiteral("series"),
                            CommandLine::tr("DICOM series (1-based index or UID)."),
                            QStringLiteral("S")};
  QCommandLineOption filter{
      QStringLiteral("filter"),
      CommandLine::tr("Filter (bspline, catmull-rom, gauss0.5, gauss0.6, gauss0.7), "
                      "optionally with partition and continuity."),
      QStringLiteral("F[:P[:C]]")};
  QCommandLineOption partition{QStringLiteral("partition"),
                               CommandLine::tr("freudenthal, face-divided or face-centered."),
                               QStringLiteral("P")};
  QCommandLineOption continuity{QStringLiteral("continuity"), CommandLine::tr("c0, c1 or c1-soft."),
                                QStringLiteral("C")};
  QCommandLineOption iso{QStringLiteral("iso"),
                         CommandLine::tr("Up to 4 isosurfaces: --iso 500:skin:0.3 1150 (COLOR is "
                                         "skin, bone, a name or #rrggbb)."),
                         QStringLiteral("V[:COLOR[:OPACITY]]")};
  QCommandLineOption layout{
      QStringLiteral("layout"),
      CommandLine::tr("Views side by side; mpr: the axial, sagittal and coronal slices beside "
                      "the 3D view; slice: the axial slice beside the 3D view; compare: the "
                      "axial slice's samples and its BT reconstruction beside the 3D view."),
      QStringLiteral("1|1x2|2x2|mpr|slice|compare")};
  QCommandLineOption cursor{
      QStringLiteral("cursor"),
      CommandLine::tr("The cursor at the patient point X Y Z (LPS, mm): the slices go through it."),
      QStringLiteral("X Y Z")};
  QCommandLineOption session{
      QStringLiteral("session"),
      CommandLine::tr("Restore a saved session (its scan, views, slices, window and cursor)."),
      QStringLiteral("FILE.json")};
  QCommandLineOption clipBox{
      QStringLiteral("clip-box"),
      CommandLine::tr("Keep the box X0 X1 Y0 Y1 Z0 Z1 (patient LPS, mm) of the volume: the "
                      "surfaces end exactly at its faces."),
      QStringLiteral("X0 X1 Y0 Y1 Z0 Z1")};
  QCommandLineOption clipPlane{
      QStringLiteral("clip-plane"),
      CommandLine::tr("Keep the half-space NX x + NY y + NZ z <= D (patient LPS, mm)."),
      QStringLiteral("NX NY NZ D")};
  QCommandLineOption caps{
      QStringLiteral("caps"),
      CommandLine::tr("Fill the cuts of --clip-box and --clip-plane with the scan's values, under "
                      "the slices' window.")};
  QCommandLineOption window{
      QStringLiteral("window"),
      CommandLine::tr("The slices' window: WIDTH/LEVEL (400/40) or a preset (series, abdomen, "
                      "brain, bone, lung; histogram for MR)."),
      QStringLiteral("W/L")};
  QCommandLineOption filters{
      QStringLiteral("filters"),
      CommandLine::tr("One filter per view of the layout; \"mc\" is the marching-cubes "
                      "reference (VTK flying edges of the scan)."),
      QStringLiteral("a,b,c,d")};
  QCommandLineOption view{QStringLiteral("view"),
                          CommandLine::tr("anterior, posterior, left, right, superior or "
                                          "inferior."),
                          QStringLiteral("V")};
  QCommandLineOption azimuth{QStringLiteral("azimuth"),
                             CommandLine::tr("Turn the view about the image's up axis."),
                             QStringLiteral("DEG")};
  QCommandLineOption elevation{QStringLiteral("elevation"),
                               CommandLine::tr("Turn the view about the image's right axis."),
                               QStringLiteral("DEG")};
  QCommandLineOption zoom{QStringLiteral("zoom"),
                          CommandLine::tr("Magnify the standard framing (0.05 to 50)."),
                          QStringLiteral("FACTOR")};
  QCommandLineOption perspective{
      QStringLiteral("perspective"),
      CommandLine::tr("Perspective projection (default: orthographic).")};
  QCommandLineOption phong{QStringLiteral("phong"),
                           CommandLine::tr("Phong shading (default: Gooch cool-to-warm).")};
  QCommandLineOption backend{
      QStringLiteral("backend"),
      CommandLine::tr("Who draws the exact isosurfaces: gl (the GPU, the default), cpu (the CPU "
                      "ray caster) or auto (the CPU on software OpenGL)."),
      QStringLiteral("gl|cpu|auto")};
  QCommandLineOption screenshot{
      QStringLiteral("screenshot"),
      CommandLine::tr("Batch mode: render offscreen, write the PNG and exit (no window)."),
      QStringLiteral("OUT.png")};
  QCommandLineOption secondaryCapture{
      QStringLiteral("secondary-capture"),
      CommandLine::tr("Batch mode: also write the picture as a DICOM Secondary Capture of the "
                      "scan's patient and study."),
      QStringLiteral("OUT.dcm")};
  QCommandLineOption send{
      QStringLiteral("send"),
      CommandLine::tr("Batch mode: send the Secondary Capture (next to the PNG unless "
                      "--secondary-capture names it) to a PACS by C-STORE."),
      QStringLiteral("AET@HOST:PORT")};
  QCommandLineOption size{QStringLiteral("size"),
                          CommandLine::tr("Batch mode: image size (default 800x600, up to "
                                          "16384x16384)."),
                          QStringLiteral("WxH")};
  QCommandLineOption transparent{QStringLiteral("transparent"),
                                 CommandLine::tr("Batch mode: transparent background.")};
  QCommandLineOption orientation{
      QStringLiteral("orientation"),
      CommandLine::tr("For a scan whose file gives no orientation: the patient directions of its "
                      "x, y and z axes, such as LPI (x left, y back, z down)."),
      QStringLiteral("XYZ")};
  QCommandLineOption noOverlay{
      QStringLiteral("no-overlay"),
      CommandLine::tr("Batch mode: leave out the orientation letters and the captions.")};

  void addTo(QCommandLineParser &p) const {
    p.setApplicationDescription(CommandLine::tr("BTView: isosurfaces of CT and MR scans."));
    p.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    p.addHelpOption();
    p.addVersionOption();
    p.addPositionalArgument(
        QStringLiteral("PATH"),
        CommandLine::tr("A scan: DICOM folder or file, NRRD, MHD, NIfTI, SLC or .btv."),
        QStringLiteral("[PATH]"));
    for (const QCommandLineOption *o : {&sample,      &series,      &filter,           &partition,
                                        &continuity,  &iso,         &layout,           &filters,
                                        &view,        &azimuth,     &elevation,        &zoom,
                                        &perspective, &phong,       &backend,          &screenshot,
                                        &size,        &transparent, &orientation,      &cursor,
                                        &window,      &clipBox,     &clipPlane,        &caps,
                                        &session,     &noOverlay,   &secondaryCapture, &send})
      p.addOption(*o);
  }
};

/// `--iso a b c` gives several surfaces to one option; QCommandLineParser takes one value per
/// occurrence, so the list becomes `--iso a --iso b --iso c`. A word that is not an isosurface
/// ends the list (it is the scan's path).
QStringList expandIsoLists(const QStringList &args) {
  QStringList out;
  for (int i = 0; i < args.size(); ++i) {
    out << args[i];
    // --cursor X Y Z, --clip-box X0 X1 Y0 Y1 Z0 Z1, --clip-plane NX NY NZ D: one value each.
    const int words = args[i] == QLatin1String("--cursor")       ? 3
                      : args[i] == QLatin1String("--clip-box")   ? 6
                      : args[i] == QLatin1String("--clip-plane") ? 4
                                                                 : 0;
    if (words > 0 && i + words < args.size()) {
      out << args.mid(i + 1, words).join(QLatin1Char(' '));
      i += words;
      continue;
    }
    if (args[i] != QLatin1String("--iso") || i + 1 >= args.size())
      continue;
    out << args[++i]; // the first value, whatever it is: parse() reports a bad one
    while (i + 1 < args.size() && !args[i + 1].startsWith(QLatin1String("--")) &&
           CommandLine::parseIso(args[i + 1]))
      out << QStringLiteral("--iso") << args[++i];
  }
  return out;
}

} // namespace

QString CommandLine::usage() {
  QCommandLineParser p;
  Options().addTo(p);
  return p.helpText();
}

CommandLine CommandLine::parse(const QStringList &args) {
  CommandLine c;
  auto fail = [&](const QString &why) {
    c.error = why;
    return c;
  };
  QCommandLineParser p;
  const Options o;
  o.addTo(p);
  if (!p.parse(QStringList{QStringLiteral("btview")} + expandIsoLists(args))) {
    const QStringList unknown = p.unknownOptionNames();
    if (!unknown.isEmpty())
      return fail(
          tr("unknown option '%1'")
              .arg((unknown.front().size() > 1 ? QStringLiteral("--") : QStringLiteral("-")) +
                   unknown.front()));
    return fail(p.errorText());
  }
  c.help = p.isSet(QStringLiteral("help")) || p.isSet(QStringLiteral("help-all"));
  c.version = p.isSet(QStringLiteral("version"));
  c.transparent = p.isSet(o.transparent);
  c.overlay = !p.isSet(o.noOverlay);
  c.phong = p.isSet(o.phong);
  c.perspective = p.isSet(o.perspective);
  c.screenshot = p.value(o.screenshot);
  c.secondaryCapture = p.value(o.secondaryCapture);
  c.send = p.value(o.send);
  if ((!c.secondaryCapture.isEmpty() || !c.send.isEmpty()) && c.screenshot.isEmpty())
    return fail(tr("--secondary-capture and --send go with --screenshot"));
  c.backend = p.value(o.backend);
  if (!c.backend.isEmpty() && c.backend != QLatin1String("gl") &&
      c.backend != QLatin1String("cpu") && c.backend != QLatin1String("auto"))
    return fail(tr("--backend takes gl, cpu or auto, not '%1'").arg(c.backend));
  c.series = p.value(o.series);
  c.orientation = p.value(o.orientation).toUpper();
  if (!c.orientation.isEmpty())
    if (auto m = btv::orientationMatrix(c.orientation.toStdString()); !m)
      return fail(tr("--orientation: %1").arg(QString::fromStdString(m.error().message)));

  const QStringList positional = p.positionalArguments();
  if (positional.size() > 1)
    return fail(
        tr("only one scan can be given, not '%1' and '%2'").arg(positional[0], positional[1]));
  if (!positional.isEmpty())
    c.path = positional.front();
  if (p.isSet(o.sample)) {
    if (!c.path.isEmpty())
      return fail(tr("only one scan can be given, not --sample and '%1'").arg(c.path));
    c.path = QStringLiteral(":sample");
  }

  for (const QString &text : p.values(o.iso)) {
    auto s = parseIso(text);
    if (!s)
      return fail(tr("--iso takes VALUE[:COLOR[:OPACITY]], not '%1'").arg(text));
    c.surfaces.push_back(*s);
  }
  if (c.surfaces.size() > static_cast<std::size_t>(btv::kMaxSurfaces))
    return fail(tr("at most %1 isosurfaces").arg(btv::kMaxSurfaces));

  if (p.isSet(o.size)) {
    const QString v = p.value(o.size);
    const QStringList wh = v.split(QLatin1Char('x'));
    bool okW = false, okH = false;
    const int w = wh.size() == 2 ? wh[0].toInt(&okW) : 0;
    const int h = wh.size() == 2 ? wh[1].toInt(&okH) : 0;
    if (!okW || !okH || w < 1 || h < 1 || w > 16384 || h > 16384)
      return fail(tr("--size takes WxH (1..16384), not '%1'").arg(v));
    c.size = QSize(w, h);
  }
  if (p.isSet(o.view)) {
    auto view = parseView(p.value(o.view));
    if (!view)
      return fail(tr("--view takes anterior, posterior, left, right, superior or inferior"));
    c.view = *view;
  }
  for (auto [option, out] : {std::pair{&o.azimuth, &c.azimuth}, {&o.elevation, &c.elevation}}) {
    if (!p.isSet(*option))
      continue;
    bool ok = false;
    const QString v = p.value(*option);
    *out = v.toDouble(&ok);
    if (!ok)
      return fail(tr("--%1 takes degrees, not '%2'").arg(option->names().front(), v));
  }
  if (p.isSet(o.zoom)) {
    bool ok = false;
    const QString v = p.value(o.zoom);
    const double z = v.toDouble(&ok);
    if (!ok || z < 0.05 || z > 50.0)
      return fail(tr("--zoom takes a factor between 0.05 and 50, not '%1'").arg(v));
    c.zoom = z;
  }
  if (p.isSet(o.layout)) {
    const QString v = p.value(o.layout);
    if (findLayout(v) == nullptr)
      return fail(tr("--layout takes 1, 1x2, 2x2, mpr, slice or compare, not '%1'").arg(v));
    c.layout = v;
  }
  if (p.isSet(o.cursor)) {
    const QStringList xyz = p.value(o.cursor).split(QLatin1Char(' '), Qt::SkipEmptyParts);
    bool ok = xyz.size() == 3;
    Eigen::Vector3d at;
    for (int a = 0; ok && a < 3; ++a)
      at[a] = xyz[a].toDouble(&ok);
    if (!ok || !at.allFinite())
      return fail(tr("--cursor takes X Y Z in mm, not '%1'").arg(p.value(o.cursor)));
    c.cursor = at;
  }
  c.window = p.value(o.window);
  c.session = p.value(o.session);
  const auto numbers = [&](const QCommandLineOption &option, std::vector<double> &out) {
    if (!p.isSet(option))
      return true;
    for (const QString &w : p.value(option).split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
      bool ok = false;
      out.push_back(w.toDouble(&ok));
      if (!ok)
        return false;
    }
    return true;
  };
  std::vector<double> box, plane;
  if (!numbers(o.clipBox, box) || !numbers(o.clipPlane, plane))
    return fail(tr("--clip-box and --clip-plane take numbers (mm)"));
  auto clipping = btv::Clipping::fromArguments(box, plane);
  if (!clipping)
    return fail(QString::fromStdString(clipping.error().message));
  c.clipping = clipping.value();
  c.clipping.caps = p.isSet(o.caps);

  const QString partition = p.value(o.partition), continuity = p.value(o.continuity),
                filter = p.value(o.filter), filters = p.value(o.filters);
  FilterChoice defaults;
  c.partitionGiven = !partition.isEmpty() || filter.contains(QLatin1Char(':')) ||
                     filters.contains(QLatin1Char(':'));
  if (!partition.isEmpty()) {
    auto kind = btv::parsePartition(partition.toStdString());
    if (!kind)
      return fail(tr("unknown partition '%1'").arg(partition));
    defaults.partition = *kind;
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
    if (c.layout == QLatin1String("1"))
      c.layout = volumeLayout(static_cast<int>(c.filters.size())).id;
  }
  return c;
}

} // namespace btview
