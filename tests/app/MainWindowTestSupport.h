#pragma once
/// @file MainWindowTestSupport.h
/// @brief What the window's QtTests (MainWindowTest, in several files) share: the filters
/// and timeouts they use, windows made fresh, scans opened and waited for, pictures compared,
/// modal dialogs answered, mouse events sent.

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

namespace btview::testing {

// Freudenthal keeps llvmpipe quick: 6 tetrahedra per voxel instead of 24.
inline const FilterChoice kBSpline{btv::FilterKind::BSpline, btv::PartitionKind::Freudenthal,
                                   btv::Continuity::C0};
inline const FilterChoice kCatmullRom{btv::FilterKind::CatmullRom, btv::PartitionKind::Freudenthal,
                                      btv::Continuity::C0};
inline constexpr int kTimeout = 120000; // ms; software GL on a shared machine
/// ms for what is let go of at once (no conversion or frame to wait for): a failure is then
/// reported well within the test function's time limit.
inline constexpr int kReleaseTimeout = 20000;

/// Fraction of pixels that differ from the corner pixel (the background), and distinct colours.
/// The environment of a batch-mode child: no display, so that it renders headless (EGL).
inline QProcessEnvironment headlessEnvironment() {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.remove(QStringLiteral("DISPLAY"));
  env.remove(QStringLiteral("QT_QPA_PLATFORM"));
  return env;
}

inline std::pair<double, std::size_t> content(const QImage &image) {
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

inline QMessageBox *errorBox(QWidget *parent) {
  for (QMessageBox *b : parent->findChildren<QMessageBox *>())
    if (b->objectName() == QLatin1String("errorBox") && b->isVisible())
      return b;
  return nullptr;
}

/// Types `path` into Qt's file dialog and accepts it, as a user would.
inline void chooseFile(QFileDialog *d, const QString &path) {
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
inline QImage independentRender(const btv::BTVolume &volume, const ViewConfig &config,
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
inline QImage batchRender(const ViewWidget *v) {
  return independentRender(*v->volume(), v->config(), v->shownCamera(), v->frameSize());
}

/// Fraction of pixels whose channels differ by more than `tolerance`.
inline double differingFraction(const QImage &a, const QImage &b, int tolerance = 8) {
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
inline std::pair<btv::ScalarVolume, std::uint64_t> onDemandScan(const std::string &input,
                                                                float iso) {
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
inline std::pair<btv::ScalarVolume, std::uint64_t> onDemandSphere() {
  return onDemandScan("sphere:64", 12.0f);
}

/// Opens `path` in `w` as the command line would, with `filter` and `surfaces`.
inline void openWith(MainWindow &w, const QString &path, const FilterChoice &filter,
                     const std::vector<Surface> &surfaces) {
  CommandLine cl;
  cl.path = path;
  cl.filter = filter;
  cl.surfaces = surfaces;
  w.applyCommandLine(cl);
}

/// A second window, in one view with the quick Freudenthal B-spline, for tests that open scans
/// of their own: the main window's state and recent files stay as the other tests left them.
inline std::unique_ptr<MainWindow> freshWindow() {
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

/// A fresh window (freshWindow) with `path` opened as the command line would, with `filter` and
/// `surfaces`, once its conversion has ended converted; null where it did not.
inline std::unique_ptr<MainWindow> openedWindow(const QString &path, const FilterChoice &filter,
                                                const std::vector<Surface> &surfaces) {
  auto w = freshWindow();
  if (!w)
    return nullptr;
  QSignalSpy ended(w.get(), &MainWindow::conversionEnded);
  openWith(*w, path, filter, surfaces);
  if (!QTest::qWaitFor([&] { return ended.count() > 0; }, kTimeout) ||
      !ended.first().first().toBool())
    return nullptr;
  return w;
}

/// Opens `source` in `w` as a new scan and waits for its conversion to end: whether it ended
/// converted.
inline bool openAndWait(MainWindow &w, const QString &source) {
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  w.openScan(ScanSource{source, {}, {}});
  return QTest::qWaitFor([&] { return ended.count() > 0; }, kTimeout) &&
         ended.first().first().toBool();
}

/// A fresh window that plans within `gpuBudget` and streams the bricks to the views as they
/// convert, as on a hardware GPU.
inline std::unique_ptr<MainWindow> streamingWindow(std::uint64_t gpuBudget) {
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
inline void pinTheGpuBackend() {
  QSettings().setValue(QStringLiteral("renderer"), QStringLiteral("gl"));
}

/// Resident memory of this process now (VmRSS), in bytes.
inline std::uint64_t residentBytes() {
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

inline void sendMouse(QWidget *w, QEvent::Type type, QPointF pos, Qt::MouseButton button,
                      Qt::MouseButtons buttons) {
  QMouseEvent e(type, pos, w->mapToGlobal(pos), button, buttons, Qt::NoModifier);
  QCoreApplication::sendEvent(w, &e);
}

/// The mean difference of two slice views' grey values within their frames and captions (the
/// middle 70 % each way), both scaled to 64×64.
inline double meanGreyDifference(const QImage &a, const QImage &b) {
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

} // namespace btview::testing
