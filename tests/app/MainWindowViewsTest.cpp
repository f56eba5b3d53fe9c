// The window's QtTests (MainWindowTest): the histogram, new scans in the views, the backends,
// picking, cancel, textures, refinement, shared volumes.
#include "MainWindowTestSupport.h"

namespace btview {

using namespace testing;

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

  // The case: the Philips phantom of ../shared/data, cancelled at 20 % of its reading.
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

} // namespace btview
