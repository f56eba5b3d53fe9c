#pragma once
// The workstation's model without widgets: opening scans, undo and redo of the user's edits,
// the layout, the camera linking and the cursor. Its conversions run on the real Converter.
#include <QObject>

namespace btview {

class WorkstationModelTest : public QObject {
  Q_OBJECT

private slots:
  void openingAScanGivesTheShownViewsItsVolume();
  void undoAndRedoIsovalueAndFilterEdits();
  void aDragOfOneIsovalueIsOneUndoStep();
  void aNewLayoutCopiesTheFirstViewAndLinksCameras();
  void aNewScanClearsTheCursorAndTheUndoStack();
  void measurementsAreUndoableCommands();
};

} // namespace btview
