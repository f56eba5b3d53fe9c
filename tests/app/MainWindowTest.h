#pragma once
// Drives the real btview window under Xvfb: open the bundled head CT, convert in the
// background, presets, the 2x2 layout with another filter, screenshots with metadata, cancel,
// a broken file, the German translation and batch mode. The functions run in order and build
// on each other, as a user's session would.
#include "RenderWorker.h"

#include <QObject>

#include <memory>

namespace btview {

class MainWindow;

class MainWindowTest : public QObject {
  Q_OBJECT

public:
  MainWindowTest();
  ~MainWindowTest() override;

private slots:
  void initTestCase();
  void init();
  void openAndConvert();
  void skinOverBonePreset();
  void zoomMagnifiesWithoutClipping();
  void dragRendersAtReducedResolutionThenFull();
  void dragShowsPreviewThenExactFrame();
  void layout2x2WithAnotherFilter();
  void screenshotCarriesMetadata();
  void marchingCubesReference();
  void hiddenViewsReleaseTheGpu();
  void screenshotThroughTheDialogs();
  void screenshotCancelled();
  void surfaceColourThroughTheDialog();
  void meshExportThroughTheMenu();
  void dicomSearchCancelled();
  void cancelKeepsThePreviousView();
  void truncatedFileShowsAnError();
  void germanMenus();
  void qtDialogsTranslated();
  void dicomFolderWithSeriesPicker();
  void rawFileDroppedThroughTheDialog();
  void histogramMarkerMovesTheIsovalue();
  void newScanNeverShowsThePrevious();
  void newScanNeverShowsThePreviousOnTheCpu();
  void cpuBackendDrawsTheScan();
  void automaticPlansForTheCpu();
  void gpuRefusalFallsBackToTheCpu();
  void clickPutsTheCursorOnTheExactSurface();
  void editMenuUndoesThePanelsEdits();
  void assumedOrientationIsMarkedAndCanBeChanged();
  void mprLayoutLinksTheSlicesAndTheCursor();
  void sliceDragsTheCropBoxEdge();
  void viewDragsTheCropBoxFace();
  void batchWritesTheMprLayout();
  void sliceLayoutPutsTheAxialBesideThe3D();
  void compareLayoutShowsTheSamplesBesideTheReconstruction();
  void pacsSearchRetrieveOpenAndSendBack();
  void clipDialogCutsTheViewsAndUndoes();
  void sessionRestoresTheViewsAndRefusesAMissingScan();
  void twoPicksMeasureAChordInMillimetres();
  void cancelInEveryPhase();
  void planFallbackIsPerScan();
  void viewsDrawTexturesWithoutReadback();
  void slowFramesRefineAndStopForNewerOnes();
  void twoViewsOfOneVolumeUploadOnce();
  void twoViewsOfOneVolumeShareItsCulls();
  void cropAndPruningFromMemory();
  void largeScanConvertsOnDemand();
  void streamedBricksDrawAsTheyArrive();
  void isovalueChangeStreamsItsBricks();
  void streamedSlabsComeNearestTheViewFirst();
  void onDemandEvictsWithinTheBrickBudget();
  void largeScanShowsItsPreviewWhileConverting();
  void tooSmallGpuBudgetKeepsThePreviousScan();
  void projectionLivesInTheCamera();
  void memoryStaysWithinBudget();
  void sharedScansInTurn();
  void fullChestCtOnDemand();
  void importWarningsInTheStatusBar();
  void aboutNamesTheVersions();
  void batchScreenshot();
  void batchMatchesBtvolRender();
  void cleanupTestCase();

private:
  /// newScanNeverShowsThePrevious with the exact frames drawn by `backend`.
  void checkNewScanNeverShowsThePrevious(RenderWorker::Backend backend);
  std::unique_ptr<MainWindow> m_window;
  int m_functionsRun = 0; ///< test functions run so far (init)
};

} // namespace btview
