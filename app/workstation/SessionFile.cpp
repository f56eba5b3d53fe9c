#include "SessionFile.h"

#include "Layout.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace btview {

namespace {

QJsonArray vec(const Eigen::Vector3d &v) {
  return {v.x(), v.y(), v.z()};
}
QJsonArray vec(const glm::dvec3 &v) {
  return {v.x, v.y, v.z};
}

/// The three numbers of `a`, or none.
std::optional<Eigen::Vector3d> vec3(const QJsonValue &a) {
  const QJsonArray arr = a.toArray();
  if (arr.size() != 3)
    return std::nullopt;
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    if (!arr[i].isDouble())
      return std::nullopt;
    v[i] = arr[i].toDouble();
  }
  return v;
}

const char *const kAxes[] = {"axial", "coronal", "sagittal"};

} // namespace

QByteArray SessionFile::toJson() const {
  QJsonObject root;
  root[QStringLiteral("format")] = QStringLiteral("btview-session");
  root[QStringLiteral("version")] = kVersion;
  QJsonObject scan{{QStringLiteral("path"), scanPath}};
  if (!series.isEmpty())
    scan[QStringLiteral("series")] = series;
  if (!seriesUid.isEmpty())
    scan[QStringLiteral("seriesUid")] = seriesUid;
  if (crop)
    scan[QStringLiteral("crop")] = QString::fromStdString(crop->text());
  if (!orientation.isEmpty())
    scan[QStringLiteral("orientation")] = orientation;
  root[QStringLiteral("scan")] = scan;
  root[QStringLiteral("layout")] = layout;
  root[QStringLiteral("active")] = active;
  root[QStringLiteral("linkCameras")] = linked;
  QJsonArray vs;
  for (const SessionView &v : views) {
    QJsonObject o;
    o[QStringLiteral("filter")] = FilterChoice(v.config.choice).id();
    if (v.config.requested)
      o[QStringLiteral("requestedFilter")] = FilterChoice(*v.config.requested).id();
    QJsonArray surfaces;
    for (const Surface &s : v.config.surfaces)
      surfaces.append(
          QJsonObject{{QStringLiteral("value"), s.value},
                      {QStringLiteral("color"), QJsonArray{s.color.r, s.color.g, s.color.b}},
                      {QStringLiteral("opacity"), s.opacity},
                      {QStringLiteral("visible"), s.visible}});
    o[QStringLiteral("isosurfaces")] = surfaces;
    o[QStringLiteral("lighting")] =
        v.config.phong ? QStringLiteral("phong") : QStringLiteral("gooch");
    o[QStringLiteral("marchingCubes")] = v.config.marchingCubes;
    QJsonObject clip;
    if (v.config.clipping.box)
      clip[QStringLiteral("box")] =
          QJsonObject{{QStringLiteral("lo"), vec(v.config.clipping.box->first)},
                      {QStringLiteral("hi"), vec(v.config.clipping.box->second)}};
    if (v.config.clipping.plane)
      clip[QStringLiteral("plane")] =
          QJsonObject{{QStringLiteral("normal"), vec(v.config.clipping.plane->normal)},
                      {QStringLiteral("offset"), v.config.clipping.plane->offset}};
    if (v.config.clipping.caps)
      clip[QStringLiteral("caps")] =
          QJsonObject{{QStringLiteral("width"), v.config.clipping.capWidth},
                      {QStringLiteral("level"), v.config.clipping.capLevel}};
    o[QStringLiteral("clipping")] = clip;
    const btv::Camera &c = v.camera;
    o[QStringLiteral("camera")] = QJsonObject{{QStringLiteral("target"), vec(c.target)},
                                              {QStringLiteral("forward"), vec(c.forward)},
                                              {QStringLiteral("up"), vec(c.up)},
                                              {QStringLiteral("halfHeight"), c.halfHeight},
                                              {QStringLiteral("zoom"), c.zoom},
                                              {QStringLiteral("perspective"), c.perspective},
                                              {QStringLiteral("fovYDegrees"), c.fovYDegrees}};
    vs.append(o);
  }
  root[QStringLiteral("views")] = vs;
  QJsonArray ss;
  for (const SliceViewState &s : slices)
    ss.append(QJsonObject{{QStringLiteral("axis"), QLatin1String(kAxes[static_cast<int>(s.axis)])},
                          {QStringLiteral("index"), s.index},
                          {QStringLiteral("zoom"), s.zoom},
                          {QStringLiteral("pan"), QJsonArray{s.pan.x(), s.pan.y()}},
                          {QStringLiteral("reconstruction"), s.reconstruction}});
  root[QStringLiteral("slices")] = ss;
  if (window)
    root[QStringLiteral("window")] = QJsonObject{{QStringLiteral("width"), window->width},
                                                 {QStringLiteral("level"), window->level}};
  if (cursor)
    root[QStringLiteral("cursor")] = vec(*cursor);
  QJsonArray ms;
  for (const Measurement &m : measurements) {
    QJsonArray points;
    for (const Eigen::Vector3d &p : m.points)
      points.append(vec(p));
    ms.append(QJsonObject{{QStringLiteral("points"), points}});
  }
  root[QStringLiteral("measurements")] = ms;
  return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

btv::Result<SessionFile> SessionFile::fromJson(const QByteArray &json, const QString &name) {
  const auto bad = [&](const QString &why) {
    return btv::makeError(QStringLiteral("session %1: %2").arg(name, why).toStdString());
  };
  QJsonParseError err;
  const QJsonDocument doc = QJsonDocument::fromJson(json, &err);
  if (doc.isNull())
    return bad(QStringLiteral("not JSON (%1 at byte %2)").arg(err.errorString()).arg(err.offset));
  const QJsonObject root = doc.object();
  if (root.value(QStringLiteral("format")).toString() != QLatin1String("btview-session"))
    return bad(QStringLiteral("not a BTView session (no \"format\": \"btview-session\")"));
  if (root.value(QStringLiteral("version")).toInt() != kVersion)
    return bad(QStringLiteral("version %1 is not supported (this BTView reads %2)")
                   .arg(root.value(QStringLiteral("version")).toInt())
                   .arg(kVersion));
  SessionFile s;
  const QJsonObject scan = root.value(QStringLiteral("scan")).toObject();
  s.scanPath = scan.value(QStringLiteral("path")).toString();
  if (s.scanPath.isEmpty())
    return bad(QStringLiteral("no scan path"));
  s.series = scan.value(QStringLiteral("series")).toString();
  s.seriesUid = scan.value(QStringLiteral("seriesUid")).toString();
  s.orientation = scan.value(QStringLiteral("orientation")).toString();
  if (scan.contains(QStringLiteral("crop"))) {
    auto r = btv::Region::parse(scan.value(QStringLiteral("crop")).toString().toStdString());
    if (!r)
      return bad(QString::fromStdString(r.error().message));
    s.crop = r.value();
  }
  s.layout = root.value(QStringLiteral("layout")).toString(QStringLiteral("1"));
  if (findLayout(s.layout) == nullptr)
    return bad(QStringLiteral("unknown layout '%1' (1, 1x2, 2x2, mpr or slice)").arg(s.layout));
  s.active = std::clamp(root.value(QStringLiteral("active")).toInt(), 0, Session::kMaxViews - 1);
  s.linked = root.value(QStringLiteral("linkCameras")).toBool(true);
  const QJsonArray vs = root.value(QStringLiteral("views")).toArray();
  if (vs.size() != Session::kMaxViews)
    return bad(QStringLiteral("it holds %1 views, not %2").arg(vs.size()).arg(Session::kMaxViews));
  for (int i = 0; i < Session::kMaxViews; ++i) {
    const QJsonObject o = vs[i].toObject();
    SessionView &v = s.views[static_cast<std::size_t>(i)];
    const auto f = FilterChoice::parse(o.value(QStringLiteral("filter")).toString());
    if (!f)
      return bad(QStringLiteral("view %1: unknown filter '%2'")
                     .arg(i + 1)
                     .arg(o.value(QStringLiteral("filter")).toString()));
    v.config.choice = *f;
    if (o.contains(QStringLiteral("requestedFilter")))
      if (const auto r = FilterChoice::parse(o.value(QStringLiteral("requestedFilter")).toString()))
        v.config.requested = *r;
    for (const QJsonValue &sv : o.value(QStringLiteral("isosurfaces")).toArray()) {
      const QJsonObject so = sv.toObject();
      Surface surface;
      surface.value = static_cast<float>(so.value(QStringLiteral("value")).toDouble());
      const QJsonArray c = so.value(QStringLiteral("color")).toArray();
      if (c.size() == 3)
        surface.color = {static_cast<float>(c[0].toDouble()), static_cast<float>(c[1].toDouble()),
                         static_cast<float>(c[2].toDouble())};
      surface.opacity = static_cast<float>(so.value(QStringLiteral("opacity")).toDouble(1.0));
      surface.visible = so.value(QStringLiteral("visible")).toBool(true);
      v.config.surfaces.push_back(surface);
    }
    if (v.config.surfaces.size() > 4)
      return bad(QStringLiteral("view %1: more than 4 isosurfaces").arg(i + 1));
    v.config.phong = o.value(QStringLiteral("lighting")).toString() == QLatin1String("phong");
    v.config.marchingCubes = o.value(QStringLiteral("marchingCubes")).toBool(false);
    const QJsonObject clip = o.value(QStringLiteral("clipping")).toObject();
    if (clip.contains(QStringLiteral("box"))) {
      const auto lo = vec3(clip.value(QStringLiteral("box"))[QStringLiteral("lo")]);
      const auto hi = vec3(clip.value(QStringLiteral("box"))[QStringLiteral("hi")]);
      if (!lo || !hi)
        return bad(
            QStringLiteral("view %1: a clip box needs lo and hi of three numbers").arg(i + 1));
      v.config.clipping.box = {*lo, *hi};
    }
    if (clip.contains(QStringLiteral("plane"))) {
      const auto n = vec3(clip.value(QStringLiteral("plane"))[QStringLiteral("normal")]);
      if (!n || n->norm() == 0.0)
        return bad(QStringLiteral("view %1: a clip plane needs a normal").arg(i + 1));
      v.config.clipping.plane =
          btv::ClipPlane{n->normalized(),
                         clip.value(QStringLiteral("plane"))[QStringLiteral("offset")].toDouble()};
    }
    if (clip.contains(QStringLiteral("caps"))) {
      const QJsonObject caps = clip.value(QStringLiteral("caps")).toObject();
      const double width = caps.value(QStringLiteral("width")).toDouble(0.0);
      if (!(width > 0.0) || !caps.value(QStringLiteral("level")).isDouble())
        return bad(
            QStringLiteral("view %1: caps need a window width above 0 and a level").arg(i + 1));
      v.config.clipping.caps = true;
      v.config.clipping.capWidth = width;
      v.config.clipping.capLevel = caps.value(QStringLiteral("level")).toDouble();
    }
    const QJsonObject cam = o.value(QStringLiteral("camera")).toObject();
    const auto target = vec3(cam.value(QStringLiteral("target")));
    const auto forward = vec3(cam.value(QStringLiteral("forward")));
    const auto up = vec3(cam.value(QStringLiteral("up")));
    if (!target || !forward || !up || forward->norm() == 0.0 || up->norm() == 0.0)
      return bad(QStringLiteral("view %1: the camera needs target, forward and up").arg(i + 1));
    v.camera.target = {target->x(), target->y(), target->z()};
    v.camera.forward = {forward->x(), forward->y(), forward->z()};
    v.camera.up = {up->x(), up->y(), up->z()};
    v.camera.halfHeight = cam.value(QStringLiteral("halfHeight")).toDouble(100.0);
    v.camera.zoom = cam.value(QStringLiteral("zoom")).toDouble(1.0);
    v.camera.perspective = cam.value(QStringLiteral("perspective")).toBool(false);
    v.camera.fovYDegrees = cam.value(QStringLiteral("fovYDegrees")).toDouble(30.0);
  }
  // The slice views in the model's order, each of its axis (kSliceViewAxes); the ones a file
  // leaves out start as they do in a new window.
  const QJsonArray ss = root.value(QStringLiteral("slices")).toArray();
  if (ss.size() > static_cast<qsizetype>(s.slices.size()))
    return bad(QStringLiteral("%1 slice views, more than the %2 there are")
                   .arg(ss.size())
                   .arg(s.slices.size()));
  for (qsizetype i = 0; i < ss.size(); ++i) {
    const QJsonObject o = ss[i].toObject();
    const auto axis = btv::parseSliceAxis(o.value(QStringLiteral("axis")).toString().toStdString());
    if (!axis)
      return bad(QStringLiteral("unknown slice axis '%1'")
                     .arg(o.value(QStringLiteral("axis")).toString()));
    SliceViewState &st = s.slices[static_cast<std::size_t>(i)];
    if (*axis != st.axis)
      return bad(QStringLiteral("slice view %1 is %2, not %3")
                     .arg(i + 1)
                     .arg(QString::fromLatin1(btv::sliceAxisName(st.axis)),
                          o.value(QStringLiteral("axis")).toString()));
    st.index = o.value(QStringLiteral("index")).toInt(-1);
    st.zoom = o.value(QStringLiteral("zoom")).toDouble(1.0);
    const QJsonArray pan = o.value(QStringLiteral("pan")).toArray();
    if (pan.size() == 2)
      st.pan = {pan[0].toDouble(), pan[1].toDouble()};
    st.reconstruction = o.value(QStringLiteral("reconstruction")).toBool(false);
  }
  if (root.contains(QStringLiteral("window"))) {
    const QJsonObject w = root.value(QStringLiteral("window")).toObject();
    s.window = btv::Window{w.value(QStringLiteral("width")).toDouble(),
                           w.value(QStringLiteral("level")).toDouble()};
    if (!(s.window->width > 0.0))
      return bad(QStringLiteral("the window's width is not positive"));
  }
  if (root.contains(QStringLiteral("cursor"))) {
    s.cursor = vec3(root.value(QStringLiteral("cursor")));
    if (!s.cursor)
      return bad(QStringLiteral("the cursor is not three numbers"));
  }
  for (const QJsonValue &mv : root.value(QStringLiteral("measurements")).toArray()) {
    Measurement m;
    for (const QJsonValue &pv : mv.toObject().value(QStringLiteral("points")).toArray()) {
      const auto p = vec3(pv);
      if (!p)
        return bad(QStringLiteral("a measurement's point is not three numbers"));
      m.points.push_back(*p);
    }
    if (m.points.size() != 2 && m.points.size() != 3)
      return bad(QStringLiteral("a measurement has %1 points, not 2 or 3").arg(m.points.size()));
    s.measurements.push_back(m);
  }
  return s;
}

ScanSource SessionFile::source() const {
  ScanSource s{scanPath, {}, {}};
  s.load.series = series.toStdString();
  s.load.crop = crop;
  s.load.orientation = orientation.toStdString();
  return s;
}

} // namespace btview
