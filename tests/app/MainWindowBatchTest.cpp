// The window's QtTests (MainWindowTest): memory, shared scans, the chest CT, warnings, About, batch
// mode, undo, assumed orientation, the MPR layout.
#include "MainWindowTestSupport.h"

namespace btview {

using namespace testing;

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
  // The steps on real scans of ../shared/data, one after another in one window, with the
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

void MainWindowTest::editMenuUndoesThePanelsEdits() {
  // An isovalue edited in the panel, then a lighting change: Edit > Undo (Ctrl+Z) takes them
  // back one by one, the view and the panel show each state, and Redo (Ctrl+Shift+Z) brings
  // them back. The actions name what they undo.
  auto window = openedWindow(QStringLiteral("sphere:24"), kBSpline, {Surface{12.0f}});
  QVERIFY(window);
  MainWindow &w = *window;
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
