// The window's QtTests (MainWindowTest): the crop box on slices and in 3D, PACS, the slice and
// compare layouts.
#include "MainWindowTestSupport.h"

namespace btview {

using namespace testing;

void MainWindowTest::mprLayoutLinksTheSlicesAndTheCursor() {
  // The MPR layout: axial, sagittal and coronal slices beside the 3D view, each with the exact
  // contours of the isosurface. A click on the 3D surface moves the cursor there and every
  // slice to the slices through it; a click on a slice moves the cursor within its plane and
  // the other slices follow; the keys scroll; a right drag sets the window, and Edit > Undo
  // takes it back.
  auto window = openedWindow(QStringLiteral("sphere:40"), kBSpline, {Surface{12.0f}});
  QVERIFY(window);
  MainWindow &w = *window;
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

void MainWindowTest::sliceDragsTheCropBoxEdge() {
  // A crop box shows on the slices as its section, dashed; a left drag on its right edge in the
  // axial slice moves the box's face there to the patient point under the pointer (the cursor
  // stays), every shown view's clipping follows, and one undo step takes the drag back.
  auto window = openedWindow(QStringLiteral("sphere:40"), kBSpline, {Surface{12.0f}});
  QVERIFY(window);
  MainWindow &w = *window;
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
  auto window = openedWindow(QStringLiteral("sphere:40"), kBSpline, {Surface{12.0f}});
  QVERIFY(window);
  MainWindow &w = *window;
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
  auto window = openedWindow(QStringLiteral("sphere:32"), kBSpline, {Surface{10.0f}});
  QVERIFY(window);
  MainWindow &w = *window;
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

} // namespace btview
