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

namespace {
std::shared_ptr<const btv::BTVolume> volumeOf(int n) {
  // (n+1)^3 storage voxels × 27 point types (Freudenthal) × 4 bytes.
  return std::make_shared<const btv::BTVolume>(btv::PartitionKind::Freudenthal, btv::IVec3(n, n, n),
                                               btv::IVec3::Zero());
}
ScanStats statsOf(const std::vector<float> &values, const char *modality) {
  btv::ScalarVolume v;
  v.dims = {static_cast<int>(values.size()), 1, 1};
  v.data = values;
  if (modality)
    v.metadata["modality"] = modality;
  return ScanStats::compute(v);
}
} // namespace

void ModelTest::cacheEvictsLeastRecentlyUsed() {
  auto a = volumeOf(4), b = volumeOf(4), c = volumeOf(4);
  VolumeCache cache(a->weightBytes() * 2);
  FilterChoice fa, fb, fc;
  fb.filter = btv::FilterKind::CatmullRom;
  fc.filter = btv::FilterKind::Gauss07;
  cache.insert({"s", fa}, a);
  cache.insert({"s", fb}, b);
  QCOMPARE(cache.find({"s", fa}), a); // a becomes the most recent
  cache.insert({"s", fc}, c);         // over budget: b goes
  QCOMPARE(cache.size(), std::size_t{2});
  QVERIFY(!cache.find({"s", fb}));
  QCOMPARE(cache.find({"s", fa}), a);
  QCOMPARE(cache.find({"s", fc}), c);
  QVERIFY(!cache.find({"other scan", fa}));
  QVERIFY(cache.bytes() <= cache.budget());
  // A single entry larger than the budget stays: the view needs it.
  cache.setBudget(1);
  QCOMPARE(cache.size(), std::size_t{1});
}

void ModelTest::filterChoiceRoundTrip() {
  for (btv::FilterKind f : btv::kAllFilters)
    for (btv::PartitionKind p : btv::kAllPartitions)
      for (btv::Continuity c : btv::kAllContinuities) {
        const FilterChoice choice{f, p, c};
        const auto back = FilterChoice::parse(choice.id());
        QVERIFY(back.has_value());
        QVERIFY(*back == choice);
        QVERIFY(!FilterChoice::filterTradeOff(f).isEmpty());
        QVERIFY(!FilterChoice::partitionTradeOff(p).isEmpty());
        QVERIFY(!FilterChoice::continuityTradeOff(c).isEmpty());
      }
  QVERIFY(!FilterChoice::parse(QStringLiteral("bspline:cubes")));
}

void ModelTest::usableChoices() {
  // Exact C1 exists only on the face-centred partition (docs/filters.md).
  QVERIFY(
      (FilterChoice{btv::FilterKind::BSpline, btv::PartitionKind::FaceCentered, btv::Continuity::C1}
           .usable()));
  QVERIFY(
      !(FilterChoice{btv::FilterKind::BSpline, btv::PartitionKind::Freudenthal, btv::Continuity::C1}
            .usable()));
  QVERIFY(
      (FilterChoice{btv::FilterKind::BSpline, btv::PartitionKind::Freudenthal, btv::Continuity::C0}
           .usable()));
}

void ModelTest::presetsInHounsfield() {
  std::vector<float> ct;
  for (int i = 0; i < 1000; ++i)
    ct.push_back(-1000.0f + 2.5f * static_cast<float>(i));
  const ScanStats s = statsOf(ct, "CT");
  QVERIFY(s.hounsfield);
  const auto both = SurfacePresets::make(SurfacePresets::SkinOverBone, s);
  QCOMPARE(both.size(), std::size_t{2});
  QCOMPARE(both[0].value, -500.0f);
  QVERIFY(both[0].opacity < 1.0f);
  QCOMPARE(both[1].value, 300.0f);
  QCOMPARE(SurfacePresets::make(SurfacePresets::Bone, s).front().value, 300.0f);
}

void ModelTest::presetsFromHistogram() {
  // Noisy background (0-10, half the samples), tissue (90-110) and a bright class (180-220), as
  // in an 8-bit MR: skin between background and tissue, bone in the bright class.
  std::vector<float> v;
  for (int i = 0; i < 20000; ++i) {
    const float u = static_cast<float>((i * 7919) % 1000) / 1000.0f; // spread within a class
    v.push_back(i < 10000 ? 10.0f * u : (i < 17000 ? 90.0f + 20.0f * u : 180.0f + 40.0f * u));
  }
  for (const char *modality : {"MR", ""}) {
    const ScanStats s = statsOf(v, modality);
    QVERIFY(!s.hounsfield);
    const float skin = SurfacePresets::skinValue(s), bone = SurfacePresets::boneValue(s);
    QVERIFY2(skin > 40.0f && skin < 65.0f, qPrintable(QString::number(skin)));
    QVERIFY2(bone > 180.0f && bone < 220.0f, qPrintable(QString::number(bone)));
    QVERIFY(s.foregroundThreshold() > 10.0f && s.foregroundThreshold() < 90.0f);
    QVERIFY(s.percentile(50.0) < 11.0f);
    QVERIFY(s.percentile(50.0, 50.0f) > 90.0f && s.percentile(50.0, 50.0f) < 111.0f);
  }
  // VTK's head CT in scanner units (no Hounsfield scale): near the skin 500 and bone 1150 that
  // VTK's own example uses.
  auto head = btv::loadScan(BTV_SOURCE_DIR "/tests/data/vtk-headsq/quarter-lps.nhdr");
  QVERIFY2(head.ok(), head ? "" : head.error().message.c_str());
  const ScanStats hs = ScanStats::compute(head.value());
  QVERIFY(!hs.hounsfield);
  const float skin = SurfacePresets::skinValue(hs), bone = SurfacePresets::boneValue(hs);
  QVERIFY2(skin > 400.0f && skin < 700.0f, qPrintable(QString::number(skin)));
  QVERIFY2(bone > 1100.0f && bone < 1600.0f, qPrintable(QString::number(bone)));
}

void ModelTest::orientationLettersSupineAndProne() {
  btv::BTVolume supine(btv::PartitionKind::Freudenthal, btv::IVec3(4, 4, 4), btv::IVec3::Zero());
  btv::BTVolume prone = supine;
  // Prone: the rows run to the patient's right and the columns to anterior.
  prone.placement.direction = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  for (const btv::BTVolume *v : {&supine, &prone}) {
    auto a =
        btv::OrientationMarker::edgeLetters(btv::Camera::standard(*v, btv::StandardView::Anterior));
    QCOMPARE(a.left, std::string("R"));
    QCOMPARE(a.right, std::string("L"));
    QCOMPARE(a.top, std::string("S"));
    QCOMPARE(a.bottom, std::string("I"));
    auto s =
        btv::OrientationMarker::edgeLetters(btv::Camera::standard(*v, btv::StandardView::Superior));
    QCOMPARE(s.left, std::string("L"));
    QCOMPARE(s.right, std::string("R"));
    QCOMPARE(s.top, std::string("A"));
    QCOMPARE(s.bottom, std::string("P"));
  }
  // Turned 45° about the vertical axis: two letters.
  auto t = btv::OrientationMarker::edgeLetters(
      btv::Camera::standard(supine, btv::StandardView::Anterior, 45.0, 0.0));
  QCOMPARE(t.right.size(), std::size_t{2});
}

void ModelTest::orientationMarkerMarksAssumedLetters() {
  // A scan without an orientation (Placement::assumed): the letters are grey with a question
  // mark, none of the known letters' yellow.
  btv::BTVolume v(btv::PartitionKind::Freudenthal, btv::IVec3(4, 4, 4), btv::IVec3::Zero());
  const btv::Camera cam = btv::Camera::standard(v, btv::StandardView::Anterior);
  auto paint = [&](bool assumed, long &yellow, long &grey) {
    QImage img(256, 256, QImage::Format_ARGB32);
    img.fill(Qt::black);
    QPainter p(&img);
    {
      QtCanvas canvas(p);
      btv::OrientationMarker::paint(canvas, {0, 0, 256, 256}, cam, 0, 1.0, assumed);
    }
    p.end();
    yellow = grey = 0;
    for (int y = 0; y < 256; ++y)
      for (int x = 0; x < 256; ++x) {
        const QColor c = img.pixelColor(x, y);
        if (c.red() > 200 && c.green() > 180 && c.blue() < 150)
          ++yellow;
        else if (c.red() > 120 && std::abs(c.red() - c.green()) < 8 &&
                 std::abs(c.green() - c.blue()) < 8)
          ++grey;
      }
  };
  long knownYellow = 0, knownGrey = 0, assumedYellow = 0, assumedGrey = 0;
  paint(false, knownYellow, knownGrey);
  paint(true, assumedYellow, assumedGrey);
  QVERIFY(knownYellow > 50);
  QCOMPARE(assumedYellow, 0L);
  QVERIFY(assumedGrey > knownGrey + 50);
}

void ModelTest::orientationMarkerScalesWithExports() {
  QCOMPARE(btv::OrientationMarker::exportScale(640, 480), 1.0);
  QVERIFY(btv::OrientationMarker::exportScale(4096, 4096) > 5.0);
  btv::BTVolume v(btv::PartitionKind::Freudenthal, btv::IVec3(4, 4, 4), btv::IVec3::Zero());
  const btv::Camera cam = btv::Camera::standard(v, btv::StandardView::Anterior, 30, 10);
  auto inked = [&](double scale) {
    QImage img(4096, 4096, QImage::Format_ARGB32);
    img.fill(Qt::transparent);
    QPainter p(&img);
    {
      QtCanvas canvas(p);
      btv::OrientationMarker::paint(canvas, {0, 0, img.width(), img.height()}, cam, 0, scale);
    }
    p.end();
    long n = 0;
    for (int y = 0; y < img.height(); y += 2)
      for (int x = 0; x < img.width(); x += 2)
        n += qAlpha(img.pixel(x, y)) > 0 ? 1 : 0;
    return n;
  };
  const long screen = inked(1.0), exported = inked(btv::OrientationMarker::exportScale(4096, 4096));
  QVERIFY(screen > 0);
  // Letters and triad five times as large cover about 25 times the pixels.
  QVERIFY2(exported > 10 * screen,
           qPrintable(QStringLiteral("%1 vs %2").arg(exported).arg(screen)));
}

void ModelTest::metadataNamesTheView() {
  ViewConfig c;
  c.choice = {btv::FilterKind::CatmullRom, btv::PartitionKind::FaceDivided,
              btv::Continuity::C1Soft};
  c.surfaces = {Surface{-500.0f, toColor(QColor(255, 0, 0)), 0.3f, true},
                Surface{300.0f, toColor(QColor(0, 0, 255)), 1.0f, true},
                Surface{999.0f, toColor(QColor(0, 255, 0)), 1.0f, false}};
  btv::Camera cam;
  const auto text = Compositor::metadata(QStringLiteral("head.nrrd"), c, cam);
  QCOMPARE(text.at(QStringLiteral("Scan")), QStringLiteral("head.nrrd"));
  QCOMPARE(text.at(QStringLiteral("Filter")), QStringLiteral("catmull-rom"));
  QCOMPARE(text.at(QStringLiteral("Partition")), QStringLiteral("face-divided"));
  QCOMPARE(text.at(QStringLiteral("Continuity")), QStringLiteral("c1-soft"));
  QCOMPARE(text.at(QStringLiteral("Isovalues")), QStringLiteral("-500:#ff0000:0.3 300:#0000ff:1"));
  QVERIFY(text.at(QStringLiteral("Camera")).contains(QStringLiteral("projection=ortho")));
}

void ModelTest::meshExportFromBtVolume() {
  auto scan = btv::loadScan("sphere:12");
  QVERIFY(scan.ok());
  auto filter = btv::FilterLibrary::get(btv::FilterKind::BSpline, btv::PartitionKind::Freudenthal,
                                        btv::Continuity::C0);
  QVERIFY(filter.ok());
  auto vol = btv::convolve(scan.value(), *filter.value(), btv::ConvolveOptions{});
  QVERIFY(vol.ok());
  QTemporaryDir dir;
  for (const char *ext : {"stl", "ply", "obj"}) {
    const QString path = dir.filePath(QStringLiteral("sphere.") + QLatin1String(ext));
    auto n = MeshExport::write(vol.value(), 4.0f, path, 2);
    QVERIFY2(n.ok(), n.ok() ? "" : n.error().message.c_str());
    QVERIFY(n.value() > 100);
    QVERIFY(QFile(path).size() > 1000);
  }
  // The OBJ vertices lie on the BT volume's isosurface: a sphere of radius about 4 voxels
  // around the centre 5.5 (spacing 1, zero origin).
  QFile obj(dir.filePath(QStringLiteral("sphere.obj")));
  QVERIFY(obj.open(QIODevice::ReadOnly));
  int vertices = 0;
  double worst = 0.0;
  while (!obj.atEnd()) {
    const QList<QByteArray> f = obj.readLine().simplified().split(' ');
    if (f.size() == 4 && f[0] == "v") {
      const Eigen::Vector3d p(f[1].toDouble(), f[2].toDouble(), f[3].toDouble());
      worst = std::max(worst, std::abs(vol->value(p) - 4.0));
      ++vertices;
    }
  }
  QVERIFY(vertices > 100);
  // Linear interpolation between samples half a voxel apart of a smooth function: small error.
  QVERIFY2(worst < 0.05, qPrintable(QString::number(worst)));
  auto bad = MeshExport::write(vol.value(), 4.0f, dir.filePath(QStringLiteral("x.txt")));
  QVERIFY(!bad.ok());

  // Clipped by a plane and a box: no vertex beyond them, some on the plane (the cut), fewer
  // triangles; a clipping that keeps nothing is an error.
  btv::Clipping clip;
  clip.plane = btv::ClipPlane{Eigen::Vector3d(1.0, 1.0, 0.0).normalized(), 0.0};
  clip.plane->offset = clip.plane->normal.dot(Eigen::Vector3d(5.5, 5.5, 5.5)) + 0.7;
  clip.box = {Eigen::Vector3d(-10.0, -10.0, 3.0), Eigen::Vector3d(20.0, 20.0, 20.0)};
  const QString clipped = dir.filePath(QStringLiteral("clipped.obj"));
  auto c = MeshExport::write(vol.value(), 4.0f, clipped, 2, {}, clip);
  QVERIFY2(c.ok(), c.ok() ? "" : c.error().message.c_str());
  QVERIFY(c.value() > 20);
  QFile cut(clipped);
  QVERIFY(cut.open(QIODevice::ReadOnly));
  int onPlane = 0, kept = 0;
  while (!cut.atEnd()) {
    const QList<QByteArray> f = cut.readLine().simplified().split(' ');
    if (f.size() != 4 || f[0] != "v")
      continue;
    const Eigen::Vector3d p(f[1].toDouble(), f[2].toDouble(), f[3].toDouble());
    QVERIFY2(clip.keeps(p, 1e-5),
             qPrintable(QStringLiteral("%1 %2 %3").arg(p.x()).arg(p.y()).arg(p.z())));
    onPlane += std::abs(clip.plane->normal.dot(p) - clip.plane->offset) < 1e-5;
    ++kept;
  }
  QVERIFY(kept > 20 && kept < vertices);
  QVERIFY(onPlane > 4);
  btv::Clipping none;
  none.box = {Eigen::Vector3d(100, 100, 100), Eigen::Vector3d(101, 101, 101)};
  QVERIFY(!MeshExport::write(vol.value(), 4.0f, clipped, 2, {}, none).ok());
}

void ModelTest::planFitsTheGpuBeforeConverting() {
  constexpr std::uint64_t kLlvmpipe = 8ull * (128ull << 20); // 8 shader buffers of 128 MiB
  const FilterChoice faceCentred{btv::FilterKind::BSpline, btv::PartitionKind::FaceCentered,
                                 btv::Continuity::C0};
  // The sample (64 x 64 x 93): face-centred fits, in fp16 (169 MiB in fp32 is over the limit).
  {
    const FilterPlan p = FilterPlanner::plan(btv::IVec3(64, 64, 93), faceCentred, kLlvmpipe, 0);
    QVERIFY(p.possible && !p.changed);
    QVERIFY(p.chosen.fp16);
    QCOMPARE(p.chosen.weightBytes, std::uint64_t{64} * 64 * 93 * 111 * 2);
  }
  // CThead (256 x 256 x 113): face-centred needs 1.6 GiB even in fp16; face-divided fits.
  {
    const FilterPlan p = FilterPlanner::plan(btv::IVec3(256, 256, 113), faceCentred, kLlvmpipe, 0);
    QVERIFY(p.possible && p.changed);
    QVERIFY(p.chosen.choice.partition == btv::PartitionKind::FaceDivided);
    QVERIFY(p.chosen.choice.filter == btv::FilterKind::BSpline);
    QVERIFY(p.chosen.fits() && p.chosen.fp16);
    QCOMPARE(p.alternatives.size(), std::size_t{3});
    QVERIFY(!p.alternatives[0].fitsGpu);
    // The message names the numbers, the partition passed over and the one taken.
    QVERIFY2(
        p.message.contains(QStringLiteral("256 × 256 × 113")) &&
            p.message.contains(QStringLiteral("1024 MiB")) &&
            p.message.contains(FilterChoice::partitionName(btv::PartitionKind::FaceCentered)) &&
            p.message.contains(FilterChoice::partitionName(btv::PartitionKind::FaceDivided)),
        qPrintable(p.message));
    QVERIFY(!p.refusal.isEmpty());
  }
  // Exact C1 exists only face-centred: the fallback keeps C0.
  {
    FilterChoice c1 = faceCentred;
    c1.continuity = btv::Continuity::C1;
    const FilterPlan p = FilterPlanner::plan(btv::IVec3(256, 256, 113), c1, kLlvmpipe, 0);
    QVERIFY(p.changed && p.chosen.choice.usable());
  }
  // The whole chest CT (512 x 512 x 275) converted whole fits no partition: said before any work.
  {
    const FilterPlan p = FilterPlanner::plan(btv::IVec3(512, 512, 275), faceCentred, kLlvmpipe, 0);
    QVERIFY(!p.possible);
    QVERIFY(p.message.contains(QStringLiteral("Crop")));
  }
  // Memory, too: a conversion larger than the free memory is not started.
  {
    const FilterPlan p =
        FilterPlanner::plan(btv::IVec3(64, 64, 93), faceCentred, 0, std::uint64_t{16} << 20);
    QVERIFY(p.changed || !p.possible);
    QVERIFY(!p.alternatives[0].fitsCpu);
  }
  // Unknown limits are not checked.
  QVERIFY(!FilterPlanner::plan(btv::IVec3(512, 512, 275), faceCentred, 0, 0).changed);
}

void ModelTest::cacheKeepsOnlyTheCurrentScan() {
  VolumeCache cache(1ull << 30);
  auto vol = std::make_shared<const btv::BTVolume>(btv::PartitionKind::Freudenthal,
                                                   btv::IVec3(2, 2, 2), btv::IVec3::Zero(),
                                                   btv::Continuity::C0, btv::Precision::Float32);
  const FilterChoice a{},
      b{btv::FilterKind::CatmullRom, btv::PartitionKind::Freudenthal, btv::Continuity::C0};
  cache.insert(VolumeKey{"scan1", a}, vol);
  cache.insert(VolumeKey{"scan1", b}, vol);
  cache.insert(VolumeKey{"scan2", a}, vol);
  cache.retainSource("scan2");
  QCOMPARE(cache.size(), std::size_t{1});
  QVERIFY(cache.find(VolumeKey{"scan2", a}));
  QVERIFY(!cache.find(VolumeKey{"scan1", b}));
}

void ModelTest::planReplacementIsPerScan() {
  FilterChoice asked; // face-centred B-spline
  FilterChoice used = asked;
  used.partition = btv::PartitionKind::FaceDivided;
  FilterChoice other = asked;
  other.filter = btv::FilterKind::CatmullRom;
  ViewConfig c;
  c.choice = asked;
  c.substitute(other, used); // not what this view asked for
  QCOMPARE(c.choice, asked);
  QVERIFY(!c.requested);
  c.substitute(asked, used);
  QCOMPARE(c.choice, used);
  QCOMPARE(c.askedChoice(), asked);
  // A second replacement on the same scan still remembers the first request.
  FilterChoice coarsest = asked;
  coarsest.partition = btv::PartitionKind::Freudenthal;
  c.substitute(used, coarsest);
  QCOMPARE(c.choice, coarsest);
  QCOMPARE(c.askedChoice(), asked);
  // The next scan is planned from the request again.
  const ViewConfig next = c.forNewScan();
  QCOMPARE(next.choice, asked);
  QVERIFY(!next.requested);
}

void ModelTest::compositorTilesAndMetadata() {
  // The tiles of every layout cover the image once, whatever its size.
  for (int views : {1, 2, 4})
    for (const QSize size : {QSize(301, 199), QSize(64, 64), QSize(1, 3)}) {
      std::vector<int> covered(static_cast<std::size_t>(size.width() * size.height()), 0);
      for (int i = 0; i < views; ++i) {
        const QRect t = Compositor::tile(i, views, size);
        QVERIFY(QRect(QPoint(0, 0), size).contains(t) || t.isEmpty());
        for (int y = t.top(); y <= t.bottom(); ++y)
          for (int x = t.left(); x <= t.right(); ++x)
            ++covered[static_cast<std::size_t>(y * size.width() + x)];
      }
      QVERIFY2(
          std::all_of(covered.begin(), covered.end(), [](int n) { return n == 1; }),
          qPrintable(
              QStringLiteral("%1 views, %2x%3").arg(views).arg(size.width()).arg(size.height())));
    }
  QCOMPARE(Compositor::tile(1, 2, QSize(200, 100)), QRect(100, 0, 100, 100));
  QCOMPARE(Compositor::tile(3, 4, QSize(200, 100)), QRect(100, 50, 100, 50));

  // Each view's image lands in its tile; the text names the active view and the layout.
  ViewConfig bt;
  bt.surfaces = {Surface{500.0f}};
  ViewConfig mc = bt;
  mc.marchingCubes = true;
  const QSize size(400, 200);
  std::vector<ComposedView> views;
  for (const auto &[config, colour] :
       {std::pair{bt, QColor(200, 0, 0)}, std::pair{mc, QColor(0, 0, 200)}}) {
    QImage img(Compositor::tile(static_cast<int>(views.size()), 2, size).size(),
               QImage::Format_RGBA8888);
    img.fill(colour);
    views.push_back(ComposedView{img, btv::Camera{}, config});
  }
  const QImage out = Compositor::compose(size, Qt::black, views);
  QCOMPARE(out.size(), size);
  // Away from the caption, the letters and the axis triad.
  QCOMPARE(QColor(out.pixel(150, 60)), QColor(200, 0, 0));
  QCOMPARE(QColor(out.pixel(350, 60)), QColor(0, 0, 200));
  const auto text = Compositor::metadata(QStringLiteral("head"), views, 1);
  QCOMPARE(text.at(QStringLiteral("Layout")), QStringLiteral("1x2"));
  QCOMPARE(text.at(QStringLiteral("Filters")),
           FilterChoice(bt.choice).id() + QStringLiteral(",marching-cubes"));
  QCOMPARE(text.at(QStringLiteral("Filter")), QStringLiteral("marching-cubes"));
  QCOMPARE(text.at(QStringLiteral("Scan")), QStringLiteral("head"));
  QVERIFY(
      Compositor::metadata(QStringLiteral("head"), {views[0]}, 0).count(QStringLiteral("Layout")) ==
      0);
}

void ModelTest::sessionGivesEachScanItsOwnIdentity() {
  Session session;
  auto scanOf = [](const QString &path, int n) {
    ConversionResult r;
    r.request.source.path = path;
    auto v = std::make_shared<btv::ScalarVolume>();
    v->dims = btv::IVec3(n, n, n);
    r.scan = v;
    return r;
  };
  const ConversionResult head = scanOf(QStringLiteral("head.nrrd"), 4);
  session.setScan(head, QStringLiteral("head"));
  const std::uint64_t first = session.scan().id;
  QCOMPARE(session.scan().name, QStringLiteral("head"));
  QCOMPARE(session.uncroppedName(), QStringLiteral("head"));
  QVERIFY(session.isCurrent(head));
  const FilterChoice choice;
  auto volume = std::make_shared<btv::BTVolume>(btv::PartitionKind::Freudenthal,
                                                btv::IVec3(2, 2, 2), btv::IVec3::Zero());
  session.volumes().insert(session.keyFor(choice), volume);
  QVERIFY(session.volume(choice) == volume);

  // Another scan: a new identity, the first one's volumes dropped, its results no longer current.
  const ConversionResult chest = scanOf(QStringLiteral("chest.nrrd"), 5);
  session.setScan(chest, QStringLiteral("chest"));
  QVERIFY(session.scan().id > first);
  QVERIFY(!session.volume(choice));
  QVERIFY(!session.isCurrent(head));
  QVERIFY(session.isCurrent(chest));
  // The same file read again is a new scan too: its frames are not the previous reading's.
  const std::uint64_t second = session.scan().id;
  session.setScan(chest, QStringLiteral("chest"));
  QVERIFY(session.scan().id > second);

  // Layouts of 1, 2 or 4 views; the active view stays among those shown.
  session.setLayout(4);
  session.setActive(3);
  QCOMPARE(session.active(), 3);
  session.setLayout(3);
  QCOMPARE(session.layout(), 2);
  QCOMPARE(session.active(), 1);
  session.setLayout(1);
  QCOMPARE(session.active(), 0);
}

void ModelTest::newScanSettingsFollowThePlanAndThePreset() {
  // A view whose filter the last scan replaced asks for its own again; this scan's plan
  // replaces it where it must; new isosurfaces come from --iso or the preset, in four slots.
  FilterChoice asked; // face-centred
  FilterChoice coarser = asked;
  coarser.partition = btv::PartitionKind::Freudenthal;
  std::vector<ViewConfig> views(Session::kMaxViews);
  views[0].choice = coarser;
  views[0].requested = asked; // replaced for the previous scan
  const FilterChoice catmullRom{btv::FilterKind::CatmullRom, btv::PartitionKind::FaceDivided,
                                btv::Continuity::C0};
  views[1].choice = catmullRom;
  ConversionResult r;
  r.request.source.path = QStringLiteral("chest");
  auto stats = std::make_shared<ScanStats>();
  stats->hounsfield = true;
  r.stats = stats;
  r.substitutions = {{asked, coarser}};
  auto out = Session::settingsForNewScan(views, r, std::nullopt);
  QCOMPARE(FilterChoice(out[0].choice), coarser);
  QVERIFY(out[0].requested && FilterChoice(*out[0].requested) == asked);
  QCOMPARE(FilterChoice(out[1].choice), catmullRom);
  QVERIFY(!out[1].requested);
  QCOMPARE(out[0].surfaces.size(), std::size_t{4});
  QCOMPARE(out[0].surfaces[0].value, -500.0f); // skin over bone in HU
  QCOMPARE(out[0].surfaces[1].value, 300.0f);
  QVERIFY(!out[0].surfaces[2].visible && !out[0].surfaces[3].visible);
  // --iso wins over the preset.
  out = Session::settingsForNewScan(views, r, std::vector<Surface>{Surface{42.0f}});
  QCOMPARE(out[1].surfaces[0].value, 42.0f);
  QVERIFY(!out[1].surfaces[1].visible);
}

void ModelTest::sessionPlansWhatItsViewsNeed() {
  Session session;
  session.setLayout(2);
  const FilterChoice faceCentred; // the default
  FilterChoice freudenthal = faceCentred;
  freudenthal.partition = btv::PartitionKind::Freudenthal;
  const FilterChoice catmullRom{btv::FilterKind::CatmullRom, btv::PartitionKind::FaceDivided,
                                btv::Continuity::C0};
  const FilterChoice gaussian{btv::FilterKind::Gauss06, btv::PartitionKind::Freudenthal,
                              btv::Continuity::C0};
  session.viewState(0).settings.choice = freudenthal;
  session.viewState(0).settings.requested = faceCentred; // the last scan's replacement
  session.viewState(1).settings.choice = catmullRom;
  session.viewState(2).settings.choice = gaussian; // hidden
  session.viewState(3).settings.choice = catmullRom;

  // A new scan: the shown views' own filters converted, the hidden ones' only planned (each
  // once), on demand for the visible --iso values, within the budgets given.
  ScanSource source;
  source.path = QStringLiteral("chest.nrrd");
  std::vector<Surface> iso{Surface{-500.0f}, Surface{300.0f}};
  iso[1].visible = false;
  ConversionRequest r =
      session.newScanRequest(source, nullptr, iso, ConversionBudgets{64, 128, 4096, true});
  QCOMPARE(r.tag, int(NewScan));
  QVERIFY(r.previewFirst && r.adaptChoices);
  QCOMPARE(r.choices, (std::vector<FilterChoice>{faceCentred, catmullRom}));
  QCOMPARE(r.planOnly, std::vector<FilterChoice>{gaussian});
  QCOMPARE(r.isovalues, std::vector<float>{-500.0f});
  QCOMPARE(r.gpuBytes, std::uint64_t{64});
  QCOMPARE(r.brickBudgetBytes, std::uint64_t{128});
  QCOMPARE(r.memoryBudgetBytes, std::uint64_t{4096});
  QVERIFY(r.gpuInProcessMemory);
  QVERIFY(session.newScanRequest(source, nullptr, std::nullopt, {}).isovalues.empty());

  // The scan is shown; view 0 has its volume, view 1 none yet: a refilter for view 1 alone.
  ConversionResult loaded;
  loaded.request.source = source;
  auto samples = std::make_shared<btv::ScalarVolume>();
  samples->dims = btv::IVec3(4, 4, 4);
  loaded.scan = samples;
  session.setScan(loaded, QStringLiteral("chest"));
  session.viewState(0).settings.requested.reset();
  auto dense = std::make_shared<btv::BTVolume>(btv::PartitionKind::Freudenthal, btv::IVec3(2, 2, 2),
                                               btv::IVec3::Zero());
  session.volumes().insert(session.keyFor(freudenthal), dense);
  std::optional<ConversionRequest> missing = session.missingConversion({});
  QVERIFY(missing);
  QCOMPARE(missing->tag, int(Refilter));
  QVERIFY(missing->scan == samples && !missing->base);
  QCOMPARE(missing->choices, std::vector<FilterChoice>{catmullRom});

  // Both views show one on-demand volume converted for -500: view 1 asks 300 as well, so its
  // bricks are converted, for every shown view's isovalues (view 0 keeps its surface).
  auto onDemand = std::make_shared<btv::BTVolume>(btv::PartitionKind::Freudenthal,
                                                  btv::IVec3(2, 2, 2), btv::IVec3::Zero());
  onDemand->coverage = btv::BTVolume::Coverage{};
  onDemand->coverage->isovalues = {-500.0f};
  session.volumes().clear();
  session.viewState(1).settings.choice = freudenthal;
  for (int i = 0; i < 2; ++i)
    session.viewState(i).settings.surfaces = {Surface{-500.0f}};
  // The cache let it go; the views still show it.
  for (int i = 0; i < 2; ++i)
    session.content(i) =
        ViewContent{onDemand, samples, session.scan().id, QStringLiteral("chest"), freudenthal};
  QVERIFY(!session.missingConversion({})); // each view has what it draws
  session.viewState(1).settings.surfaces.push_back(Surface{300.0f});
  missing = session.missingConversion({});
  QVERIFY(missing && missing->base == onDemand);
  QCOMPARE(missing->choices, std::vector<FilterChoice>{freudenthal});
  QCOMPARE(missing->isovalues, (std::vector<float>{-500.0f, 300.0f}));
  // A hidden view's isovalue is not converted for.
  session.setLayout(1);
  QVERIFY(!session.missingConversion({}));
  // A volume a view shows of another scan, or with another filter, does not count.
  session.setLayout(2);
  session.content(1).choice = catmullRom;
  missing = session.missingConversion({});
  QVERIFY(missing && !missing->base);
  QCOMPARE(missing->choices, std::vector<FilterChoice>{freudenthal});
}

void ModelTest::framePacingLearnsFromTheFramesShown() {
  FramePacing p;
  // Nothing timed yet: exact frames at full resolution; software GL shows new content's preview
  // first (when a scan is at hand to preview).
  FramePacing::Next n = p.next(true, true);
  QVERIFY(!n.proxy && !n.previewFirst);
  QCOMPARE(n.scale, 1.0);
  p.newContent(true, true);
  QVERIFY(p.next(false, true).previewFirst);
  QVERIFY(!p.next(false, false).previewFirst);
  // A partial exact frame ends the preview-first but times nothing.
  p.shown(false, 0.3, 5000.0, 1.0);
  QVERIFY(!p.next(false, true).previewFirst);
  QCOMPARE(p.fullFrameMs(), 0.0);
  // A slow exact frame: drags draw the preview, then at a resolution for about 40 ms.
  p.shown(false, 1.0, 1600.0, 1.0);
  QCOMPARE(p.fullFrameMs(), 1600.0);
  n = p.next(true, true);
  QVERIFY(n.proxy);
  QCOMPARE(n.scale, 1.0);        // no preview timed yet
  p.shown(true, 1.0, 40.0, 0.5); // 160 ms at full resolution
  QCOMPARE(p.proxyFrameMs(), 160.0);
  n = p.next(true, true);
  QVERIFY(n.proxy);
  QCOMPARE(n.scale, 0.5);
  // No scan to preview (a .btv file, or the CPU backend's drags): the exact frame, reduced for
  // about 40 ms (sqrt(40 / 1600)), down to an eighth.
  n = p.next(true, false);
  QVERIFY(!n.proxy);
  QVERIFY(std::abs(n.scale - std::sqrt(40.0 / 1600.0)) < 1e-12);
  {
    // The drag's own frames teach it: a reduced frame slower than its share of the full one
    // makes the next one smaller, down to an eighth.
    FramePacing drag = p;
    drag.shown(false, 1.0, 40.0, 0.125);  // 2560 ms at full resolution
    QCOMPARE(drag.fullFrameMs(), 1600.0); // still the full frame's own time
    n = drag.next(true, false);
    QCOMPARE(n.scale, 0.125);
    drag.shown(false, 1.0, 20.0, 0.25); // 320 ms at full resolution
    n = drag.next(true, false);
    QVERIFY(std::abs(n.scale - std::sqrt(40.0 / 320.0)) < 1e-12);
  }
  // Settled: the exact frame at full resolution; new content on this slow view, preview first.
  n = p.next(false, true);
  QVERIFY(!n.proxy && !n.previewFirst);
  QCOMPARE(n.scale, 1.0);
  p.newContent(false, true);
  QVERIFY(p.next(false, true).previewFirst);
  // A fast view never previews, and a reduced exact frame does not time the full one.
  FramePacing fast;
  fast.shown(false, 1.0, 20.0, 1.0);
  fast.newContent(true, true);
  QVERIFY(!fast.next(true, true).proxy && !fast.next(false, true).previewFirst);
  fast.shown(false, 1.0, 500.0, 0.5);
  QCOMPARE(fast.fullFrameMs(), 20.0);
}

} // namespace btview
