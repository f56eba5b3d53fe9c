// ModelTest (continued): session files, the overlay of the 3D views, layouts and slices.
#include "ModelTest.h"

#include "Compositor.h"
#include "FilterChoice.h"
#include "FilterPlan.h"
#include "FramePacing.h"
#include "Layout.h"
#include "MeshExport.h"
#include "SceneOverlay.h"
#include "SceneRender.h"
#include "Session.h"
#include "SessionFile.h"
#include "SliceRender.h"
#include "SurfacePresets.h"
#include "ViewConfig.h"
#include "VolumeCache.h"

#include "core/Convolve.h"
#include "filters/FilterLibrary.h"
#include "io/LoadScan.h"
#include "scene/Pipeline.h"
#include "scene/Slice.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPainter>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <map>
#include <set>

namespace btview {

void ModelTest::sessionFileRoundTrip() {
  // Everything a session holds survives its JSON; a bad file's error names it and the problem.
  SessionFile s;
  s.scanPath = QStringLiteral("/data/chest");
  s.series = QStringLiteral("2");
  s.seriesUid = QStringLiteral("1.2.3.4");
  s.crop = btv::Region{{1, 2, 3}, {40, 50, 60}};
  s.orientation = QStringLiteral("LPI");
  s.layout = QStringLiteral("mpr");
  s.active = 0;
  s.linked = false;
  for (int i = 0; i < 4; ++i) {
    SessionView &v = s.views[static_cast<std::size_t>(i)];
    v.config.choice = FilterChoice::parse(i % 2 ? QStringLiteral("catmull-rom:face-divided:c0")
                                                : QStringLiteral("gauss0.6:freudenthal:c1-soft"))
                          .value();
    v.config.surfaces = {Surface{-500.0f + i, {0.9f, 0.7f, 0.6f}, 0.3f, true},
                         Surface{300.0f, {1.0f, 1.0f, 0.9f}, 1.0f, i != 2}};
    v.config.phong = i == 1;
    v.config.clipping.box = {Eigen::Vector3d(-10, -20, -30), Eigen::Vector3d(10, 20, 30 + i)};
    v.config.clipping.plane = btv::ClipPlane{Eigen::Vector3d(0, 0.6, 0.8), 12.5};
    if (i % 2 == 0) {
      v.config.clipping.caps = true;
      v.config.clipping.capWidth = 350.0 + i;
      v.config.clipping.capLevel = -40.5;
    }
    v.camera.target = {1.5, -2.0, 3.25};
    v.camera.forward = {0.0, 1.0, 0.0};
    v.camera.up = {0.0, 0.0, 1.0};
    v.camera.zoom = 1.75 + i;
    v.camera.perspective = i == 3;
  }
  s.slices[1] = SliceViewState{btv::SliceAxis::Coronal, 17, 2.0, QPointF(5, -3), true};
  s.slices[3] = SliceViewState{btv::SliceAxis::Axial, 4, 1.5, QPointF(0, 2), false};
  s.window = btv::Window{1500.0, -600.0};
  s.cursor = Eigen::Vector3d(-12.5, 40.0, -540.25);
  auto back = SessionFile::fromJson(s.toJson(), QStringLiteral("a.json"));
  QVERIFY2(back.ok(), back.ok() ? "" : back.error().message.c_str());
  QCOMPARE(back->scanPath, s.scanPath);
  QCOMPARE(back->series, s.series);
  QCOMPARE(back->seriesUid, s.seriesUid);
  QVERIFY(back->crop == s.crop);
  QCOMPARE(back->orientation, s.orientation);
  QCOMPARE(back->layout, QStringLiteral("mpr"));
  QCOMPARE(back->linked, false);
  QVERIFY(back->views == s.views);
  QVERIFY(back->slices == s.slices);
  QCOMPARE(back->window->width, 1500.0);
  QCOMPARE(back->window->level, -600.0);
  QCOMPARE(*back->cursor, *s.cursor);
  {
    // A file of the three slice views of one per axis (the slices before there were two of one
    // axis): those three as written, the fourth as in a new window.
    QJsonObject o = QJsonDocument::fromJson(s.toJson()).object();
    QJsonArray slices = o.value(QStringLiteral("slices")).toArray();
    slices.removeLast();
    o[QStringLiteral("slices")] = slices;
    auto three = SessionFile::fromJson(QJsonDocument(o).toJson(), QStringLiteral("c.json"));
    QVERIFY2(three.ok(), three.ok() ? "" : three.error().message.c_str());
    QCOMPARE(three->slices.size(), std::size_t{kSliceViews});
    QVERIFY(three->slices[1] == s.slices[1]);
    QVERIFY(three->slices[3] == initialSliceViews()[3]);
    // A slice view of another axis than its index's is refused, naming it.
    QJsonObject wrong = slices[0].toObject();
    wrong[QStringLiteral("axis")] = QStringLiteral("sagittal");
    slices[0] = wrong;
    o[QStringLiteral("slices")] = slices;
    auto bad = SessionFile::fromJson(QJsonDocument(o).toJson(), QStringLiteral("d.json"));
    QVERIFY(!bad.ok());
    QVERIFY2(bad.error().message.find("slice view 1 is axial, not sagittal") != std::string::npos,
             bad.error().message.c_str());
  }
  const std::pair<QByteArray, const char *> bad[] = {
      {"{ not json", "not JSON"},
      {R"({"format": "other", "version": 1})", "not a BTView session"},
      {R"({"format": "btview-session", "version": 9})", "version 9"},
      {R"({"format": "btview-session", "version": 1, "scan": {"path": "x"}, "views": []})",
       "0 views"}};
  for (const auto &[text, why] : bad) {
    auto r = SessionFile::fromJson(text, QStringLiteral("b.json"));
    QVERIFY(!r.ok());
    QVERIFY2(QString::fromStdString(r.error().message).contains(QStringLiteral("session b.json")),
             r.error().message.c_str());
    QVERIFY2(r.error().message.find(why) != std::string::npos, r.error().message.c_str());
  }
}

void ModelTest::sceneOverlayDrawsPlanesAndCursor() {
  // A scan of 21³ samples, anisotropic and moved, seen from the front: its coronal slice is
  // face-on (a green rectangle around the volume), its axial slice edge-on (a red line at its
  // height), and the cursor a yellow ring about its projection.
  btv::Placement placement;
  placement.spacing = {0.8, 0.9, 1.5};
  placement.origin = {-10.0, 5.0, 3.0};
  const Eigen::Vector3i dims(21, 21, 21);
  btv::BTVolume v(btv::PartitionKind::Freudenthal, btv::IVec3(20, 20, 20), btv::IVec3::Zero());
  v.placement = placement;
  const btv::Camera cam = btv::Camera::standard(v, btv::StandardView::Anterior);
  const QSize size(200, 200);
  const Eigen::Vector3d centre = placement.toPatient(Eigen::Vector3d(10, 10, 10));
  const auto c = projectToView(cam, v, size, centre);
  QVERIFY(c);
  QVERIFY(std::abs(c->x() - 100.0) < 1.0 && std::abs(c->y() - 100.0) < 1.0);
  // The axial slice 15 lies at z = 3 + 15·1.5 mm: above the centre on the screen.
  const std::vector<PlaneOutline> planes =
      planeOutlines(dims, placement, {{btv::SliceAxis::Axial, 15}, {btv::SliceAxis::Coronal, 10}});
  QCOMPARE(planes.size(), std::size_t{2});
  for (const Eigen::Vector3d &corner : planes[0].corners)
    QVERIFY(std::abs(corner.z() - (3.0 + 15 * 1.5)) < 1e-9);
  const Eigen::Vector3d cursor = placement.toPatient(Eigen::Vector3d(5, 10, 7));
  QImage img(size, QImage::Format_ARGB32);
  img.fill(Qt::black);
  {
    QPainter p(&img);
    drawSceneOverlay(p, cam, v, size, SceneOverlay{cursor, {}, planes});
  }
  const auto near = [&](const QPointF &at, const QColor &want) {
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const QColor got = img.pixelColor(static_cast<int>(std::lround(at.x())) + dx,
                                          static_cast<int>(std::lround(at.y())) + dy);
        if (std::abs(got.red() - want.red()) < 60 && std::abs(got.green() - want.green()) < 60 &&
            std::abs(got.blue() - want.blue()) < 60 && got.value() > 80)
          return true;
      }
    return false;
  };
  // The coronal outline's edges, half-way along them; nothing of it inside.
  const std::array<Eigen::Vector3d, 4> &k = planes[1].corners;
  for (int e = 0; e < 4; ++e) {
    const auto mid = projectToView(cam, v, size, 0.5 * (k[e] + k[(e + 1) % 4]));
    QVERIFY(mid);
    QVERIFY2(near(*mid, sliceColor(btv::SliceAxis::Coronal)), qPrintable(QString::number(e)));
  }
  // The axial line, at its height, a quarter across.
  const auto axial =
      projectToView(cam, v, size, 0.75 * planes[0].corners[0] + 0.25 * planes[0].corners[2]);
  QVERIFY(axial && axial->y() < 100.0);
  QVERIFY(near(*axial, sliceColor(btv::SliceAxis::Axial)));
  // The cursor's ring, 6 pixels about it; its centre left clear.
  const auto at = projectToView(cam, v, size, cursor);
  QVERIFY(at);
  QVERIFY(near(*at + QPointF(6.0, 0.0), QColor(255, 230, 0)) ||
          near(*at - QPointF(6.0, 0.0), QColor(255, 230, 0)));
  QCOMPARE(img.pixelColor(static_cast<int>(at->x()), static_cast<int>(at->y())), QColor(Qt::black));
}

void ModelTest::layoutsListViewsOfMixedKinds() {
  // Every layout: cells that do not overlap and cover its grid, 3D views numbered 0 .. n - 1,
  // each slice view at most once and of its index's axis (so that it keeps its slice from one
  // layout to the next), two of one axis where a layout likes; the ids are those sessions and
  // --layout use.
  QStringList ids;
  for (const Layout &l : layouts()) {
    ids << l.id;
    QVERIFY(findLayout(l.id) == &l);
    std::set<std::pair<int, int>> cells;
    std::set<int> volumeIndices;
    std::map<ViewKind, int> slices;
    std::set<int> sliceIndices;
    for (const LayoutView &v : l.views) {
      QVERIFY2(cells.insert({v.row, v.column}).second, qPrintable(l.id));
      if (v.kind == ViewKind::Volume) {
        volumeIndices.insert(v.index);
      } else {
        ++slices[v.kind];
        QVERIFY2(v.index >= 0 && v.index < kSliceViews, qPrintable(l.id));
        QVERIFY2(sliceIndices.insert(v.index).second, qPrintable(l.id));
        QCOMPARE(sliceAxisOf(v.kind), std::optional(kSliceViewAxes[v.index]));
        QVERIFY(l.showsSliceView(v.index));
      }
    }
    QCOMPARE(static_cast<int>(cells.size()), l.rows() * l.columns());
    QCOMPARE(static_cast<int>(volumeIndices.size()), l.volumeViews());
    QVERIFY(l.volumeViews() >= 1);
    QCOMPARE(*volumeIndices.rbegin(), l.volumeViews() - 1);
    for (const auto &[kind, n] : slices)
      QVERIFY(l.shows(*sliceAxisOf(kind)));
    for (int i = 0; i < kSliceViews; ++i)
      QCOMPARE(l.showsSliceView(i), sliceIndices.count(i) == 1);
    QCOMPARE(l.hasSlices(), !slices.empty());
    // The cells tile a picture of the layout.
    const QSize size(300, 200);
    QRect covered;
    for (const LayoutView &v : l.views)
      covered |= l.cell(v, size);
    QCOMPARE(covered, QRect(0, 0, 300 / l.columns() * l.columns(), 200 / l.rows() * l.rows()));
  }
  QCOMPARE(ids, QStringList({QStringLiteral("1"), QStringLiteral("1x2"), QStringLiteral("2x2"),
                             QStringLiteral("mpr"), QStringLiteral("slice"),
                             QStringLiteral("compare")}));
  QVERIFY(findLayout(QStringLiteral("3x3")) == nullptr);
  QCOMPARE(volumeLayout(1).id, QStringLiteral("1"));
  QCOMPARE(volumeLayout(3).id, QStringLiteral("1x2"));
  QCOMPARE(volumeLayout(4).id, QStringLiteral("2x2"));
  // The MPR layout as 3D Slicer's four-up: axial | 3D over sagittal | coronal.
  const Layout &mpr = *findLayout(QStringLiteral("mpr"));
  QCOMPARE(mpr.views.size(), std::size_t{4});
  QCOMPARE(mpr.views[0], (LayoutView{ViewKind::Axial, 0, 0, 0}));
  QCOMPARE(mpr.views[1], (LayoutView{ViewKind::Volume, 0, 0, 1}));
  QCOMPARE(mpr.views[2], (LayoutView{ViewKind::Sagittal, 2, 1, 0}));
  QCOMPARE(mpr.views[3], (LayoutView{ViewKind::Coronal, 1, 1, 1}));
  // Each 3D view's cell, by its index.
  QCOMPARE(mpr.volumeCells(QSize(300, 200)), std::vector<QSize>{QSize(150, 100)});
  QCOMPARE(findLayout(QStringLiteral("1x2"))->volumeCells(QSize(300, 200)),
           (std::vector<QSize>{QSize(150, 200), QSize(150, 200)}));
  QCOMPARE(volumeLayout(1).volumeCells(QSize(300, 200)), std::vector<QSize>{QSize(300, 200)});
  const Layout &slice = *findLayout(QStringLiteral("slice"));
  QVERIFY(slice.shows(btv::SliceAxis::Axial) && !slice.shows(btv::SliceAxis::Coronal));
  // The filter compared on one slice: two axial views, the second of the reconstruction.
  const Layout &compare = *findLayout(QStringLiteral("compare"));
  QCOMPARE(compare.views.size(), std::size_t{3});
  QCOMPARE(compare.views[0], (LayoutView{ViewKind::Axial, 0, 0, 0}));
  QCOMPARE(compare.views[1], (LayoutView{ViewKind::Axial, 3, 0, 1, true}));
  QCOMPARE(compare.views[2], (LayoutView{ViewKind::Volume, 0, 0, 2}));
  const std::vector<SliceViewState> first = initialSliceViews();
  QCOMPARE(first.size(), std::size_t{kSliceViews});
  for (int i = 0; i < kSliceViews; ++i) {
    QCOMPARE(first[static_cast<std::size_t>(i)].axis, kSliceViewAxes[i]);
    QCOMPARE(first[static_cast<std::size_t>(i)].reconstruction, i == 3);
  }

  // A session names its layout by id; one it does not know is refused, naming it.
  SessionFile s;
  s.scanPath = QStringLiteral("sphere:16");
  s.layout = QStringLiteral("slice");
  auto back = SessionFile::fromJson(s.toJson(), QStringLiteral("s.json"));
  QVERIFY(back);
  QCOMPARE(back->layout, QStringLiteral("slice"));
  QByteArray json = s.toJson();
  json.replace("\"slice\"", "\"3x3\"");
  auto bad = SessionFile::fromJson(json, QStringLiteral("s.json"));
  QVERIFY(!bad);
  QVERIFY2(QString::fromStdString(bad.error().message).contains(QStringLiteral("'3x3'")),
           bad.error().message.c_str());
}

void ModelTest::sliceOfAnOnDemandVolumeDimsWhatIsNotConverted() {
  // A slice of the BT reconstruction of a volume converted on demand for one isovalue: near the
  // isosurface its converted bricks give the reconstruction; elsewhere it has none, and the
  // samples show dimmed (never black, as zero weights would), the caption saying so. A volume
  // converted whole is the reconstruction everywhere.
  auto loaded = btv::loadScan("sphere:32");
  QVERIFY(loaded);
  auto scan = std::make_shared<const btv::ScalarVolume>(std::move(loaded).value());
  const btv::FilterSpec spec{btv::FilterKind::BSpline, btv::PartitionKind::Freudenthal,
                             btv::Continuity::C0};
  btv::Pipeline::Options po;
  auto partial = btv::Pipeline::convertFor(*scan, spec, {10.0f}, po);
  QVERIFY(partial && partial->coverage);
  auto whole = btv::Pipeline::convert(*scan, spec, po);
  QVERIFY(whole);
  SliceScene scene;
  scene.scan = scan;
  scene.window = btv::Window{40.0, 10.0};
  const SliceViewState axial{btv::SliceAxis::Axial, 16, 1.0, {}, true};
  const QSize size(128, 128);
  SliceViewState samplesOnly = axial;
  samplesOnly.reconstruction = false;
  const SliceFrame samples = renderSlice(scene, samplesOnly, size, false);
  QVERIFY(!samples.reconstruction);
  scene.volume = std::make_shared<const btv::BTVolume>(std::move(partial).value());
  const SliceFrame part = renderSlice(scene, axial, size, false);
  QVERIFY(part.reconstruction && part.unconverted);
  // A slice pixel outside the converted bricks and one inside them (each with its eight
  // neighbours alike, so that the view's smooth scaling mixes in no other), in view pixels.
  const btv::SliceGeometry &g = part.geometry;
  const std::vector<float> rec = btv::sliceReconstruction(*scene.volume, g);
  const auto alike = [&](int c, int r, bool converted) {
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc)
        if (std::isnan(rec[static_cast<std::size_t>(r + dr) * g.width + (c + dc)]) == converted)
          return false;
    return true;
  };
  std::optional<QPoint> outside, inside;
  for (int r = 1; r + 1 < g.height; ++r)
    for (int c = 1; c + 1 < g.width; ++c) {
      const QPoint v = part.toView.map(QPointF(c, r)).toPoint();
      if (!outside && alike(c, r, false))
        outside = v;
      if (!inside && alike(c, r, true))
        inside = v;
    }
  QVERIFY(outside && inside);
  const auto grey = [](const SliceFrame &f, QPoint p) { return qGray(f.image.pixel(p)); };
  // Outside: the samples at half their grey.
  QVERIFY(grey(samples, *outside) > 20);
  QVERIFY2(std::abs(grey(part, *outside) - grey(samples, *outside) / 2) <= 1,
           qPrintable(
               QStringLiteral("%1 vs %2").arg(grey(part, *outside)).arg(grey(samples, *outside))));
  // Inside: the reconstruction at its full grey, near the samples'.
  QVERIFY2(
      std::abs(grey(part, *inside) - grey(samples, *inside)) < 20,
      qPrintable(QStringLiteral("%1 vs %2").arg(grey(part, *inside)).arg(grey(samples, *inside))));
  scene.volume = std::make_shared<const btv::BTVolume>(std::move(whole).value());
  const SliceFrame full = renderSlice(scene, axial, size, false);
  QVERIFY(full.reconstruction && !full.unconverted);
  QVERIFY(std::abs(grey(full, *outside) - grey(samples, *outside)) < 20);
}

} // namespace btview
