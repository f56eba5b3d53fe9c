// DCMTK's configuration header must precede the other DCMTK headers (DicomTestUtil.h).
#include "DicomTestUtil.h"

#include "MainWindowTest.h"

#include "ClipDialog.h"
#include "SessionFile.h"
#include "io/Synthetic.h"
#include "scene/Slice.h"

#include "FilterPlan.h"

#include "AboutDialog.h"
#include "HistogramWidget.h"
#include "MainWindow.h"
#include "PacsDialog.h"
#include "PacsLink.h"
#include "RawDialog.h"
#include "RegionDialog.h"
#include "SampleScan.h"
#include "SceneRender.h"
#include "ScreenshotDialog.h"
#include "SeriesDialog.h"
#include "SurfacePresets.h"

#include "core/Bricks.h"
#include "io/LoadScan.h"
#include "render/Camera.h"
#include "render/CpuRayCaster.h"
#include "render/HeadlessContext.h"
#include "render/Renderer.h"
#include "scene/BrickStream.h"
#include "scene/Pipeline.h"

#include "../net/OrthancServer.h"

#include <Eigen/Geometry>
#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QColorDialog>
#include <QComboBox>
#include <QDate>
#include <QDialogButtonBox>
#include <QDir>
#include <QDragEnterEvent>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QMetaMethod>
#include <QMimeData>
#include <QOpenGLContext>
#include <QOpenGLWidget>
#include <QPlainTextEdit>
#include <QProcess>
#include <QProgressBar>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>

#include <QListWidget>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QThreadPool>
#include <QTimer>
#include <QToolButton>
#include <QTreeWidget>
#include <array>

#include <glm/matrix.hpp>

#include <cstring>
#include <fstream>
#include <map>
#include <set>

namespace btview {

namespace {
// Freudenthal keeps llvmpipe quick: 6 tetrahedra per voxel instead of 24.
const FilterChoice kBSpline{btv::FilterKind::BSpline, btv::PartitionKind::Freudenthal,
                            btv::Continuity::C0};
const FilterChoice kCatmullRom{btv::FilterKind::CatmullRom, btv::PartitionKind::Freudenthal,
                               btv::Continuity::C0};
constexpr int kTimeout = 120000; // ms; software GL on a shared machine
/// ms for what is let go of at once (no conversion or frame to wait for): a failure is then
/// reported well within the test function's time limit.
constexpr int kReleaseTimeout = 20000;

/// Fraction of pixels that differ from the corner pixel (the background), and distinct colours.
/// The environment of a batch-mode child: no display, so that it renders headless (EGL).
QProcessEnvironment headlessEnvironment() {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.remove(QStringLiteral("DISPLAY"));
  env.remove(QStringLiteral("QT_QPA_PLATFORM"));
  return env;
}

std::pair<double, std::size_t> content(const QImage &image) {
  const QImage img = image.convertToFormat(QImage::Format_RGBA8888);
  const QRgb bg = img.pixel(0, 0);
  std::size_t differing = 0;
  std::set<QRgb> colours;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QRgb p = img.pixel(x, y);
      differing += p != bg;
      if (colours.size() < 10000)
        colours.insert(p);
    }
  return {static_cast<double>(differing) / (img.width() * img.height()), colours.size()};
}

QMessageBox *errorBox(QWidget *parent) {
  for (QMessageBox *b : parent->findChildren<QMessageBox *>())
    if (b->objectName() == QLatin1String("errorBox") && b->isVisible())
      return b;
  return nullptr;
}

/// Types `path` into Qt's file dialog and accepts it, as a user would.
void chooseFile(QFileDialog *d, const QString &path) {
  auto *edit = d->findChild<QLineEdit *>(QStringLiteral("fileNameEdit"));
  QVERIFY(edit);
  edit->setText(path);
  QTest::keyClick(edit, Qt::Key_Return);
}

/// Answers the next modal dialog of type T from a timer inside its own event loop: `answer`
/// fills it in and accepts or rejects it. Returns the timer (stopped once answered).
template <typename T, typename F> std::unique_ptr<QTimer> whenModal(F answer) {
  auto timer = std::make_unique<QTimer>();
  timer->setInterval(50);
  QTimer *t = timer.get();
  QObject::connect(t, &QTimer::timeout, [t, answer] {
    if (auto *d = qobject_cast<T *>(QApplication::activeModalWidget()); d && d->isVisible()) {
      t->stop();
      answer(d);
    }
  });
  timer->start();
  return timer;
}

/// `volume` rendered independently of any view: a headless context and renderer of the test's
/// own, with `config` from `camera` at `size`, on black.
QImage independentRender(const btv::BTVolume &volume, const ViewConfig &config,
                         const btv::Camera &camera, QSize size) {
  // The views' context (GLX under Xvfb) goes off this thread before an EGL one comes on.
  if (QOpenGLContext *current = QOpenGLContext::currentContext())
    current->doneCurrent();
  auto ctx = btv::HeadlessContext::create();
  if (!ctx) {
    qWarning("batch render: %s", ctx.error().message.c_str());
    return {};
  }
  auto r = btv::Renderer::create();
  if (!r) {
    qWarning("batch render: %s", r.error().message.c_str());
    return {};
  }
  if (auto s = btv::uploadFor(*r.value(), volume, config.lowestValue()); !s) {
    qWarning("batch render: %s", s.error().message.c_str());
    return {};
  }
  auto img =
      SceneRender::render(*r.value(), camera, config, size.width(), size.height(), Qt::black);
  if (!img)
    qWarning("batch render: %s", img.error().message.c_str());
  return img ? img.value() : QImage();
}

/// The view's frame rendered again, independently: the view's volume, configuration and the
/// pose of the frame on screen.
QImage batchRender(const ViewWidget *v) {
  return independentRender(*v->volume(), v->config(), v->shownCamera(), v->frameSize());
}

/// Fraction of pixels whose channels differ by more than `tolerance`.
double differingFraction(const QImage &a, const QImage &b, int tolerance = 8) {
  if (a.size() != b.size())
    return 1.0;
  const QImage x = a.convertToFormat(QImage::Format_RGBA8888);
  const QImage y = b.convertToFormat(QImage::Format_RGBA8888);
  std::size_t bad = 0;
  for (int j = 0; j < x.height(); ++j)
    for (int i = 0; i < x.width(); ++i) {
      const QRgb p = x.pixel(i, j), q = y.pixel(i, j);
      bad += std::abs(qRed(p) - qRed(q)) > tolerance ||
             std::abs(qGreen(p) - qGreen(q)) > tolerance ||
             std::abs(qBlue(p) - qBlue(q)) > tolerance;
    }
  return static_cast<double>(bad) / (x.width() * x.height());
}

/// The scan `input` and a GPU budget (1.5 times its active set at `iso`, Freudenthal B-spline)
/// that it fits on demand but in no partition whole; 0 bytes when the premise fails.
std::pair<btv::ScalarVolume, std::uint64_t> onDemandScan(const std::string &input, float iso) {
  auto scan = btv::loadScan(input);
  if (!scan)
    return {};
  const OnDemandChoice od = FilterPlanner::planOnDemand(scan.value(), kBSpline, {iso}, 0, false);
  const std::uint64_t gpu = od.plan.gpuBytes * 3 / 2;
  if (!od.possible || FilterPlanner::plan(scan->dims, kBSpline, gpu, 0).possible)
    return {std::move(scan).value(), 0};
  return {std::move(scan).value(), gpu};
}

/// sphere:64 with its budget at isovalue 12 (onDemandScan).
std::pair<btv::ScalarVolume, std::uint64_t> onDemandSphere() {
  return onDemandScan("sphere:64", 12.0f);
}

/// Opens `path` in `w` as the command line would, with `filter` and `surfaces`.
void openWith(MainWindow &w, const QString &path, const FilterChoice &filter,
              const std::vector<Surface> &surfaces) {
  CommandLine cl;
  cl.path = path;
  cl.filter = filter;
  cl.surfaces = surfaces;
  w.applyCommandLine(cl);
}

/// A second window, in one view with the quick Freudenthal B-spline, for tests that open scans
/// of their own: the main window's state and recent files stay as the other tests left them.
std::unique_ptr<MainWindow> freshWindow() {
  auto w = std::make_unique<MainWindow>();
  w->resize(520, 400);
  w->show();
  if (!QTest::qWaitForWindowExposed(w.get()))
    return nullptr;
  w->setViewLayout(QStringLiteral("1"));
  ViewConfig c = w->view(0)->config();
  c.choice = kBSpline;
  c.marchingCubes = false;
  w->applyConfig(0, c);
  return w;
}

/// Opens `source` in `w` as a new scan and waits for its conversion to end: whether it ended
/// converted.
bool openAndWait(MainWindow &w, const QString &source) {
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  w.openScan(ScanSource{source, {}, {}});
  return QTest::qWaitFor([&] { return ended.count() > 0; }, kTimeout) &&
         ended.first().first().toBool();
}

/// A fresh window that plans within `gpuBudget` and streams the bricks to the views as they
/// convert, as on a hardware GPU.
std::unique_ptr<MainWindow> streamingWindow(std::uint64_t gpuBudget) {
  auto w = freshWindow();
  if (w) {
    w->setGpuBudget(gpuBudget);
    w->setStreamBricks(true);
  }
  return w;
}

/// Slows the exact frames of a window's render thread to at least kSlowFrameMs for its scope
/// (RenderWorker::setMinimumExactMs): the claims about slow frames then hold by construction,
/// on a GPU as on software OpenGL, instead of only where this machine happens to be slow.
class SlowRenderer {
public:
  /// Three times the time above which drags show the preview.
  static constexpr double kSlowFrameMs = 3.0 * ViewWidget::kProxyAboveMs;
  explicit SlowRenderer(MainWindow &w) : m_worker(w.renderWorker()) {
    m_worker->setMinimumExactMs(kSlowFrameMs);
  }
  ~SlowRenderer() { m_worker->setMinimumExactMs(0.0); }
  SlowRenderer(const SlowRenderer &) = delete;
  SlowRenderer &operator=(const SlowRenderer &) = delete;

private:
  RenderWorker *m_worker;
};

/// The windows the tests make draw with the GPU's passes (the renderer setting, which a window
/// reads when it is made): most claims here are about them. The default, Automatic, takes the
/// CPU ray caster on software OpenGL; the tests of that set it themselves.
void pinTheGpuBackend() {
  QSettings().setValue(QStringLiteral("renderer"), QStringLiteral("gl"));
}

/// Resident memory of this process now (VmRSS), in bytes.
std::uint64_t residentBytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      std::uint64_t kib = 0;
      status >> kib;
      return kib * 1024u;
    }
    status.ignore(1 << 16, '\n');
  }
  return 0;
}
} // namespace

MainWindowTest::MainWindowTest() = default;
MainWindowTest::~MainWindowTest() = default;

void MainWindowTest::initTestCase() {
  QSettings().clear();
  pinTheGpuBackend();
  m_window = std::make_unique<MainWindow>();
  m_window->resize(720, 480);
  m_window->show();
  QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
  ViewConfig c = m_window->view(0)->config();
  c.choice = kBSpline;
  m_window->applyConfig(0, c);
}

void MainWindowTest::openAndConvert() {
  MainWindow &w = *m_window;
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  QSignalSpy progress(&w.converter(), &Converter::progress);
  w.openPath(QStringLiteral(BTV_SOURCE_DIR "/tests/data/vtk-headsq/quarter-lps.nhdr"));
  auto *bar = w.findChild<QProgressBar *>(QStringLiteral("conversionProgress"));
  QVERIFY(bar);
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  QCOMPARE(ended.first().first().toBool(), true);
  QVERIFY(progress.count() > 0);
  QCOMPARE(progress.last().first().toDouble(), 1.0);
  QVERIFY(!bar->isVisible()); // hidden once idle
  QVERIFY(w.scan());
  QCOMPARE(w.scan()->dims, Eigen::Vector3i(64, 64, 93));
  ViewWidget *v = w.view(0);
  QVERIFY(v->volume());
  QVERIFY(v->volume()->partitionKind() == btv::PartitionKind::Freudenthal);
  QTRY_VERIFY_WITH_TIMEOUT(v->stats().frames > 0, kTimeout);
  QVERIFY(!v->stats().survivors.empty());
  QVERIFY(v->stats().survivors.front() > 0);
  QVERIFY(w.logText().contains(QStringLiteral("quarter-lps.nhdr")));
}

void MainWindowTest::skinOverBonePreset() {
  MainWindow &w = *m_window;
  ViewWidget *v = w.view(0);
  const int before = v->stats().frames;
  w.controlPanel()->applyPreset(SurfacePresets::SkinOverBone);
  const auto surfaces = v->config().renderSurfaces();
  QCOMPARE(surfaces.size(), std::size_t{2});
  QVERIFY(surfaces[0].opacity < 1.0f); // skin is translucent
  QVERIFY(surfaces[0].value < surfaces[1].value);
  QVERIFY(surfaces[0].value > w.scan()->data.front()); // above the air in the corner
  QTRY_VERIFY_WITH_TIMEOUT(v->stats().frames > before, kTimeout);
  QCOMPARE(v->stats().survivors.size(), std::size_t{2});
  const auto [covered, colours] = content(v->readFrame());
  QVERIFY2(covered > 0.1, qPrintable(QString::number(covered)));
  QVERIFY(colours > 50);
}

void MainWindowTest::zoomMagnifiesWithoutClipping() {
  ViewWidget *v = m_window->view(0);
  const btv::Camera original = v->camera();
  auto one = v->renderOffscreen(160, 160, Qt::black);
  QVERIFY(one.ok());
  btv::Camera zoomed = original;
  zoomed.zoom = 2.0;
  v->setCamera(zoomed);
  auto two = v->renderOffscreen(160, 160, Qt::black);
  QVERIFY(two.ok());
  const double c1 = content(one.value()).first, c2 = content(two.value()).first;
  // Twice the magnification covers more than twice the pixels (four times, less what leaves
  // the frame), and the near plane still lies in front of the head: its centre stays opaque.
  QVERIFY2(c2 > 2.0 * c1, qPrintable(QStringLiteral("%1 -> %2").arg(c1).arg(c2)));
  zoomed.zoom = 6.0;
  v->setCamera(zoomed);
  auto six = v->renderOffscreen(64, 64, QColor(0, 0, 0, 0));
  QVERIFY(six.ok());
  QCOMPARE(qAlpha(six.value().pixel(32, 32)), 255);
  v->setCamera(original);
}

void MainWindowTest::dragRendersAtReducedResolutionThenFull() {
  ViewWidget *v = m_window->view(0);
  const btv::Camera original = v->camera();
  // Exact frames as slow as on software GL, whatever this machine: a full frame first, so the
  // view knows how long one takes.
  const SlowRenderer slow(*m_window);
  QTRY_VERIFY_WITH_TIMEOUT(!v->rendering(), 20000);
  const auto initial = v->stats().frames;
  v->setCamera(original); // a new frame, at full resolution
  // The frame renders on the view's own thread: setCamera returned without waiting for it.
  QVERIFY(v->rendering());
  QCOMPARE(v->stats().frames, initial);
  QTRY_VERIFY_WITH_TIMEOUT(v->stats().frames > initial && !v->rendering(), 20000);
  QCOMPARE(v->frameScale(), 1.0);
  const double fullMs = v->fullFrameMs();
  QVERIFY2(fullMs >= SlowRenderer::kSlowFrameMs, qPrintable(QString::number(fullMs)));
  double smallest = 1.0;
  int dragFrames = 0, exactDragFrames = 0;
  bool preview = false;
  auto watch = connect(v, &ViewWidget::frameRendered, v, [&](ViewWidget *) {
    smallest = std::min(smallest, v->frameScale());
    preview = preview || v->showingProxy();
    exactDragFrames += !v->showingProxy() && v->frameScale() < 1.0;
    ++dragFrames;
  });
  QTest::mousePress(v, Qt::LeftButton, Qt::NoModifier, QPoint(40, 40));
  QMouseEvent move(QEvent::MouseMove, QPointF(60, 45), v->mapToGlobal(QPointF(60, 45)),
                   Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(v, &move);
  QTRY_VERIFY_WITH_TIMEOUT(dragFrames > 0, 20000);
  // Exact frames this slow (over kProxyAboveMs) make the drag draw the preview, itself reduced
  // only when it is slow too: never the full-resolution exact frame. (How the resolution
  // follows the frame time between 40 and 100 ms is FramePacing's, tested in ModelTest.)
  QVERIFY2(preview,
           qPrintable(
               QStringLiteral("%1 drag frames, smallest scale %2").arg(dragFrames).arg(smallest)));
  QTest::mouseRelease(v, Qt::LeftButton, Qt::NoModifier, QPoint(60, 45));
  // Once the interaction settles, the full resolution and the exact frame come back.
  QTRY_VERIFY_WITH_TIMEOUT(!v->rendering() && v->frameScale() == 1.0 && !v->showingProxy() &&
                               v->frameSize().width() ==
                                   std::lround(v->width() * v->devicePixelRatioF()),
                           20000);
  disconnect(watch);
  QCOMPARE(exactDragFrames, 0);
  QVERIFY(v->camera().forward != original.forward);
  v->setCamera(original);
}

void MainWindowTest::dragShowsPreviewThenExactFrame() {
  ViewWidget *v = m_window->view(0);
  // Exact frames as slow as on software GL, whatever this machine.
  const SlowRenderer slow(*m_window);
  QTRY_VERIFY_WITH_TIMEOUT(!v->rendering(), kTimeout);
  v->setCamera(v->camera()); // an exact full frame, timed
  QTRY_VERIFY_WITH_TIMEOUT(!v->rendering() && v->frameScale() == 1.0, kTimeout);
  const double exactMs = v->fullFrameMs();
  QVERIFY2(exactMs >= SlowRenderer::kSlowFrameMs, qPrintable(QString::number(exactMs)));
  // A drag of a second and a half, a move every 50 ms, as a hand would.
  std::vector<double> previewMs;
  bool lettersFollow = true;
  auto watch = connect(v, &ViewWidget::frameRendered, v, [&](ViewWidget *) {
    if (v->showingProxy())
      previewMs.push_back(v->stats().milliseconds);
    // The letters are drawn for the frame on screen: its pose is the one it was rendered in.
    lettersFollow = lettersFollow && v->shownIdentity() == v->identity();
  });
  QTest::mousePress(v, Qt::LeftButton, Qt::NoModifier, QPoint(40, 40));
  for (int i = 1; i <= 30; ++i) {
    const QPointF at(40 + 2 * i, 40 + i / 3);
    QMouseEvent move(QEvent::MouseMove, at, v->mapToGlobal(at), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(v, &move);
    QTest::qWait(50);
  }
  QTest::mouseRelease(v, Qt::LeftButton, Qt::NoModifier, QPoint(100, 50));
  QTRY_VERIFY_WITH_TIMEOUT(!v->rendering() && !v->showingProxy() && v->frameScale() == 1.0,
                           kTimeout);
  disconnect(watch);
  QVERIFY(lettersFollow);
  // Previews were shown, each far cheaper than an exact frame (the first includes extracting the
  // mesh), and the drag ended on the exact frame at the final pose.
  QVERIFY(!previewMs.empty());
  std::sort(previewMs.begin(), previewMs.end());
  const double median = previewMs[previewMs.size() / 2];
  qInfo("exact frame %.0f ms; %zu previews, median %.0f ms", exactMs, previewMs.size(), median);
  QVERIFY2(median < exactMs / 2, qPrintable(QStringLiteral("%1 vs %2").arg(median).arg(exactMs)));
  QVERIFY(glm::distance(v->shownCamera().forward, v->camera().forward) < 1e-12);
  const QImage batch = batchRender(v);
  QVERIFY(!batch.isNull());
  const double diff = differingFraction(v->readFrame(), batch);
  QVERIFY2(diff < 0.01, qPrintable(QString::number(diff)));
}

void MainWindowTest::layout2x2WithAnotherFilter() {
  MainWindow &w = *m_window;
  w.setViewLayout(QStringLiteral("2x2"));
  QCOMPARE(w.viewLayout().id, QStringLiteral("2x2"));
  // Views 2-4 start as copies of the first one and get its volume from the cache at once.
  for (int i = 1; i < 4; ++i) {
    QVERIFY(w.view(i)->isVisible());
    QCOMPARE(w.view(i)->volume(), w.view(0)->volume());
  }
  QVERIFY(!w.converter().busy());

  // Change the filter of view 2 through the panel, as a user would.
  w.setActiveView(1);
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  auto *combo = w.controlPanel()->findChild<QComboBox *>(QStringLiteral("filterCombo"));
  QVERIFY(combo);
  combo->setCurrentIndex(combo->findData(static_cast<int>(btv::FilterKind::CatmullRom)));
  QVERIFY(w.view(1)->config().choice == kCatmullRom);
  // The old volume stays on screen until the new one is ready.
  QCOMPARE(w.view(1)->volume(), w.view(0)->volume());
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  QCOMPARE(ended.first().first().toBool(), true);
  QVERIFY(w.view(1)->volume() != w.view(0)->volume());
  QCOMPARE(w.view(1)->volume()->metadata.at("filter"), std::string("catmull-rom"));
  QCOMPARE(w.view(2)->volume(), w.view(0)->volume());
  QVERIFY(w.cache().find({std::string(), kCatmullRom}) == nullptr); // keyed by scan too
  for (int i = 0; i < 4; ++i)
    QTRY_VERIFY_WITH_TIMEOUT(w.view(i)->stats().frames > 0, kTimeout);

  // Switching back is instant: the B-spline volume is cached.
  ViewConfig c = w.view(1)->config();
  c.choice = kBSpline;
  w.applyConfig(1, c);
  QCOMPARE(w.view(1)->volume(), w.view(0)->volume());
  QVERIFY(!w.converter().busy());
  c.choice = kCatmullRom;
  w.applyConfig(1, c);
  QVERIFY(!w.converter().busy());
  QCOMPARE(w.view(1)->volume()->metadata.at("filter"), std::string("catmull-rom"));

  // Copy Layout to Clipboard (Ctrl+Shift+C) takes all four views at the window's size.
  QAction *copyLayout = nullptr;
  for (QAction *a : w.findChildren<QAction *>())
    if (a->shortcut() == QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C))
      copyLayout = a;
  QVERIFY(copyLayout != nullptr);
  QGuiApplication::clipboard()->clear();
  copyLayout->trigger();
  const QImage copied = QGuiApplication::clipboard()->image();
  QVERIFY(!copied.isNull());
  const QSize expected = w.centralWidget()->size() * w.devicePixelRatioF();
  QCOMPARE(copied.size(), expected);
  QVERIFY(copied.width() > w.view(0)->width());
  QVERIFY(content(copied).first > 0.05);
}

void MainWindowTest::screenshotCarriesMetadata() {
  MainWindow &w = *m_window;
  QTemporaryDir dir;
  const QString layoutPng = dir.filePath(QStringLiteral("layout.png"));
  QString error;
  QVERIFY2(w.saveScreenshot(layoutPng, QSize(320, 256), true, false, &error), qPrintable(error));
  QImage img(layoutPng);
  QCOMPARE(img.size(), QSize(320, 256));
  const auto [covered, colours] = content(img);
  QVERIFY2(covered > 0.1, qPrintable(QString::number(covered)));
  QVERIFY(colours > 50);
  QCOMPARE(img.text(QStringLiteral("Layout")), QStringLiteral("2x2"));
  QCOMPARE(img.text(QStringLiteral("Filters")),
           QStringLiteral("bspline:freudenthal:c0,catmull-rom:freudenthal:c0,"
                          "bspline:freudenthal:c0,bspline:freudenthal:c0"));
  QCOMPARE(img.text(QStringLiteral("Scan")), QStringLiteral("quarter-lps.nhdr"));
  // The active view (2) carries the Catmull-Rom filter and the preset's two isovalues.
  QCOMPARE(img.text(QStringLiteral("Filter")), QStringLiteral("catmull-rom"));
  QCOMPARE(img.text(QStringLiteral("Partition")), QStringLiteral("freudenthal"));
  QCOMPARE(img.text(QStringLiteral("Continuity")), QStringLiteral("c0"));
  QCOMPARE(img.text(QStringLiteral("Isovalues")).split(QLatin1Char(' ')).size(), 2);
  QVERIFY(img.text(QStringLiteral("Camera")).contains(QStringLiteral("forward=")));
  QVERIFY(img.text(QStringLiteral("Software")).startsWith(QStringLiteral("BTView")));

  // One view, larger than the window, with a transparent background.
  const QString viewPng = dir.filePath(QStringLiteral("view.png"));
  QVERIFY2(w.saveScreenshot(viewPng, QSize(600, 500), false, true, &error), qPrintable(error));
  QImage single(viewPng);
  QCOMPARE(single.size(), QSize(600, 500));
  QVERIFY(single.hasAlphaChannel());
  QCOMPARE(qAlpha(single.pixel(0, 0)), 0);
  QCOMPARE(qAlpha(single.pixel(300, 250)), 255); // the head in the middle is opaque

  // Large screenshots render tile by tile: 4 x 3 tiles of at most 64 pixels give the same image.
  ViewWidget *v = w.view(0);
  auto whole = v->renderOffscreen(200, 150, Qt::black);
  auto tiled = v->renderOffscreen(200, 150, Qt::black, 64);
  QVERIFY(whole.ok() && tiled.ok());
  QCOMPARE(tiled.value().size(), QSize(200, 150));
  QVERIFY(content(whole.value()).first > 0.1);
  int differing = 0;
  for (int y = 0; y < 150; ++y)
    for (int x = 0; x < 200; ++x) {
      const QRgb a = whole.value().pixel(x, y), b = tiled.value().pixel(x, y);
      differing += std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                             std::abs(qBlue(a) - qBlue(b))}) > 8
                       ? 1
                       : 0;
    }
  QVERIFY2(differing < 200 * 150 / 100, qPrintable(QString::number(differing)));
}

void MainWindowTest::marchingCubesReference() {
  MainWindow &w = *m_window;
  w.setActiveView(3);
  ViewWidget *mc = w.view(3);
  const int before = mc->stats().frames;
  auto *check = w.controlPanel()->findChild<QCheckBox *>(QStringLiteral("marchingCubesCheck"));
  QVERIFY(check);
  check->setChecked(true);
  QVERIFY(mc->config().marchingCubes);
  QTRY_VERIFY_WITH_TIMEOUT(mc->stats().frames > before, kTimeout);
  // Two surfaces, each a non-empty flying-edges mesh of the scan.
  QCOMPARE(mc->stats().survivors.size(), std::size_t{2});
  QVERIFY(mc->stats().survivors[0] > 1000);
  QVERIFY(mc->stats().survivors[1] > 1000);
  // Same scan, isovalues, camera and size as view 1 (B-spline): the head covers about the same
  // pixels; the surfaces differ in detail only.
  const double coverMc = content(mc->readFrame()).first;
  const double coverBt = content(w.view(0)->readFrame()).first;
  QVERIFY2(coverMc > 0.1 && std::abs(coverMc - coverBt) < 0.05 * std::max(1.0, coverBt / 0.2),
           qPrintable(QStringLiteral("%1 vs %2").arg(coverMc).arg(coverBt)));

  QTemporaryDir dir;
  const QString png = dir.filePath(QStringLiteral("mc.png"));
  QString error;
  QVERIFY2(w.saveScreenshot(png, QSize(256, 200), true, false, &error), qPrintable(error));
  QImage img(png);
  QVERIFY(img.text(QStringLiteral("Filters")).endsWith(QStringLiteral(",marching-cubes")));
  QCOMPARE(img.text(QStringLiteral("Filter")), QStringLiteral("marching-cubes"));
  QVERIFY(content(img.copy(128, 100, 128, 100)).first > 0.1);

  check->setChecked(false);
  QVERIFY(!mc->config().marchingCubes);
}

void MainWindowTest::hiddenViewsReleaseTheGpu() {
  // A window of its own, four views of one scan with four filters: what this test starts from
  // does not depend on the tests before it.
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  QVERIFY(openAndWait(w, QStringLiteral("sphere:24")));
  w.setViewLayout(QStringLiteral("2x2"));
  QCOMPARE(w.viewLayout().id, QStringLiteral("2x2"));
  const btv::FilterKind filters[] = {btv::FilterKind::BSpline, btv::FilterKind::CatmullRom,
                                     btv::FilterKind::Gauss05, btv::FilterKind::Gauss07};
  for (int i = 1; i < 4; ++i) {
    ViewConfig c = w.view(i)->config();
    c.choice.filter = filters[i];
    c.marchingCubes = false;
    w.applyConfig(i, c);
  }
  // Each view shows its own filter's volume (a view starts with the first one's until its own
  // conversion is done), uploaded.
  const auto ownVolumes = [&] {
    std::set<const btv::BTVolume *> distinct;
    for (int i = 0; i < 4; ++i) {
      if (!w.view(i)->volume() || w.view(i)->gpuBytes() == 0 || w.view(i)->rendering())
        return false;
      distinct.insert(w.view(i)->volume().get());
    }
    return distinct.size() == 4 && !w.converter().busy();
  };
  QTRY_VERIFY_WITH_TIMEOUT(ownVolumes(), kTimeout);
  const std::uint64_t shown = w.renderWorker()->gpuBytes();
  const int frames = w.view(3)->stats().frames;
  w.setViewLayout(QStringLiteral("1"));
  QVERIFY(!w.view(3)->isVisible());
  for (int i = 1; i < 4; ++i)
    QTRY_VERIFY2_WITH_TIMEOUT(
        w.view(i)->gpuBytes() == 0,
        qPrintable(QStringLiteral("view %1 holds %2 bytes").arg(i).arg(w.view(i)->gpuBytes())),
        kReleaseTimeout);
  QVERIFY(w.view(0)->gpuBytes() > 0);
  // The render thread holds the first view's upload alone now.
  QTRY_COMPARE_WITH_TIMEOUT(w.renderWorker()->gpuBytes(), w.view(0)->gpuBytes(), kReleaseTimeout);
  QVERIFY2(w.renderWorker()->gpuBytes() < shown,
           qPrintable(QStringLiteral("%1 bytes held, %2 with four views; views %3 %4 %5 %6")
                          .arg(w.renderWorker()->gpuBytes())
                          .arg(shown)
                          .arg(w.view(0)->config().choice.id().c_str())
                          .arg(w.view(1)->config().choice.id().c_str())
                          .arg(w.view(2)->config().choice.id().c_str())
                          .arg(w.view(3)->config().choice.id().c_str())));
  // Shown again, a view uploads anew and renders.
  w.setViewLayout(QStringLiteral("2x2"));
  QTRY_VERIFY_WITH_TIMEOUT(w.view(3)->gpuBytes() > 0 && w.view(3)->stats().frames > frames,
                           kTimeout);
  for (int i = 0; i < 4; ++i)
    QTRY_VERIFY_WITH_TIMEOUT(!w.view(i)->rendering(), kTimeout);
}

void MainWindowTest::screenshotThroughTheDialogs() {
  MainWindow &w = *m_window;
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("dialog")); // the .png is added
  // File > Save Screenshot (Ctrl+S): the whole layout at a chosen size, transparent.
  auto options = whenModal<ScreenshotDialog>([](ScreenshotDialog *d) {
    d->findChild<QComboBox *>(QStringLiteral("screenshotWhat"))->setCurrentIndex(1);
    d->findChild<QComboBox *>(QStringLiteral("screenshotSizeMode"))->setCurrentIndex(1);
    d->findChild<QSpinBox *>(QStringLiteral("screenshotWidth"))->setValue(300);
    d->findChild<QSpinBox *>(QStringLiteral("screenshotHeight"))->setValue(180);
    d->findChild<QCheckBox *>(QStringLiteral("screenshotTransparent"))->setChecked(true);
    d->accept();
  });
  auto file = whenModal<QFileDialog>([path](QFileDialog *d) { chooseFile(d, path); });
  QAction *save = nullptr;
  for (QAction *a : w.findChildren<QAction *>())
    if (a->shortcut() == QKeySequence(QKeySequence::Save))
      save = a;
  QVERIFY(save != nullptr);
  save->trigger();
  QVERIFY(!options->isActive() && !file->isActive());
  QImage img(path + QStringLiteral(".png"));
  QCOMPARE(img.size(), QSize(300, 180));
  QVERIFY(img.hasAlphaChannel());
  QCOMPARE(qAlpha(img.pixel(0, 0)), 0);
  QCOMPARE(img.text(QStringLiteral("Layout")), QStringLiteral("2x2"));
  QVERIFY(content(img).first > 0.05);

  // The window size is the default: the dialog offers the active view's size.
  auto defaults = whenModal<ScreenshotDialog>([&](ScreenshotDialog *d) {
    QCOMPARE(d->imageSize(), w.view(w.activeView())->size() * w.devicePixelRatioF());
    QVERIFY(!d->wholeLayout() && !d->transparent());
    d->reject();
  });
  save->trigger();
  QVERIFY(!defaults->isActive());
}

void MainWindowTest::screenshotCancelled() {
  MainWindow &w = *m_window;
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("cancelled.png"));
  w.setProgressDialogDelay(0); // the progress dialog at once, however fast the GPU
  bool shown = false;
  auto cancel = whenModal<QProgressDialog>([&](QProgressDialog *d) {
    shown = true;
    d->cancel();
  });
  QString error;
  QVERIFY(!w.saveScreenshot(path, QSize(640, 480), true, false, &error));
  w.setProgressDialogDelay(500);
  QVERIFY(shown);
  QCOMPARE(error, QString::fromLatin1(SceneRender::kCancelled));
  QVERIFY(!QFile::exists(path));
  QVERIFY(!errorBox(&w)); // a cancel is not an error
  auto *log = w.findChild<QPlainTextEdit *>(QStringLiteral("log"));
  QVERIFY(log->toPlainText().contains(QStringLiteral("Screenshot cancelled")));
  // The views are untouched and the next screenshot works.
  QVERIFY2(w.saveScreenshot(path, QSize(128, 96), true, false, &error), qPrintable(error));
  QCOMPARE(QImage(path).size(), QSize(128, 96));
}

void MainWindowTest::surfaceColourThroughTheDialog() {
  MainWindow &w = *m_window;
  const int active = w.activeView();
  auto *button = w.controlPanel()->findChild<QToolButton *>(QStringLiteral("colorButton2"));
  QVERIFY(button);
  const QColor chosen(20, 200, 120);
  auto colour = whenModal<QColorDialog>([chosen](QColorDialog *d) {
    d->setCurrentColor(chosen);
    d->accept();
  });
  const int frames = w.view(active)->stats().frames;
  button->click();
  QVERIFY(!colour->isActive());
  QCOMPARE(toQColor(w.view(active)->config().surfaces[1].color), chosen);
  QTRY_VERIFY_WITH_TIMEOUT(w.view(active)->stats().frames > frames, kTimeout);
  // A cancelled dialog changes nothing.
  auto cancelled = whenModal<QColorDialog>([](QColorDialog *d) {
    d->setCurrentColor(Qt::red);
    d->reject();
  });
  button->click();
  QVERIFY(!cancelled->isActive());
  QCOMPARE(toQColor(w.view(active)->config().surfaces[1].color), chosen);
}

void MainWindowTest::meshExportThroughTheMenu() {
  MainWindow &w = *m_window;
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("bone.stl"));
  const auto surfaces = w.view(w.activeView())->config().renderSurfaces();
  QCOMPARE(surfaces.size(), std::size_t{2}); // skin over bone
  // Two surfaces: the export asks which first (offering the opaque bone), then for the file,
  // suggesting a name from the scan, the filter, the surface and the date.
  QString offered, suggested;
  bool askedFirst = false;
  auto file = whenModal<QFileDialog>([&](QFileDialog *d) {
    askedFirst = !offered.isEmpty();
    suggested = d->selectedFiles().value(0);
    chooseFile(d, path);
  });
  auto which = whenModal<QInputDialog>([&](QInputDialog *d) {
    offered = d->textValue();
    d->accept();
  });
  QAction *exportAct = nullptr;
  for (QAction *a : w.findChildren<QAction *>())
    if (a->shortcut() == QKeySequence(Qt::CTRL | Qt::Key_E))
      exportAct = a;
  QVERIFY(exportAct != nullptr);
  exportAct->trigger();
  QVERIFY(!file->isActive() && !which->isActive());
  QVERIFY2(offered.contains(QString::number(static_cast<double>(surfaces[1].value))),
           qPrintable(offered));
  QVERIFY(askedFirst);
  QVERIFY2(suggested.endsWith(QStringLiteral(".stl")) &&
               suggested.contains(QDate::currentDate().toString(QStringLiteral("yyyy-MM-dd"))) &&
               suggested.contains(QStringLiteral("bspline-freudenthal-c0")) &&
               suggested.contains(QStringLiteral("iso")),
           qPrintable(suggested));
  auto *log = w.findChild<QPlainTextEdit *>(QStringLiteral("log"));
  QTRY_VERIFY_WITH_TIMEOUT(log->toPlainText().contains(QStringLiteral("triangles to")), kTimeout);
  QFile stl(path);
  QVERIFY(stl.open(QIODevice::ReadOnly));
  // Binary STL: an 80-byte header, the triangle count, then 50 bytes per triangle.
  const QByteArray bytes = stl.readAll();
  QVERIFY(bytes.size() > 84);
  quint32 triangles = 0;
  std::memcpy(&triangles, bytes.constData() + 80, 4);
  QVERIFY(triangles > 1000);
  QCOMPARE(static_cast<qint64>(bytes.size()), 84 + 50 * static_cast<qint64>(triangles));

  // The export runs in the background with the status bar's progress and Cancel.
  const QString other = dir.filePath(QStringLiteral("cancelled.ply"));
  auto file2 = whenModal<QFileDialog>([other](QFileDialog *d) { chooseFile(d, other); });
  auto which2 = whenModal<QInputDialog>([](QInputDialog *d) { d->accept(); });
  exportAct->trigger();
  auto *cancel = w.findChild<QPushButton *>(QStringLiteral("cancelButton"));
  QVERIFY(cancel->isVisible());
  QTest::mouseClick(cancel, Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(!cancel->isVisible(), kTimeout);
  const QString text = log->toPlainText();
  QVERIFY(text.contains(QStringLiteral("Mesh export cancelled")) ||
          text.count(QStringLiteral("triangles to")) == 2); // finished before the click
  QCOMPARE(QFile::exists(other), text.count(QStringLiteral("triangles to")) == 2);
  QVERIFY(!errorBox(&w));
}

void MainWindowTest::dicomSearchCancelled() {
  MainWindow &w = *m_window;
  QTemporaryDir dir;
  btv::test::SeriesSpec ct;
  ct.slices = 40;
  QVERIFY(!btv::test::writeSeries(dir.path().toStdString(), ct).empty());
  const auto scanBefore = w.scan();
  const auto volumeBefore = w.view(0)->volume();
  auto *cancel = w.findChild<QPushButton *>(QStringLiteral("cancelButton"));
  QVERIFY(cancel);
  auto *log = w.findChild<QPlainTextEdit *>(QStringLiteral("log"));
  w.openPath(dir.path());
  // The search runs in the background with the status bar's Cancel button.
  QVERIFY(cancel->isVisible());
  QTest::mouseClick(cancel, Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(
      log->toPlainText().contains(QStringLiteral("DICOM search in %1 cancelled").arg(dir.path())),
      kTimeout);
  QTRY_VERIFY(!cancel->isVisible());
  QVERIFY(w.findChildren<SeriesDialog *>().isEmpty() ||
          !w.findChildren<SeriesDialog *>().first()->isVisible());
  QCOMPARE(w.scan(), scanBefore);
  QCOMPARE(w.view(0)->volume(), volumeBefore);
  QVERIFY(!errorBox(&w));
}

void MainWindowTest::cancelKeepsThePreviousView() {
  MainWindow &w = *m_window;
  w.setActiveView(0);
  ViewWidget *v = w.view(0);
  const auto before = v->volume();
  const ViewConfig config = v->config();
  // The face-centred partition converts long enough to be cancelled halfway.
  ViewConfig slow = config;
  slow.choice.partition = btv::PartitionKind::FaceCentered;
  double cancelledAt = -1.0;
  auto connection =
      connect(&w.converter(), &Converter::progress, this, [&](double f, double, const QString &) {
        if (f >= 0.3 && cancelledAt < 0.0) {
          cancelledAt = f;
          w.converter().cancel();
        }
      });
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  w.applyConfig(0, slow);
  QVERIFY(w.converter().busy());
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  disconnect(connection);
  QCOMPARE(ended.first().first().toBool(), false);
  QVERIFY2(cancelledAt >= 0.3 && cancelledAt < 1.0, qPrintable(QString::number(cancelledAt)));
  // The previous volume and filter are back, and the view still renders.
  QCOMPARE(v->volume(), before);
  QVERIFY(v->config().choice == config.choice);
  QVERIFY(w.logText().contains(QStringLiteral("Cancelled")));
  const int frames = v->stats().frames;
  v->setCamera(v->camera()); // a new frame of the restored volume
  QTRY_VERIFY_WITH_TIMEOUT(v->stats().frames > frames && !v->rendering(), kTimeout);
  QVERIFY(content(v->readFrame()).first > 0.05);
  // No worker left behind.
  QVERIFY(!w.converter().busy());
  QVERIFY(QThreadPool::globalInstance()->waitForDone(10000));
  QCOMPARE(QThreadPool::globalInstance()->activeThreadCount(), 0);
}

void MainWindowTest::truncatedFileShowsAnError() {
  MainWindow &w = *m_window;
  const auto before = w.view(0)->volume();
  const auto scanBefore = w.scan();
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("truncated.nrrd"));
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write("NRRD0004\ntype: short\ndimension: 3\nsizes: 64 64 93\nendian: little\n"
          "encoding: raw\n\n");
  f.write(QByteArray(1000, '\0')); // far fewer than 64*64*93 samples
  f.close();
  QSignalSpy errors(&w, &MainWindow::errorShown);
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  w.openPath(path);
  QTRY_VERIFY_WITH_TIMEOUT(errors.count() == 1, kTimeout);
  QVERIFY2(errors.first().first().toString().contains(QStringLiteral("truncated.nrrd")),
           qPrintable(errors.first().first().toString()));
  QMessageBox *box = errorBox(&w);
  QVERIFY(box);
  QVERIFY(box->text().contains(QStringLiteral("truncated.nrrd")));
  box->accept();
  QTRY_VERIFY(!errorBox(&w));
  QVERIFY(w.logText().contains(QStringLiteral("truncated.nrrd")));
  // What was loaded before is still there.
  QCOMPARE(w.scan(), scanBefore);
  QCOMPARE(w.view(0)->volume(), before);
  QVERIFY(w.isVisible());
}

void MainWindowTest::germanMenus() {
  MainWindow &w = *m_window;
  QCOMPARE(w.fileMenu()->title(), QStringLiteral("&File"));
  w.setLanguage(QStringLiteral("de"));
  QCOMPARE(w.language(), QStringLiteral("de"));
  QCOMPARE(w.fileMenu()->title(), QStringLiteral("&Datei"));
  auto *combo = w.controlPanel()->findChild<QComboBox *>(QStringLiteral("shadingCombo"));
  // The panel follows through the LanguageChange event, which Qt delivers from the event loop.
  QTRY_COMPARE(combo->itemText(0), QStringLiteral("Gooch (kalt nach warm)"));
  w.setLanguage(QStringLiteral("fr"));
  QCOMPARE(w.fileMenu()->title(), QStringLiteral("&Fichier"));
  w.setLanguage(QStringLiteral("en"));
  QCOMPARE(w.fileMenu()->title(), QStringLiteral("&File"));
  QTRY_COMPARE(combo->itemText(0), QStringLiteral("Gooch (cool to warm)"));
}

void MainWindowTest::qtDialogsTranslated() {
  // Qt's own strings (standard buttons, file dialogs) follow the interface language too.
  MainWindow &w = *m_window;
  const std::pair<const char *, QString> expected[] = {{"de", QStringLiteral("Abbrechen")},
                                                       {"fr", QStringLiteral("Annuler")}};
  for (const auto &[code, cancel] : expected) {
    w.setLanguage(QString::fromLatin1(code));
    QDialogButtonBox box(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    QCOMPARE(box.button(QDialogButtonBox::Cancel)->text().remove(QLatin1Char('&')), cancel);
    // Numbers in the interface language: a decimal comma in both.
    QCOMPARE(QLocale().toString(0.5, 'f', 1), QStringLiteral("0,5"));
  }
  w.setLanguage(QStringLiteral("en"));
  QDialogButtonBox box(QDialogButtonBox::Cancel);
  QCOMPARE(box.button(QDialogButtonBox::Cancel)->text().remove(QLatin1Char('&')),
           QStringLiteral("Cancel"));
  QCOMPARE(QLocale().toString(0.5, 'f', 1), QStringLiteral("0.5"));
}

void MainWindowTest::dicomFolderWithSeriesPicker() {
  MainWindow &w = *m_window;
  // Two series in one folder: a CT and an MR, each in its own subfolder.
  QTemporaryDir dir;
  QVERIFY(QDir().mkpath(dir.filePath(QStringLiteral("ct"))));
  QVERIFY(QDir().mkpath(dir.filePath(QStringLiteral("mr"))));
  btv::test::SeriesSpec ct;
  ct.slices = 6;
  btv::test::SeriesSpec mr = ct;
  mr.modality = "MR";
  mr.sopClass = UID_MRImageStorage;
  mr.seriesUid = "1.2.826.0.1.3680043.2.1143.42.2";
  mr.rows = 12;
  mr.patientPosition = "HFP";
  mr.seriesNumber = 8;
  QVERIFY(!btv::test::writeSeries(dir.filePath(QStringLiteral("ct")).toStdString(), ct).empty());
  QVERIFY(!btv::test::writeSeries(dir.filePath(QStringLiteral("mr")).toStdString(), mr).empty());

  // The picker is modal: answer it from a timer inside its own event loop.
  int rows = -1;
  bool thumbnails = true;
  std::map<QString, QStringList> columns;
  QTimer picker;
  picker.setInterval(50);
  connect(&picker, &QTimer::timeout, this, [&] {
    for (SeriesDialog *d : w.findChildren<SeriesDialog *>()) {
      if (!d->isVisible())
        continue;
      auto *list = d->findChild<QTreeWidget *>();
      rows = list->topLevelItemCount();
      for (int i = 0; i < rows; ++i) {
        QTreeWidgetItem *item = list->topLevelItem(i);
        thumbnails = thumbnails && !item->icon(0).isNull();
        for (int c = 0; c < list->columnCount(); ++c)
          columns[list->headerItem()->text(c)] << item->text(c);
        if (item->text(2) == QLatin1String("MR"))
          list->setCurrentItem(item);
      }
      picker.stop();
      d->accept();
    }
  });
  picker.start();
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  w.openPath(dir.path());
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  QCOMPARE(ended.first().first().toBool(), true);
  QCOMPARE(rows, 2);
  QVERIFY(thumbnails);
  // What tells the two apart: series number, position, grid; and what they share.
  QCOMPARE(columns[QStringLiteral("Series")], QStringList({"7", "8"}));
  QCOMPARE(columns[QStringLiteral("Position")], QStringList({"HFS", "HFP"}));
  QCOMPARE(columns[QStringLiteral("Samples")],
           QStringList({QStringLiteral("10 × 8 × 6"), QStringLiteral("10 × 12 × 6")}));
  QCOMPARE(columns[QStringLiteral("Patient ID")], QStringList({"BTV-0001", "BTV-0001"}));
  QVERIFY(columns[QStringLiteral("Date and time")].front().contains(QStringLiteral("26")));
  QVERIFY(columns[QStringLiteral("Spacing (mm)")].front().contains(QStringLiteral("0.75")));
  QVERIFY(w.scan());
  QCOMPARE(w.scan()->dims, Eigen::Vector3i(10, 12, 6)); // the MR series was picked
  QVERIFY(w.scanName().contains(QStringLiteral("MR")));
  QTRY_VERIFY_WITH_TIMEOUT(w.view(0)->volume() && w.view(0)->volume()->dims()[1] == 11, kTimeout);
}

void MainWindowTest::rawFileDroppedThroughTheDialog() {
  MainWindow &w = *m_window;
  // A 12 x 10 x 8 uint8 ball in a headerless file.
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("ball.raw"));
  QByteArray bytes;
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 12; ++i) {
        const double r =
            std::sqrt((i - 5.5) * (i - 5.5) + (j - 4.5) * (j - 4.5) + (k - 3.5) * (k - 3.5));
        bytes.append(static_cast<char>(r < 3.0 ? 200 : 10));
      }
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(bytes);
  f.close();

  bool okEnabledBefore = true, okEnabledAfter = false;
  QTimer answer;
  answer.setInterval(50);
  connect(&answer, &QTimer::timeout, this, [&] {
    for (RawDialog *d : w.findChildren<RawDialog *>()) {
      if (!d->isVisible())
        continue;
      answer.stop();
      auto *ok = d->findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok);
      okEnabledBefore = ok->isEnabled(); // 256 x 256 x 1 int16 does not match 960 bytes
      const int dims[3] = {12, 10, 8};
      for (int i = 0; i < 3; ++i)
        d->findChild<QSpinBox *>(QStringLiteral("dim%1").arg(i))->setValue(dims[i]);
      auto *type = d->findChild<QComboBox *>(QStringLiteral("sampleType"));
      type->setCurrentIndex(type->findText(QStringLiteral("uint8")));
      okEnabledAfter = ok->isEnabled();
      d->accept();
    }
  });
  answer.start();
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  // Dropped on the window as a user would: Qt delivers the drop to the widget that accepted the
  // drag's enter event.
  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(path)});
  QDragEnterEvent enter(QPoint(20, 20), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QCoreApplication::sendEvent(&w, &enter);
  QVERIFY(enter.isAccepted());
  QDropEvent drop(QPointF(20, 20), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QCoreApplication::sendEvent(&w, &drop);
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  QCOMPARE(ended.first().first().toBool(), true);
  QVERIFY(!okEnabledBefore);
  QVERIFY(okEnabledAfter);
  QCOMPARE(w.scan()->dims, Eigen::Vector3i(12, 10, 8));
  QCOMPARE(w.scanName(), QStringLiteral("ball.raw"));
  QTRY_VERIFY_WITH_TIMEOUT(w.view(0)->volume() && w.view(0)->volume()->dims()[0] == 11, kTimeout);
  // 8-bit data: the presets come from the histogram, between the two classes.
  const auto surfaces = w.view(0)->config().renderSurfaces();
  QVERIFY(!surfaces.empty());
  QVERIFY(surfaces.front().value > 10.0f && surfaces.front().value < 200.0f);
}

void MainWindowTest::histogramMarkerMovesTheIsovalue() {
  MainWindow &w = *m_window;
  w.setActiveView(0);
  auto *h = w.controlPanel()->findChild<HistogramWidget *>(QStringLiteral("histogram"));
  QVERIFY(h);
  const float before = w.view(0)->config().surfaces[0].value;
  // Exact frames as slow as on software GL, whatever this machine: one of them timed first.
  const SlowRenderer slow(w);
  QTRY_VERIFY_WITH_TIMEOUT(!w.view(0)->rendering(), kTimeout);
  w.view(0)->setCamera(w.view(0)->camera());
  QTRY_VERIFY_WITH_TIMEOUT(!w.view(0)->rendering() && w.view(0)->frameScale() == 1.0, kTimeout);
  const int frames = w.view(0)->stats().frames;
  // What the view decides from (the last exact full frame), not the last frame's time.
  const double fullMs = w.view(0)->fullFrameMs();
  QVERIFY2(fullMs >= SlowRenderer::kSlowFrameMs, qPrintable(QString::number(fullMs)));
  double smallest = 1.0;
  bool preview = false;
  auto watch = connect(w.view(0), &ViewWidget::frameRendered, this, [&](ViewWidget *v) {
    smallest = std::min(smallest, v->frameScale());
    preview = preview || v->showingProxy();
  });
  const QPointF from(h->xOf(before), h->height() / 2.0);
  const QPointF to(h->xOf(before) + 20.0, h->height() / 2.0);
  QMouseEvent press(QEvent::MouseButtonPress, from, h->mapToGlobal(from), Qt::LeftButton,
                    Qt::LeftButton, Qt::NoModifier);
  QCoreApplication::sendEvent(h, &press);
  // The hand keeps moving (every 50 ms, as in a real drag) until the view has drawn a frame of
  // the drag, so that the interaction has not settled before its first frame.
  QElapsedTimer dragging;
  dragging.start();
  for (int step = 0; w.view(0)->stats().frames == frames && dragging.elapsed() < kTimeout; ++step) {
    const QPointF at(to.x() - (step % 2), to.y());
    QMouseEvent move(QEvent::MouseMove, at, h->mapToGlobal(at), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QCoreApplication::sendEvent(h, &move);
    QTest::qWait(50);
  }
  QVERIFY(w.view(0)->stats().frames > frames);
  QMouseEvent move(QEvent::MouseMove, to, h->mapToGlobal(to), Qt::NoButton, Qt::LeftButton,
                   Qt::NoModifier);
  QCoreApplication::sendEvent(h, &move);
  QMouseEvent release(QEvent::MouseButtonRelease, to, h->mapToGlobal(to), Qt::LeftButton,
                      Qt::NoButton, Qt::NoModifier);
  QCoreApplication::sendEvent(h, &release);
  const float after = w.view(0)->config().surfaces[0].value;
  QVERIFY2(after > before, qPrintable(QStringLiteral("%1 -> %2").arg(before).arg(after)));
  QVERIFY(std::abs(after - h->valueAt(to.x())) < 1.0f); // spin box rounding
  // Exact frames this slow make the drag show the preview, then the exact frame at full
  // resolution once it ends.
  QTRY_VERIFY_WITH_TIMEOUT(!w.view(0)->rendering() && w.view(0)->frameScale() == 1.0 &&
                               !w.view(0)->showingProxy(),
                           kTimeout);
  disconnect(watch);
  QVERIFY2(preview, qPrintable(QStringLiteral("smallest scale %1").arg(smallest)));
}

void MainWindowTest::newScanNeverShowsThePrevious() {
  checkNewScanNeverShowsThePrevious(RenderWorker::Backend::Gl);
}

void MainWindowTest::newScanNeverShowsThePreviousOnTheCpu() {
  checkNewScanNeverShowsThePrevious(RenderWorker::Backend::Cpu);
}

void MainWindowTest::checkNewScanNeverShowsThePrevious(RenderWorker::Backend backend) {
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  w.setBackend(backend);
  QCOMPARE(w.renderWorker()->cpuBackend(), backend == RenderWorker::Backend::Cpu);
  ViewWidget *v = w.view(0);
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  // Scan A: the sample head CT. On software OpenGL even the window's first scan shows its
  // preview first (no frame has been timed yet).
  int framesOfA = 0;
  bool firstOfAWasPreview = false;
  auto firstA = connect(v, &ViewWidget::frameRendered, v, [&](ViewWidget *) {
    if (framesOfA++ == 0)
      firstOfAWasPreview = v->showingProxy();
  });
  w.openSample();
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  const std::uint64_t a = w.scanId();
  QTRY_VERIFY_WITH_TIMEOUT(v->shownIdentity().scanId == a && !v->rendering(), kTimeout);
  disconnect(firstA);
  QCOMPARE(firstOfAWasPreview, w.renderWorker()->softwareRendering());
  QVERIFY(!v->showingProxy()); // the exact frame followed
  // From here on A's exact frames are slow on any machine and are never cut short (no partial
  // frames, no stop between parts): a frame of A still being drawn when B is named comes back
  // whole, and the view must not show it.
  const SlowRenderer slow(w);
  w.renderWorker()->setRefineInterval(1e9);
  v->setCamera(v->camera());
  QTRY_VERIFY_WITH_TIMEOUT(!v->rendering() && v->fullFrameMs() >= SlowRenderer::kSlowFrameMs,
                           kTimeout);
  const QImage imageOfA = v->readFrame();
  // Every frame drawn from here on must be of the scan the window names at that moment; every
  // one drawn once B is named is kept, with the pose it was drawn from, to be checked against
  // an independent render of B's scan below.
  struct Shown {
    QImage image;
    btv::Camera camera;
    bool preview = false;
  };
  std::vector<Shown> afterB;
  std::vector<bool> previewsOfB; // in the order shown
  int wrong = 0, wrongVolume = 0;
  std::uint64_t b = 0;
  auto watch = connect(v, &ViewWidget::frameRendered, v, [&](ViewWidget *) {
    wrong += v->shownIdentity().scanId != w.scanId();
    if (b == 0)
      return;
    afterB.push_back({v->readFrame(), v->shownCamera(), v->showingProxy()});
    previewsOfB.push_back(v->showingProxy());
    // The volume the view holds is B's own conversion: its size and its source.
    wrongVolume += !v->volume() || v->volume()->dims() != Eigen::Vector3i(39, 39, 39) ||
                   v->volume()->metadata.count("source") == 0 ||
                   v->volume()->metadata.at("source").find("sphere:40") == std::string::npos;
  });
  // Scan B, a different one, opened while A's frames are still rendering: the camera is moved
  // again and again until B is named, so that a frame of A is always being drawn then.
  bool aWasRendering = false;
  int droppedBefore = 0;
  auto named = connect(&w, &MainWindow::conversionEnded, v, [&](bool ok) {
    if (!ok)
      return;
    b = w.scanId();
    aWasRendering = v->rendering();
    droppedBefore = v->stats().dropped;
    // From the moment B is named, nothing of A is on screen: B's frame or "Rendering…".
    QVERIFY(!v->hasFrame() || v->shownIdentity().scanId == b);
  });
  QTimer keepA;
  keepA.setInterval(20);
  connect(&keepA, &QTimer::timeout, v, [&] {
    if (b == 0)
      v->setCamera(v->camera());
  });
  const int before = ended.count();
  w.openScan(ScanSource{QStringLiteral("sphere:40"), {}, {}});
  v->setCamera(v->camera());
  keepA.start();
  QVERIFY(v->rendering());
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == before + 1, kTimeout);
  keepA.stop();
  QCOMPARE(ended.last().first().toBool(), true);
  QVERIFY(b != a);
  QCOMPARE(v->content().scanId, b);
  QTRY_VERIFY_WITH_TIMEOUT(!previewsOfB.empty() && !v->rendering() && !v->showingProxy(), kTimeout);
  disconnect(watch);
  disconnect(named);
  qInfo("%zu frames shown of the new scan (%s first); %d frames of the old one dropped",
        previewsOfB.size(), previewsOfB.front() ? "preview" : "exact",
        v->stats().dropped - droppedBefore);
  QCOMPARE(wrong, 0);
  QCOMPARE(wrongVolume, 0);
  // A's frame in flight when B was named came back and was not shown.
  QVERIFY(aWasRendering);
  QVERIFY2(v->stats().dropped > droppedBefore,
           qPrintable(QStringLiteral("%1 dropped").arg(v->stats().dropped)));
  // Exact frames are slow, so B's preview came first, then its exact frame.
  QVERIFY(previewsOfB.front());
  QVERIFY(std::find(previewsOfB.begin(), previewsOfB.end(), false) != previewsOfB.end());
  QVERIFY(!previewsOfB.back());
  QCOMPARE(v->shownIdentity().scanName, w.scanName());
  QVERIFY(w.scan()->dims == Eigen::Vector3i(40, 40, 40));
  // What was on screen once B was named is B, as an independent conversion and render of B's
  // scan draws it, frame by frame: exact frames to within 1% of the pixels, previews (the
  // scan's flying-edges mesh) to within 5%. The last frame of A on screen is far from it.
  auto scanB = btv::loadScan("sphere:40");
  QVERIFY(scanB);
  auto volumeB = btv::Pipeline::convert(scanB.value(), kBSpline.spec(), {});
  QVERIFY(volumeB);
  QVERIFY(v->volume().get() != &volumeB.value());
  for (std::size_t i = 0; i < afterB.size(); ++i) {
    const Shown &f = afterB[i];
    const QImage ref = independentRender(volumeB.value(), v->config(), f.camera, f.image.size());
    QVERIFY(!ref.isNull());
    const double diff = differingFraction(f.image, ref);
    qInfo("frame %zu of B (%s): %.4f of the pixels differ from B's own render", i,
          f.preview ? "preview" : "exact", diff);
    QVERIFY2(diff < (f.preview ? 0.05 : 0.01),
             qPrintable(QStringLiteral("frame %1: %2").arg(i).arg(diff)));
  }
  const QImage last =
      independentRender(volumeB.value(), v->config(), v->shownCamera(), v->frameSize());
  QVERIFY(content(v->readFrame()).first > 0.02);
  QVERIFY2(differingFraction(v->readFrame(), last) < 0.01, "the final frame");
  QVERIFY2(differingFraction(imageOfA.scaled(last.size()), last) > 0.1,
           "A's frame would have passed for B's");
}

void MainWindowTest::automaticPlansForTheCpu() {
  // With no renderer chosen the window is Automatic: on software OpenGL the CPU ray caster
  // draws and the status bar says so, and the conversions are planned for it (btv::Planner): a
  // GPU budget that nothing fits does not change the asked partition, and a 2x2 comparison of
  // four filters opens with each view in its asked filter and partition. The menu's choice is
  // kept for the next window.
  QSettings().remove(QStringLiteral("renderer"));
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  auto *autoAct = w.findChild<QAction *>(QStringLiteral("backendAction0"));
  QVERIFY(autoAct && autoAct->isChecked());
  QCOMPARE(w.renderWorker()->backend(), RenderWorker::Backend::Auto);
  w.renderWorker()->waitForContext();
  QCOMPARE(w.renderWorker()->cpuBackend(), w.renderWorker()->softwareRendering());
  if (!w.renderWorker()->softwareRendering()) {
    qInfo("a hardware GPU: Automatic draws with it; the CPU's plans are checked on the CPU");
    w.setBackend(RenderWorker::Backend::Cpu);
  }
  w.setGpuBudget(64u << 10); // 64 KiB: the GPU would refuse every partition, even on demand
  w.setViewLayout(QStringLiteral("2x2"));
  std::array<FilterChoice, 4> asked;
  const btv::FilterKind filters[] = {btv::FilterKind::BSpline, btv::FilterKind::CatmullRom,
                                     btv::FilterKind::Gauss05, btv::FilterKind::Gauss07};
  for (int i = 0; i < 4; ++i) {
    asked[static_cast<std::size_t>(i)] =
        FilterChoice{filters[i], btv::PartitionKind::FaceCentered, btv::Continuity::C0};
    ViewConfig c = w.view(i)->config();
    c.choice = asked[static_cast<std::size_t>(i)];
    c.marchingCubes = false;
    w.applyConfig(i, c);
  }
  const std::uint64_t uploads = w.renderWorker()->uploads();
  QVERIFY2(openAndWait(w, QStringLiteral("sphere:32")), qPrintable(w.logText().right(800)));
  for (int i = 0; i < 4; ++i) {
    ViewWidget *v = w.view(i);
    QCOMPARE(v->content().choice, asked[static_cast<std::size_t>(i)]);
    QVERIFY(!v->config().requested); // nothing was replaced
    QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->rendering() && !v->showingProxy(), kTimeout);
    QVERIFY(content(v->readFrame()).first > 0.02);
  }
  QCOMPARE(w.renderWorker()->uploads(), uploads); // drawn from memory
  auto *label = w.findChild<QLabel *>(QStringLiteral("gpuLabel"));
  QVERIFY(label);
  QTRY_VERIFY(label->text().contains(QStringLiteral("CPU")));
  // The user's choice in the menu is the setting a new window starts with.
  auto *cpuAct = w.findChild<QAction *>(QStringLiteral("backendAction2"));
  QVERIFY(cpuAct);
  cpuAct->trigger();
  QCOMPARE(QSettings().value(QStringLiteral("renderer")).toString(), QStringLiteral("cpu"));
  window.reset();
  MainWindow again;
  QCOMPARE(again.renderWorker()->backend(), RenderWorker::Backend::Cpu);
  auto *againCpu = again.findChild<QAction *>(QStringLiteral("backendAction2"));
  QVERIFY(againCpu && againCpu->isChecked());
}

void MainWindowTest::gpuRefusalFallsBackToTheCpu() {
  // On the GPU backend a volume the GPU cannot take (here: weight buffers of 4 KiB, of which the
  // driver allows 8; in use, a volume planned for the CPU ray caster and then View > Renderer >
  // GPU) is drawn by the CPU ray caster, the same image, and the log says so once.
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  QVERIFY(!w.renderWorker()->cpuBackend());
  btv::UploadOptions tiny;
  tiny.maxChunkBytes = 4096;
  w.setPruning(tiny);
  QVERIFY(openAndWait(w, QStringLiteral("sphere:40")));
  ViewWidget *v = w.view(0);
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->rendering() && !v->showingProxy(), kTimeout);
  QVERIFY2(w.logText().count(QStringLiteral("the CPU ray caster draws it")) == 1,
           qPrintable(w.logText().right(800)));
  const QImage frame = v->readFrame();
  btv::CpuRayCaster caster(*v->volume());
  auto cpu = SceneRender::render(caster, v->shownCamera(), v->config(), v->frameSize().width(),
                                 v->frameSize().height(), Qt::black);
  QVERIFY(cpu);
  QVERIFY(content(frame).first > 0.02);
  QCOMPARE(differingFraction(frame, cpu.value(), 2), 0.0);
  // Another frame of it goes to the CPU directly, without a second message.
  v->setCamera(v->camera());
  QTRY_VERIFY_WITH_TIMEOUT(!v->rendering(), kTimeout);
  QCOMPARE(w.logText().count(QStringLiteral("the CPU ray caster draws it")), 1);
}

void MainWindowTest::clickPutsTheCursorOnTheExactSurface() {
  // A click (not a drag) on a 3D view puts the cursor on the exact surface under the pointer:
  // the root of the cubic on the pixel's ray (RenderWorker::pick, the CPU ray caster's
  // firstHits), whichever backend draws. The BT volume's value there is the isovalue, the point
  // projects back under the click, the status bar names it, a drag
  // moves no cursor, and a new scan clears it. (The marker is drawn where cursorOnScreen says.)
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  QVERIFY(!w.renderWorker()->cpuBackend()); // the GPU draws; the pick is exact all the same
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  constexpr float kIso = 12.0f;
  openWith(w, QStringLiteral("sphere:40"), kBSpline, {Surface{kIso}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  ViewWidget *v = w.view(0);
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering(), kTimeout);
  QSignalSpy moved(&w, &MainWindow::cursorChanged);
  const QPoint at(v->width() / 2 + 7, v->height() / 2 - 5);
  QTest::mouseClick(v, Qt::LeftButton, Qt::NoModifier, at);
  QTRY_VERIFY_WITH_TIMEOUT(w.cursorPoint().has_value(), kTimeout);
  const Eigen::Vector3d patient = *w.cursorPoint();
  const btv::BTVolume &vol = *v->volume();
  const glm::dvec4 l = glm::inverse(btv::latticeToPatient(vol)) *
                       glm::dvec4(patient[0], patient[1], patient[2], 1.0);
  const double value = vol.value(Eigen::Vector3d(l.x, l.y, l.z));
  qInfo("cursor at %.4f %.4f %.4f mm; the volume's value there %.7f (isovalue %g)", patient[0],
        patient[1], patient[2], value, static_cast<double>(kIso));
  QVERIFY2(std::abs(value - kIso) < 1e-4, qPrintable(QString::number(value, 'g', 10)));
  const auto onScreen = v->cursorOnScreen();
  QVERIFY(onScreen.has_value());
  QVERIFY2(std::abs(onScreen->x() - (at.x() + 0.5)) <= 1.0 &&
               std::abs(onScreen->y() - (at.y() + 0.5)) <= 1.0,
           qPrintable(QStringLiteral("%1, %2").arg(onScreen->x()).arg(onScreen->y())));
  auto *label = w.findChild<QLabel *>(QStringLiteral("cursorLabel"));
  // The position (LPS, mm), the nearest sample and the scan's value there.
  QVERIFY(label);
  const btv::ScalarVolume &scan = *w.scan();
  const Eigen::Vector3d lattice = btv::patientToLattice(scan.placement, patient);
  const Eigen::Vector3i s(static_cast<int>(std::lround(lattice[0])),
                          static_cast<int>(std::lround(lattice[1])),
                          static_cast<int>(std::lround(lattice[2])));
  QCOMPARE(label->text(),
           QStringLiteral("Cursor: %1  voxel %2, %3, %4: %5")
               .arg(MainWindow::patientText(patient))
               .arg(s[0])
               .arg(s[1])
               .arg(s[2])
               .arg(QLocale().toString(static_cast<double>(scan.at(s[0], s[1], s[2])), 'g', 6)));
  // A drag turns the camera and leaves the cursor where it was.
  const int before = static_cast<int>(moved.count());
  QTest::mousePress(v, Qt::LeftButton, Qt::NoModifier, QPoint(40, 40));
  for (int i = 1; i <= 5; ++i) {
    const QPointF to(40 + 4 * i, 40);
    QMouseEvent move(QEvent::MouseMove, to, v->mapToGlobal(to), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(v, &move);
  }
  QTest::mouseRelease(v, Qt::LeftButton, Qt::NoModifier, QPoint(60, 40));
  QTest::qWait(200);
  QCOMPARE(static_cast<int>(moved.count()), before);
  QCOMPARE(*w.cursorPoint(), patient);
  // A click beside the sphere finds no surface: the cursor stays.
  QTest::mouseClick(v, Qt::LeftButton, Qt::NoModifier, QPoint(2, 2));
  QTest::qWait(300);
  QCOMPARE(*w.cursorPoint(), patient);
  // A new scan: the cursor was a point of the previous one.
  QVERIFY(openAndWait(w, QStringLiteral("sphere:24")));
  QVERIFY(!w.cursorPoint().has_value());
  QVERIFY(label->text().isEmpty());
}

void MainWindowTest::cpuBackendDrawsTheScan() {
  // View > Renderer > CPU: the exact frames come from the CPU ray caster, which uploads no
  // volume, and are the image an independent conversion and render of the scan gives, by the
  // CPU backend and by the GPU alike; the status bar says who draws. Automatic takes the CPU
  // on software OpenGL.
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  auto *cpuAct = w.findChild<QAction *>(QStringLiteral("backendAction2"));
  QVERIFY(cpuAct);
  cpuAct->trigger();
  QCOMPARE(w.renderWorker()->backend(), RenderWorker::Backend::Cpu);
  QVERIFY(w.renderWorker()->cpuBackend());
  QVERIFY(cpuAct->isChecked());
  const std::uint64_t uploads = w.renderWorker()->uploads();
  QVERIFY(openAndWait(w, QStringLiteral("sphere:40")));
  ViewWidget *v = w.view(0);
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->rendering() && !v->showingProxy(), kTimeout);
  QCOMPARE(w.renderWorker()->uploads(), uploads); // the BT volume never went to the GPU
  auto *label = w.findChild<QLabel *>(QStringLiteral("gpuLabel"));
  QVERIFY(label);
  QTRY_VERIFY(label->text().contains(QStringLiteral("CPU")));
  auto scan = btv::loadScan("sphere:40");
  QVERIFY(scan);
  auto own = btv::Pipeline::convert(scan.value(), v->config().choice, {});
  QVERIFY(own);
  btv::CpuRayCaster caster(own.value());
  auto cpu = SceneRender::render(caster, v->shownCamera(), v->config(), v->frameSize().width(),
                                 v->frameSize().height(), Qt::black);
  QVERIFY(cpu);
  const QImage frame = v->readFrame();
  QVERIFY(content(frame).first > 0.02);
  const double vsCpu = differingFraction(frame, cpu.value(), 2);
  const double vsGpu = differingFraction(
      frame, independentRender(own.value(), v->config(), v->shownCamera(), v->frameSize()));
  qInfo("the CPU backend's frame against its own render: %.4f of the pixels differ; against "
        "the GPU's: %.4f",
        vsCpu, vsGpu);
  QCOMPARE(vsCpu, 0.0);
  QVERIFY2(vsGpu < 0.01, qPrintable(QString::number(vsGpu)));
  {
    // A drag where exact frames are slow shows exact frames at a reduced resolution, not the
    // preview, then the full resolution once it ends.
    const SlowRenderer slow(w);
    v->setCamera(v->camera());
    QTRY_VERIFY_WITH_TIMEOUT(!v->rendering() && v->fullFrameMs() >= SlowRenderer::kSlowFrameMs,
                             kTimeout);
    double smallest = 1.0;
    bool preview = false;
    int dragFrames = 0;
    auto watch = connect(v, &ViewWidget::frameRendered, v, [&](ViewWidget *) {
      smallest = std::min(smallest, v->frameScale());
      preview = preview || v->showingProxy();
      ++dragFrames;
    });
    QTest::mousePress(v, Qt::LeftButton, Qt::NoModifier, QPoint(40, 40));
    for (int i = 1; i <= 40 && dragFrames < 2; ++i) {
      const QPointF at(40 + 2 * i, 40 + i / 3);
      QMouseEvent move(QEvent::MouseMove, at, v->mapToGlobal(at), Qt::NoButton, Qt::LeftButton,
                       Qt::NoModifier);
      QApplication::sendEvent(v, &move);
      QTest::qWait(50);
    }
    QTRY_VERIFY_WITH_TIMEOUT(dragFrames > 0, kTimeout);
    // The frames drawn while the button is down. (The one after the drag may show the preview
    // first: a slowed frame's time does not scale with its pixels, so after the small frames the
    // full one is predicted to be slow.)
    disconnect(watch);
    QTest::mouseRelease(v, Qt::LeftButton, Qt::NoModifier, QPoint(60, 45));
    QVERIFY(!preview);
    QVERIFY2(smallest < 1.0, qPrintable(QString::number(smallest)));
    QTRY_VERIFY_WITH_TIMEOUT(!v->rendering() && v->frameScale() == 1.0 && !v->showingProxy(),
                             kTimeout);
  }
  {
    // A screenshot is drawn by the same backend, and its text says so.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("cpu.png"));
    QString error;
    QVERIFY2(w.saveScreenshot(path, QSize(64, 48), false, false, &error), qPrintable(error));
    const QImage saved(path);
    QVERIFY2(saved.text(QStringLiteral("Software")).contains(QStringLiteral("CPU ray caster")),
             qPrintable(saved.text(QStringLiteral("Software"))));
    QCOMPARE(w.renderWorker()->uploads(), uploads);
  }
  // Back to the GPU: the volume is uploaded and the frame drawn there.
  w.setBackend(RenderWorker::Backend::Gl);
  QVERIFY(!w.renderWorker()->cpuBackend());
  QTRY_VERIFY_WITH_TIMEOUT(w.renderWorker()->uploads() > uploads && !v->rendering(), kTimeout);
  QTRY_VERIFY(label->text().contains(QStringLiteral("GPU")));
  // Automatic: the CPU where the context renders in software.
  w.setBackend(RenderWorker::Backend::Auto);
  QCOMPARE(w.renderWorker()->cpuBackend(), w.renderWorker()->softwareRendering());
}

void MainWindowTest::cancelInEveryPhase() {
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  {
    // What must survive the cancels: a scan on screen.
    QSignalSpy ended(&w, &MainWindow::conversionEnded);
    w.openScan(ScanSource{QStringLiteral("sphere:32"), {}, {}});
    QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1 && w.view(0)->volume(), kTimeout);
  }
  QTemporaryDir dir;
  btv::test::SeriesSpec ct;
  ct.slices = 40;
  QVERIFY(!btv::test::writeSeries(dir.path().toStdString(), ct).empty());
  const auto phases = {QStringLiteral("Reading slice"), QStringLiteral("Converting with")};
  for (const QString &phase : phases) {
    const auto scanBefore = w.scan();
    const auto volumeBefore = w.view(0)->volume();
    const std::uint64_t idBefore = w.scanId();
    const QString nameBefore = w.scanName();
    bool cancelled = false;
    auto watch = connect(
        &w.converter(), &Converter::progress, this, [&](double, double, const QString &stage) {
          if (!cancelled && stage.startsWith(phase)) {
            cancelled = true;
            auto *button = w.findChild<QPushButton *>(QStringLiteral("cancelButton"));
            QVERIFY(button && button->isVisible());
            QTest::mouseClick(button, Qt::LeftButton);
          }
        });
    QSignalSpy ended(&w, &MainWindow::conversionEnded);
    w.openPath(dir.path());
    QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
    disconnect(watch);
    QVERIFY2(cancelled, qPrintable(phase));
    QCOMPARE(ended.first().first().toBool(), false);
    // The previous state, whole: scan, volume, name and identity.
    QCOMPARE(w.scan(), scanBefore);
    QCOMPARE(w.view(0)->volume(), volumeBefore);
    QCOMPARE(w.scanId(), idBefore);
    QCOMPARE(w.scanName(), nameBefore);
    QVERIFY(w.logText().contains(QStringLiteral("Cancelled")));
    QVERIFY(!errorBox(&w));
  }

  // The issue's case: the Philips phantom of ../shared/data, cancelled at 20 % of its reading.
  const QString phantom =
      QStringLiteral(BTV_SOURCE_DIR "/../shared/data/ct-head-phantom-philips-dcmqa");
  if (!QFileInfo(phantom).isDir()) {
    qInfo("../shared/data/ct-head-phantom-philips-dcmqa is absent: its Cancel is not checked");
    return;
  }
  const auto scanBefore = w.scan();
  QElapsedTimer sinceCancel;
  double cancelledAt = -1.0;
  auto watch = connect(
      &w.converter(), &Converter::progress, this,
      [&](double fraction, double, const QString &stage) {
        // Reading is the first fifth of the request: 20 % of it is 0.04.
        if (cancelledAt < 0.0 && stage.startsWith(QStringLiteral("Reading")) && fraction >= 0.04) {
          cancelledAt = fraction;
          sinceCancel.start();
          auto *button = w.findChild<QPushButton *>(QStringLiteral("cancelButton"));
          QVERIFY(button && button->isVisible());
          QTest::mouseClick(button, Qt::LeftButton);
        }
      });
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  w.openPath(phantom);
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  disconnect(watch);
  QVERIFY2(cancelledAt >= 0.0, "the phantom's reading reported no progress to cancel at");
  QCOMPARE(ended.first().first().toBool(), false);
  QCOMPARE(w.scan(), scanBefore);
  // How soon is reported, not asserted: it is this machine's speed (a benchmark's matter).
  qInfo("phantom: cancelled at %.0f %% of reading; the views were restored %lld ms later",
        100.0 * cancelledAt / 0.2, static_cast<long long>(sinceCancel.elapsed()));
}

void MainWindowTest::planFallbackIsPerScan() {
  // A scan too large for the GPU budget in the asked partition is converted in a coarser one;
  // the next scan, which fits, gets the asked partition again (the fallback does not stick).
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  FilterChoice asked = kBSpline;
  asked.partition = btv::PartitionKind::FaceCentered;
  FilterChoice coarser = asked;
  coarser.partition = btv::PartitionKind::FaceDivided;
  const btv::IVec3 big{60, 60, 60}, small{40, 40, 40};
  const std::uint64_t budget = FilterPlanner::cost(big, coarser, 0, 0).weightBytes * 21 / 20;
  QVERIFY(FilterPlanner::cost(big, asked, budget, 0).fitsGpu == false);
  QVERIFY(FilterPlanner::cost(big, coarser, budget, 0).fitsGpu);
  QVERIFY(FilterPlanner::cost(small, asked, budget, 0).fitsGpu);
  w.setGpuBudget(budget);
  ViewConfig c = w.view(0)->config();
  c.choice = asked;
  w.applyConfig(0, c);
  // A view hidden by the layout asks for the same: it is planned with the scan, not converted.
  QCOMPARE(w.viewLayout().id, QStringLiteral("1"));
  ViewConfig hidden = w.view(1)->config();
  hidden.choice = asked;
  hidden.marchingCubes = false;
  w.view(1)->setConfig(hidden);
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  w.openScan(ScanSource{QStringLiteral("sphere:60"), {}, {}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  QCOMPARE(ended.last().first().toBool(), true);
  QCOMPARE(w.view(0)->content().choice, coarser);
  QCOMPARE(w.view(0)->config().askedChoice(), asked);
  QVERIFY(w.logText().contains(FilterChoice::partitionName(coarser.partition)));
  QCOMPARE(w.view(1)->config().choice, coarser);
  QCOMPARE(w.view(1)->config().askedChoice(), asked);
  QVERIFY(!w.view(1)->volume());
  w.openScan(ScanSource{QStringLiteral("sphere:40"), {}, {}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 2, kTimeout);
  QCOMPARE(ended.last().first().toBool(), true);
  QCOMPARE(w.view(0)->content().choice, asked);
  QCOMPARE(w.view(0)->config().choice, asked);
  QVERIFY(!w.view(0)->config().requested);
  QCOMPARE(w.view(1)->config().choice, asked);
  QTRY_VERIFY_WITH_TIMEOUT(w.view(0)->shownIdentity().scanId == w.scanId(), kTimeout);
  // Converted once, in the asked partition: not in the previous scan's fallback first.
  const QString log = w.logText();
  const QString second = log.mid(log.lastIndexOf(QStringLiteral("Opening sphere:40")));
  QCOMPARE(second.count(QStringLiteral("Converted with")), 1);
  QVERIFY(second.contains(QStringLiteral("Converted with ") + asked.id()));
}

void MainWindowTest::viewsDrawTexturesWithoutReadback() {
  // A view is a QOpenGLWidget that draws the render thread's texture: its framebuffer has the
  // surface, and interactive frames read nothing back from the GPU.
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  ViewWidget *v = w.view(0);
  QVERIFY(qobject_cast<QOpenGLWidget *>(v));
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  w.openScan(ScanSource{QStringLiteral("sphere:40"), {}, {}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  QTRY_VERIFY_WITH_TIMEOUT(
      v->hasFrame() && v->shownIdentity().scanId == w.scanId() && !v->rendering(), kTimeout);
  const QImage grabbed = v->grabFramebuffer();
  QVERIFY(!grabbed.isNull());
  QVERIFY2(content(grabbed).first > 0.02, "the view's framebuffer shows no surface");
  // What the view draws is the frame the renderer made (grabbed without the overlay text at the
  // centre, where the sphere is).
  const QImage frame = v->readFrame();
  QCOMPARE(frame.size(), v->frameSize());
  QVERIFY(content(frame).first > 0.02);
  const std::uint64_t readbacks = btv::readbackCount();
  const int frames = v->stats().frames;
  const QPoint c = v->rect().center();
  QTest::mousePress(v, Qt::LeftButton, {}, c);
  for (int i = 1; i <= 6; ++i) {
    QMouseEvent move(QEvent::MouseMove, QPointF(c + QPoint(8 * i, 3 * i)),
                     v->mapToGlobal(QPointF(c + QPoint(8 * i, 3 * i))), Qt::NoButton,
                     Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(v, &move);
    QTRY_VERIFY_WITH_TIMEOUT(!v->rendering(), kTimeout);
  }
  QTest::mouseRelease(v, Qt::LeftButton, {}, c + QPoint(48, 18));
  QTRY_VERIFY_WITH_TIMEOUT(!v->rendering() && v->frameScale() == 1.0 && !v->showingProxy(),
                           kTimeout);
  QVERIFY(v->stats().frames >= frames + 2);
  QCOMPARE(btv::readbackCount(), readbacks);
  qInfo("%d interactive frames drawn from textures, %llu readbacks", v->stats().frames - frames,
        static_cast<unsigned long long>(btv::readbackCount() - readbacks));
}

void MainWindowTest::slowFramesRefineAndStopForNewerOnes() {
  // An exact frame slower than the refinement interval shows its preview, then itself partly
  // drawn over it, and ends as the frame drawn at once; a newer request of the view stops it.
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  ViewWidget *v = w.view(0);
  RenderWorker *worker = w.renderWorker();
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  w.openScan(ScanSource{QStringLiteral("sphere:64"), {}, {}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  QTRY_VERIFY_WITH_TIMEOUT(
      v->hasFrame() && v->shownIdentity().scanId == w.scanId() && !v->rendering(), kTimeout);
  worker->setRefineInterval(1e9); // never: the reference frame, drawn at once
  v->setCamera(v->camera());
  QTRY_VERIFY_WITH_TIMEOUT(!v->rendering() && v->frameScale() == 1.0, kTimeout);
  QCOMPARE(v->shownRefined(), 1.0);
  const QImage whole = v->readFrame();

  worker->setRefineInterval(0.0, 1000); // every chunk of the ray pass shows, from a small one
  const int partials = v->stats().partials, previews = v->stats().proxies;
  std::vector<double> fractions;
  auto watch = connect(v, &ViewWidget::frameRendered, v, [&](ViewWidget *) {
    if (!v->showingProxy())
      fractions.push_back(v->shownRefined());
  });
  v->setCamera(v->camera());
  QTRY_VERIFY_WITH_TIMEOUT(!v->rendering(), kTimeout);
  disconnect(watch);
  QVERIFY2(v->stats().partials > partials, "no partial frame was shown");
  QVERIFY(v->stats().proxies > previews); // the preview it refined over came first
  QVERIFY(std::is_sorted(fractions.begin(), fractions.end()));
  QCOMPARE(fractions.back(), 1.0);
  QCOMPARE(v->shownRefined(), 1.0);
  QCOMPARE(differingFraction(v->readFrame(), whole, 0), 0.0);
  qInfo("%d partial frames before the exact one", v->stats().partials - partials);

  // On its first partial frame the camera turns: that frame stops, the newer one completes.
  bool turned = false, stoppedOneCompleted = false;
  std::uint64_t stopped = 0;
  btv::Camera turnedTo = v->camera();
  turnedTo.orbit(0.4, 0.1);
  watch = connect(v, &ViewWidget::frameRendered, v, [&](ViewWidget *) {
    if (!turned && !v->showingProxy() && v->shownRefined() < 1.0) {
      turned = true;
      stopped = v->shownSerial();
      v->setCamera(turnedTo);
    } else if (turned && v->shownSerial() == stopped && v->shownRefined() == 1.0) {
      stoppedOneCompleted = true;
    }
  });
  v->setCamera(v->camera());
  QTRY_VERIFY_WITH_TIMEOUT(turned && !v->rendering(), kTimeout);
  disconnect(watch);
  QVERIFY2(!stoppedOneCompleted, "the frame went on after a newer one was asked");
  QVERIFY(v->shownSerial() > stopped);
  QCOMPARE(v->shownRefined(), 1.0);
  QVERIFY(glm::distance(v->shownCamera().forward, turnedTo.forward) < 1e-12);
  worker->setRefineInterval(1000.0);
}

void MainWindowTest::twoViewsOfOneVolumeUploadOnce() {
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  w.setViewLayout(QStringLiteral("1x2"));
  const ViewConfig c = w.view(0)->config();
  w.applyConfig(1, c);
  RenderWorker *worker = w.renderWorker();
  const std::uint64_t uploads = worker->uploads();
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  w.openScan(ScanSource{QStringLiteral("sphere:40"), {}, {}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  for (int i = 0; i < 2; ++i)
    QTRY_VERIFY_WITH_TIMEOUT(w.view(i)->hasFrame() &&
                                 w.view(i)->shownIdentity().scanId == w.scanId() &&
                                 !w.view(i)->rendering(),
                             kTimeout);
  QCOMPARE(w.view(0)->volume(), w.view(1)->volume());
  QCOMPARE(worker->uploads(), uploads + 1);
  const std::uint64_t bytes = worker->gpuBytes();
  QVERIFY(bytes > 0);
  QCOMPARE(w.view(0)->gpuBytes(), bytes); // both show the one upload
  QCOMPARE(w.view(1)->gpuBytes(), bytes);
  // The status bar counts it once.
  const auto *label = w.findChild<QLabel *>(QStringLiteral("gpuLabel"));
  QVERIFY(label);
  QVERIFY2(
      label->text().contains(QLocale().toString(static_cast<double>(bytes) / (1 << 20), 'f', 1)),
      qPrintable(label->text()));
  // Beside it, the process's real memory.
  const auto *memory = w.findChild<QLabel *>(QStringLiteral("memoryLabel"));
  QVERIFY(memory);
  QTRY_VERIFY(memory->text().contains(QStringLiteral("MiB")));
  const double mib = QLocale().toDouble(memory->text().section(QLatin1Char(' '), 1, 1));
  QVERIFY2(mib > 50.0, qPrintable(memory->text()));
  // A second filter in the other view is a second residency; back to one when it goes.
  ViewConfig other = c;
  other.choice.filter = btv::FilterKind::CatmullRom;
  w.applyConfig(1, other);
  QTRY_VERIFY_WITH_TIMEOUT(w.view(1)->hasFrame() && w.view(1)->content().choice == other.choice &&
                               !w.view(1)->rendering(),
                           kTimeout);
  QCOMPARE(worker->uploads(), uploads + 2);
  QVERIFY(worker->gpuBytes() > bytes);
  w.setViewLayout(QStringLiteral("1"));
  QTRY_VERIFY_WITH_TIMEOUT(worker->gpuBytes() == bytes, kTimeout);
}

void MainWindowTest::twoViewsOfOneVolumeShareItsCulls() {
  // Two views of one volume, one at the skin and one at the skin and the bone, taking turns:
  // each isovalue is culled once for both, and each view's frame is the frame it draws alone.
  auto window = freshWindow();
  QVERIFY(window);
  RenderWorker *worker = window->renderWorker();
  auto scan = btv::loadScan("sphere:32");
  QVERIFY(scan);
  auto converted = btv::Pipeline::convert(scan.value(), kBSpline.spec(), {});
  QVERIFY(converted);
  auto volume = std::make_shared<const btv::BTVolume>(std::move(converted).value());
  const auto [lo, hi] = btv::valueRange(scan.value());
  const float skin = lo + 0.3f * (hi - lo), bone = lo + 0.6f * (hi - lo);
  FrameRequest a;
  a.identity.scanId = 1;
  a.volume = volume;
  a.view.settings.choice = kBSpline;
  a.view.settings.surfaces = {Surface{skin}};
  a.view.camera = btv::Camera::standard(*volume, btv::StandardView::Anterior, 20.0, 10.0);
  a.width = a.height = 64;
  FrameRequest b = a;
  b.view.settings.surfaces = {Surface{bone}, Surface{skin}};
  b.view.camera = btv::Camera::standard(*volume, btv::StandardView::Left, -10.0, 30.0);
  b.width = 48;
  // Each alone first: a view of its own, of a copy of the volume (an upload of its own).
  const auto copy = std::make_shared<const btv::BTVolume>(*volume);
  std::vector<QImage> alone;
  for (FrameRequest q : {a, b}) {
    q.client = worker->addClient();
    q.volume = copy;
    auto image = worker->renderAndWait(q);
    QVERIFY2(image, image ? "" : image.error().message.c_str());
    alone.push_back(image.value());
    worker->removeClient(q.client);
  }
  a.client = worker->addClient();
  b.client = worker->addClient();
  const std::uint64_t culls = worker->cullPasses();
  for (int turn = 0; turn < 3; ++turn) {
    auto imageA = worker->renderAndWait(a);
    auto imageB = worker->renderAndWait(b);
    QVERIFY(imageA && imageB);
    QCOMPARE(differingFraction(imageA.value(), alone[0], 0), 0.0);
    QCOMPARE(differingFraction(imageB.value(), alone[1], 0), 0.0);
  }
  // Both isovalues culled once, then never again while the two views take turns.
  QCOMPARE(worker->cullPasses(), culls + 2);
  worker->removeClient(a.client);
  worker->removeClient(b.client);
}

void MainWindowTest::cropAndPruningFromMemory() {
  // File > Crop and Pruning: a crop is made from the scan in memory (no file is read again), is
  // a new scan for the frames' identities, keeps the user's isovalues, and returns to the whole
  // scan; the pruning epsilon uploads again and changes what is on the GPU.
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  w.openScan(ScanSource{QStringLiteral("sphere:40"), {}, {}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  QTRY_VERIFY_WITH_TIMEOUT(w.view(0)->hasFrame() && !w.view(0)->rendering(), kTimeout);
  const std::shared_ptr<const btv::ScalarVolume> whole = w.scan();
  QCOMPARE(w.wholeScan(), whole);
  ViewConfig c = w.view(0)->config();
  for (std::size_t i = 0; i < c.surfaces.size(); ++i)
    c.surfaces[i].value = 20.0f + static_cast<float>(i); // distances from the centre
  w.applyConfig(0, c);
  const std::uint64_t firstId = w.scanId();

  // The dialog gives the region and the pruning it shows.
  {
    RegionDialog d(whole->dims, whole->placement.spacing, std::nullopt, w.pruning());
    QVERIFY(!d.crop()); // the whole scan
    d.setRange(0, 4, 33);
    d.setRange(2, 10, 30);
    QCOMPARE(d.crop().value(), (btv::Region{{4, 0, 10}, {33, 39, 30}}));
    d.setEpsilon(0.25f);
    QCOMPARE(d.pruning().epsilon.value(), 0.25f);
    QVERIFY(d.pruning().prune);
  }

  const btv::Region region{{4, 0, 10}, {33, 39, 30}};
  w.cropScan(region);
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 2, kTimeout);
  QCOMPARE(ended.last().first().toBool(), true);
  QCOMPARE(w.scan()->dims, Eigen::Vector3i(30, 40, 21));
  QCOMPARE(w.scan()->at(0, 0, 0), whole->at(4, 0, 10));
  QCOMPARE(w.scan()->at(29, 39, 20), whole->at(33, 39, 30));
  QCOMPARE(w.wholeScan(), whole); // kept for the next crop, not read again
  QVERIFY2(w.logText().count(QStringLiteral("Opening sphere:40")) == 1, qPrintable(w.logText()));
  QCOMPARE(w.crop().value(), region);
  QVERIFY(w.scanId() > firstId);
  QVERIFY2(w.scanName().contains(QStringLiteral("30 × 40 × 21")), qPrintable(w.scanName()));
  QCOMPARE(w.view(0)->config().surfaces.at(0).value, 20.0f); // the user's isovalue stays
  QTRY_VERIFY_WITH_TIMEOUT(w.view(0)->hasFrame() &&
                               w.view(0)->shownIdentity().scanId == w.scanId() &&
                               !w.view(0)->rendering(),
                           kTimeout);
  QCOMPARE(w.view(0)->volume()->dims(), Eigen::Vector3i(29, 39, 20)); // cells of the crop

  // A crop outside the scan is refused with the scan's name; the crop on screen stays.
  QSignalSpy errors(&w, &MainWindow::errorShown);
  w.cropScan(btv::Region{{0, 0, 0}, {40, 39, 39}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 3, kTimeout);
  QCOMPARE(ended.last().first().toBool(), false);
  QCOMPARE(errors.count(), 1);
  QVERIFY2(errors.first().first().toString().contains(QStringLiteral("beyond")),
           qPrintable(errors.first().first().toString()));
  QCOMPARE(w.scan()->dims, Eigen::Vector3i(30, 40, 21));
  QVERIFY(w.view(0)->hasFrame());

  // Back to the whole scan: the very samples loaded first.
  w.cropScan(std::nullopt);
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 4, kTimeout);
  QCOMPARE(w.scan(), whole);
  QVERIFY(!w.crop());
  QCOMPARE(w.scanName(), QStringLiteral("sphere:40"));
  QTRY_VERIFY_WITH_TIMEOUT(w.view(0)->hasFrame() &&
                               w.view(0)->shownIdentity().scanId == w.scanId() &&
                               !w.view(0)->rendering(),
                           kTimeout);

  // Pruning: an epsilon of 15 voxels leaves the bricks near the centre off the GPU (the
  // automatic one, 1 % of the range, hardly any); no pruning uploads them all.
  RenderWorker *worker = w.renderWorker();
  const std::uint64_t uploads = worker->uploads(), automatic = worker->gpuBytes();
  btv::UploadOptions wide = w.pruning();
  wide.epsilon = 15.0f;
  w.setPruning(wide);
  QTRY_VERIFY_WITH_TIMEOUT(worker->uploads() == uploads + 1 && !w.view(0)->rendering(), kTimeout);
  const std::uint64_t pruned = worker->gpuBytes();
  QVERIFY2(pruned < automatic, qPrintable(QStringLiteral("%1 vs %2").arg(pruned).arg(automatic)));
  btv::UploadOptions off = w.pruning();
  off.prune = false;
  w.setPruning(off);
  QTRY_VERIFY_WITH_TIMEOUT(worker->uploads() == uploads + 2 && !w.view(0)->rendering(), kTimeout);
  QVERIFY(worker->gpuBytes() > pruned);
  QVERIFY(worker->gpuBytes() >= automatic);
  QVERIFY(w.view(0)->hasFrame());
}

void MainWindowTest::largeScanConvertsOnDemand() {
  // A scan whose whole conversion fits no partition within the GPU budget is converted on
  // demand: only the bricks its isosurfaces can meet, drawn exactly. A new isovalue shows the
  // preview while its bricks are converted, keeping the others, then its exact frame.
  const QString input = QStringLiteral("sphere:64");
  auto scan = btv::loadScan(input.toStdString());
  QVERIFY(scan);
  const std::vector<float> isovalues{12.0f}; // a sphere of radius 12 in 64³
  FilterChoice asked = kBSpline;
  asked.partition = btv::PartitionKind::Freudenthal;
  const OnDemandChoice od = FilterPlanner::planOnDemand(scan.value(), asked, isovalues, 0, false);
  QVERIFY(od.possible);
  const std::uint64_t budget = od.plan.gpuBytes * 3 / 2;
  // Nothing fits whole: the test's premise.
  QVERIFY2(!FilterPlanner::plan(scan->dims, asked, budget, 0).possible,
           qPrintable(QStringLiteral("%1 of %2 bricks, %3 bytes")
                          .arg(od.plan.neededCount)
                          .arg(od.plan.total)
                          .arg(od.plan.gpuBytes)));

  auto window = streamingWindow(budget);
  QVERIFY(window);
  MainWindow &w = *window;
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  openWith(w, input, asked, {Surface{12.0f}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  QCOMPARE(ended.first().first().toBool(), true);
  ViewWidget *v = w.view(0);
  QVERIFY(v->volume() && v->volume()->coverage);
  QCOMPARE(v->content().choice, asked);
  const std::size_t first = v->volume()->coverage->converted;
  QVERIFY(first < v->volume()->coverage->present->size());
  QVERIFY2(w.logText().contains(QStringLiteral("on demand")), qPrintable(w.logText().right(800)));
  QVERIFY2(w.logText().contains(QStringLiteral("as its bricks are converted")),
           qPrintable(w.logText().right(800)));
  // The panel marks the partitions this scan does not fit whole.
  auto *partitions = w.controlPanel()->findChild<QComboBox *>(QStringLiteral("partitionCombo"));
  QVERIFY(partitions);
  for (int i = 0; i < partitions->count(); ++i)
    QVERIFY2(partitions->itemText(i).contains(QStringLiteral("on demand")),
             qPrintable(partitions->itemText(i)));
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering(), kTimeout);
  QVERIFY(w.renderWorker()->gpuBytes() <= budget + (8u << 20)); // weights plus tables

  // A new isovalue: the preview first, then its bricks, then the exact frame.
  ViewConfig c = v->config();
  const float moved = c.surfaces.at(0).value + 1.5f; // within the budget's bricks of 4³
  c.surfaces[0].value = moved;
  w.applyConfig(0, c);
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 2, kTimeout);
  QCOMPARE(ended.last().first().toBool(), true);
  QVERIFY(v->volume()->coverage->covers(moved));
  QVERIFY(v->volume()->coverage->covers(isovalues.front())); // kept
  QVERIFY(v->volume()->coverage->converted >= first);
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering() &&
                               v->shownConfig().surfaces == v->config().surfaces,
                           kTimeout);
  QVERIFY(v->stats().proxies > 0); // the preview stood in meanwhile
}

void MainWindowTest::streamedSlabsComeNearestTheViewFirst() {
  // A new scan's streamed bricks convert from the slices nearest the view it opens in: from the
  // top down for a view from above (the sphere's slices run feet to head), from the bottom up
  // otherwise; the volume is the same either way.
  const QString input = QStringLiteral("sphere:96"); // three slabs of 32 storage slices
  const std::vector<float> isovalues{30.0f};
  const auto [scan, budget] = onDemandScan(input.toStdString(), isovalues.front());
  QVERIFY(budget > 0); // on demand
  const FilterChoice asked = kBSpline;
  std::vector<std::size_t> converted;
  for (const btv::StandardView view : {btv::StandardView::Superior, btv::StandardView::Anterior}) {
    auto window = streamingWindow(budget);
    QVERIFY(window);
    MainWindow &w = *window;
    std::shared_ptr<btv::BrickStream> stream;
    connect(&w.converter(), &Converter::previewReady, &w, [&](const ConversionResult &preview) {
      if (!preview.streams.empty())
        stream = preview.streams.front();
    });
    QSignalSpy ended(&w, &MainWindow::conversionEnded);
    CommandLine cl;
    cl.path = input;
    cl.filter = asked;
    cl.surfaces = {Surface{isovalues.front()}};
    cl.view = view;
    w.applyCommandLine(cl);
    QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
    QCOMPARE(ended.first().first().toBool(), true);
    QVERIFY(stream);
    const auto slices = stream->batchSlices();
    QVERIFY2(slices.size() >= 2, qPrintable(QString::number(slices.size())));
    // The slices converted when each batch was queued: growing down from the top, or up from
    // the bottom.
    const bool fromTheTop = view == btv::StandardView::Superior;
    if (fromTheTop)
      QVERIFY(slices.front().second >= scan.dims.z() - 1); // the last storage slice
    else
      QCOMPARE(slices.front().first, 0);
    for (std::size_t i = 1; i < slices.size(); ++i) {
      QCOMPARE(fromTheTop ? slices[i].second : slices[i].first,
               fromTheTop ? slices.front().second : slices.front().first);
      if (fromTheTop)
        QVERIFY(slices[i].first < slices[i - 1].first);
      else
        QVERIFY(slices[i].second > slices[i - 1].second);
    }
    ViewWidget *v = w.view(0);
    QVERIFY(v->volume() && v->volume()->coverage);
    converted.push_back(v->volume()->coverage->converted);
    QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering(), kTimeout);
  }
  QCOMPARE(converted.front(), converted.back());
}

void MainWindowTest::streamedBricksDrawAsTheyArrive() {
  // The render thread draws an on-demand conversion's bricks as they arrive: a frame of the
  // placeholder shows the first slab's bricks exactly (partial), and when the conversion is done
  // the finished volume takes over the streamed upload, with the bricks no slab sent, and draws
  // the frame of a fresh upload without uploading again.
  auto window = freshWindow();
  QVERIFY(window);
  RenderWorker *worker = window->renderWorker();
  auto loaded = btv::loadScan("sphere:96"); // three slabs of 32 storage slices
  QVERIFY(loaded);
  auto scan = std::make_shared<const btv::ScalarVolume>(std::move(loaded).value());
  const std::vector<float> isos{30.0f};
  const btv::FilterSpec spec{btv::FilterKind::BSpline, btv::PartitionKind::Freudenthal,
                             btv::Continuity::C0};
  btv::Pipeline::Options po;
  auto plan = btv::Pipeline::planOnDemand(*scan, spec, isos, po, 0, 4);
  QVERIFY(plan);
  btv::BTVolume geometry(spec.partition, scan->dims - btv::IVec3::Ones(), btv::IVec3::Zero(),
                         spec.continuity, plan->precision);
  geometry.placement = scan->placement;
  btv::BTVolume::Coverage none;
  none.brickSize = plan->brickSize;
  none.present = std::make_shared<const std::vector<std::uint8_t>>(plan->needed->size(), 0);
  geometry.coverage = none;
  auto placeholder = std::make_shared<const btv::BTVolume>(std::move(geometry));
  auto stream = std::make_shared<btv::BrickStream>(plan->brickSize, plan->needed, isos, 1ull << 30);
  // Only the first slab goes through the stream; the rest follow from the finished volume.
  int slabs = 0;
  po.onSlab = [&](const btv::BTVolume &v, int z0, int z1) {
    if (slabs++ == 0)
      stream->onSlab(v, z0, z1);
  };
  auto converted = btv::Pipeline::convertOnDemand(*scan, spec, plan.value(), isos, po);
  QVERIFY(converted);
  auto finished = std::make_shared<const btv::BTVolume>(std::move(converted).value());
  QVERIFY(slabs >= 3);
  QCOMPARE(stream->batches(), std::size_t{1});
  QVERIFY(!stream->unsent().empty());

  const int client = worker->addClient();
  QSignalSpy advanced(worker, &RenderWorker::streamAdvanced);
  QSignalSpy frames(worker, &RenderWorker::frameReady);
  const std::uint64_t uploads = worker->uploads();
  worker->attachStream(placeholder, stream);
  QTRY_VERIFY_WITH_TIMEOUT(advanced.count() == 1, kTimeout);
  QCOMPARE(advanced.first().first().value<const btv::BTVolume *>(), placeholder.get());
  QCOMPARE(worker->uploads(), uploads + 1); // the stream's

  FrameRequest q;
  q.client = client;
  q.identity.scanId = 1;
  q.volume = placeholder;
  q.scan = scan;
  q.view.settings.choice = spec;
  q.view.settings.surfaces = {Surface{isos[0]}};
  q.view.camera = btv::Camera::standard(*placeholder, btv::StandardView::Left, 20.0, 10.0);
  q.width = q.height = 128;
  auto take = [&]() -> FrameResult {
    const FrameResult r = frames.takeFirst().first().value<FrameResult>();
    worker->discard(r.frame);
    return r;
  };
  // The first frame of the bricks arrived shows itself as it is drawn, as a slow exact frame
  // does (here after every chunk of the ray pass), each part marked as partial.
  worker->setRefineInterval(0.0, 64);
  q.serial = 1;
  worker->submit(q);
  QTRY_VERIFY_WITH_TIMEOUT(frames.count() >= 1 && !worker->busy(client), kTimeout);
  QVERIFY2(frames.count() >= 2, qPrintable(QString::number(frames.count())));
  double last = 0.0;
  while (frames.count() > 1) {
    const FrameResult part = take();
    QVERIFY2(part.ok && !part.proxy && part.exactFollows, qPrintable(part.error));
    QVERIFY(part.refined >= last && part.refined < 1.0);
    last = part.refined;
  }
  worker->setRefineInterval(1000.0);
  const FrameResult partial = take();
  QVERIFY2(partial.ok, qPrintable(partial.error));
  QVERIFY(!partial.proxy && !partial.awaitingBricks);
  QVERIFY(partial.exactFollows);
  QVERIFY2(partial.refined > 0.0 && partial.refined < 1.0 && partial.refined >= last,
           qPrintable(QString::number(partial.refined)));
  QCOMPARE(partial.survivors.size(), std::size_t{1});
  QVERIFY(partial.survivors[0] > 0);

  // Done: the finished volume takes the stream's upload over.
  worker->endStream(stream, finished);
  q.volume = finished;
  q.serial = 2;
  worker->submit(q);
  QTRY_VERIFY_WITH_TIMEOUT(frames.count() == 1 && !worker->busy(client), kTimeout);
  const FrameResult whole = take();
  QVERIFY2(whole.ok, qPrintable(whole.error));
  QVERIFY(!whole.proxy);
  QCOMPARE(whole.refined, 1.0);
  QVERIFY(whole.survivors[0] > partial.survivors[0]);
  QCOMPARE(worker->uploads(), uploads + 1); // not uploaded again
  auto streamed = worker->renderAndWait(q);
  QVERIFY(streamed);

  // The same volume uploaded afresh draws the same frame.
  FrameRequest fresh = q;
  fresh.client = worker->addClient();
  fresh.volume = std::make_shared<const btv::BTVolume>(*finished);
  auto uploaded = worker->renderAndWait(fresh);
  QVERIFY(uploaded);
  QCOMPARE(worker->uploads(), uploads + 2);
  QCOMPARE(differingFraction(streamed.value(), uploaded.value(), 0), 0.0);
  worker->removeClient(client);
  worker->removeClient(fresh.client);
}

void MainWindowTest::isovalueChangeStreamsItsBricks() {
  // Where bricks stream (a hardware GPU), an isovalue the volume does not cover streams its
  // bricks too: the view shows a placeholder, drawing the kept bricks and the new ones as they
  // arrive, and the finished volume takes the streamed upload over (no second upload) and draws
  // the frame of a fresh upload. An extension that fails gives the view back the volume it
  // showed.
  const QString input = QStringLiteral("sphere:96"); // three slabs of 32 storage slices
  const std::vector<float> isovalues{30.0f};
  const auto [scan, budget] = onDemandScan(input.toStdString(), isovalues.front());
  QVERIFY(budget > 0); // on demand
  const FilterChoice asked = kBSpline;

  auto window = streamingWindow(budget);
  QVERIFY(window);
  MainWindow &w = *window;
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  openWith(w, input, asked, {Surface{isovalues.front()}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  QCOMPARE(ended.first().first().toBool(), true);
  ViewWidget *v = w.view(0);
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering(), kTimeout);
  const std::shared_ptr<const btv::BTVolume> first = v->volume();
  QVERIFY(first && first->coverage);

  // What the view shows once the stream's placeholders are handed out (the window's own
  // handler of previewReady runs first).
  std::shared_ptr<btv::BrickStream> stream;
  std::shared_ptr<const btv::BTVolume> placeholder, shownWhileStreaming;
  connect(&w.converter(), &Converter::previewReady, &w, [&](const ConversionResult &preview) {
    if (preview.streams.empty() || preview.volumes.empty())
      return;
    stream = preview.streams.front();
    placeholder = preview.volumes.front();
    shownWhileStreaming = v->volume();
  });
  RenderWorker *worker = w.renderWorker();
  const std::uint64_t uploads = worker->uploads();
  QCOMPARE(uploads, std::uint64_t{1}); // the new scan's stream, taken over as well
  ViewConfig c = v->config();
  const float moved = isovalues.front() + 1.5f;
  c.surfaces[0].value = moved;
  w.applyConfig(0, c);
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 2, kTimeout);
  QCOMPARE(ended.last().first().toBool(), true);
  QVERIFY(stream && placeholder);
  QCOMPARE(shownWhileStreaming, placeholder);
  QCOMPARE(placeholder->coverage->converted, std::size_t{0});
  QVERIFY(stream->batches() >= 1);
  // Every brick of the new isovalue went through the slabs, the kept ones with the new.
  const std::shared_ptr<const btv::BTVolume> extended = v->volume();
  QVERIFY(extended && extended != first && extended->coverage);
  QVERIFY(extended->coverage->covers(moved) && extended->coverage->covers(isovalues.front()));
  std::size_t kept = 0;
  const std::vector<std::uint8_t> &planned = *stream->planned();
  for (std::size_t i = 0; i < planned.size(); ++i)
    kept += planned[i] != 0 && (*first->coverage->present)[i] != 0 ? 1 : 0;
  QVERIFY(kept > 0 && kept < stream->plannedCount());
  QCOMPARE(stream->sentBricks(), stream->plannedCount());
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering() &&
                               v->shownConfig().surfaces == v->config().surfaces,
                           kTimeout);
  QCOMPARE(worker->uploads(), uploads + 1); // the stream's, taken over by the finished volume

  // The finished volume's frame is that of a fresh upload.
  FrameRequest q;
  q.client = worker->addClient();
  q.identity.scanId = w.scanId();
  q.volume = extended;
  q.scan = w.scan();
  q.view = v->state();
  q.upload = v->uploadOptions();
  q.width = q.height = 96;
  auto streamed = worker->renderAndWait(q);
  QVERIFY(streamed);
  QCOMPARE(worker->uploads(), uploads + 1);
  FrameRequest fresh = q;
  fresh.client = worker->addClient();
  fresh.volume = std::make_shared<const btv::BTVolume>(*extended);
  auto uploaded = worker->renderAndWait(fresh);
  QVERIFY(uploaded);
  QCOMPARE(differingFraction(streamed.value(), uploaded.value(), 0), 0.0);
  worker->removeClient(q.client);
  worker->removeClient(fresh.client);

  // Refused after its placeholder was shown (a budget for converted bricks far below what the
  // isovalue needs): the view shows the extended volume again, and its exact surface when the
  // isovalue comes back.
  stream.reset();
  placeholder.reset();
  shownWhileStreaming.reset();
  w.setBrickBudget(4096);
  c.surfaces[0].value = moved + 1.5f;
  w.applyConfig(0, c);
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 3, kTimeout);
  QCOMPARE(ended.last().first().toBool(), false);
  QVERIFY(placeholder);
  QCOMPARE(shownWhileStreaming, placeholder);
  QTRY_VERIFY_WITH_TIMEOUT(errorBox(&w), kTimeout);
  QVERIFY2(errorBox(&w)->text().contains(QStringLiteral("memory budget")),
           qPrintable(errorBox(&w)->text()));
  errorBox(&w)->accept();
  QCOMPARE(v->volume(), extended);
  w.setBrickBudget(0);
  c.surfaces[0].value = moved;
  w.applyConfig(0, c);
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering() &&
                               v->shownConfig().surfaces == v->config().surfaces,
                           kTimeout);
  QCOMPARE(ended.count(), 3); // nothing more to convert
  QCOMPARE(v->volume(), extended);

  // Another filter streams the same way, converted for the view's isovalue (not the preset's).
  FilterChoice other = asked;
  other.filter = btv::FilterKind::Gauss05;
  QVERIFY(other.usable());
  const OnDemandChoice od1 = FilterPlanner::planOnDemand(scan, other, {moved}, 0, false);
  QVERIFY(od1.possible && od1.plan.gpuBytes <= budget);
  QVERIFY(!FilterPlanner::plan(scan.dims, other, budget, 0).possible);
  stream.reset();
  placeholder.reset();
  shownWhileStreaming.reset();
  const std::uint64_t uploadsBefore = worker->uploads();
  c = v->config();
  c.choice = other;
  w.applyConfig(0, c);
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 4, kTimeout);
  QCOMPARE(ended.last().first().toBool(), true);
  QVERIFY(stream && placeholder);
  QCOMPARE(shownWhileStreaming, placeholder);
  QCOMPARE(stream->sentBricks(), stream->plannedCount());
  const std::shared_ptr<const btv::BTVolume> refiltered = v->volume();
  QVERIFY(refiltered && refiltered->coverage && refiltered->coverage->covers(moved));
  QCOMPARE(refiltered->coverage->isovalues, std::vector<float>{moved});
  QCOMPARE(v->content().choice, other);
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering() &&
                               v->shownConfig().choice == other,
                           kTimeout);
  QCOMPARE(ended.count(), 4);
  QCOMPARE(worker->uploads(), uploadsBefore + 1);

  // Another filter refused after its placeholder was shown: the view shows exactly what it
  // showed, under its own filter's name, and the panel goes back to that filter.
  FilterChoice third = asked;
  third.filter = btv::FilterKind::Gauss06;
  QVERIFY(!FilterPlanner::plan(scan.dims, third, budget, 0).possible);
  stream.reset();
  placeholder.reset();
  shownWhileStreaming.reset();
  w.setBrickBudget(4096);
  c = v->config();
  c.choice = third;
  w.applyConfig(0, c);
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 5, kTimeout);
  QCOMPARE(ended.last().first().toBool(), false);
  QVERIFY(placeholder);
  QCOMPARE(shownWhileStreaming, placeholder);
  QTRY_VERIFY_WITH_TIMEOUT(errorBox(&w), kTimeout);
  errorBox(&w)->accept();
  QCOMPARE(v->volume(), refiltered);
  QCOMPARE(v->content().choice, other);
  QCOMPARE(v->config().choice, other);
  w.setBrickBudget(0);
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering(), kTimeout);

  // A finished volume continues its placeholder's content: the image stays, frames still on
  // their way keep the view's identity, and a frame drawn again whole (a volume uploaded afresh
  // here, refining after every chunk) shows no partial image over it. Another volume drops the
  // image at once, and its partial frames show.
  worker->setRefineInterval(0.0, 64);
  const ViewWidget::FrameStats before = v->stats();
  ViewContent same = v->content();
  same.volume = std::make_shared<const btv::BTVolume>(*refiltered);
  v->setContent(same, v->config(), false, true);
  QVERIFY(v->hasFrame());
  QTRY_VERIFY_WITH_TIMEOUT(v->stats().frames > before.frames && !v->rendering(), kTimeout);
  QCOMPARE(v->stats().dropped, before.dropped);
  QCOMPARE(v->stats().partials, before.partials);
  QCOMPARE(v->shownRefined(), 1.0);
  ViewContent another = same;
  another.volume = std::make_shared<const btv::BTVolume>(*refiltered);
  v->setContent(another, v->config(), false);
  QVERIFY(!v->hasFrame());
  QTRY_VERIFY_WITH_TIMEOUT(
      v->hasFrame() && !v->showingProxy() && v->shownRefined() == 1.0 && !v->rendering(), kTimeout);
  QVERIFY(v->stats().partials > before.partials);
  worker->setRefineInterval(1000.0);
}

void MainWindowTest::onDemandEvictsWithinTheBrickBudget() {
  // Under a budget for converted bricks (the pages their weights take) smaller than two
  // isovalues' together, moving the isovalue away and back drops the least recently used bricks
  // and converts them again; the exact frame of the first isovalue is the same before and after.
  // The scan: 256 x 32 x 32, two bumps far apart along x, one rising from 0 to 100 and one from
  // 1000 to 1100, so that the isovalues 50 and 1050 each meet one bump (and the step between
  // the halves): rows of 27 KiB, on whose pages the two bumps' bricks lie apart. The GPU holds
  // either active set but not the whole volume.
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const QString input = dir.filePath(QStringLiteral("bumps.nrrd"));
  {
    const int nx = 256, ny = 32, nz = 32;
    std::vector<float> data(static_cast<std::size_t>(nx) * ny * nz);
    for (int z = 0; z < nz; ++z)
      for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x) {
          const bool left = x < nx / 2;
          const double cx = left ? 40.0 : 216.0;
          const double d2 = (x - cx) * (x - cx) + (y - 15.5) * (y - 15.5) + (z - 15.5) * (z - 15.5);
          data[(static_cast<std::size_t>(z) * ny + y) * nx + x] =
              static_cast<float>((left ? 0.0 : 1000.0) + 100.0 * std::exp(-d2 / 72.0));
        }
    QFile f(input);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("NRRD0004\ntype: float\ndimension: 3\nsizes: 256 32 32\nencoding: raw\n"
            "endian: little\n\n");
    f.write(reinterpret_cast<const char *>(data.data()),
            static_cast<qint64>(data.size() * sizeof(float)));
  }
  const float first = 50.0f, other = 1050.0f;
  const FilterChoice asked = kBSpline;
  auto loaded = btv::loadScan(input.toStdString());
  QVERIFY2(loaded, loaded ? "" : loaded.error().message.c_str());
  const btv::ScalarVolume &scan = loaded.value();
  const OnDemandChoice odA = FilterPlanner::planOnDemand(scan, asked, {first}, 0, false);
  const OnDemandChoice odB = FilterPlanner::planOnDemand(scan, asked, {other}, 0, false);
  QVERIFY(odA.possible && odB.possible);
  const std::uint64_t gpu = std::max(odA.plan.gpuBytes, odB.plan.gpuBytes) * 3 / 2;
  QVERIFY2(!FilterPlanner::plan(scan.dims, asked, gpu, 0).possible, "the scan fits whole");

  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  w.setGpuBudget(gpu);
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  openWith(w, input, asked, {Surface{first}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  ViewWidget *v = w.view(0);
  QVERIFY(v->volume() && v->volume()->coverage);
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering(), kTimeout);
  const QImage before = v->readFrame();

  // The budget: one isovalue's bricks' pages and half of what the other adds.
  const btv::BTVolume::Coverage cov = *v->volume()->coverage; // a copy: the volume changes
  btv::Pipeline::Options po;
  auto a = btv::Pipeline::planOnDemand(scan, asked.spec(), {first}, po, 0, cov.brickSize);
  auto b = btv::Pipeline::planOnDemand(scan, asked.spec(), {other}, po, 0, cov.brickSize);
  QVERIFY(a && b);
  const btv::IVec3 brickDims = btv::brickGrid(scan.dims - btv::IVec3::Ones(), cov.brickSize);
  auto pagesOf = [&](const std::vector<std::uint8_t> &bricks) {
    return btv::touchedWeightBytes(bricks, brickDims, cov.brickSize, scan.dims,
                                   v->volume()->partition().pointTypeCount(),
                                   v->volume()->precision() == btv::Precision::Float16 ? 2 : 4);
  };
  std::vector<std::uint8_t> either = *a->needed;
  std::size_t both = 0;
  for (std::size_t i = 0; i < either.size(); ++i) {
    either[i] |= (*b->needed)[i];
    both += either[i] != 0 ? 1 : 0;
  }
  const std::uint64_t larger = std::max(pagesOf(*a->needed), pagesOf(*b->needed));
  const std::uint64_t budget = larger + (pagesOf(either) - larger) / 2;
  QVERIFY2(budget < pagesOf(either), qPrintable(QStringLiteral("%1 and %2 bytes, %3 together")
                                                    .arg(pagesOf(*a->needed))
                                                    .arg(pagesOf(*b->needed))
                                                    .arg(pagesOf(either))));
  w.setBrickBudget(budget);

  for (const float iso : {other, first}) {
    ViewConfig c = v->config();
    c.surfaces[0].value = iso;
    const int conversions = static_cast<int>(ended.count());
    w.applyConfig(0, c);
    QTRY_VERIFY_WITH_TIMEOUT(ended.count() == conversions + 1, kTimeout);
    QCOMPARE(ended.last().first().toBool(), true);
    const btv::BTVolume::Coverage &now = *v->volume()->coverage;
    QVERIFY(now.covers(iso));
    QVERIFY2(now.evicted > 0, qPrintable(w.logText().right(600)));
    QVERIFY(now.converted < both);
    QVERIFY(now.residentBytes <= budget);
  }
  QVERIFY(!v->volume()->coverage->covers(other)); // some of its bricks made room again
  QVERIFY2(w.logText().contains(QStringLiteral("least recently used")),
           qPrintable(w.logText().right(600)));
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering() &&
                               v->shownConfig().surfaces == v->config().surfaces,
                           kTimeout);
  QCOMPARE(v->readFrame(), before);

  // Two views of the volume, one at each isovalue: the conversion keeps both views' bricks
  // (rather than one view's isovalue evicting the other's surface, and the two converting in
  // turn without end). Together their 4³ bricks fit neither the GPU (1.5 times the larger set)
  // nor the brick budget, so the volume is converted afresh in 2³ bricks, which fit both: they
  // follow the surfaces more closely and touch fewer pages.
  w.setViewLayout(QStringLiteral("1x2"));
  ViewWidget *second = w.view(1);
  QTRY_VERIFY_WITH_TIMEOUT(!w.converter().busy(), kTimeout);
  ViewConfig c = second->config();
  c.surfaces[0].value = other;
  const int before2 = static_cast<int>(ended.count());
  w.applyConfig(1, c);
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == before2 + 1, kTimeout);
  QVERIFY2(ended.last().first().toBool(), qPrintable(w.logText().right(900)));
  QTest::qWait(500);
  QCOMPARE(static_cast<int>(ended.count()), before2 + 1); // nothing more converts
  const btv::BTVolume::Coverage &together = *v->volume()->coverage;
  QVERIFY(together.covers(first) && together.covers(other)); // each view keeps its surface
  QVERIFY2(together.brickSize < cov.brickSize, qPrintable(w.logText().right(900)));
  QVERIFY(together.residentBytes <= budget);
  QVERIFY(pagesOf(either) > budget); // in 4³ bricks they would not have fitted the budget either
  QCOMPARE(second->volume(), v->volume());
}

void MainWindowTest::largeScanShowsItsPreviewWhileConverting() {
  // A new scan converted on demand becomes the window's scan as soon as it is read and planned:
  // its views show its preview (named as the new scan, on placeholder volumes with no brick)
  // while the bricks convert, then the exact frame. Cancelled meanwhile, the new scan stays as
  // its preview, and the log says so; an isovalue change then converts its bricks.
  const QString input = QStringLiteral("sphere:64");
  const FilterChoice asked = kBSpline;
  const auto [scan, gpu] = onDemandSphere();
  QVERIFY2(gpu > 0, "sphere:64 fits whole or not at all");

  for (const bool cancel : {false, true}) {
    auto window = freshWindow();
    QVERIFY(window);
    MainWindow &w = *window;
    w.setGpuBudget(gpu);
    ViewWidget *v = w.view(0);
    QSignalSpy ended(&w, &MainWindow::conversionEnded);
    int previews = 0;
    bool namedTheNewScan = false, placeholder = false;
    // Connected after the window's own slot: runs once the window has taken the preview.
    connect(&w.converter(), &Converter::previewReady, &w, [&](const ConversionResult &) {
      ++previews;
      namedTheNewScan = w.scanName() == input && v->content().scanId == w.scanId() &&
                        v->content().scanName == input && ended.isEmpty();
      placeholder = v->volume() && v->volume()->coverage && v->volume()->coverage->converted == 0;
      if (cancel)
        w.converter().cancel();
    });
    openWith(w, input, asked, {Surface{12.0f}});
    QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
    QCOMPARE(previews, 1);
    QVERIFY(namedTheNewScan);
    QVERIFY(placeholder);
    const QString log = w.logText();
    QVERIFY2(log.contains(QStringLiteral("Showing the preview of ") + input), qPrintable(log));
    if (!cancel) {
      QCOMPARE(ended.first().first().toBool(), true);
      QVERIFY(log.indexOf(QStringLiteral("Showing the preview")) <
              log.indexOf(QStringLiteral("Converted with")));
      QVERIFY(v->volume()->coverage->converted > 0);
      QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering(), kTimeout);
      QCOMPARE(v->shownIdentity().scanName, input);
      continue;
    }
    QCOMPARE(ended.first().first().toBool(), false);
    QVERIFY2(log.contains(QStringLiteral("shows its preview")), qPrintable(log.right(600)));
    QCOMPARE(w.scanName(), input); // the new scan stays, as its preview
    QCOMPARE(v->volume()->coverage->converted, std::size_t{0});
    QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && v->showingProxy() && !v->rendering(), kTimeout);
    QCOMPARE(v->shownIdentity().scanId, w.scanId());
    QVERIFY(v->showingUnconvertedPreview()); // not "the exact image follows"
    // An isovalue change converts its bricks: the exact frame.
    ViewConfig c = v->config();
    c.surfaces[0].value = 12.5f;
    w.applyConfig(0, c);
    QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 2, kTimeout);
    QCOMPARE(ended.last().first().toBool(), true);
    QVERIFY(v->volume()->coverage->converted > 0);
    QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering() &&
                                 v->shownConfig().surfaces == v->config().surfaces,
                             kTimeout);
  }
}

void MainWindowTest::tooSmallGpuBudgetKeepsThePreviousScan() {
  // A GPU budget that nothing fits, whole or on demand: the message says so with the numbers
  // before any convolution, and the scan on screen stays, drawn.
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  w.openScan(ScanSource{QStringLiteral("sphere:24"), {}, {}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  QTRY_VERIFY_WITH_TIMEOUT(w.view(0)->hasFrame() && !w.view(0)->rendering(), kTimeout);
  const auto before = w.view(0)->volume();
  const std::uint64_t id = w.scanId();
  w.setGpuBudget(64u << 10); // 64 KiB
  QSignalSpy errors(&w, &MainWindow::errorShown);
  w.openScan(ScanSource{QStringLiteral("sphere:48"), {}, {}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 2, kTimeout);
  QCOMPARE(ended.last().first().toBool(), false);
  QCOMPARE(errors.count(), 1);
  const QString message = errors.first().first().toString();
  QVERIFY2(message.contains(QStringLiteral("even on demand")) &&
               message.contains(QStringLiteral("MiB")) && message.contains(QStringLiteral("48")),
           qPrintable(message));
  QVERIFY2(!w.logText().contains(QStringLiteral("Converting with")), qPrintable(w.logText()));
  QCOMPARE(w.scanId(), id);
  QCOMPARE(w.view(0)->volume(), before);
  QVERIFY(w.view(0)->hasFrame());
  QMessageBox *box = errorBox(&w); // the same words in the dialog
  QVERIFY(box && box->text().contains(QStringLiteral("even on demand")));
  box->accept();
}

void MainWindowTest::projectionLivesInTheCamera() {
  // The projection is kept once, in the camera: the panel's box and the menu set it, linked
  // views follow, a camera reset keeps it, and the screenshot's metadata names it.
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  w.setViewLayout(QStringLiteral("1x2"));
  w.setCamerasLinked(true);
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  w.openScan(ScanSource{QStringLiteral("sphere:24"), {}, {}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  auto *box = w.controlPanel()->findChild<QCheckBox *>(QStringLiteral("perspectiveCheck"));
  QVERIFY(box);
  QVERIFY(!w.view(0)->perspective());
  box->setChecked(true);
  QVERIFY(w.view(0)->perspective());
  QVERIFY(w.view(1)->perspective()); // linked
  QVERIFY(w.view(0)->camera().perspective);
  w.view(0)->resetCamera();
  QVERIFY(w.view(0)->perspective());
  QTRY_VERIFY_WITH_TIMEOUT(w.view(0)->hasFrame() && !w.view(0)->rendering() &&
                               w.view(0)->shownCamera().perspective,
                           kTimeout);
  std::map<QString, QString> meta;
  auto shot = w.renderScreenshot(QSize(64, 48), false, false, &meta);
  QVERIFY(shot);
  QVERIFY2(meta[QStringLiteral("Camera")].contains(QStringLiteral("projection=perspective")),
           qPrintable(meta[QStringLiteral("Camera")]));
  // Unlinked, the other view keeps its own.
  w.setCamerasLinked(false);
  w.setPerspective(false);
  QVERIFY(!w.view(0)->perspective());
  QVERIFY(w.view(1)->perspective());
  QVERIFY(!box->isChecked());
}

void MainWindowTest::memoryStaysWithinBudget() {
  // Eight scans opened one after another: the converted volumes stay within the cache's budget
  // (least recently used out), and what a scan held is really freed once another replaces it:
  // its samples and volumes are destroyed (no owner is left anywhere: cache, views, render
  // thread, converter) and the GPU holds only what the view shows. These are checked through
  // the objects themselves, not the process's resident size, which also counts the allocator's
  // and (under ThreadSanitizer) the sanitizer's own memory and differs between systems: that is
  // reported only.
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  const std::uint64_t budget = 48ull << 20;
  w.cache().setBudget(budget);
  const QStringList scans = {"sphere:56", "ml:49", "sphere:60", "ml:53",
                             "sphere:52", "ml:57", "sphere:64", "ml:45"};
  std::vector<std::weak_ptr<const btv::ScalarVolume>> samples;
  std::vector<std::weak_ptr<const btv::BTVolume>> volumes;
  std::uint64_t first = 0, peak = 0;
  for (int i = 0; i < scans.size(); ++i) {
    QVERIFY2(openAndWait(w, scans[i]), qPrintable(w.logText().right(600)));
    QTRY_VERIFY2_WITH_TIMEOUT(w.view(0)->shownIdentity().scanId == w.scanId() &&
                                  !w.view(0)->rendering(),
                              qPrintable(w.logText().right(600)), kTimeout);
    QVERIFY(w.cache().bytes() <=
            std::max<std::uint64_t>(budget, w.view(0)->volume()->weightBytes()));
    samples.push_back(w.scan());
    volumes.push_back(w.view(0)->volume());
    // Every earlier scan's samples and volume are gone (the render thread lets go of a volume
    // when the view's next frame shows another, which it has by now).
    for (int j = 0; j < i; ++j) {
      QTRY_VERIFY2_WITH_TIMEOUT(samples[j].expired(),
                                qPrintable(scans[j] + QStringLiteral("'s samples are still held")),
                                kReleaseTimeout);
      QTRY_VERIFY2_WITH_TIMEOUT(volumes[j].expired(),
                                qPrintable(scans[j] + QStringLiteral("'s volume is still held")),
                                kReleaseTimeout);
    }
    // The GPU holds the shown volume's upload alone.
    QTRY_COMPARE_WITH_TIMEOUT(w.renderWorker()->gpuBytes(), w.view(0)->gpuBytes(), kReleaseTimeout);
    QVERIFY(w.view(0)->gpuBytes() > 0);
    const std::uint64_t rss = residentBytes();
    if (i == 0)
      first = rss;
    peak = std::max(peak, rss);
    qInfo("%s: RSS %.0f MiB, cache %.0f MiB, GPU %.0f MiB", qPrintable(scans[i]), rss / 1048576.0,
          w.cache().bytes() / 1048576.0, w.renderWorker()->gpuBytes() / 1048576.0);
  }
  qInfo("resident size grew %.0f MiB beyond the first scan's over %lld scans (reported only)",
        (peak - first) / 1048576.0, static_cast<long long>(scans.size()));
}

void MainWindowTest::sharedScansInTurn() {
  // The issue's steps on real scans of ../shared/data, one after another in one window, with the
  // window's defaults (partition and precision planned against the GPU): each scan's first frame
  // is its own, no frame of another scan is ever drawn after it is named, and memory stays
  // bounded. Minutes on software GL, so only on request (scripts/measure-scans.sh).
  if (qEnvironmentVariableIsEmpty("BTV_SHARED_SCANS"))
    QSKIP("set BTV_SHARED_SCANS=1 to open the shared data's real scans in turn (minutes on "
          "software GL; scripts/measure-scans.sh)");
  const QString shared = QStringLiteral(BTV_SOURCE_DIR "/../shared/data");
  if (!QFileInfo::exists(shared))
    QSKIP("../shared/data is absent: no real scans to open");
  struct Step {
    const char *path, *series;
  };
  const Step steps[] = {{"fnndsc-mr-head-memprage", "1"},
                        {"ct-head-phantom-philips-dcmqa", "1"},
                        {"stanford-CThead/CThead.nhdr", ""},
                        {"mr-head-t1-sag-HFS-dcmqa", "1"},
                        {"mr-head-t1-sag-HFP-dcmqa", "1"},
                        {"ct-head-ge-tilt-dcmqa", "1"},
                        {"fnndsc-pet-wb", "1"},
                        {"lidc-0314-chest-ct-every5th", "1"}};
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  ViewWidget *v = w.view(0);
  {
    // The workstation's own default filter (face-centred), not the suite's fast one: the plan
    // must fall back where it does not fit.
    ViewConfig c = v->config();
    c.choice = FilterChoice{};
    w.applyConfig(0, c);
  }
  int wrong = 0;
  QElapsedTimer clock;
  qint64 firstImage = -1; // the first frame of the scan being opened, preview or exact
  std::uint64_t previous = 0;
  auto watch = connect(v, &ViewWidget::frameRendered, v, [&](ViewWidget *) {
    wrong += v->shownIdentity().scanId != w.scanId();
    if (firstImage < 0 && w.scanId() != previous && v->shownIdentity().scanId == w.scanId())
      firstImage = clock.elapsed();
  });
  std::uint64_t first = 0, peak = 0, largest = 0;
  for (const Step &step : steps) {
    const QString path = shared + QLatin1Char('/') + QLatin1String(step.path);
    if (!QFileInfo::exists(path))
      QSKIP(qPrintable(QStringLiteral("%1 is absent").arg(path)));
    ScanSource source{path, {}, {}};
    source.load.series = step.series;
    QSignalSpy ended(&w, &MainWindow::conversionEnded);
    previous = w.scanId();
    clock.start();
    firstImage = -1;
    w.openScan(source);
    QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, 3 * kTimeout);
    QVERIFY2(ended.first().first().toBool(), qPrintable(w.logText().right(600)));
    const qint64 converted = clock.elapsed();
    QTRY_VERIFY_WITH_TIMEOUT(v->shownIdentity().scanId == w.scanId() && !v->rendering(),
                             3 * kTimeout);
    const qint64 shown = clock.elapsed();
    QVERIFY(w.scanId() != previous);
    QCOMPARE(v->shownIdentity().scanName, w.scanName());
    const std::uint64_t rss = residentBytes();
    const btv::BTVolume &vol = *v->volume();
    largest = std::max(largest, vol.weightBytes() + w.scan()->sampleCount() * sizeof(float));
    if (first == 0)
      first = rss;
    peak = std::max(peak, rss);
    const auto &d = w.scan()->dims;
    qInfo("%s: %dx%dx%d, %s %s, %.0f MiB of weights; converted after %lld ms, first image "
          "after %lld ms, exact frame after %lld ms (it took %.0f ms; %s on screen); RSS %.0f "
          "MiB",
          step.path, d[0], d[1], d[2], btv::toString(vol.partitionKind()).data(),
          vol.precision() == btv::Precision::Float16 ? "fp16" : "fp32",
          vol.weightBytes() / 1048576.0, static_cast<long long>(converted),
          static_cast<long long>(firstImage), static_cast<long long>(shown), v->fullFrameMs(),
          v->showingProxy() ? "preview" : "exact", rss / 1048576.0);
    // A two-second drag, as a hand turns the head: the frames shown while it lasts (previews on
    // a slow view) and the exact frame after the release.
    const int framesBefore = v->stats().frames, proxiesBefore = v->stats().proxies;
    const QPoint centre = v->rect().center();
    QTest::mousePress(v, Qt::LeftButton, {}, centre);
    QElapsedTimer drag;
    drag.start();
    for (int i = 1; drag.elapsed() < 2000; ++i) {
      const QPointF at(centre + QPoint((i % 40) * 3, (i % 20) - 10));
      QMouseEvent move(QEvent::MouseMove, at, v->mapToGlobal(at), Qt::NoButton, Qt::LeftButton,
                       Qt::NoModifier);
      QApplication::sendEvent(v, &move);
      QTest::qWait(40);
    }
    const qint64 dragMs = drag.elapsed();
    const int dragFrames = v->stats().frames - framesBefore;
    const int dragPreviews = v->stats().proxies - proxiesBefore;
    QTest::mouseRelease(v, Qt::LeftButton, {}, centre);
    QElapsedTimer settle;
    settle.start();
    QTRY_VERIFY_WITH_TIMEOUT(!v->rendering() && !v->showingProxy() && v->frameScale() == 1.0,
                             3 * kTimeout);
    QVERIFY(dragFrames > 0);
    qInfo("%s: drag of %lld ms showed %d frames (%.1f per second, %d of them previews); exact "
          "frame %lld ms after the release",
          step.path, static_cast<long long>(dragMs), dragFrames, 1000.0 * dragFrames / dragMs,
          dragPreviews, static_cast<long long>(settle.elapsed()));
  }
  disconnect(watch);
  QCOMPARE(wrong, 0);
  const std::uint64_t allowed = w.cache().budget() + 2 * largest + (64ull << 20);
  qInfo("RSS: first %.0f MiB, peak %.0f MiB over %zu scans (allowed growth %.0f MiB)",
        first / 1048576.0, peak / 1048576.0, std::size(steps), allowed / 1048576.0);
  QVERIFY(peak - first <= allowed);
}

void MainWindowTest::fullChestCtOnDemand() {
  // The whole chest CT of ../shared/data (512×512×275) in the window with its defaults: it is
  // converted on demand for skin and bone, drawn exactly, and moving the bone isovalue converts
  // the new bricks only. Minutes on software GL, so only on request (scripts/measure-scans.sh).
  if (qEnvironmentVariableIsEmpty("BTV_SHARED_SCANS"))
    QSKIP("set BTV_SHARED_SCANS=1 to open the whole chest CT (minutes on software GL; "
          "scripts/measure-scans.sh)");
  const QString path = QStringLiteral(BTV_SOURCE_DIR "/../shared/data/lidc-0314-chest-ct-full");
  if (!QFileInfo::exists(path))
    QSKIP("../shared/data/lidc-0314-chest-ct-full is absent");
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  // BTV_STREAM_BRICKS=1 or 0 measures with streaming on or off (default: the window's own).
  if (qEnvironmentVariableIsSet("BTV_STREAM_BRICKS"))
    w.setStreamBricks(qEnvironmentVariableIntValue("BTV_STREAM_BRICKS") != 0);
  ViewWidget *v = w.view(0);
  {
    ViewConfig c = v->config();
    c.choice = FilterChoice{}; // the workstation's default (face-centred)
    w.applyConfig(0, c);
  }
  QElapsedTimer clock;
  qint64 firstImage = -1, firstExact = -1, exact = -1;
  auto watch = connect(v, &ViewWidget::frameRendered, v, [&](ViewWidget *) {
    if (v->shownIdentity().scanId != w.scanId() || !v->hasFrame())
      return;
    if (firstImage < 0)
      firstImage = clock.elapsed();
    if (firstExact < 0 && !v->showingProxy()) // the exact frame, partly drawn
      firstExact = clock.elapsed();
    if (exact < 0 && !v->showingProxy() && v->shownRefined() == 1.0)
      exact = clock.elapsed();
  });
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  clock.start();
  w.openPath(path);
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, 5 * kTimeout);
  QVERIFY2(ended.first().first().toBool(), qPrintable(w.logText().right(800)));
  const qint64 converted = clock.elapsed();
  QVERIFY(v->volume() && v->volume()->coverage);
  QTRY_VERIFY_WITH_TIMEOUT(exact >= 0 && !v->rendering(), 10 * kTimeout);
  const std::size_t bricks = v->volume()->coverage->converted,
                    total = v->volume()->coverage->present->size();
  qInfo("chest: %s; converted at %lld ms (%zu of %zu bricks), first image %lld ms, first "
        "partial exact %lld ms, exact %lld ms (%d partial frames), GPU %.0f MiB, RSS %.0f MiB",
        qPrintable(v->content().choice.id()), static_cast<long long>(converted), bricks, total,
        static_cast<long long>(firstImage), static_cast<long long>(firstExact),
        static_cast<long long>(exact), v->stats().partials,
        static_cast<double>(w.renderWorker()->gpuBytes()) / 1048576.0,
        static_cast<double>(residentBytes()) / 1048576.0);
  // Bone 300 -> 400: its bricks are converted, the others kept.
  ViewConfig c = v->config();
  std::size_t bone = 0;
  for (std::size_t i = 0; i < c.surfaces.size(); ++i)
    if (c.surfaces[i].visible && c.surfaces[i].value > c.surfaces[bone].value)
      bone = i;
  const float to = c.surfaces[bone].value + 100.0f;
  c.surfaces[bone].value = to;
  exact = -1;
  firstExact = -1;
  firstImage = -1;
  clock.start();
  w.applyConfig(0, c);
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 2, 5 * kTimeout);
  QVERIFY2(ended.last().first().toBool(), qPrintable(w.logText().right(800)));
  const qint64 reconverted = clock.elapsed();
  QVERIFY(v->volume()->coverage->covers(to));
  QTRY_VERIFY_WITH_TIMEOUT(exact >= 0 && !v->rendering() &&
                               v->shownConfig().surfaces == v->config().surfaces,
                           10 * kTimeout);
  qInfo("chest: bone to %g: bricks %zu -> %zu, converted at %lld ms, preview %lld ms, first "
        "partial exact %lld ms, exact %lld ms, GPU %.0f MiB, RSS %.0f MiB",
        static_cast<double>(to), bricks, v->volume()->coverage->converted,
        static_cast<long long>(reconverted), static_cast<long long>(firstImage),
        static_cast<long long>(firstExact), static_cast<long long>(exact),
        static_cast<double>(w.renderWorker()->gpuBytes()) / 1048576.0,
        static_cast<double>(residentBytes()) / 1048576.0);
  disconnect(watch);
}

void MainWindowTest::importWarningsInTheStatusBar() {
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  // A series with a missing slice (positions 0, 2, 4, 8, 10 mm) is resampled, with a warning.
  QTemporaryDir dir;
  btv::test::SeriesSpec ct;
  ct.slices = 5;
  ct.positions = {{0, 0, 0}, {0, 0, 2}, {0, 0, 4}, {0, 0, 8}, {0, 0, 10}};
  QVERIFY(!btv::test::writeSeries(dir.path().toStdString(), ct).empty());
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  w.openPath(dir.path());
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  QCOMPARE(ended.first().first().toBool(), true);
  auto *label = w.findChild<QLabel *>(QStringLiteral("warningLabel"));
  QVERIFY(label);
  QVERIFY(label->isVisible());
  QVERIFY(!label->text().isEmpty());
  QVERIFY(!label->toolTip().isEmpty());
  // A temporary note in the status bar does not hide the warning.
  w.statusBar()->showMessage(QStringLiteral("a note"), 10000);
  QVERIFY(label->isVisible());
  w.statusBar()->clearMessage();
  QVERIFY(w.logText().contains(QStringLiteral("Warning:")));
  // A scan without warnings clears it.
  w.openScan(ScanSource{QStringLiteral("sphere:24"), {}, {}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 2, kTimeout);
  QVERIFY(!label->isVisible());
}

void MainWindowTest::aboutNamesTheVersions() {
  // Help > User Guide (F1): the guide built into the program.
  QAction *guide = nullptr;
  for (QAction *act : m_window->findChildren<QAction *>())
    if (act->shortcut() == QKeySequence(QKeySequence::HelpContents))
      guide = act;
  QVERIFY(guide);
  guide->trigger();
  QDialog *dialog = m_window->findChild<QDialog *>(QStringLiteral("userGuide"));
  QVERIFY(dialog && dialog->isVisible());
  auto *browser = dialog->findChild<QTextBrowser *>();
  QVERIFY(browser && browser->toPlainText().contains(QStringLiteral("Opening a scan")));
  dialog->close();
  // Software OpenGL is said once, with what it means for speed.
  const QString gl = m_window->renderWorker()->glDescription();
  if (gl.contains(QStringLiteral("llvmpipe")))
    QCOMPARE(m_window->logText().count(QStringLiteral("OpenGL is software rendering")), 1);
  const QString text = AboutDialog::versions(m_window->renderWorker()->glDescription());
  QVERIFY(text.contains(QStringLiteral("Qt ") + QString::fromLatin1(qVersion())));
  QVERIFY(text.contains(QStringLiteral("VTK 9")));
  QVERIFY(text.contains(QStringLiteral("DCMTK 3.6")));
  QVERIFY(!m_window->renderWorker()->glDescription().isEmpty());
  QVERIFY(text.contains(m_window->renderWorker()->glDescription()));
}

void MainWindowTest::batchScreenshot() {
  // Batch mode needs no display: run it without DISPLAY at all.
  QTemporaryDir dir;
  const QString out = dir.filePath(QStringLiteral("batch.png"));
  QProcess p;
  const QProcessEnvironment env = headlessEnvironment();
  p.setProcessEnvironment(env);
  p.start(QStringLiteral(BTVIEW_EXE),
          {QStringLiteral("--screenshot"), out, QStringLiteral("--size"), QStringLiteral("192x160"),
           QStringLiteral("--layout"), QStringLiteral("1x2"), QStringLiteral("--filters"),
           QStringLiteral("bspline:freudenthal,mc"), QStringLiteral("--iso"),
           QStringLiteral("700:skin")});
  QVERIFY(p.waitForFinished(kTimeout));
  QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
  QImage img(out);
  QCOMPARE(img.size(), QSize(192, 160));
  QCOMPARE(img.text(QStringLiteral("Layout")), QStringLiteral("1x2"));
  QCOMPARE(img.text(QStringLiteral("Filters")),
           QStringLiteral("bspline:freudenthal:c0,marching-cubes"));
  QVERIFY(img.text(QStringLiteral("Isovalues")).startsWith(QStringLiteral("700:")));
  QCOMPARE(img.text(QStringLiteral("Scan")), SampleScan::displayName());
  // Both halves show the head: the BT volume's surface and VTK's marching cubes.
  QVERIFY(content(img.copy(0, 0, 96, 160)).first > 0.1);
  QVERIFY(content(img.copy(96, 0, 96, 160)).first > 0.1);

  // Bad arguments: status 2 and a message.
  QProcess bad;
  bad.setProcessEnvironment(env);
  bad.start(QStringLiteral(BTVIEW_EXE),
            {QStringLiteral("--screenshot"), out, QStringLiteral("--size"), QStringLiteral("0x0")});
  QVERIFY(bad.waitForFinished(kTimeout));
  QCOMPARE(bad.exitCode(), 2);
  QVERIFY(bad.readAllStandardError().contains("--size"));
}

void MainWindowTest::batchMatchesBtvolRender() {
  // The same request through btview's batch mode and `btvol render`: both convert through
  // btv::Pipeline, hold the view in a btv::ViewState and describe it with btv::Compositor, so
  // the pixels and the PNG text agree; without --iso both draw the same preset, skin over bone.
  QString why;
  const QString scan = SampleScan::path(&why);
  QVERIFY2(!scan.isEmpty(), qPrintable(why));
  QTemporaryDir dir;
  const QString fromBatch = dir.filePath(QStringLiteral("batch.png")),
                fromBtvol = dir.filePath(QStringLiteral("btvol.png"));
  const QProcessEnvironment env = headlessEnvironment();
  auto run = [&](const QString &exe, const QStringList &args) {
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(exe, args);
    if (!p.waitForFinished(kTimeout) || p.exitCode() != 0)
      return QString::fromLocal8Bit(p.readAllStandardError());
    return QString();
  };
  for (const QStringList &isos :
       {QStringList{QStringLiteral("--iso"), QStringLiteral("700:skin")}, QStringList{}}) {
    const QStringList common =
        QStringList{QStringLiteral("--size"), QStringLiteral("128x112"),   QStringLiteral("--view"),
                    QStringLiteral("left"),   QStringLiteral("--azimuth"), QStringLiteral("20")} +
        isos;
    QString error =
        run(QStringLiteral(BTVIEW_EXE),
            QStringList{scan, QStringLiteral("--screenshot"), fromBatch, QStringLiteral("--filter"),
                        QStringLiteral("bspline:freudenthal:c0"), QStringLiteral("--no-overlay")} +
                common);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    error = run(QStringLiteral(BTVOL_EXE),
                QStringList{QStringLiteral("render"), scan, QStringLiteral("-o"), fromBtvol,
                            QStringLiteral("--filter"), QStringLiteral("bspline"),
                            QStringLiteral("--partition"), QStringLiteral("freudenthal"),
                            QStringLiteral("--continuity"), QStringLiteral("c0")} +
                    common);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    const QImage a = QImage(fromBatch).convertToFormat(QImage::Format_RGBA8888),
                 b = QImage(fromBtvol).convertToFormat(QImage::Format_RGBA8888);
    QCOMPARE(a.size(), QSize(128, 112));
    QCOMPARE(b.size(), a.size());
    QVERIFY(content(a).first > 0.05); // the head is in the picture
    int differing = 0;
    for (int y = 0; y < a.height(); ++y)
      for (int x = 0; x < a.width(); ++x)
        differing += a.pixel(x, y) != b.pixel(x, y) ? 1 : 0;
    QVERIFY2(differing == 0, qPrintable(QStringLiteral("%1 pixels differ").arg(differing)));
    for (const char *key : {"Scan", "Filter", "Partition", "Continuity", "Isovalues", "Shading",
                            "Camera", "Software"}) {
      const QString k = QString::fromLatin1(key);
      QVERIFY2(!a.text(k).isEmpty(), key);
      QCOMPARE(b.text(k), a.text(k));
    }
    if (isos.isEmpty())
      QCOMPARE(a.text(QStringLiteral("Isovalues")).count(QLatin1Char(':')), 4); // two surfaces
  }
}

void MainWindowTest::init() {
  ++m_functionsRun;
  pinTheGpuBackend();
}

void MainWindowTest::cleanupTestCase() {
  m_window->close();
  m_window.reset();
  // What the settings hold is what the whole session of test functions left (the files it
  // opened, its layout and filters): checked only when all of them ran.
  int functions = 0;
  for (int i = metaObject()->methodOffset(); i < metaObject()->methodCount(); ++i) {
    const QMetaMethod m = metaObject()->method(i);
    const QByteArray name = m.name();
    functions += m.methodType() == QMetaMethod::Slot && m.parameterCount() == 0 &&
                 name != "initTestCase" && name != "cleanupTestCase" && name != "init";
  }
  if (m_functionsRun < functions) {
    qInfo("%d of %d test functions ran: the settings they leave are not checked", m_functionsRun,
          functions);
    return;
  }
  // Settings persist: recent files (newest first), layout and the preferred filter.
  QSettings settings;
  const QStringList recent = settings.value(QStringLiteral("recentFiles")).toStringList();
  // The raw ball, the DICOM folder, then the head; the broken file is not kept.
  QCOMPARE(recent.size(), 3);
  QVERIFY(recent.first().endsWith(QStringLiteral("ball.raw")));
  QVERIFY(!recent.contains(QStringLiteral(":sample")));
  QVERIFY(recent.last().endsWith(QStringLiteral("quarter-lps.nhdr")));
  QCOMPARE(settings.value(QStringLiteral("layout")).toString(), QStringLiteral("2x2"));
  QCOMPARE(settings.value(QStringLiteral("filter")).toString(),
           QStringLiteral("bspline:freudenthal:c0"));
  // Each view of the comparison layout keeps its own filter.
  QCOMPARE(settings.value(QStringLiteral("views/1/filter")).toString(),
           QStringLiteral("catmull-rom:freudenthal:c0"));
  QCOMPARE(settings.value(QStringLiteral("views/3/marchingCubes")).toBool(), false);
  {
    // A new window restores the layout and the views' filters.
    MainWindow again;
    QCOMPARE(again.viewLayout().id, QStringLiteral("2x2"));
    QVERIFY(again.view(0)->config().choice == kBSpline);
    QVERIFY(again.view(1)->config().choice == kCatmullRom);
    QVERIFY(again.view(2)->config().choice == kBSpline);
  }
  QVERIFY(QThreadPool::globalInstance()->waitForDone(10000));
  QCOMPARE(QThreadPool::globalInstance()->activeThreadCount(), 0);
}

} // namespace btview

namespace btview {

void MainWindowTest::editMenuUndoesThePanelsEdits() {
  // An isovalue edited in the panel, then a lighting change: Edit > Undo (Ctrl+Z) takes them
  // back one by one, the view and the panel show each state, and Redo (Ctrl+Shift+Z) brings
  // them back. The actions name what they undo.
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  openWith(w, QStringLiteral("sphere:24"), kBSpline, {Surface{12.0f}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  auto *undo = w.findChild<QAction *>(QStringLiteral("undoAction"));
  auto *redo = w.findChild<QAction *>(QStringLiteral("redoAction"));
  QVERIFY(undo && redo);
  QVERIFY(!undo->isEnabled() && !redo->isEnabled());
  const ViewConfig original = w.view(0)->config();

  ViewConfig iso = original;
  iso.surfaces[0].value = 9.0f;
  emit w.controlPanel()->configEdited(iso);
  QCOMPARE(w.view(0)->config().surfaces[0].value, 9.0f);
  QVERIFY(undo->isEnabled());
  QVERIFY2(undo->text().contains(QStringLiteral("isovalue")), qPrintable(undo->text()));
  ViewConfig lit = w.view(0)->config();
  lit.phong = !lit.phong;
  emit w.controlPanel()->configEdited(lit);
  QCOMPARE(w.view(0)->config().phong, lit.phong);

  w.activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(&w));
  QTest::keySequence(&w, QKeySequence::Undo);
  QCOMPARE(w.view(0)->config().phong, original.phong);
  QCOMPARE(w.controlPanel()->config().phong, original.phong);
  QCOMPARE(w.view(0)->config().surfaces[0].value, 9.0f);
  undo->trigger();
  QCOMPARE(w.view(0)->config(), original);
  QCOMPARE(w.controlPanel()->config().surfaces[0].value, original.surfaces[0].value);
  QVERIFY(!undo->isEnabled() && redo->isEnabled());
  QTRY_VERIFY_WITH_TIMEOUT(!w.converter().busy(), kTimeout);

  redo->trigger();
  redo->trigger();
  QCOMPARE(w.view(0)->config().surfaces[0].value, 9.0f);
  QCOMPARE(w.view(0)->config().phong, lit.phong);
  QVERIFY(!redo->isEnabled());
  // The view draws what it names after the edits.
  QTRY_VERIFY_WITH_TIMEOUT(w.view(0)->hasFrame() && !w.view(0)->rendering() &&
                               w.view(0)->shownConfig() == w.view(0)->config(),
                           kTimeout);
}

} // namespace btview

namespace btview {

void MainWindowTest::assumedOrientationIsMarkedAndCanBeChanged() {
  // A NRRD whose space is not anatomical ("3D-left-handed"): its volume says that its
  // orientation is a guess, the import warning names the file, and View > Orientation of Scans
  // Without One opens it again with its z axis flipped. A scan that gives its orientation is
  // left alone.
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  w.openPath(QStringLiteral(BTV_SOURCE_DIR "/tests/data/vtk-headsq/quarter.nhdr"));
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  QVERIFY(ended.last().first().toBool());
  QVERIFY(w.view(0)->volume());
  QVERIFY(w.view(0)->volume()->placement.assumed);
  QVERIFY(w.scan()->placement.assumed);
  auto *label = w.findChild<QLabel *>(QStringLiteral("warningLabel"));
  QVERIFY(label && label->isVisible());
  QVERIFY2(label->toolTip().contains(QStringLiteral("quarter.nhdr gives no patient orientation")),
           qPrintable(label->toolTip()));
  QCOMPARE(w.scan()->placement.direction(2, 2), 1.0);
  const QString name = w.scanName();

  w.setAssumedOrientation(QStringLiteral("LPI"));
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 2, kTimeout);
  QVERIFY(ended.last().first().toBool());
  QCOMPARE(w.scan()->placement.direction(2, 2), -1.0);
  QCOMPARE(w.view(0)->volume()->placement.direction(2, 2), -1.0);
  QVERIFY(w.view(0)->volume()->placement.assumed);
  QCOMPARE(w.scanName(), name);
  // Bad letters: an error, nothing reopened.
  QSignalSpy errors(&w, &MainWindow::errorShown);
  w.setAssumedOrientation(QStringLiteral("LPL"));
  QCOMPARE(errors.count(), 1);
  QVERIFY(!w.converter().busy());

  // A scan that gives its orientation: the setting does not touch it.
  w.openPath(QStringLiteral(BTV_SOURCE_DIR "/tests/data/vtk-headsq/quarter-lps.nhdr"));
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 3, kTimeout);
  QVERIFY(!w.scan()->placement.assumed);
  QCOMPARE(w.scan()->placement.direction(2, 2), -1.0); // its own: z from superior to inferior
  w.setAssumedOrientation(QStringLiteral("LPS"));
  QVERIFY(!w.converter().busy());
  // Back to the default for the next tests.
  QVERIFY(w.model().assumedOrientation().empty());
}

} // namespace btview

namespace btview {

namespace {
void sendMouse(QWidget *w, QEvent::Type type, QPointF pos, Qt::MouseButton button,
               Qt::MouseButtons buttons) {
  QMouseEvent e(type, pos, w->mapToGlobal(pos), button, buttons, Qt::NoModifier);
  QCoreApplication::sendEvent(w, &e);
}
} // namespace

void MainWindowTest::mprLayoutLinksTheSlicesAndTheCursor() {
  // The MPR layout: axial, sagittal and coronal slices beside the 3D view, each with the exact
  // contours of the isosurface. A click on the 3D surface moves the cursor there and every
  // slice to the slices through it; a click on a slice moves the cursor within its plane and
  // the other slices follow; the keys scroll; a right drag sets the window, and Edit > Undo
  // takes it back.
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  openWith(w, QStringLiteral("sphere:40"), kBSpline, {Surface{12.0f}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  w.setViewLayout(QStringLiteral("mpr"));
  QCOMPARE(w.viewLayout().id, QStringLiteral("mpr"));
  SliceWidget *axial = w.sliceView(btv::SliceAxis::Axial);
  SliceWidget *coronal = w.sliceView(btv::SliceAxis::Coronal);
  SliceWidget *sagittal = w.sliceView(btv::SliceAxis::Sagittal);
  for (SliceWidget *s : {axial, coronal, sagittal})
    QVERIFY(s->isVisible());
  QVERIFY(w.view(0)->isVisible());
  QVERIFY(!w.view(1)->isVisible());
  QTRY_VERIFY_WITH_TIMEOUT(axial->frames() > 0 && !axial->rendering() && coronal->frames() > 0 &&
                               !coronal->rendering() && sagittal->frames() > 0 &&
                               !sagittal->rendering(),
                           kTimeout);
  for (SliceWidget *s : {axial, coronal, sagittal})
    QVERIFY2(s->frame().contourSegments > 20, s->objectName().toLatin1().constData());
  const btv::ScalarVolume &scan = *w.scan();
  const auto through = [&](btv::SliceAxis a, const Eigen::Vector3d &p) {
    return btv::SliceGeometry::through(scan.dims, scan.placement, a, p).index;
  };

  // A click on the sphere in 3D: the cursor on the surface, the slices through it.
  ViewWidget *v = w.view(0);
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering(), kTimeout);
  QTest::mouseClick(v, Qt::LeftButton, Qt::NoModifier, QPoint(v->width() / 2 + 5, v->height() / 2));
  QTRY_VERIFY_WITH_TIMEOUT(w.cursorPoint().has_value(), kTimeout);
  Eigen::Vector3d c = *w.cursorPoint();
  for (btv::SliceAxis a :
       {btv::SliceAxis::Axial, btv::SliceAxis::Coronal, btv::SliceAxis::Sagittal})
    QCOMPARE(w.model().slice(w.sliceView(a)->view()).index, through(a, c));
  QVERIFY(w.findChild<QLabel *>(QStringLiteral("cursorLabel"))
              ->text()
              .contains(QStringLiteral("voxel")));

  // A click on the axial slice: the cursor there, in its plane; the others follow.
  QTRY_VERIFY_WITH_TIMEOUT(!axial->rendering(), kTimeout);
  const QPointF at(axial->width() * 0.4, axial->height() * 0.6);
  const std::optional<Eigen::Vector3d> expected = axial->patientAt(at);
  QVERIFY(expected);
  QTest::mouseClick(axial, Qt::LeftButton, Qt::NoModifier, at.toPoint());
  c = *w.cursorPoint();
  QVERIFY((c - *axial->patientAt(at.toPoint())).norm() < 1e-9);
  const int axialIndex = w.model().slice(w.sliceView(btv::SliceAxis::Axial)->view()).index;
  QCOMPARE(axialIndex, through(btv::SliceAxis::Axial, c));
  QCOMPARE(w.model().slice(w.sliceView(btv::SliceAxis::Coronal)->view()).index,
           through(btv::SliceAxis::Coronal, c));
  QCOMPARE(w.model().slice(w.sliceView(btv::SliceAxis::Sagittal)->view()).index,
           through(btv::SliceAxis::Sagittal, c));
  const std::optional<QPointF> back = coronal->viewPoint(c);
  QVERIFY(back);
  // The 3D view draws the three slices' planes, each through the cursor's slice.
  {
    const std::vector<PlaneOutline> &planes = w.view(0)->slicePlanes();
    QCOMPARE(planes.size(), std::size_t{3});
    for (const PlaneOutline &o : planes) {
      const btv::SliceGeometry g =
          btv::SliceGeometry::through(scan.dims, scan.placement, o.axis, c);
      for (const Eigen::Vector3d &corner : o.corners)
        QVERIFY(std::abs(g.normal.dot(corner) - g.position()) < 1e-6);
    }
  }

  // Keys scroll the slice under focus.
  axial->setFocus();
  QTest::keyClick(axial, Qt::Key_Up);
  QCOMPARE(w.model().slice(w.sliceView(btv::SliceAxis::Axial)->view()).index, axialIndex + 1);
  QTest::keyClick(axial, Qt::Key_Home);
  QCOMPARE(w.model().slice(w.sliceView(btv::SliceAxis::Axial)->view()).index, 0);

  // A right drag sets the window of all three; one undo step takes it back.
  const btv::Window before = w.model().window();
  const QPointF p0(axial->width() / 2.0, axial->height() / 2.0);
  sendMouse(axial, QEvent::MouseButtonPress, p0, Qt::RightButton, Qt::RightButton);
  sendMouse(axial, QEvent::MouseMove, p0 + QPointF(40, -20), Qt::NoButton, Qt::RightButton);
  sendMouse(axial, QEvent::MouseButtonRelease, p0 + QPointF(40, -20), Qt::RightButton,
            Qt::NoButton);
  const btv::Window after = w.model().window();
  QVERIFY(after.width > before.width);
  QVERIFY(after.level > before.level);
  QVERIFY(w.model().undoStack().canUndo());
  w.model().undoStack().undo();
  QCOMPARE(w.model().window().width, before.width);
  QCOMPARE(w.model().window().level, before.level);
  QTRY_VERIFY_WITH_TIMEOUT(!axial->rendering(), kTimeout);

  // The window's screenshot of the whole layout holds the slices too: each in its quarter with
  // its frame's colour, the 3D view in the fourth, and the text names them and the window.
  {
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("mpr.png"));
    QString error;
    QVERIFY2(w.saveScreenshot(png, QSize(256, 256), true, false, &error), qPrintable(error));
    const QImage shot(png);
    QCOMPARE(shot.size(), QSize(256, 256));
    QCOMPARE(shot.text(QStringLiteral("Layout")), QStringLiteral("mpr"));
    const auto named = [&](btv::SliceAxis a) {
      const btv::SliceGeometry g = sliceGeometry(scan, w.model().slice(w.sliceView(a)->view()));
      return QStringLiteral("%1 %2/%3")
          .arg(QString::fromLatin1(btv::sliceAxisName(a)))
          .arg(g.index)
          .arg(g.count);
    };
    QCOMPARE(shot.text(QStringLiteral("Slices")),
             QStringList({named(btv::SliceAxis::Axial), named(btv::SliceAxis::Sagittal),
                          named(btv::SliceAxis::Coronal)})
                 .join(QStringLiteral(", ")));
    const auto near = [](QColor a, QColor b) {
      return std::abs(a.red() - b.red()) < 30 && std::abs(a.green() - b.green()) < 30 &&
             std::abs(a.blue() - b.blue()) < 30;
    };
    QVERIFY(near(shot.pixelColor(64, 1), sliceColor(btv::SliceAxis::Axial)));
    QVERIFY(near(shot.pixelColor(64, 129), sliceColor(btv::SliceAxis::Sagittal)));
    QVERIFY(near(shot.pixelColor(192, 129), sliceColor(btv::SliceAxis::Coronal)));
    QVERIFY(content(shot.copy(128, 0, 128, 128)).first > 0.05);
  }

  // Back to one view: the slices go, and their planes with them.
  w.setViewLayout(QStringLiteral("1"));
  QCOMPARE(w.viewLayout().id, QStringLiteral("1"));
  QVERIFY(!axial->isVisible());
  QVERIFY(w.view(0)->isVisible());
  QVERIFY(w.view(0)->slicePlanes().empty());
}

} // namespace btview

namespace btview {

void MainWindowTest::sliceDragsTheCropBoxEdge() {
  // A crop box shows on the slices as its section, dashed; a left drag on its right edge in the
  // axial slice moves the box's face there to the patient point under the pointer (the cursor
  // stays), every shown view's clipping follows, and one undo step takes the drag back.
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  openWith(w, QStringLiteral("sphere:40"), kBSpline, {Surface{12.0f}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  w.setViewLayout(QStringLiteral("mpr"));
  const btv::ScalarVolume &scan = *w.scan();
  const auto [lo, hi] = btv::patientBounds(scan.dims, scan.placement);
  btv::Clipping clip;
  const Eigen::Vector3d blo = lo + 0.25 * (hi - lo), bhi = hi - 0.25 * (hi - lo);
  clip.box = {blo, bhi};
  w.setClipping(clip);
  QCOMPARE(w.model().clipping(), clip);
  const int stepsBefore = w.model().undoStack().count();
  SliceWidget *axial = w.sliceView(btv::SliceAxis::Axial);
  QTRY_VERIFY_WITH_TIMEOUT(axial->frames() > 0 && !axial->rendering(), kTimeout);
  // The box's section is drawn in its colour on the slice's middle.
  const btv::SliceGeometry g = axial->frame().geometry;
  const std::vector<CropEdge> edges = cropBoxEdges(*clip.box, g);
  QCOMPARE(edges.size(), std::size_t{4});
  // The edge on the box's high x face (the patient's left: the slice's right).
  const auto edge = std::find_if(edges.begin(), edges.end(),
                                 [](const CropEdge &e) { return e.axis == 0 && e.high; });
  QVERIFY(edge != edges.end());
  const std::optional<QPointF> at = axial->viewPoint(0.5 * (edge->a + edge->b));
  QVERIFY(at);
  QVERIFY(axial->cropEdgeAt(*at));
  const QImage shown = axial->frame().image;
  const QPointF px = *at * axial->devicePixelRatioF();
  const QColor c = shown.pixelColor(static_cast<int>(std::lround(px.x())),
                                    static_cast<int>(std::lround(px.y())));
  QVERIFY2(std::abs(c.red() - cropBoxColor().red()) < 40 &&
               std::abs(c.blue() - cropBoxColor().blue()) < 40,
           qPrintable(c.name()));
  const std::optional<Eigen::Vector3d> cursorBefore = w.cursorPoint();
  // The drag, 20 pixels towards the slice's right edge.
  const QPointF to = *at + QPointF(20.0, 0.0);
  sendMouse(axial, QEvent::MouseButtonPress, *at, Qt::LeftButton, Qt::LeftButton);
  sendMouse(axial, QEvent::MouseMove, *at + QPointF(10.0, 0.0), Qt::NoButton, Qt::LeftButton);
  sendMouse(axial, QEvent::MouseMove, to, Qt::NoButton, Qt::LeftButton);
  sendMouse(axial, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
  const btv::Clipping after = w.model().clipping();
  QVERIFY(after.box);
  QVERIFY(std::abs(after.box->second.x() - axial->patientAt(to)->x()) < 1e-9);
  QVERIFY(after.box->second.x() > bhi.x() + 1.0);
  QCOMPARE(after.box->first, blo);
  QCOMPARE(w.view(0)->config().clipping, after);
  QVERIFY(w.cursorPoint() == cursorBefore); // the drag moved the box, not the cursor
  QCOMPARE(w.model().undoStack().count(), stepsBefore + 1);
  w.model().undoStack().undo();
  QCOMPARE(w.model().clipping(), clip);
}

void MainWindowTest::viewDragsTheCropBoxFace() {
  // The crop box in 3D: its edges dashed and a handle at each face's centre; a left drag from
  // the handle of the box's high x face moves that face along x by the drag's length along the
  // face's normal on the screen (no orbit, no pick), every shown view follows, one undo step.
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  openWith(w, QStringLiteral("sphere:40"), kBSpline, {Surface{12.0f}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  w.setViewLayout(QStringLiteral("1x2"));
  ViewWidget *v = w.view(0);
  // Seen from an angle, so that the x face's normal has a direction on the screen.
  w.model().setCamera(0, btv::Camera::standard(*v->volume(), btv::StandardView::Anterior, 30, 20));
  const btv::ScalarVolume &scan = *w.scan();
  const auto [lo, hi] = btv::patientBounds(scan.dims, scan.placement);
  btv::Clipping clip;
  const Eigen::Vector3d blo = lo + 0.25 * (hi - lo), bhi = hi - 0.25 * (hi - lo);
  clip.box = {blo, bhi};
  // Exact frames as slow as on software GL, whatever this machine: the drag's steps draw at
  // the drag's reduced resolution (or the preview), as a camera drag does.
  const SlowRenderer slow(w);
  w.setClipping(clip);
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering() &&
                               v->shownConfig().clipping == clip && v->frameScale() == 1.0,
                           kTimeout);
  std::optional<bool> firstStepReduced;
  auto watch = connect(v, &ViewWidget::frameRendered, v, [&](ViewWidget *) {
    if (!firstStepReduced && v->shownConfig().clipping != clip)
      firstStepReduced = v->showingProxy() || v->frameScale() < 1.0;
  });
  const int stepsBefore = w.model().undoStack().count();
  const std::vector<CropFace> faces = cropFaces(*clip.box);
  const auto face = std::find_if(faces.begin(), faces.end(),
                                 [](const CropFace &f) { return f.axis == 0 && f.high; });
  QVERIFY(face != faces.end());
  const auto at = v->screenPoint(face->centre);
  const auto further = v->screenPoint(face->centre + Eigen::Vector3d::UnitX());
  QVERIFY(at && further);
  QVERIFY(v->cropFaceAt(*at));
  const QPointF along = *further - *at; // pixels per mm of x
  const double perMm = std::hypot(along.x(), along.y());
  QVERIFY(perMm > 0.1);
  const QPointF to = *at + along * (12.0 / perMm); // 12 pixels along the normal
  const btv::Camera before = v->camera();
  const std::optional<Eigen::Vector3d> cursor = w.cursorPoint();
  sendMouse(v, QEvent::MouseButtonPress, *at, Qt::LeftButton, Qt::LeftButton);
  sendMouse(v, QEvent::MouseMove, *at + 0.5 * (to - *at), Qt::NoButton, Qt::LeftButton);
  sendMouse(v, QEvent::MouseMove, to, Qt::NoButton, Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(firstStepReduced.has_value(), kTimeout);
  disconnect(watch);
  QVERIFY2(*firstStepReduced, "a step of the drag was drawn at full resolution");
  sendMouse(v, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
  const btv::Clipping after = w.model().clipping();
  QVERIFY(after.box);
  // The widget reads whole pixels: the drag it saw is the rounded one.
  const QPointF seen = QPointF(to.toPoint() - at->toPoint());
  const double mm = QPointF::dotProduct(seen, along) / (perMm * perMm);
  QVERIFY(mm > 3.0);
  QVERIFY2(std::abs(after.box->second.x() - (bhi.x() + mm)) < 1e-6,
           qPrintable(QString::number(after.box->second.x() - bhi.x())));
  QCOMPARE(after.box->first, blo);
  QCOMPARE(w.view(1)->config().clipping, after);
  QVERIFY(v->camera() == before);     // no orbit
  QVERIFY(w.cursorPoint() == cursor); // no pick
  QCOMPARE(w.model().undoStack().count(), stepsBefore + 1);
  w.model().undoStack().undo();
  QCOMPARE(w.model().clipping(), clip);
}

void MainWindowTest::pacsSearchRetrieveOpenAndSendBack() {
  // The clinician's PACS round trip against a real Orthanc on loopback: set up the node, test
  // it, search, retrieve a series and explore it, then send the view back as a Secondary
  // Capture, from the window and from batch mode. The series is a small synthetic CT (a ball in
  // 24 × 20 × 12 voxels, oblique), so that the sanitizer builds run it in time; the real scans'
  // retrieves are tests/net's.
  QTemporaryDir seriesDir;
  btv::test::SeriesSpec spec;
  spec.rows = 20;
  spec.columns = 24;
  spec.slices = 12;
  spec.columnDir = Eigen::Vector3d(0, std::cos(0.2), std::sin(0.2));
  spec.step = spec.rowDir.cross(spec.columnDir) * 1.5;
  spec.value = [](int i, int j, int k) {
    const double r = std::hypot(i - 12.0, j - 10.0, (k - 6.0) * 2.0);
    return static_cast<std::int32_t>(r < 7.0 ? 600 : -800);
  };
  const std::vector<std::string> names =
      btv::test::writeSeries(seriesDir.path().toStdString(), spec);
  QCOMPARE(names.size(), std::size_t{12});
  const QString tilted = seriesDir.path();
  btv::test::OrthancServer server;
  std::string why;
  QVERIFY2(server.start(&why), why.c_str());
  const std::vector<std::filesystem::path> files(names.begin(), names.end());
  QVERIFY(btv::PacsClient(server.node()).store(files));
  QTemporaryDir cache;
  {
    PacsSettings s = PacsSettings::load();
    s.node = server.node();
    s.node.port = btv::test::freePort(); // nothing there; the right one is set below
    s.nodes = {s.node};
    s.cacheFolder = cache.filePath(QStringLiteral("pacs"));
    s.sentFolder = cache.filePath(QStringLiteral("sent"));
    s.save();
  }
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  PacsDialog *d = w.openFromPacs();
  QVERIFY(d && d->isVisible());
  QSignalSpy finished(d, &PacsDialog::finished);
  auto *status = d->findChild<QLabel *>(QStringLiteral("pacsStatus"));
  // Test Connection, first on a port with nothing there, then on the server's.
  d->findChild<QPushButton *>(QStringLiteral("pacsEcho"))->click();
  QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, kTimeout);
  QCOMPARE(finished.takeFirst().at(0).toBool(), false);
  QVERIFY2(status->text().contains(QStringLiteral("nothing listens")), qPrintable(status->text()));
  // A second node, the server's: both are kept in the settings, each with its own port.
  auto *nodes = d->findChild<QComboBox *>(QStringLiteral("pacsNodes"));
  QCOMPARE(nodes->count(), 1);
  const int wrongPort = d->findChild<QSpinBox *>(QStringLiteral("pacsPort"))->value();
  d->findChild<QPushButton *>(QStringLiteral("pacsAddNode"))->click();
  QCOMPARE(nodes->count(), 2);
  QCOMPARE(nodes->currentIndex(), 1);
  d->findChild<QSpinBox *>(QStringLiteral("pacsPort"))->setValue(server.dicomPort());
  d->findChild<QPushButton *>(QStringLiteral("pacsEcho"))->click();
  QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, kTimeout);
  QCOMPARE(finished.takeFirst().at(0).toBool(), true);
  QCOMPARE(PacsSettings::load().node.port, server.dicomPort()); // kept in the settings
  QCOMPARE(PacsSettings::load().nodes.size(), std::size_t{2});
  QCOMPARE(PacsSettings::load().nodes[0].port, wrongPort);
  nodes->setCurrentIndex(0);
  QCOMPARE(d->findChild<QSpinBox *>(QStringLiteral("pacsPort"))->value(), wrongPort);
  nodes->setCurrentIndex(1);
  QCOMPARE(d->findChild<QSpinBox *>(QStringLiteral("pacsPort"))->value(), server.dicomPort());
  // Search by modality: the study and its series in the tree.
  d->findChild<QComboBox *>(QStringLiteral("pacsModality"))->setCurrentText(QStringLiteral("CT"));
  d->findChild<QPushButton *>(QStringLiteral("pacsSearch"))->click();
  QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, kTimeout);
  QCOMPARE(finished.takeFirst().at(0).toBool(), true);
  auto *tree = d->findChild<QTreeWidget *>(QStringLiteral("pacsResults"));
  QCOMPARE(tree->topLevelItemCount(), 1);
  QTreeWidgetItem *series = tree->topLevelItem(0)->child(0);
  QVERIFY(series);
  QCOMPARE(series->text(1), QStringLiteral("CT"));
  QCOMPARE(series->text(3).toInt(), static_cast<int>(files.size()));
  // Retrieve and open: the series lands complete in the cache and opens as its folder does.
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  tree->setCurrentItem(series);
  d->findChild<QPushButton *>(QStringLiteral("pacsRetrieve"))->click();
  QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, kTimeout);
  QVERIFY2(finished.takeFirst().at(0).toBool(), qPrintable(status->text()));
  const QString folder = PacsSettings::load().folderFor(series->data(0, Qt::UserRole).toString());
  QVERIFY(btv::isCompleteRetrieve(folder.toStdString()));
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  QVERIFY(ended.first().first().toBool());
  auto original = btv::loadScan(tilted.toStdString());
  QVERIFY(original);
  QCOMPARE(w.scan()->dims, original->dims);
  QVERIFY(w.scan()->placement == original->placement);
  QVERIFY(w.scan()->data == original->data);
  QVERIFY(!d->isVisible()); // it steps aside for the scan
  // Again by C-MOVE to our own storage SCP (the cache emptied first).
  QVERIFY(QDir(folder).removeRecursively());
  w.openFromPacs();
  d->findChild<QSpinBox *>(QStringLiteral("pacsMovePort"))->setValue(server.movePort());
  tree->setCurrentItem(series);
  d->findChild<QPushButton *>(QStringLiteral("pacsRetrieve"))->click();
  QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, kTimeout);
  QVERIFY2(finished.takeFirst().at(0).toBool(), qPrintable(status->text()));
  QVERIFY(btv::isCompleteRetrieve(folder.toStdString()));
  QCOMPARE(PacsSettings::load().movePort, server.movePort());
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 2, kTimeout);
  QVERIFY(w.scan()->data == original->data);

  // Send the view back: a Secondary Capture in the sent folder, stored in the scan's study.
  QTRY_VERIFY_WITH_TIMEOUT(w.view(0)->hasFrame() && !w.view(0)->rendering(), kTimeout);
  QSignalSpy sent(&w, &MainWindow::pacsSent);
  w.sendToPacs(false);
  QTRY_VERIFY_WITH_TIMEOUT(sent.count() == 1, kTimeout);
  QVERIFY2(sent.first().at(0).toBool(), qPrintable(sent.first().at(1).toString()));
  QCOMPARE(QDir(cache.filePath(QStringLiteral("sent"))).entryList({QStringLiteral("*.dcm")}).size(),
           1);
  btv::PacsQuery inStudy;
  inStudy.studyUid = original->metadata.at("dicom.StudyInstanceUID");
  inStudy.modality = "OT";
  auto found = btv::PacsClient(server.node()).find(inStudy);
  QVERIFY(found && found->size() == 1 && found->front().series.size() == 1);
  QVERIFY2(QString::fromStdString(found->front().series.front().description)
               .startsWith(QStringLiteral("BTView 3D")),
           found->front().series.front().description.c_str());

  // Batch mode: --send stores the screenshot's Secondary Capture too; dciodvfy takes it.
  QTemporaryDir out;
  const QString png = out.filePath(QStringLiteral("shot.png"));
  QProcess p;
  p.setProcessEnvironment(headlessEnvironment());
  p.start(QStringLiteral(BTVIEW_EXE),
          {tilted, QStringLiteral("--screenshot"), png, QStringLiteral("--size"),
           QStringLiteral("128x128"), QStringLiteral("--send"),
           QString::fromStdString(server.node().text())});
  QVERIFY(p.waitForFinished(kTimeout));
  QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
  const QString dcm = out.filePath(QStringLiteral("shot.dcm"));
  QVERIFY(QFileInfo::exists(dcm));
  QProcess v;
  v.start(QStringLiteral("dciodvfy"), {dcm});
  QVERIFY(v.waitForFinished(kTimeout));
  const QString verdict =
      QString::fromLocal8Bit(v.readAllStandardError() + v.readAllStandardOutput());
  QVERIFY2(!verdict.contains(QStringLiteral("Error")), qPrintable(verdict));
  auto again = btv::PacsClient(server.node()).find(inStudy);
  QVERIFY(again && again->size() == 1);
  QCOMPARE(again->front().series.size(), std::size_t{2});
  QSettings().remove(QStringLiteral("pacs"));
}

void MainWindowTest::sliceLayoutPutsTheAxialBesideThe3D() {
  // A layout is a list of views of mixed kinds: "slice" is the axial slice beside the 3D view.
  // The window builds its grid from the list, the 3D view outlines only the plane shown, the
  // slice draws no hidden slice's plane, and the screenshot and batch mode draw the same cells.
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  openWith(w, QStringLiteral("sphere:32"), kBSpline, {Surface{10.0f}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  QVERIFY(w.setViewLayout(QStringLiteral("slice")));
  QVERIFY(!w.setViewLayout(QStringLiteral("3x3"))); // not a layout: nothing changes
  QCOMPARE(w.viewLayout().id, QStringLiteral("slice"));
  SliceWidget *axial = w.sliceView(btv::SliceAxis::Axial);
  QVERIFY(axial->isVisible());
  QVERIFY(!w.sliceView(btv::SliceAxis::Coronal)->isVisible());
  QVERIFY(!w.sliceView(btv::SliceAxis::Sagittal)->isVisible());
  QVERIFY(w.view(0)->isVisible());
  QVERIFY(!w.view(1)->isVisible());
  QCOMPARE(w.session().layout(), 1);
  // Side by side, the slice on the left.
  QVERIFY(axial->geometry().right() < w.view(0)->geometry().left());
  QCOMPARE(axial->geometry().top(), w.view(0)->geometry().top());
  // Only the axial plane, in 3D and nowhere else.
  const std::vector<PlaneOutline> planes = w.model().slicePlaneOutlines();
  QCOMPARE(planes.size(), std::size_t{1});
  QCOMPARE(planes.front().axis, btv::SliceAxis::Axial);
  QVERIFY(w.model().sliceScene(w.sliceView(btv::SliceAxis::Axial)->view()).planes.empty());
  // The layout's checked action is its own.
  int checked = 0;
  for (QAction *a : w.findChildren<QAction *>())
    if (a->isCheckable() && a->isChecked() && a->data().toString() == QLatin1String("slice"))
      ++checked;
  QCOMPARE(checked, 1);

  // The whole layout's screenshot: the slice in the left half with its frame, the surface in the
  // right half.
  QTRY_VERIFY_WITH_TIMEOUT(axial->frames() > 0 && !axial->rendering(), kTimeout);
  QTRY_VERIFY_WITH_TIMEOUT(w.view(0)->hasFrame() && !w.view(0)->rendering(), kTimeout);
  const auto near = [](QColor a, QColor b) {
    return std::abs(a.red() - b.red()) < 30 && std::abs(a.green() - b.green()) < 30 &&
           std::abs(a.blue() - b.blue()) < 30;
  };
  const auto expectSliceBeside3D = [&](const QImage &shot) {
    QCOMPARE(shot.size(), QSize(256, 128));
    QCOMPARE(shot.text(QStringLiteral("Layout")), QStringLiteral("slice"));
    QVERIFY2(shot.text(QStringLiteral("Slices")).startsWith(QStringLiteral("axial ")),
             qPrintable(shot.text(QStringLiteral("Slices"))));
    QVERIFY(!shot.text(QStringLiteral("Slices")).contains(QStringLiteral(",")));
    QVERIFY(near(shot.pixelColor(64, 1), sliceColor(btv::SliceAxis::Axial)));
    QVERIFY(!near(shot.pixelColor(192, 1), sliceColor(btv::SliceAxis::Axial)));
    QVERIFY(content(shot.copy(128, 0, 128, 128)).first > 0.05);
  };
  QTemporaryDir dir;
  const QString png = dir.filePath(QStringLiteral("slice.png"));
  QString error;
  QVERIFY2(w.saveScreenshot(png, QSize(256, 128), true, false, &error), qPrintable(error));
  expectSliceBeside3D(QImage(png));

  // Batch mode draws the layout alike.
  const QString out = dir.filePath(QStringLiteral("batch.png"));
  QProcess p;
  p.setProcessEnvironment(headlessEnvironment());
  p.start(QStringLiteral(BTVIEW_EXE),
          {QStringLiteral("sphere:32"), QStringLiteral("--layout"), QStringLiteral("slice"),
           QStringLiteral("--screenshot"), out, QStringLiteral("--size"), QStringLiteral("256x128"),
           QStringLiteral("--iso"), QStringLiteral("10")});
  QVERIFY(p.waitForFinished(kTimeout));
  QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
  expectSliceBeside3D(QImage(out));
}

namespace {
/// The mean difference of two slice views' grey values within their frames and captions (the
/// middle 70 % each way), both scaled to 64×64.
double meanGreyDifference(const QImage &a, const QImage &b) {
  const auto grey = [](const QImage &i) {
    const QRect inner(i.width() * 15 / 100, i.height() * 15 / 100, i.width() * 70 / 100,
                      i.height() * 70 / 100);
    return i.copy(inner)
        .scaled(64, 64, Qt::IgnoreAspectRatio, Qt::SmoothTransformation)
        .convertToFormat(QImage::Format_Grayscale8);
  };
  const QImage x = grey(a), y = grey(b);
  double sum = 0.0;
  for (int r = 0; r < 64; ++r)
    for (int c = 0; c < 64; ++c)
      sum += std::abs(x.constScanLine(r)[c] - y.constScanLine(r)[c]);
  return sum / (64.0 * 64.0);
}
} // namespace

void MainWindowTest::compareLayoutShowsTheSamplesBesideTheReconstruction() {
  // "compare": two axial slice views of the model beside the 3D view, the scan's samples and
  // the same slice of the BT reconstruction, so that the filter is judged on the grey values.
  // Each is a view of its own (its slice, its content: R switches it), the cursor moves both,
  // and sessions and screenshots keep them apart.
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  w.resize(780, 400);
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  // The Marschner–Lobb signal: the B-spline's reconstruction differs from its samples.
  openWith(w, QStringLiteral("ml:41"), kBSpline, {Surface{0.5f}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  QVERIFY(w.setViewLayout(QStringLiteral("compare")));
  SliceWidget *samples = w.sliceViewAt(0), *bt = w.sliceViewAt(3);
  QVERIFY(samples != bt);
  QCOMPARE(samples->axis(), btv::SliceAxis::Axial);
  QCOMPARE(bt->axis(), btv::SliceAxis::Axial);
  QCOMPARE(bt->objectName(), QStringLiteral("slice-axial-3"));
  QVERIFY(samples->isVisible() && bt->isVisible() && w.view(0)->isVisible());
  QVERIFY(!w.sliceView(btv::SliceAxis::Coronal)->isVisible());
  QVERIFY(samples->geometry().right() < bt->geometry().left());
  QVERIFY(bt->geometry().right() < w.view(0)->geometry().left());
  // Of one size, so that the two pictures compare pixel by pixel (a grid of three columns may
  // give them widths a pixel apart).
  samples->setFixedSize(200, 200);
  bt->setFixedSize(200, 200);
  const auto drawn = [&] {
    return samples->frames() > 0 && !samples->rendering() && bt->frames() > 0 && !bt->rendering();
  };
  QTRY_VERIFY_WITH_TIMEOUT(drawn(), kTimeout);
  QVERIFY(!samples->frame().reconstruction);
  QVERIFY(bt->frame().reconstruction);
  QCOMPARE(samples->frame().geometry.index, bt->frame().geometry.index);
  const double apart = meanGreyDifference(samples->frame().image, bt->frame().image);
  // One plane in 3D for the two views of one slice.
  QCOMPARE(w.model().slicePlaneOutlines().size(), std::size_t{1});

  // R shows the samples in the second view too: then the two show the same.
  const QPoint middle(bt->width() / 2, bt->height() / 2);
  QTest::mouseClick(bt, Qt::LeftButton, Qt::NoModifier, middle); // the view last used
  QTRY_VERIFY_WITH_TIMEOUT(drawn(), kTimeout);
  QTest::keyClick(bt, Qt::Key_R);
  QVERIFY(!w.model().slice(3).reconstruction);
  QTRY_VERIFY_WITH_TIMEOUT(!bt->rendering() && !bt->frame().reconstruction, kTimeout);
  const double same = meanGreyDifference(samples->frame().image, bt->frame().image);
  qInfo("mean grey difference: samples vs reconstruction %.2f, samples vs samples %.2f", apart,
        same);
  QVERIFY2(apart > 4.0 * same + 1.0,
           qPrintable(QStringLiteral("samples vs reconstruction %1, samples vs samples %2")
                          .arg(apart)
                          .arg(same)));
  QTest::keyClick(bt, Qt::Key_R);
  QVERIFY(w.model().slice(3).reconstruction);
  // View > Slice Shows the BT Reconstruction shows and sets it for the view last used.
  auto *recon = w.findChild<QAction *>(QStringLiteral("sliceReconstructionAction"));
  QVERIFY(recon && recon->isEnabled() && recon->isChecked());
  QTest::mouseClick(samples, Qt::LeftButton, Qt::NoModifier, middle);
  QVERIFY(!recon->isChecked());
  recon->trigger();
  QVERIFY(w.model().slice(0).reconstruction);
  recon->trigger();
  QVERIFY(!w.model().slice(0).reconstruction);
  QVERIFY(w.model().slice(3).reconstruction);

  // Each scrolls alone; the cursor moves both to its slice.
  const int index = w.model().slice(0).index;
  QTest::keyClick(bt, Qt::Key_Up);
  QCOMPARE(w.model().slice(3).index, bt->frame().geometry.index + 1);
  QCOMPARE(w.model().slice(0).index, index);
  QTRY_VERIFY_WITH_TIMEOUT(drawn(), kTimeout);
  {
    // Each view's plane in 3D in the view's own colour: two axial views, two colours.
    const std::vector<PlaneOutline> planes = w.model().slicePlaneOutlines();
    QCOMPARE(planes.size(), std::size_t{2});
    QCOMPARE(planes[0].color, sliceViewColor(0));
    QCOMPARE(planes[1].color, sliceViewColor(3));
    QVERIFY(sliceViewColor(3) != sliceViewColor(0));
  }
  const QPointF at(samples->width() * 0.5, samples->height() * 0.5);
  QTest::mouseClick(samples, Qt::LeftButton, Qt::NoModifier, at.toPoint());
  QVERIFY(w.cursorPoint());
  QCOMPARE(w.model().slice(3).index, w.model().slice(0).index);
  QTRY_VERIFY_WITH_TIMEOUT(drawn(), kTimeout);

  // The screenshot names both; a session keeps them apart.
  QTemporaryDir dir;
  const QString png = dir.filePath(QStringLiteral("compare.png"));
  QString error;
  QVERIFY2(w.saveScreenshot(png, QSize(384, 128), true, false, &error), qPrintable(error));
  {
    // Each slice view framed in its own colour.
    const QImage shot(png);
    const auto near = [](QColor a, QColor b) {
      return std::abs(a.red() - b.red()) < 30 && std::abs(a.green() - b.green()) < 30 &&
             std::abs(a.blue() - b.blue()) < 30;
    };
    QVERIFY(near(shot.pixelColor(64, 1), sliceViewColor(0)));
    QVERIFY2(near(shot.pixelColor(192, 1), sliceViewColor(3)),
             qPrintable(shot.pixelColor(192, 1).name()));
  }
  const QString names = QImage(png).text(QStringLiteral("Slices"));
  const QStringList both = names.split(QStringLiteral(", "));
  QCOMPARE(both.size(), 2);
  QVERIFY2(!both[0].contains(QStringLiteral("reconstruction")), qPrintable(names));
  QVERIFY2(both[1].endsWith(QStringLiteral(" reconstruction")), qPrintable(names));
  const QString json = dir.filePath(QStringLiteral("compare.json"));
  QVERIFY2(w.saveSession(json, &error), qPrintable(error));
  const SliceViewState kept = w.model().slice(3);
  w.model().setSliceReconstruction(3, false);
  w.model().scrollSlice(3, 2);
  QSignalSpy restored(&w, &MainWindow::sessionRestored);
  QVERIFY(w.restoreSession(json));
  QTRY_VERIFY_WITH_TIMEOUT(restored.count() == 1, kTimeout);
  QCOMPARE(w.viewLayout().id, QStringLiteral("compare"));
  QVERIFY(w.model().slice(3) == kept);

  // Batch mode draws the layout alike.
  const QString out = dir.filePath(QStringLiteral("batch.png"));
  QProcess p;
  p.setProcessEnvironment(headlessEnvironment());
  p.start(QStringLiteral(BTVIEW_EXE),
          {QStringLiteral("ml:41"), QStringLiteral("--layout"), QStringLiteral("compare"),
           QStringLiteral("--screenshot"), out, QStringLiteral("--size"), QStringLiteral("384x128"),
           QStringLiteral("--iso"), QStringLiteral("0.5")});
  QVERIFY(p.waitForFinished(kTimeout));
  QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
  const QStringList batch = QImage(out).text(QStringLiteral("Slices")).split(QStringLiteral(", "));
  QCOMPARE(batch.size(), 2);
  QVERIFY(!batch[0].contains(QStringLiteral("reconstruction")));
  QVERIFY(batch[1].endsWith(QStringLiteral(" reconstruction")));
}

void MainWindowTest::batchWritesTheMprLayout() {
  // `btview SCAN --layout mpr --screenshot OUT --cursor X Y Z --window W/L`: the slices through
  // the cursor in three quarters (their frames in their colours), the 3D view in the fourth, and
  // the PNG text names the layout, the slices and the window.
  QTemporaryDir dir;
  const QString out = dir.filePath(QStringLiteral("mpr.png"));
  QProcess p;
  const QProcessEnvironment env = headlessEnvironment();
  p.setProcessEnvironment(env);
  // sphere:32: samples 0 … 31 at 1 mm from the origin; (10, 12, 20) mm is sample (10, 12, 20).
  p.start(QStringLiteral(BTVIEW_EXE),
          {QStringLiteral("sphere:32"), QStringLiteral("--layout"), QStringLiteral("mpr"),
           QStringLiteral("--screenshot"), out, QStringLiteral("--size"), QStringLiteral("256x256"),
           QStringLiteral("--iso"), QStringLiteral("10"), QStringLiteral("--cursor"),
           QStringLiteral("10"), QStringLiteral("12"), QStringLiteral("20"),
           QStringLiteral("--window"), QStringLiteral("30/10")});
  QVERIFY(p.waitForFinished(kTimeout));
  QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
  QImage img(out);
  QCOMPARE(img.size(), QSize(256, 256));
  QCOMPARE(img.text(QStringLiteral("Layout")), QStringLiteral("mpr"));
  QCOMPARE(img.text(QStringLiteral("Window")), QStringLiteral("30/10"));
  const btv::Placement placement = [] {
    auto s = btv::makeSynthetic("sphere:32");
    return s->placement;
  }();
  const auto index = [&](btv::SliceAxis a) {
    return btv::SliceGeometry::through({32, 32, 32}, placement, a, Eigen::Vector3d(10, 12, 20))
        .index;
  };
  QCOMPARE(img.text(QStringLiteral("Slices")),
           QStringLiteral("axial %1/32, sagittal %2/32, coronal %3/32")
               .arg(index(btv::SliceAxis::Axial))
               .arg(index(btv::SliceAxis::Sagittal))
               .arg(index(btv::SliceAxis::Coronal)));
  // The frames: axial red at the top left, sagittal yellow at the bottom left, coronal green at
  // the bottom right; the 3D view at the top right shows the sphere.
  const auto near = [](QColor a, QColor b) {
    return std::abs(a.red() - b.red()) < 30 && std::abs(a.green() - b.green()) < 30 &&
           std::abs(a.blue() - b.blue()) < 30;
  };
  QVERIFY(near(img.pixelColor(64, 1), sliceColor(btv::SliceAxis::Axial)));
  QVERIFY(near(img.pixelColor(64, 129), sliceColor(btv::SliceAxis::Sagittal)));
  QVERIFY(near(img.pixelColor(192, 129), sliceColor(btv::SliceAxis::Coronal)));
  QVERIFY(content(img.copy(128, 0, 128, 128)).first > 0.05);
  // The 3D view shows the cursor's ring and the slices' planes (red, yellow and green lines) in
  // their colours, as the window does.
  {
    // The axial plane is seen edge-on from the front: one long red row across the volume (the
    // marker's red axis is a short one).
    const QImage view3d = img.copy(128, 0, 128, 128);
    int axialRow = 0, cursorInk = 0;
    for (int y = 0; y < 128; ++y) {
      int row = 0;
      for (int x = 0; x < 128; ++x) {
        const QColor c = view3d.pixelColor(x, y);
        row += near(c, sliceColor(btv::SliceAxis::Axial));
        cursorInk += near(c, QColor(255, 230, 0));
      }
      axialRow = std::max(axialRow, row);
    }
    QVERIFY2(axialRow > 40, qPrintable(QString::number(axialRow)));
    QVERIFY2(cursorInk > 5, qPrintable(QString::number(cursorInk)));
  }
  // A bad window: status 2, naming it.
  QProcess bad;
  bad.setProcessEnvironment(env);
  bad.start(QStringLiteral(BTVIEW_EXE), {QStringLiteral("sphere:16"), QStringLiteral("--layout"),
                                         QStringLiteral("mpr"), QStringLiteral("--screenshot"), out,
                                         QStringLiteral("--window"), QStringLiteral("wide")});
  QVERIFY(bad.waitForFinished(kTimeout));
  QCOMPARE(bad.exitCode(), 2);
  QVERIFY(bad.readAllStandardError().contains("window 'wide'"));
  // The cut faces follow --window too: in any layout, a bad one is refused the same way.
  QProcess badCaps;
  badCaps.setProcessEnvironment(env);
  badCaps.start(QStringLiteral(BTVIEW_EXE),
                {QStringLiteral("sphere:16"), QStringLiteral("--clip-plane"), QStringLiteral("0"),
                 QStringLiteral("0"), QStringLiteral("1"), QStringLiteral("8"),
                 QStringLiteral("--caps"), QStringLiteral("--screenshot"), out,
                 QStringLiteral("--window"), QStringLiteral("wide")});
  QVERIFY(badCaps.waitForFinished(kTimeout));
  QCOMPARE(badCaps.exitCode(), 2);
  QVERIFY(badCaps.readAllStandardError().contains("window 'wide'"));

  // btview --session FILE --screenshot OUT: the session's layout, slices, window and camera.
  SessionFile s;
  s.scanPath = QStringLiteral("sphere:32");
  s.layout = QStringLiteral("mpr");
  for (SessionView &v : s.views) {
    v.config.surfaces = {Surface{10.0f}};
    v.camera.forward = {0.0, 1.0, 0.0};
    v.camera.target = {15.5, 15.5, 15.5};
    v.camera.halfHeight = 30.0;
  }
  s.slices[static_cast<std::size_t>(btv::SliceAxis::Axial)].index = 7;
  s.window = btv::Window{40.0, 12.0};
  const QString sessionPath = dir.filePath(QStringLiteral("s.json"));
  QFile sf(sessionPath);
  QVERIFY(sf.open(QIODevice::WriteOnly));
  sf.write(s.toJson());
  sf.close();
  QProcess fromSession;
  fromSession.setProcessEnvironment(env);
  fromSession.start(QStringLiteral(BTVIEW_EXE),
                    {QStringLiteral("--session"), sessionPath, QStringLiteral("--screenshot"), out,
                     QStringLiteral("--size"), QStringLiteral("128x128")});
  QVERIFY(fromSession.waitForFinished(kTimeout));
  QVERIFY2(fromSession.exitCode() == 0, fromSession.readAllStandardError().constData());
  QImage restored(out);
  QCOMPARE(restored.text(QStringLiteral("Layout")), QStringLiteral("mpr"));
  QCOMPARE(restored.text(QStringLiteral("Window")), QStringLiteral("40/12"));
  QVERIFY(restored.text(QStringLiteral("Slices")).startsWith(QStringLiteral("axial 7/32")));
}

} // namespace btview

namespace btview {

void MainWindowTest::clipDialogCutsTheViewsAndUndoes() {
  // View > Clipping, "Facing the View": the plane cuts the near half of the sphere away in the
  // view's settings; the frame drawn is of them; a click finds the surface behind the cut, never
  // a point cut away; Edit > Undo takes the plane back. A new scan starts unclipped.
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  openWith(w, QStringLiteral("sphere:40"), kBSpline, {Surface{12.0f}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  ViewWidget *v = w.view(0);
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering(), kTimeout);
  QTest::mouseClick(v, Qt::LeftButton, Qt::NoModifier, QPoint(v->width() / 2, v->height() / 2));
  QTRY_VERIFY_WITH_TIMEOUT(w.cursorPoint().has_value(), kTimeout);
  const Eigen::Vector3d front = *w.cursorPoint();

  w.findChild<QAction *>(QStringLiteral("clipAction"))->trigger();
  auto *dialog = w.findChild<ClipDialog *>(QStringLiteral("clipDialog"));
  QVERIFY(dialog);
  dialog->findChild<QPushButton *>(QStringLiteral("facingView"))->click();
  const btv::Clipping clip = v->config().clipping;
  QVERIFY(clip.plane.has_value());
  QVERIFY(!clip.keeps(front)); // the front of the sphere is cut away
  QVERIFY(w.model().undoStack().canUndo());
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering() &&
                               v->shownConfig().clipping == clip,
                           kTimeout);
  QSignalSpy moved(&w, &MainWindow::cursorChanged);
  QTest::mouseClick(v, Qt::LeftButton, Qt::NoModifier, QPoint(v->width() / 2, v->height() / 2));
  QTRY_VERIFY_WITH_TIMEOUT(moved.count() > 0, kTimeout);
  QVERIFY(w.cursorPoint());
  QVERIFY(clip.keeps(*w.cursorPoint(), 1e-6)); // behind the cut
  QVERIFY((*w.cursorPoint() - front).norm() > 5.0);

  // "Fill the cuts": the caps take the slices' window, follow it, and change the frame; one
  // undo takes them away.
  const QImage uncapped = v->grabFramebuffer();
  auto *caps = dialog->findChild<QCheckBox *>(QStringLiteral("capsOn"));
  QVERIFY(caps);
  caps->setChecked(true);
  QVERIFY(v->config().clipping.caps);
  QCOMPARE(v->config().clipping.capWidth, w.model().window().width);
  QCOMPARE(v->config().clipping.capLevel, w.model().window().level);
  w.model().setWindow(btv::Window{7.0, 3.0});
  QCOMPARE(v->config().clipping.capWidth, 7.0);
  QCOMPARE(v->config().clipping.capLevel, 3.0);
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering() &&
                               v->shownConfig().clipping.caps &&
                               v->shownConfig().clipping.capWidth == 7.0,
                           kTimeout);
  QVERIFY(v->grabFramebuffer() != uncapped);
  // A click on the cut face (the sphere holds distances: its solid is the outside, which the
  // plane opens beside the sphere) puts the cursor on the plane, where the face is drawn.
  {
    const btv::Clipping capped = v->config().clipping;
    // 16 mm from the sphere's centre (12 mm behind the front hit), to the side, on the plane.
    const btv::Camera cam = v->camera();
    const Eigen::Vector3d forward(cam.forward.x, cam.forward.y, cam.forward.z);
    const Eigen::Vector3d up(cam.up.x, cam.up.y, cam.up.z);
    const Eigen::Vector3d centre = front + 12.0 * forward.normalized();
    Eigen::Vector3d q = centre + 16.0 * forward.cross(up).normalized();
    q -= (capped.plane->normal.dot(q) - capped.plane->offset) * capped.plane->normal;
    const std::optional<QPointF> onScreen = v->screenPoint(q);
    QVERIFY(onScreen);
    const QPoint beside = onScreen->toPoint();
    QSignalSpy picked(&w, &MainWindow::cursorChanged);
    QTest::mouseClick(v, Qt::LeftButton, Qt::NoModifier, beside);
    QTRY_VERIFY_WITH_TIMEOUT(picked.count() > 0, kTimeout);
    QVERIFY(w.cursorPoint());
    QVERIFY2(std::abs(capped.plane->normal.dot(*w.cursorPoint()) - capped.plane->offset) < 1e-6,
             qPrintable(QStringLiteral("%1 vs %2")
                            .arg(capped.plane->normal.dot(*w.cursorPoint()))
                            .arg(capped.plane->offset)));
  }
  w.model().undoStack().undo();
  QVERIFY(!v->config().clipping.caps);
  QVERIFY(v->config().clipping.plane);

  // A drag of the plane's slider moves the plane in every step and is one undo step.
  {
    auto *slider = dialog->findChild<QSlider *>(QStringLiteral("planeOffset"));
    QVERIFY(slider);
    const btv::Clipping before = v->config().clipping;
    const int steps = w.model().undoStack().index();
    slider->setSliderDown(true);
    slider->setValue(slider->value() + 20);
    const double first = v->config().clipping.plane->offset;
    QVERIFY(first > before.plane->offset);
    slider->setValue(slider->value() + 20);
    QVERIFY(v->config().clipping.plane->offset > first);
    QCOMPARE(w.model().undoStack().index(), steps); // the steps are not undoable one by one
    slider->setSliderDown(false);
    QCOMPARE(w.model().undoStack().index(), steps + 1);
    w.model().undoStack().undo();
    QCOMPARE(v->config().clipping, before);
  }

  w.model().undoStack().undo();
  QVERIFY(!v->config().clipping.plane);
  QVERIFY(!dialog->clipping().plane); // the dialog shows the undone state
  dialog->close();

  dialog = nullptr;
  w.model().undoStack().redo();
  QVERIFY(v->config().clipping.plane);
  openWith(w, QStringLiteral("sphere:24"), kBSpline, {Surface{8.0f}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 2, kTimeout);
  QVERIFY(v->config().clipping.empty());
}

} // namespace btview

namespace btview {

void MainWindowTest::sessionRestoresTheViewsAndRefusesAMissingScan() {
  // A session saved from one scan's views, restored after another scan was opened: the same
  // scan, layout, isosurfaces, lighting, clipping, cameras, slices, window and cursor. A
  // session whose scan is missing says so and leaves the views as they are.
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  openWith(w, QStringLiteral("sphere:32"), kBSpline, {Surface{9.0f}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  w.setViewLayout(QStringLiteral("mpr"));
  ViewConfig c = w.view(0)->config();
  c.surfaces[0].value = 10.5f;
  c.phong = true;
  c.clipping.plane = btv::ClipPlane{Eigen::Vector3d(0, -1, 0), -12.0};
  w.applyConfig(0, c);
  QTRY_VERIFY_WITH_TIMEOUT(!w.converter().busy(), kTimeout);
  btv::Camera cam = w.view(0)->camera();
  cam.zoom = 2.25;
  w.model().setCamera(0, cam);
  w.setCursorPoint(Eigen::Vector3d(14.0, 12.0, 18.0));
  SliceViewState axial = w.model().slice(w.sliceView(btv::SliceAxis::Axial)->view());
  axial.zoom = 1.5;
  w.model().setSlice(w.sliceView(btv::SliceAxis::Axial)->view(), axial);
  w.model().setWindow(btv::Window{25.0, 8.0});
  const SessionFile saved = w.currentSession();
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("s.json"));
  QVERIFY(w.saveSession(path));

  openWith(w, QStringLiteral("sphere:16"), kBSpline, {Surface{5.0f}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() >= 2 && !w.converter().busy(), kTimeout);
  w.setViewLayout(QStringLiteral("1"));
  QSignalSpy restored(&w, &MainWindow::sessionRestored);
  QVERIFY(w.restoreSession(path));
  QTRY_VERIFY_WITH_TIMEOUT(restored.count() == 1, kTimeout);
  QTRY_VERIFY_WITH_TIMEOUT(!w.converter().busy(), kTimeout);
  QCOMPARE(w.session().scan().source.path, QStringLiteral("sphere:32"));
  QCOMPARE(w.viewLayout().id, QStringLiteral("mpr"));
  QCOMPARE(w.view(0)->config(), c);
  QCOMPARE(w.view(0)->camera(), cam);
  QVERIFY(w.cursorPoint());
  QCOMPARE(*w.cursorPoint(), Eigen::Vector3d(14.0, 12.0, 18.0));
  QVERIFY(w.model().slice(w.sliceView(btv::SliceAxis::Axial)->view()) == axial);
  QCOMPARE(w.model().window().width, 25.0);
  const SessionFile again = w.currentSession();
  QVERIFY(again.views == saved.views);
  QVERIFY(again.slices == saved.slices);
  QTRY_VERIFY_WITH_TIMEOUT(
      w.view(0)->hasFrame() && !w.view(0)->rendering() && w.view(0)->shownConfig() == c, kTimeout);

  // Its scan gone: an error naming it, nothing changes.
  QFile f(path);
  QVERIFY(f.open(QIODevice::ReadOnly));
  QByteArray json = f.readAll();
  f.close();
  json.replace("\"sphere:32\"", "\"/nonexistent/chest\"");
  const QString missing = dir.filePath(QStringLiteral("missing.json"));
  QFile m(missing);
  QVERIFY(m.open(QIODevice::WriteOnly));
  m.write(json);
  m.close();
  QSignalSpy errors(&w, &MainWindow::errorShown);
  const std::uint64_t id = w.scanId();
  QVERIFY(!w.restoreSession(missing));
  QCOMPARE(errors.count(), 1);
  QVERIFY(
      errors.first().first().toString().contains(QStringLiteral("/nonexistent/chest is missing")));
  QCOMPARE(w.scanId(), id);
  QCOMPARE(w.view(0)->config(), c);
  QVERIFY(!w.converter().busy());
}

} // namespace btview

namespace btview {

void MainWindowTest::twoPicksMeasureAChordInMillimetres() {
  // A sphere of radius 7 mm in a scan of anisotropic spacing (0.5, 1 and 2 mm): View › Measure ›
  // Distance, then two clicks on the surface. Each pick is the exact surface point (the BT
  // volume's value there is the isovalue) about 7 mm from the centre, and the measurement is the
  // chord between them in millimetres, not in voxels. It is listed, drawn, written into the
  // screenshot's text, and kept in the session.
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  auto scan = std::make_shared<btv::ScalarVolume>();
  scan->dims = {48, 24, 12};
  scan->placement.spacing = {0.5, 1.0, 2.0};
  scan->source = "anisotropic sphere";
  const Eigen::Vector3d centre(11.75, 11.5, 11.0);
  scan->data.resize(scan->sampleCount());
  for (int k = 0; k < 12; ++k)
    for (int j = 0; j < 24; ++j)
      for (int i = 0; i < 48; ++i)
        scan->data[scan->index(i, j, k)] = static_cast<float>(
            (scan->placement.toPatient(Eigen::Vector3d(i, j, k)) - centre).norm());
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  ViewConfig c = w.view(0)->config();
  c.surfaces = {Surface{7.0f}};
  w.model().setPendingSurfaces(c.surfaces);
  w.openScan(ScanSource{QStringLiteral("anisotropic-sphere"), {}, {}}, scan);
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  QVERIFY(ended.first().first().toBool());
  ViewWidget *v = w.view(0);
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering(), kTimeout);
  w.findChild<QAction *>(QStringLiteral("measureDistance"))->trigger();
  QSignalSpy picked(&w, &MainWindow::cursorChanged);
  const QPoint a(v->width() / 2 - 10, v->height() / 2 - 4),
      b(v->width() / 2 + 12, v->height() / 2 + 6);
  QTest::mouseClick(v, Qt::LeftButton, Qt::NoModifier, a);
  QTRY_VERIFY_WITH_TIMEOUT(picked.count() >= 1 && w.model().measurePending().size() == 1, kTimeout);
  QTest::mouseClick(v, Qt::LeftButton, Qt::NoModifier, b);
  QTRY_VERIFY_WITH_TIMEOUT(w.model().measurements().size() == 1, kTimeout);
  const Measurement m = w.model().measurements().front();
  const btv::BTVolume &vol = *v->volume();
  for (const Eigen::Vector3d &p : m.points) {
    QVERIFY(std::abs(vol.value(btv::patientToVoxel(vol, p)) - 7.0) < 1e-4); // exact picks
    // The cubic B-spline approximates the distance rather than interpolating it: over its
    // support (up to 4 mm along z here) the curvature of a 7 mm sphere moves the surface inwards
    // by about 0.1 mm.
    QVERIFY2(std::abs((p - centre).norm() - 7.0) < 0.25,
             qPrintable(QString::number((p - centre).norm())));
  }
  const double mm = (m.points[1] - m.points[0]).norm();
  QCOMPARE(m.value(), mm);
  const Eigen::Vector3d voxels = (m.points[1] - m.points[0]).cwiseQuotient(scan->placement.spacing);
  QVERIFY(std::abs(voxels.norm() - mm) > 0.05 * mm); // millimetres, not voxels
  QVERIFY(mm > 1.0);
  auto *list = w.findChild<QListWidget *>(QStringLiteral("measurementList"));
  QVERIFY(list && list->count() == 1);
  QVERIFY(list->item(0)->text().contains(m.text()));
  std::map<QString, QString> text;
  QVERIFY(w.renderScreenshot(QSize(64, 64), false, false, &text));
  QCOMPARE(text[QStringLiteral("Measurements")], QStringLiteral("distance ") + m.text());
  QCOMPARE(w.currentSession().measurements.size(), std::size_t{1});
  // Removed from the panel, back by Undo.
  list->setCurrentRow(0);
  w.findChild<QPushButton *>(QStringLiteral("removeMeasurement"))->click();
  QVERIFY(w.model().measurements().empty());
  w.model().undoStack().undo();
  QCOMPARE(w.model().measurements().size(), std::size_t{1});
  w.findChild<QAction *>(QStringLiteral("pickCursor"))->trigger();
}

} // namespace btview
