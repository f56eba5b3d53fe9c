// The window's QtTests (MainWindowTest): clipping, sessions and measurement.
#include "MainWindowTestSupport.h"

namespace btview {

using namespace testing;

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
