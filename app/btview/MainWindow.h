#pragma once
/// @file MainWindow.h
/// @brief The BTView workstation window: views, side panel, log, menus and background work.

#include "CommandLine.h"
#include "ControlPanel.h"
#include "Converter.h"
#include "PacsDialog.h"
#include "Session.h"
#include "SessionFile.h"
#include "SliceWidget.h"
#include "ViewWidget.h"
#include "VolumeCache.h"
#include "WorkstationModel.h"

#include "core/Progress.h"
#include "io/Dicom.h"

#include <QFutureWatcher>
#include <QMainWindow>
#include <QTranslator>

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>

class QAction;
class QActionGroup;
class QDockWidget;
class QGridLayout;
class QLabel;
class QListWidget;
class QMenu;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QToolBar;

namespace btview {

/// @brief The main window. It owns four ViewWidgets (one, two or four are shown), the control
/// panel that edits the active view, the log panel and the Converter that loads and converts
/// scans in the background. A view keeps showing its current volume until its new one is
/// ready; a failed or cancelled conversion leaves every view as it was.
///
/// Usage:
/// @code
///   MainWindow w;
///   w.show();
///   w.openPath("/data/ct-folder");   // series picker, then background conversion
///   w.setViewLayout(QStringLiteral("2x2")); // four 3D views to compare filters
/// @endcode
class MainWindow : public QMainWindow {
  Q_OBJECT

public:
  explicit MainWindow(QWidget *parent = nullptr);
  ~MainWindow() override;

  /// Opens any input: a folder or DICOM file (series picker when it holds several), a raw file
  /// (asks for its description), NRRD, MetaImage, NIfTI, SLC, .btv, or ":sample".
  void openPath(const QString &path);
  /// Loads and converts `source` in the background for every shown view.
  void openScan(const ScanSource &source);
  /// The same for a scan already in memory: `inMemory` is cropped to `source.load.crop` (or
  /// used as it is) instead of reading the file.
  void openScan(const ScanSource &source, std::shared_ptr<const btv::ScalarVolume> inMemory);
  void openSample();
  /// Applies PATH, --filter, --iso, --layout, --filters, --view, --phong, --perspective.
  void applyCommandLine(const CommandLine &commandLine);

  /// Shows `layout` (Layout.h): its 3D and slice views in its grid.
  void setViewLayout(const Layout &layout);
  /// Shows the layout named `id` ("1", "1x2", "2x2", "mpr", "slice", "compare"); false for an
  /// unknown id.
  bool setViewLayout(const QString &id);
  [[nodiscard]] const Layout &viewLayout() const { return m_model->viewLayout(); }
  /// The first slice view of `axis` that the layout shows (else the first of that axis).
  [[nodiscard]] SliceWidget *sliceView(btv::SliceAxis axis) const;
  /// The widget of the model's slice view `view` (0 .. kSliceViews - 1).
  [[nodiscard]] SliceWidget *sliceViewAt(int view) const {
    return m_slices.at(static_cast<std::size_t>(view));
  }
  [[nodiscard]] ViewWidget *view(int index) const {
    return m_views[static_cast<std::size_t>(index)];
  }
  [[nodiscard]] int activeView() const { return m_model->active(); }
  /// How long a screenshot renders before its progress dialog (with Cancel) appears.
  void setProgressDialogDelay(int milliseconds) { m_progressDelayMs = milliseconds; }
  void setActiveView(int index);
  /// Gives the active view a new configuration; a new filter choice converts in the background.
  void applyConfig(int index, const ViewConfig &config);
  void setStandardView(btv::StandardView view);
  void setCamerasLinked(bool linked);
  /// The active view's projection (and its linked views'): kept in their cameras.
  void setPerspective(bool perspective);
  /// Who draws the exact frames (RenderWorker::setBackend; View > Renderer, --backend): the views
  /// draw again with it, and the status bar says which.
  void setBackend(RenderWorker::Backend backend);
  /// Plans conversions for at most `bytes` of GPU weights (0: what the driver allows), for a GPU
  /// shared with other programs.
  void setGpuBudget(std::uint64_t bytes) { m_model->setGpuBudget(bytes); }
  /// The most bytes of converted bricks an on-demand volume holds (default: half the memory
  /// free at start; 0: no limit). Beyond it the least recently needed bricks are dropped and
  /// converted again when an isovalue needs them.
  void setBrickBudget(std::uint64_t bytes) { m_model->setBrickBudget(bytes); }
  [[nodiscard]] std::uint64_t brickBudget() const { return m_model->brickBudget(); }
  /// The most memory the process may hold while it converts on demand (0: what the process
  /// holds and three quarters of the free memory when a conversion is asked for).
  void setMemoryBudget(std::uint64_t bytes) { m_model->setMemoryBudget(bytes); }
  /// Whether a new scan converted on demand streams its bricks to the views as they convert
  /// (unset: where the GPU is hardware, not software OpenGL).
  void setStreamBricks(std::optional<bool> on) { m_model->setStreamBricks(on); }
  [[nodiscard]] std::uint64_t memoryBudget() const { return m_model->memoryBudget(); }
  /// The weight bytes conversions are planned for: the budget, within what the driver allows.
  [[nodiscard]] std::uint64_t gpuPlanningBytes() const { return m_model->gpuPlanningBytes(); }
  /// The limits the next conversion is planned within (gpuPlanningBytes, the brick budget).
  [[nodiscard]] ConversionBudgets budgets() const { return m_model->budgets(); }

  /// Renders the active view (or the layout) offscreen at `size` and writes a PNG with metadata.
  bool saveScreenshot(const QString &path, QSize size, bool wholeLayout, bool transparent,
                      QString *error = nullptr);
  /// File › Open from PACS: the dialog (made on first use, kept); a series it retrieves opens.
  PacsDialog *openFromPacs();
  /// File › Send View (or Layout) to PACS: the picture at the window's size as a DICOM
  /// Secondary Capture of the scan's patient and study, kept in the sent folder and stored on
  /// the node in the background; pacsSent() tells how it ended.
  void sendToPacs(bool wholeLayout);
  /// The image saveScreenshot would write.
  /// With `metadata`, also its PNG text (Compositor::metadata).
  btv::Result<QImage> renderScreenshot(QSize size, bool wholeLayout, bool transparent,
                                       std::map<QString, QString> *metadata = nullptr);
  /// Crops the current scan (from the whole scan in memory, no file is read again) to `region`,
  /// or returns to the whole scan without one, and converts it for the shown views, keeping
  /// their isosurfaces. The crop is a new scan: frames of the previous one are not shown.
  void cropScan(const std::optional<btv::Region> &region);
  /// The crop of the current scan (none: the whole scan).
  [[nodiscard]] const std::optional<btv::Region> &crop() const {
    return session().scan().source.load.crop;
  }
  /// The near-background pruning of every view's upload (a change uploads again).
  void setPruning(const btv::UploadOptions &options);
  [[nodiscard]] const btv::UploadOptions &pruning() const { return session().upload(); }
  /// The whole scan the current one was cropped from (the current scan when it is not cropped).
  [[nodiscard]] const std::shared_ptr<const btv::ScalarVolume> &wholeScan() const {
    return session().scan().uncropped ? session().scan().uncropped : session().scan().samples;
  }

  /// Applies `letters` (such as "LPI", btv::LoadOptions::orientation) to scans whose files give
  /// no orientation, from now on and to the scan shown if it is one (it opens again).
  void setAssumedOrientation(const QString &letters);
  /// What reproduces the views now (File > Save Session).
  [[nodiscard]] SessionFile currentSession() const;
  /// Writes currentSession() to `path` as JSON (docs/session.md).
  bool saveSession(const QString &path, QString *error = nullptr);
  /// Opens `path`'s scan and, once it is converted, restores its views (sessionRestored). A
  /// session that cannot be read, or whose scan is missing, says so and changes nothing.
  bool restoreSession(const QString &path);

  /// The shown views keep only what `clipping` keeps (an undoable edit of each view's settings).
  void setClipping(const btv::Clipping &clipping);

  /// Switches the user interface language: "en", "de" or "fr".
  void setLanguage(const QString &code);
  [[nodiscard]] QString language() const { return m_language; }

  [[nodiscard]] ControlPanel *controlPanel() const { return m_panel; }
  [[nodiscard]] RenderWorker *renderWorker() const { return m_renderer; }
  [[nodiscard]] Converter &converter() { return m_model->converter(); }
  /// The model the window shows.
  [[nodiscard]] WorkstationModel &model() { return *m_model; }
  [[nodiscard]] const Session &session() const { return m_model->session(); }
  [[nodiscard]] VolumeCache &cache() { return m_model->session().volumes(); }
  [[nodiscard]] const std::shared_ptr<const btv::ScalarVolume> &scan() const {
    return session().scan().samples;
  }
  [[nodiscard]] QString scanName() const { return session().scan().name; }
  [[nodiscard]] std::uint64_t scanId() const { return session().scan().id; }
  [[nodiscard]] QMenu *fileMenu() const { return m_fileMenu; }
  [[nodiscard]] QString logText() const;
  /// The cursor: the exact surface point a click on a 3D view found (RenderWorker::pick), in
  /// patient coordinates (LPS, mm); none before a click or after a new scan.
  [[nodiscard]] const std::optional<Eigen::Vector3d> &cursorPoint() const {
    return m_model->cursor();
  }
  void setCursorPoint(const std::optional<Eigen::Vector3d> &patient);
  /// "R 12.3  A 45.6  S 78.9 mm": patient coordinates with their directions.
  static QString patientText(const Eigen::Vector3d &patient);

signals:
  /// The cursor moved (a click on a surface, a new scan's reset).
  void cursorChanged();
  /// An error was shown to the user (dialog and log).
  void errorShown(const QString &message);
  /// A session's views are back (restoreSession).
  void sessionRestored();
  /// A background conversion ended; `ok` is false when it failed or was cancelled.
  void conversionEnded(bool ok);
  /// A Send to PACS ended: `message` names the file and the node, or why it failed.
  void pacsSent(bool ok, const QString &message);

protected:
  void closeEvent(QCloseEvent *event) override;
  /// Cancels the conversion and the DICOM folder search, whichever runs.
  void cancelBackgroundWork();
  void changeEvent(QEvent *event) override;
  void dragEnterEvent(QDragEnterEvent *event) override;
  void dropEvent(QDropEvent *event) override;

private:
  void createActions();
  void createMenus();
  void createDocks();
  void createStatusBar();
  void createToolBar();
  void retranslateUi();
  /// Edit > Undo and Redo name the command they undo or redo.
  void updateUndoActions();
  /// View > Window/Level: the scan's presets (btv::windowPresets), the one in use checked.
  void updateWindowMenu();
  void updateWindowChecks();
  /// View > Slice Shows the BT Reconstruction: of the slice view last used that the layout
  /// shows (else its first), enabled where the layout has slices.
  void updateSliceChecks();
  /// The slice view the window's slice actions act on.
  [[nodiscard]] int currentSliceView() const;
  void loadSettings();
  void saveSettings();
  void updateRecentMenu();
  void addRecent(const QString &path);

  void showError(const QString &message);
  void log(const QString &message);
  void onConversionStarted(const QString &what);
  /// Shows or hides the status bar's stage, progress bar and Cancel button.
  void setProgressShown(bool shown);
  void onProgress(double fraction, double eta, const QString &stage);
  void onConversionFinished();
  /// A new scan became the session's: its statistics, partitions, recent entry and warnings.
  void onScanAdopted();
  /// View `index` of the model changed: its widget draws the change.
  void onViewChanged(int index, const ViewChange &change);
  void onCursorChanged();
  /// The measurements list, the views' drawings of them.
  void onMeasurementsChanged();
  void onDicomScanned();
  /// Shows the scan's import warnings (tilt, uneven spacing, missing slices) in the status bar.
  void showScanWarnings();
  void onViewActivated(ViewWidget *view);
  /// The model's active view changed: frames, panel, lighting and projection follow it.
  void onActiveChanged();
  void onPicked(ViewWidget *view, const PickResult &result);
  void updateStatus();
  void updateCaptions();
  [[nodiscard]] std::vector<ViewWidget *> shownViews() const;

  void openFileDialog();
  void openFolderDialog();
  void saveScreenshotDialog();
  /// The active view, or the whole layout (`layout` says which it was), rendered at the window's
  /// size; none when it was cancelled (`cancelled` logged) or failed (`fail` told why).
  std::optional<QImage> pictureAtWindowSize(bool wholeLayout, bool &layout,
                                            const QString &cancelled,
                                            const std::function<void(QString)> &fail);
  /// Copies the active view, or the whole layout, at the window's size.
  void copyToClipboard(bool wholeLayout);
  void exportMeshDialog();
  /// Marks in the panel the partitions the scan does not fit whole (they convert on demand).
  void updatePartitionFit();
  /// File > Crop and Pruning: RegionDialog, then cropScan() and setPruning().
  void regionDialog();
  /// "<scan>_<filter>[_<what>]_<date>.<extension>" in the last folder saved to.
  [[nodiscard]] QString suggestedFileName(const QString &what, const QString &extension) const;
  /// View > Orientation of Scans Without One: the patient directions of such a scan's axes
  /// (btv::LoadOptions::orientation); the scan shown, if it is one, opens again with them.
  void assumedOrientationDialog();
  /// View > Clipping: the crop box and the clip plane of the shown views (ClipDialog).
  void clipDialog();
  void saveSessionDialog();
  void openSessionDialog();
  /// Gives the views the pending session's settings (its scan is converted).
  void applyRestore();
  void showAbout();
  /// Help > User Guide: docs/user-guide.md, compiled in.
  void showUserGuide();
  /// Says once, in the log and the status bar, when OpenGL is software rendering.
  void noteSoftwareGl();

  std::vector<ViewWidget *> m_views = std::vector<ViewWidget *>(Session::kMaxViews);
  RenderWorker *m_renderer = nullptr; ///< renders every view (created before them)
  /// The model: session, conversions, layout, linking, cursor and undo. Created before the
  /// views, which draw its view states.
  std::unique_ptr<WorkstationModel> m_model;
  int m_progressDelayMs = 500;
  QGridLayout *m_grid = nullptr;
  ControlPanel *m_panel = nullptr;
  QDockWidget *m_panelDock = nullptr, *m_logDock = nullptr;
  QWidget *m_panelScroll = nullptr;
  QPlainTextEdit *m_log = nullptr;
  QProgressBar *m_progress = nullptr;
  bool m_softwareGlNoted = false;
  QLabel *m_warningLabel = nullptr;
  QLabel *m_memoryLabel = nullptr;
  QLabel *m_cursorLabel = nullptr;
  QLabel *m_stage = nullptr, *m_gpuLabel = nullptr, *m_tetLabel = nullptr, *m_timeLabel = nullptr;
  QPushButton *m_cancel = nullptr;

  QToolBar *m_toolBar = nullptr;
  QMenu *m_editMenu = nullptr;
  QMenu *m_fileMenu = nullptr, *m_recentMenu = nullptr, *m_viewMenu = nullptr,
        *m_layoutMenu = nullptr, *m_backendMenu = nullptr, *m_settingsMenu = nullptr,
        *m_languageMenu = nullptr, *m_helpMenu = nullptr;
  QAction *m_openAct = nullptr, *m_openFolderAct = nullptr, *m_openSampleAct = nullptr,
          *m_screenshotAct = nullptr, *m_copyAct = nullptr, *m_copyLayoutAct = nullptr,
          *m_meshAct = nullptr, *m_regionAct = nullptr, *m_quitAct = nullptr, *m_resetAct = nullptr,
          *m_perspectiveAct = nullptr, *m_goochAct = nullptr, *m_phongAct = nullptr,
          *m_linkAct = nullptr, *m_cancelAct = nullptr, *m_aboutAct = nullptr,
          *m_guideAct = nullptr, *m_logAct = nullptr, *m_panelAct = nullptr, *m_undoAct = nullptr,
          *m_redoAct = nullptr, *m_orientationAct = nullptr, *m_clipAct = nullptr,
          *m_sliceReconAct = nullptr, *m_saveSessionAct = nullptr, *m_openSessionAct = nullptr;
  std::array<QAction *, 6> m_standardActs{};
  std::vector<QAction *> m_layoutActs;         ///< one per layout (btview::layouts())
  std::vector<SliceWidget *> m_slices;         ///< by the model's slice view
  int m_lastSlice = 0;                         ///< the slice view last clicked or focused
  QString m_savedLayout = QStringLiteral("1"); ///< the settings' layout id
  QMenu *m_windowMenu = nullptr;               ///< View > Window/Level: the scan's presets
  QMenu *m_measureMenu = nullptr;
  std::array<QAction *, 3> m_measureActs{}; ///< cursor only, distance, angle
  QDockWidget *m_measureDock = nullptr;
  QListWidget *m_measureList = nullptr;
  QPushButton *m_removeMeasure = nullptr;
  std::array<QAction *, 3> m_backendActs{}; ///< View > Renderer: automatic, GPU, CPU
  std::array<QAction *, 3> m_languageActs{};
  QActionGroup *m_lightingGroup = nullptr;

  QString m_pendingName;                       ///< display name of the scan being opened
  std::optional<SessionFile> m_pendingRestore; ///< restoreSession: applied once its scan is in
  QString m_restorePath;
  QStringList m_recent;
  QString m_lastSaveDir;
  QFutureWatcher<std::shared_ptr<btv::Result<btv::DicomScan>>> m_dicomWatcher;
  PacsDialog *m_pacsDialog = nullptr;
  QAction *m_pacsAct = nullptr, *m_sendViewAct = nullptr, *m_sendLayoutAct = nullptr;
  QFutureWatcher<QString> m_sendWatcher; ///< a Send to PACS: its error, or empty
  /// Cancels the DICOM folder search (Esc, the Cancel button, closing the window).
  std::shared_ptr<btv::CancelToken> m_dicomCancel;
  QString m_dicomPath;
  QFutureWatcher<QString> m_meshWatcher;
  threads::Mailbox m_inbox; ///< progress of the DICOM search and the mesh export
  std::shared_ptr<btv::CancelToken> m_meshCancel;
  QTranslator m_translator, m_qtTranslator;
  QString m_language = QStringLiteral("en");
};

} // namespace btview
