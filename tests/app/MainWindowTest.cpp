// The window's QtTests (MainWindowTest): opening and converting, the views, dialogs, screenshots,
// exports, DICOM, translations.
#include "MainWindowTestSupport.h"

namespace btview {

using namespace testing;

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

} // namespace btview
