#pragma once
// The workstation's non-GUI pieces: volume cache, filter choices, presets, orientation letters,
// screenshot metadata, and mesh export from the BT volume.
#include <QObject>

namespace btview {

class ModelTest : public QObject {
  Q_OBJECT

private slots:
  void cacheEvictsLeastRecentlyUsed();
  void filterChoiceRoundTrip();
  void usableChoices();
  void presetsInHounsfield();
  void presetsFromHistogram();
  void orientationLettersSupineAndProne();
  void orientationMarkerScalesWithExports();
  void orientationMarkerMarksAssumedLetters();
  void sessionFileRoundTrip();
  void metadataNamesTheView();
  void meshExportFromBtVolume();
  void planFitsTheGpuBeforeConverting();
  void planReplacementIsPerScan();
  void compositorTilesAndMetadata();
  void cacheKeepsOnlyTheCurrentScan();
  void sessionGivesEachScanItsOwnIdentity();
  void newScanSettingsFollowThePlanAndThePreset();
  void sessionPlansWhatItsViewsNeed();
  void framePacingLearnsFromTheFramesShown();
  void sceneOverlayDrawsPlanesAndCursor();
  void layoutsListViewsOfMixedKinds();
  void sliceOfAnOnDemandVolumeDimsWhatIsNotConverted();
};

} // namespace btview
