#include "WorkstationModelTest.h"

#include "ControlPanel.h"
#include "WorkstationModel.h"

#include <QSignalSpy>
#include <QTest>

namespace btview {

namespace {

/// Opens `path` in `model` and waits for its conversion.
bool openAndWait(WorkstationModel &model, const QString &path) {
  QSignalSpy ended(&model, &WorkstationModel::conversionEnded);
  model.openScan(ScanSource{path, {}, {}}, nullptr);
  if (!ended.wait(120000))
    return false;
  return ended.front().front().toBool();
}

/// Waits for the running conversion, if any; true when none failed.
bool settle(WorkstationModel &model) {
  while (model.converter().busy()) {
    QSignalSpy ended(&model, &WorkstationModel::conversionEnded);
    if (!ended.wait(120000) || !ended.front().front().toBool())
      return false;
  }
  return true;
}

/// A model of four views with the window's four surface slots.
void prepare(WorkstationModel &model) {
  for (int i = 0; i < WorkstationModel::kMaxViews; ++i)
    model.setConfig(i, ControlPanel::withFourSurfaces(ViewConfig{}));
}

} // namespace

void WorkstationModelTest::openingAScanGivesTheShownViewsItsVolume() {
  WorkstationModel model(nullptr);
  prepare(model);
  std::vector<ViewChange> changes0;
  int otherViews = 0;
  connect(&model, &WorkstationModel::viewChanged, this, [&](int i, const ViewChange &c) {
    if (i == 0)
      changes0.push_back(c);
    else if (c.content && model.content(i).volume)
      ++otherViews;
  });
  QSignalSpy adopted(&model, &WorkstationModel::scanAdopted);
  QVERIFY(openAndWait(model, QStringLiteral("sphere:20")));
  QCOMPARE(adopted.size(), 1);
  const Session &s = model.session();
  QVERIFY(s.scan().samples);
  QCOMPARE(s.scan().name, QStringLiteral("sphere:20"));
  // The shown view has the new scan's volume for its filter, named after the scan, and the
  // widget is told to frame it.
  const ViewContent &c = model.content(0);
  QVERIFY(c.volume);
  QCOMPARE(c.scanId, s.scan().id);
  QCOMPARE(c.scanName, s.scan().name);
  QVERIFY(c.choice == model.config(0).choice);
  QVERIFY(std::any_of(changes0.begin(), changes0.end(), [](const ViewChange &ch) {
    return ch.content && ch.other && ch.resetCamera;
  }));
  // Its isosurfaces are the preset's for this scan (a sphere of values 0..1: inside its range).
  QVERIFY(!model.config(0).surfaces.empty());
  QVERIFY(model.config(0).surfaces[0].value > s.scan().stats->minimum);
  QVERIFY(model.config(0).surfaces[0].value < s.scan().stats->maximum);
  // The hidden views were only planned: no volume for them.
  QCOMPARE(otherViews, 0);
  for (int i = 1; i < WorkstationModel::kMaxViews; ++i)
    QVERIFY(!model.content(i).volume);
  QVERIFY(model.pending().empty());
}

void WorkstationModelTest::undoAndRedoIsovalueAndFilterEdits() {
  WorkstationModel model(nullptr);
  prepare(model);
  QVERIFY(openAndWait(model, QStringLiteral("sphere:20")));
  const ViewConfig original = model.config(0);
  QVERIFY(model.undoStack().count() == 0);

  ViewConfig iso = original;
  iso.surfaces[0].value = original.surfaces[0].value * 0.5f;
  model.editConfig(0, iso);
  QCOMPARE(model.config(0), iso);
  QCOMPARE(model.undoStack().count(), 1);
  QVERIFY(settle(model));

  ViewConfig filter = iso;
  filter.choice.filter = btv::FilterKind::CatmullRom;
  filter.requested.reset();
  model.editConfig(0, filter);
  QCOMPARE(model.undoStack().count(), 2);
  QVERIFY(model.undoStack().undoText().contains(QStringLiteral("Catmull")));
  // The new filter converts in the background; then the view shows its volume.
  QVERIFY(model.converter().busy());
  QVERIFY(settle(model));
  QVERIFY(model.content(0).choice == filter.choice);
  const auto catmullRom = model.content(0).volume;
  QVERIFY(catmullRom);

  // Undo: the B-spline volume again (from the cache, nothing converts), then the isovalue.
  model.undoStack().undo();
  QCOMPARE(model.config(0), iso);
  QVERIFY(!model.converter().busy());
  QVERIFY(model.content(0).choice == original.choice);
  QVERIFY(model.content(0).volume != catmullRom);
  model.undoStack().undo();
  QCOMPARE(model.config(0), original);
  QVERIFY(!model.undoStack().canUndo());

  // Redo both: the edits come back in order.
  model.undoStack().redo();
  QCOMPARE(model.config(0), iso);
  model.undoStack().redo();
  QCOMPARE(model.config(0), filter);
  QVERIFY(settle(model));
  QCOMPARE(model.content(0).volume, catmullRom);
  QVERIFY(!model.undoStack().canRedo());
}

void WorkstationModelTest::aDragOfOneIsovalueIsOneUndoStep() {
  WorkstationModel model(nullptr);
  prepare(model);
  QVERIFY(openAndWait(model, QStringLiteral("sphere:20")));
  const ViewConfig original = model.config(0);
  ViewConfig c = original;
  for (int step = 1; step <= 5; ++step) {
    c.surfaces[0].value = original.surfaces[0].value * (1.0f - 0.05f * static_cast<float>(step));
    model.editConfig(0, c);
  }
  QCOMPARE(model.undoStack().count(), 1);
  // Another surface's isovalue is another step; so is a colour.
  ViewConfig other = c;
  other.surfaces[1].value += 0.01f;
  model.editConfig(0, other);
  ViewConfig colour = other;
  colour.surfaces[0].color = {1.0f, 0.0f, 0.0f};
  model.editConfig(0, colour);
  QCOMPARE(model.undoStack().count(), 3);
  model.undoStack().undo();
  model.undoStack().undo();
  QCOMPARE(model.config(0), c);
  model.undoStack().undo();
  QCOMPARE(model.config(0), original);
  QVERIFY(settle(model));
}

void WorkstationModelTest::aNewLayoutCopiesTheFirstViewAndLinksCameras() {
  WorkstationModel model(nullptr);
  prepare(model);
  QVERIFY(openAndWait(model, QStringLiteral("sphere:20")));
  btv::Camera camera = model.session().view(0).camera;
  camera.zoom = 2.5;
  model.setCamera(0, camera);
  model.setLayout(2);
  QCOMPARE(model.layout(), 2);
  // The second view shown for the first time is a copy of the first, with its volume.
  QCOMPARE(model.config(1), model.config(0));
  QCOMPARE(model.session().view(1).camera, camera);
  QCOMPARE(model.content(1).volume, model.content(0).volume);
  QCOMPARE(model.content(1).scanId, model.session().scan().id);

  // Linked: a camera moved by the user in one view moves the other, as an interaction.
  std::vector<ViewChange> followed;
  connect(&model, &WorkstationModel::viewChanged, this, [&](int i, const ViewChange &ch) {
    if (i == 1)
      followed.push_back(ch);
  });
  camera.zoom = 0.5;
  model.session().viewState(0).camera = camera;
  model.cameraEdited(0);
  QCOMPARE(model.session().view(1).camera, camera);
  QCOMPARE(followed.size(), std::size_t{1});
  QVERIFY(followed[0].camera && followed[0].interacting);
  // Unlinked: it stays.
  model.setLinked(false);
  camera.zoom = 3.0;
  model.session().viewState(0).camera = camera;
  model.cameraEdited(0);
  QVERIFY(model.session().view(1).camera.zoom != 3.0);
  // Linked again: it follows the active view at once.
  model.setLinked(true);
  QCOMPARE(model.session().view(1).camera.zoom, 3.0);
  // Back to one view: the active second view hands over to the first.
  model.setActive(1);
  model.setLayout(1);
  QCOMPARE(model.active(), 0);
}

void WorkstationModelTest::aNewScanClearsTheCursorAndTheUndoStack() {
  WorkstationModel model(nullptr);
  prepare(model);
  QVERIFY(openAndWait(model, QStringLiteral("sphere:20")));
  const std::uint64_t first = model.session().scan().id;
  const btv::IVec3 firstDims = model.content(0).volume->dims();
  QSignalSpy cursor(&model, &WorkstationModel::cursorChanged);
  model.setCursor(Eigen::Vector3d(1.0, 2.0, 3.0));
  QCOMPARE(cursor.size(), 1);
  QVERIFY(model.cursor());
  ViewConfig c = model.config(0);
  c.surfaces[0].value *= 0.9f;
  model.editConfig(0, c);
  QVERIFY(settle(model));
  QVERIFY(model.undoStack().canUndo());

  QVERIFY(openAndWait(model, QStringLiteral("sphere:16")));
  QVERIFY(model.session().scan().id != first);
  QVERIFY(!model.cursor()); // a point of the previous scan
  QCOMPARE(cursor.size(), 2);
  QVERIFY(!model.undoStack().canUndo()); // edits of the previous scan's views
  for (int i = 0; i < WorkstationModel::kMaxViews; ++i)
    QVERIFY(model.content(i).scanId == model.session().scan().id || !model.content(i).volume);
  QVERIFY(model.content(0).volume);
  QVERIFY(model.content(0).volume->dims() != firstDims);
}

} // namespace btview

namespace btview {

void WorkstationModelTest::measurementsAreUndoableCommands() {
  WorkstationModel model(nullptr);
  prepare(model);
  QVERIFY(openAndWait(model, QStringLiteral("sphere:20")));
  QSignalSpy changed(&model, &WorkstationModel::measurementsChanged);
  // Without a tool, a pick measures nothing.
  model.addMeasurePoint(Eigen::Vector3d(1, 2, 3));
  QVERIFY(model.measurements().empty());
  model.setMeasureTool(MeasureTool::Distance);
  model.addMeasurePoint(Eigen::Vector3d(1, 2, 3));
  QCOMPARE(model.measurePending().size(), std::size_t{1});
  QVERIFY(model.measurements().empty());
  model.addMeasurePoint(Eigen::Vector3d(4, 6, 3));
  QCOMPARE(model.measurements().size(), std::size_t{1});
  QVERIFY(model.measurePending().empty());
  QCOMPARE(model.measurements()[0].value(), 5.0);
  QVERIFY(model.measurements()[0].text().endsWith(QStringLiteral(" mm")));
  model.setMeasureTool(MeasureTool::Angle);
  for (const Eigen::Vector3d &p :
       {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 2)})
    model.addMeasurePoint(p);
  QCOMPARE(model.measurements().size(), std::size_t{2});
  QVERIFY(std::abs(model.measurements()[1].value() - 90.0) < 1e-12);
  QVERIFY(changed.count() > 3);
  // Undo and redo, a removal undone.
  model.undoStack().undo();
  QCOMPARE(model.measurements().size(), std::size_t{1});
  model.undoStack().redo();
  QCOMPARE(model.measurements().size(), std::size_t{2});
  model.removeMeasurement(0);
  QCOMPARE(model.measurements().size(), std::size_t{1});
  QVERIFY(model.measurements()[0].isAngle());
  model.undoStack().undo();
  QCOMPARE(model.measurements().size(), std::size_t{2});
  QCOMPARE(model.measurements()[0].value(), 5.0);
  // The slices draw them.
  QCOMPARE(model.sliceScene(0).measurements.size(), std::size_t{2});
  // A new scan starts without them.
  QVERIFY(openAndWait(model, QStringLiteral("sphere:16")));
  QVERIFY(model.measurements().empty());
}

} // namespace btview
