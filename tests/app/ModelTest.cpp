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

} // namespace btview

namespace btview {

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
