// MainWindow: construction, menus, docks, status bar, translations and settings. The actions
// themselves (opening, conversion, screenshots, export) are in MainWindowActions.cpp, the
// cursor in MainWindowCursor.cpp and the log and messages in MainWindowMessages.cpp.
#include "MainWindow.h"

#include "AboutDialog.h"
#include "SampleScan.h"
#include "Threads.h"

#include "core/Convolve.h"
#include "scene/Slice.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileInfo>
#include <QGridLayout>
#include <QLabel>
#include <QLibraryInfo>
#include <QListWidget>
#include <QLocale>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QTextBrowser>
#include <QThreadPool>
#include <QToolBar>
#include <QVBoxLayout>

#include <omp.h>

namespace btview {

namespace {
constexpr int kMaxRecent = 8;
const char *const kLanguages[] = {"en", "de", "fr"};
} // namespace

MainWindow::MainWindow(QWidget *parent) : QMainWindow(parent) {
  setObjectName(QStringLiteral("MainWindow"));
  setAcceptDrops(true);
  // One render thread and context for every view: a volume shown in two views is uploaded once.
  m_renderer = new RenderWorker(this);
  m_model = std::make_unique<WorkstationModel>(m_renderer);
  auto *central = new QWidget(this);
  m_grid = new QGridLayout(central);
  m_grid->setContentsMargins(0, 0, 0, 0);
  m_grid->setSpacing(2);
  for (std::size_t i = 0; i < m_views.size(); ++i) {
    auto *v = new ViewWidget(m_renderer, m_model->session().viewState(static_cast<int>(i)),
                             m_model->session().content(static_cast<int>(i)), central);
    v->setObjectName(QStringLiteral("view%1").arg(i));
    m_model->setConfig(static_cast<int>(i), ControlPanel::withFourSurfaces(ViewConfig{}));
    connect(v, &ViewWidget::activated, this, &MainWindow::onViewActivated);
    connect(v, &ViewWidget::cameraEdited, this,
            [this, i] { m_model->cameraEdited(static_cast<int>(i)); });
    connect(v, &ViewWidget::frameRendered, this, &MainWindow::updateStatus);
    connect(v, &ViewWidget::renderError, this, [this](const QString &m) { log(m); });
    connect(v, &ViewWidget::renderNote, this, [this](const QString &m) { log(m); });
    connect(v, &ViewWidget::picked, this, &MainWindow::onPicked);
    // A drag of the crop box's handles: every shown view follows, one undo step at the end.
    connect(v, &ViewWidget::clippingDragged, m_model.get(),
            [this](const btv::Clipping &c) { m_model->setClipping(c, true); });
    connect(v, &ViewWidget::clippingDragEnded, m_model.get(), &WorkstationModel::editClipping);
    m_views[i] = v;
  }
  for (int i = 0; i < m_model->sliceViews(); ++i) {
    auto *s = new SliceWidget(m_model.get(), i, central);
    s->hide();
    connect(s, &SliceWidget::activated, this, [this](int view) {
      m_lastSlice = view;
      updateSliceChecks();
    });
    m_slices.push_back(s);
  }
  setCentralWidget(central);

  createDocks();
  createActions();
  createMenus();
  createToolBar();
  createStatusBar();

  connect(m_panel, &ControlPanel::projectionEdited, this, &MainWindow::setPerspective);
  connect(m_panel, &ControlPanel::configEdited, this, [this](const ViewConfig &c) {
    // Dragging an isovalue (histogram marker, spin box) is an interaction: reduced-resolution
    // frames follow it, the full resolution comes once it settles.
    std::vector<float> before, after;
    for (const Surface &s : view(session().active())->config().surfaces)
      before.push_back(s.value);
    for (const Surface &s : c.surfaces)
      after.push_back(s.value);
    if (before != after)
      view(session().active())->beginInteraction();
    ViewConfig edited = c;
    // The panel shows the filter in use; the user's own choice behind a plan's replacement
    // stays until the user picks another filter.
    if (edited.choice == view(session().active())->config().choice)
      edited.requested = view(session().active())->config().requested;
    m_model->editConfig(m_model->active(), edited);
  });
  Converter &converter = m_model->converter();
  connect(&converter, &Converter::started, this, &MainWindow::onConversionStarted);
  connect(&converter, &Converter::progress, this, &MainWindow::onProgress);
  connect(m_model.get(), &WorkstationModel::conversionEnded, this, [this](bool ok) {
    onConversionFinished();
    // A session's scan is in: its views come back.
    if (m_pendingRestore && !m_model->converter().busy()) {
      if (ok && session().scan().samples)
        applyRestore();
      else if (!ok)
        m_pendingRestore.reset();
    }
    emit conversionEnded(ok);
  });
  connect(m_model.get(), &WorkstationModel::viewChanged, this, &MainWindow::onViewChanged);
  connect(m_model.get(), &WorkstationModel::captionsChanged, this, &MainWindow::updateCaptions);
  connect(m_model.get(), &WorkstationModel::activeConfigChanged, this, [this] {
    const ViewConfig &c = m_model->config(m_model->active());
    m_panel->setConfig(c);
    (c.phong ? m_phongAct : m_goochAct)->setChecked(true);
  });
  connect(m_model.get(), &WorkstationModel::activeChanged, this, &MainWindow::onActiveChanged);
  connect(m_model.get(), &WorkstationModel::scanAdopted, this, &MainWindow::onScanAdopted);
  connect(m_model.get(), &WorkstationModel::sliceChanged, this, &MainWindow::updateWindowChecks);
  connect(m_model.get(), &WorkstationModel::sliceChanged, this, &MainWindow::updateSliceChecks);
  connect(m_model.get(), &WorkstationModel::layoutChanged, this, &MainWindow::updateSliceChecks);
  updateSliceChecks();
  // The 3D view shows the slice views' planes in their colours.
  const auto showPlanes = [this] {
    const std::vector<PlaneOutline> planes = m_model->slicePlaneOutlines();
    for (std::size_t i = 0; i < m_views.size(); ++i)
      m_views[i]->setSlicePlanes(i == 0 ? planes : std::vector<PlaneOutline>{});
  };
  connect(m_model.get(), &WorkstationModel::sliceChanged, this, showPlanes);
  connect(m_model.get(), &WorkstationModel::layoutChanged, this, showPlanes);
  connect(m_model.get(), &WorkstationModel::scanAdopted, this, showPlanes);
  connect(m_model.get(), &WorkstationModel::cursorChanged, this, &MainWindow::onCursorChanged);
  connect(m_model.get(), &WorkstationModel::measurementsChanged, this,
          &MainWindow::onMeasurementsChanged);
  connect(m_model.get(), &WorkstationModel::message, this, &MainWindow::log);
  connect(m_model.get(), &WorkstationModel::notice, this, [this](const QString &text) {
    log(text);
    statusBar()->showMessage(text, 20000);
  });
  connect(m_model.get(), &WorkstationModel::errorRaised, this, &MainWindow::showError);
  connect(&m_dicomWatcher, &QFutureWatcherBase::finished, this, &MainWindow::onDicomScanned);
  connect(&m_meshWatcher, &QFutureWatcherBase::finished, this, [this] {
    const QString message = threads::takeResult(m_meshWatcher);
    setProgressShown(m_model->converter().busy() || m_dicomWatcher.isRunning());
    // "-": cancelled, "!...": an error, else the summary.
    if (message == QLatin1String("-"))
      log(tr("Mesh export cancelled; nothing was written."));
    else if (message.startsWith(QLatin1String("!")))
      showError(message.mid(1));
    else
      log(message);
  });

  loadSettings();
  retranslateUi();
  setViewLayout(m_savedLayout);
  setActiveView(0);
}

void MainWindow::cancelBackgroundWork() {
  m_model->converter().cancel();
  if (m_dicomCancel)
    m_dicomCancel->cancel();
  if (m_meshCancel)
    m_meshCancel->cancel();
}

MainWindow::~MainWindow() {
  // No worker may outlive the window: cancel, then wait for every background task.
  cancelBackgroundWork();
  m_model->converter().waitForWorker();
  m_dicomWatcher.waitForFinished();
  m_meshWatcher.waitForFinished();
  // The views draw the session's view states: they go before it does.
  for (ViewWidget *&v : m_views) {
    delete v;
    v = nullptr;
  }
  for (SliceWidget *&s : m_slices) {
    delete s;
    s = nullptr;
  }
}

void MainWindow::createDocks() {
  m_panel = new ControlPanel(this);
  m_panel->setObjectName(QStringLiteral("controlPanel"));
  auto *scroll = new QScrollArea(this);
  scroll->setWidget(m_panel);
  scroll->setWidgetResizable(true);
  m_panelDock = new QDockWidget(this);
  m_panelDock->setObjectName(QStringLiteral("panelDock"));
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  m_panelScroll = scroll;
  // Wide enough for the panel in the current language, without a horizontal scroll bar.
  auto fit = [this] { m_panelScroll->setMinimumWidth(m_panel->sizeHint().width() + 24); };
  connect(m_panel, &ControlPanel::retranslated, this, fit);
  fit();
  m_panelDock->setWidget(scroll);
  addDockWidget(Qt::RightDockWidgetArea, m_panelDock);

  m_log = new QPlainTextEdit(this);
  m_log->setObjectName(QStringLiteral("log"));
  m_log->setReadOnly(true);
  m_log->setMaximumBlockCount(5000);
  m_measureDock = new QDockWidget(this);
  m_measureDock->setObjectName(QStringLiteral("measureDock"));
  auto *measures = new QWidget(m_measureDock);
  auto *ml = new QVBoxLayout(measures);
  m_measureList = new QListWidget(measures);
  m_measureList->setObjectName(QStringLiteral("measurementList"));
  m_removeMeasure = new QPushButton(measures);
  m_removeMeasure->setObjectName(QStringLiteral("removeMeasurement"));
  ml->addWidget(m_measureList);
  ml->addWidget(m_removeMeasure);
  m_measureDock->setWidget(measures);
  addDockWidget(Qt::RightDockWidgetArea, m_measureDock);
  connect(m_removeMeasure, &QPushButton::clicked, this,
          [this] { m_model->removeMeasurement(m_measureList->currentRow()); });
  m_logDock = new QDockWidget(this);
  m_logDock->setObjectName(QStringLiteral("logDock"));
  m_logDock->setWidget(m_log);
  addDockWidget(Qt::BottomDockWidgetArea, m_logDock);
  // The views get the space; the log is a few lines until the user drags it larger.
  resizeDocks({m_logDock}, {110}, Qt::Vertical);
}

void MainWindow::createActions() {
  auto make = [this](QAction *&a, const QKeySequence &key, auto slot) {
    a = new QAction(this);
    a->setShortcut(key);
    connect(a, &QAction::triggered, this, slot);
  };
  make(m_openAct, QKeySequence::Open, &MainWindow::openFileDialog);
  make(m_openFolderAct, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O),
       &MainWindow::openFolderDialog);
  make(m_openSampleAct, QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_O), &MainWindow::openSample);
  make(m_orientationAct, QKeySequence(), &MainWindow::assumedOrientationDialog);
  make(m_clipAct, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_K), &MainWindow::clipDialog);
  make(m_sliceReconAct, QKeySequence(),
       [this](bool on) { m_model->setSliceReconstruction(currentSliceView(), on); });
  m_sliceReconAct->setCheckable(true);
  m_sliceReconAct->setObjectName(QStringLiteral("sliceReconstructionAction"));
  auto *measureGroup = new QActionGroup(this);
  const MeasureTool tools[] = {MeasureTool::None, MeasureTool::Distance, MeasureTool::Angle};
  const char *const toolNames[] = {"pickCursor", "measureDistance", "measureAngle"};
  for (std::size_t i = 0; i < m_measureActs.size(); ++i) {
    const MeasureTool t = tools[i];
    make(m_measureActs[i], QKeySequence(), [this, t] { m_model->setMeasureTool(t); });
    m_measureActs[i]->setCheckable(true);
    m_measureActs[i]->setObjectName(QString::fromLatin1(toolNames[i]));
    measureGroup->addAction(m_measureActs[i]);
  }
  m_measureActs[0]->setChecked(true);
  make(m_saveSessionAct, QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_S),
       &MainWindow::saveSessionDialog);
  make(m_openSessionAct, QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_L),
       &MainWindow::openSessionDialog);
  m_clipAct->setObjectName(QStringLiteral("clipAction"));
  m_orientationAct->setObjectName(QStringLiteral("orientationAction"));
  make(m_undoAct, QKeySequence::Undo, [this] { m_model->undoStack().undo(); });
  make(m_redoAct, QKeySequence::Redo, [this] { m_model->undoStack().redo(); });
  m_undoAct->setObjectName(QStringLiteral("undoAction"));
  m_redoAct->setObjectName(QStringLiteral("redoAction"));
  connect(&m_model->undoStack(), &QUndoStack::indexChanged, this, &MainWindow::updateUndoActions);
  connect(&m_model->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateUndoActions);
  make(m_screenshotAct, QKeySequence::Save, &MainWindow::saveScreenshotDialog);
  make(m_copyAct, QKeySequence::Copy, [this] { copyToClipboard(false); });
  make(m_copyLayoutAct, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C),
       [this] { copyToClipboard(true); });
  make(m_meshAct, QKeySequence(Qt::CTRL | Qt::Key_E), &MainWindow::exportMeshDialog);
  make(m_pacsAct, QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_P), [this] { openFromPacs(); });
  make(m_sendViewAct, QKeySequence(), [this] { sendToPacs(false); });
  make(m_sendLayoutAct, QKeySequence(), [this] { sendToPacs(true); });
  m_pacsAct->setObjectName(QStringLiteral("pacsAction"));
  make(m_regionAct, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_X), &MainWindow::regionDialog);
  make(m_quitAct, QKeySequence::Quit, &QWidget::close);
  make(m_cancelAct, QKeySequence(Qt::Key_Escape), [this] { cancelBackgroundWork(); });
  make(m_guideAct, QKeySequence::HelpContents, &MainWindow::showUserGuide);
  make(m_aboutAct, QKeySequence(), &MainWindow::showAbout);
  make(m_resetAct, QKeySequence(Qt::CTRL | Qt::Key_R), [this] {
    for (ViewWidget *v :
         session().linked() ? shownViews() : std::vector<ViewWidget *>{view(session().active())})
      v->resetCamera();
  });
  for (std::size_t i = 0; i < m_standardActs.size(); ++i) {
    const auto sv = static_cast<btv::StandardView>(i);
    make(m_standardActs[i], QKeySequence(Qt::CTRL | (Qt::Key_1 + static_cast<int>(i))),
         [this, sv] { setStandardView(sv); });
  }
  // Ctrl+Alt+1, 2, 4 for the 3D layouts as their views, then 5, 6, 7 for those with slices.
  const int keys[] = {1, 2, 4, 5, 6, 7};
  m_layoutActs.assign(layouts().size(), nullptr);
  for (std::size_t i = 0; i < m_layoutActs.size(); ++i) {
    const QString id = layouts()[i].id;
    make(m_layoutActs[i],
         i < std::size(keys) ? QKeySequence(Qt::CTRL | Qt::ALT | (Qt::Key_0 + keys[i]))
                             : QKeySequence(),
         [this, id] { setViewLayout(id); });
    m_layoutActs[i]->setCheckable(true);
    m_layoutActs[i]->setData(id);
  }
  auto *layoutGroup = new QActionGroup(this);
  for (QAction *a : m_layoutActs)
    layoutGroup->addAction(a);

  const RenderWorker::Backend backends[] = {RenderWorker::Backend::Auto, RenderWorker::Backend::Gl,
                                            RenderWorker::Backend::Cpu};
  auto *backendGroup = new QActionGroup(this);
  for (std::size_t i = 0; i < m_backendActs.size(); ++i) {
    const RenderWorker::Backend b = backends[i];
    make(m_backendActs[i], QKeySequence(), [this, b] {
      setBackend(b);
      // The menu's choice is the user's setting (the command line's is for one run).
      QSettings().setValue(QStringLiteral("renderer"), RenderWorker::backendName(b));
    });
    m_backendActs[i]->setCheckable(true);
    m_backendActs[i]->setData(static_cast<int>(b));
    m_backendActs[i]->setObjectName(QStringLiteral("backendAction%1").arg(i));
    backendGroup->addAction(m_backendActs[i]);
  }
  m_backendActs[0]->setChecked(true);

  make(m_perspectiveAct, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P),
       [this](bool on) { setPerspective(on); });
  m_perspectiveAct->setCheckable(true);
  m_lightingGroup = new QActionGroup(this);
  make(m_goochAct, QKeySequence(Qt::CTRL | Qt::Key_G), [this] {
    ViewConfig c = view(session().active())->config();
    c.phong = false;
    applyConfig(session().active(), c);
  });
  make(m_phongAct, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_G), [this] {
    ViewConfig c = view(session().active())->config();
    c.phong = true;
    applyConfig(session().active(), c);
  });
  for (QAction *a : {m_goochAct, m_phongAct}) {
    a->setCheckable(true);
    m_lightingGroup->addAction(a);
  }
  m_goochAct->setChecked(true);
  make(m_linkAct, QKeySequence(Qt::CTRL | Qt::Key_K), [this](bool on) { setCamerasLinked(on); });
  m_linkAct->setCheckable(true);
  m_linkAct->setChecked(session().linked());

  auto *languageGroup = new QActionGroup(this);
  for (std::size_t i = 0; i < m_languageActs.size(); ++i) {
    const QString code = QString::fromLatin1(kLanguages[i]);
    make(m_languageActs[i], QKeySequence(), [this, code] { setLanguage(code); });
    m_languageActs[i]->setCheckable(true);
    languageGroup->addAction(m_languageActs[i]);
  }
  // Language names are written in their own language, untranslated.
  m_languageActs[0]->setText(QStringLiteral("English"));
  m_languageActs[1]->setText(QStringLiteral("Deutsch"));
  m_languageActs[2]->setText(QStringLiteral("Français"));
  m_panelAct = m_panelDock->toggleViewAction();
  m_logAct = m_logDock->toggleViewAction();
  m_logAct->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
}

void MainWindow::createMenus() {
  m_fileMenu = menuBar()->addMenu(QString());
  m_fileMenu->addAction(m_openAct);
  m_fileMenu->addAction(m_openFolderAct);
  m_fileMenu->addAction(m_openSampleAct);
  m_fileMenu->addAction(m_pacsAct);
  m_recentMenu = m_fileMenu->addMenu(QString());
  m_fileMenu->addAction(m_regionAct);
  m_fileMenu->addSeparator();
  m_fileMenu->addAction(m_openSessionAct);
  m_fileMenu->addAction(m_saveSessionAct);
  m_fileMenu->addSeparator();
  m_fileMenu->addAction(m_screenshotAct);
  m_fileMenu->addAction(m_copyAct);
  m_fileMenu->addAction(m_copyLayoutAct);
  m_fileMenu->addAction(m_meshAct);
  m_fileMenu->addAction(m_sendViewAct);
  m_fileMenu->addAction(m_sendLayoutAct);
  m_fileMenu->addSeparator();
  m_fileMenu->addAction(m_cancelAct);
  m_fileMenu->addSeparator();
  m_fileMenu->addAction(m_quitAct);

  m_editMenu = menuBar()->addMenu(QString());
  m_editMenu->addAction(m_undoAct);
  m_editMenu->addAction(m_redoAct);

  m_viewMenu = menuBar()->addMenu(QString());
  for (QAction *a : m_standardActs)
    m_viewMenu->addAction(a);
  m_viewMenu->addAction(m_resetAct);
  m_viewMenu->addSeparator();
  m_viewMenu->addAction(m_perspectiveAct);
  m_viewMenu->addAction(m_goochAct);
  m_viewMenu->addAction(m_phongAct);
  m_viewMenu->addSeparator();
  m_layoutMenu = m_viewMenu->addMenu(QString());
  for (QAction *a : m_layoutActs)
    m_layoutMenu->addAction(a);
  m_viewMenu->addAction(m_linkAct);
  m_windowMenu = m_viewMenu->addMenu(QString());
  m_viewMenu->addAction(m_sliceReconAct);
  m_viewMenu->addAction(m_orientationAct);
  m_viewMenu->addAction(m_clipAct);
  m_measureMenu = m_viewMenu->addMenu(QString());
  for (QAction *a : m_measureActs)
    m_measureMenu->addAction(a);
  m_backendMenu = m_viewMenu->addMenu(QString());
  for (QAction *a : m_backendActs)
    m_backendMenu->addAction(a);
  m_viewMenu->addSeparator();
  m_viewMenu->addAction(m_panelAct);
  m_viewMenu->addAction(m_logAct);

  m_settingsMenu = menuBar()->addMenu(QString());
  m_languageMenu = m_settingsMenu->addMenu(QString());
  for (QAction *a : m_languageActs)
    m_languageMenu->addAction(a);

  m_helpMenu = menuBar()->addMenu(QString());
  m_helpMenu->addAction(m_guideAct);
  m_helpMenu->addAction(m_aboutAct);
}

void MainWindow::createToolBar() {
  // One click for the common actions, the sample scan among them.
  m_toolBar = addToolBar(QString());
  m_toolBar->setObjectName(QStringLiteral("mainToolBar"));
  m_toolBar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  m_openAct->setIcon(style()->standardIcon(QStyle::SP_DialogOpenButton));
  m_openFolderAct->setIcon(style()->standardIcon(QStyle::SP_DirOpenIcon));
  m_openSampleAct->setIcon(style()->standardIcon(QStyle::SP_FileIcon));
  m_screenshotAct->setIcon(style()->standardIcon(QStyle::SP_DialogSaveButton));
  m_cancelAct->setIcon(style()->standardIcon(QStyle::SP_BrowserStop));
  m_toolBar->addAction(m_openAct);
  m_toolBar->addAction(m_openFolderAct);
  m_toolBar->addAction(m_openSampleAct);
  m_toolBar->addSeparator();
  m_toolBar->addAction(m_screenshotAct);
  m_toolBar->addSeparator();
  for (QAction *a : m_layoutActs)
    m_toolBar->addAction(a);
  m_toolBar->addAction(m_linkAct);
}

void MainWindow::createStatusBar() {
  m_stage = new QLabel(this);
  m_progress = new QProgressBar(this);
  m_progress->setObjectName(QStringLiteral("conversionProgress"));
  m_progress->setRange(0, 1000);
  m_progress->setMaximumWidth(220);
  m_cancel = new QPushButton(this);
  m_cancel->setObjectName(QStringLiteral("cancelButton"));
  connect(m_cancel, &QPushButton::clicked, this, [this] { cancelBackgroundWork(); });
  // Permanent widgets: a temporary note (showMessage) must never hide the progress, the Cancel
  // button or an import warning.
  statusBar()->addPermanentWidget(m_stage, 1);
  statusBar()->addPermanentWidget(m_progress);
  statusBar()->addPermanentWidget(m_cancel);
  for (QWidget *w : {static_cast<QWidget *>(m_stage), static_cast<QWidget *>(m_progress),
                     static_cast<QWidget *>(m_cancel)})
    w->setVisible(false);
  m_warningLabel = new QLabel(this);
  m_warningLabel->setObjectName(QStringLiteral("warningLabel"));
  m_warningLabel->setVisible(false);
  statusBar()->addPermanentWidget(m_warningLabel);
  m_gpuLabel = new QLabel(this);
  m_gpuLabel->setObjectName(QStringLiteral("gpuLabel"));
  m_tetLabel = new QLabel(this);
  m_timeLabel = new QLabel(this);
  m_tetLabel->setObjectName(QStringLiteral("survivorsLabel"));
  m_memoryLabel = new QLabel(this);
  m_memoryLabel->setObjectName(QStringLiteral("memoryLabel"));
  m_cursorLabel = new QLabel(this);
  m_cursorLabel->setObjectName(QStringLiteral("cursorLabel"));
  for (QLabel *l : {m_cursorLabel, m_gpuLabel, m_memoryLabel, m_tetLabel, m_timeLabel})
    statusBar()->addPermanentWidget(l);
}

void MainWindow::updateUndoActions() {
  const QUndoStack &stack = m_model->undoStack();
  m_undoAct->setEnabled(stack.canUndo());
  m_redoAct->setEnabled(stack.canRedo());
  m_undoAct->setText(stack.canUndo() ? tr("&Undo %1").arg(stack.undoText()) : tr("&Undo"));
  m_redoAct->setText(stack.canRedo() ? tr("&Redo %1").arg(stack.redoText()) : tr("&Redo"));
}

void MainWindow::retranslateUi() {
  setWindowTitle(session().scan().name.isEmpty() ? tr("BTView")
                                                 : tr("%1 — BTView").arg(session().scan().name));
  m_fileMenu->setTitle(tr("&File"));
  m_recentMenu->setTitle(tr("Open &Recent"));
  m_viewMenu->setTitle(tr("&View"));
  m_editMenu->setTitle(tr("&Edit"));
  updateUndoActions();
  m_layoutMenu->setTitle(tr("&Layout"));
  m_backendMenu->setTitle(tr("&Renderer"));
  m_backendActs[0]->setText(tr("&Automatic (CPU on software OpenGL)"));
  m_backendActs[1]->setText(tr("&GPU"));
  m_backendActs[2]->setText(tr("&CPU Ray Caster"));
  m_settingsMenu->setTitle(tr("&Settings"));
  m_languageMenu->setTitle(tr("&Language"));
  m_helpMenu->setTitle(tr("&Help"));
  m_openAct->setText(tr("&Open Scan File…"));
  m_openFolderAct->setText(tr("Open &DICOM Folder…"));
  m_openSampleAct->setText(tr("Open &Sample Scan"));
  m_screenshotAct->setText(tr("&Save Screenshot…"));
  m_copyAct->setText(tr("&Copy View to Clipboard"));
  m_copyLayoutAct->setText(tr("Copy &Layout to Clipboard"));
  m_pacsAct->setText(tr("Open from &PACS…"));
  m_sendViewAct->setText(tr("Send View to PACS"));
  m_sendLayoutAct->setText(tr("Send Layout to PACS"));
  m_meshAct->setText(tr("&Export Isosurface Mesh…"));
  m_regionAct->setText(tr("C&rop and Pruning…"));
  m_regionAct->setStatusTip(
      tr("Keep a box of the scan's samples, or leave more of the background off the GPU"));
  m_cancelAct->setText(tr("C&ancel Conversion"));
  m_quitAct->setText(tr("&Quit"));
  const QString views[] = {tr("&Anterior"), tr("&Posterior"), tr("&Left"),
                           tr("&Right"),    tr("&Superior"),  tr("&Inferior")};
  for (std::size_t i = 0; i < m_standardActs.size(); ++i)
    m_standardActs[i]->setText(views[i]);
  m_resetAct->setText(tr("Reset &Camera"));
  m_perspectiveAct->setText(tr("&Perspective Projection"));
  m_goochAct->setText(tr("&Gooch Lighting"));
  m_phongAct->setText(tr("P&hong Lighting"));
  for (QAction *a : m_layoutActs) {
    const QString id = a->data().toString();
    a->setText(id == QLatin1String("1")       ? tr("&Single View")
               : id == QLatin1String("1x2")   ? tr("&1 × 2 Views")
               : id == QLatin1String("2x2")   ? tr("&2 × 2 Views")
               : id == QLatin1String("mpr")   ? tr("&MPR + 3D (Axial, Sagittal, Coronal)")
               : id == QLatin1String("slice") ? tr("A&xial Slice + 3D")
                                              : tr("Axial Samples and &Reconstruction + 3D"));
  }
  m_windowMenu->setTitle(tr("&Window/Level"));
  updateWindowMenu();
  m_linkAct->setText(tr("Lin&k Cameras"));
  m_orientationAct->setText(tr("&Orientation of Scans Without One…"));
  m_clipAct->setText(tr("&Clipping…"));
  m_sliceReconAct->setText(tr("Slice Shows the BT &Reconstruction"));
  m_sliceReconAct->setStatusTip(
      tr("The slice view last clicked shows the BT reconstruction of the first 3D view's filter "
         "instead of the scan's samples (R in a slice view)"));
  m_measureMenu->setTitle(tr("&Measure"));
  m_measureActs[0]->setText(tr("&Cursor Only"));
  m_measureActs[1]->setText(tr("&Distance (two picks)"));
  m_measureActs[2]->setText(tr("&Angle (three picks, at the second)"));
  m_measureDock->setWindowTitle(tr("Measurements"));
  m_removeMeasure->setText(tr("&Remove"));
  m_saveSessionAct->setText(tr("Save Sessio&n…"));
  m_openSessionAct->setText(tr("Open Sess&ion…"));
  m_clipAct->setStatusTip(tr("Crop box and clip plane: the surfaces end exactly at them"));
  m_orientationAct->setStatusTip(tr("Flip or permute the axes of a scan whose file gives no "
                                    "orientation (its letters are marked with ?)"));
  m_aboutAct->setText(tr("&About BTView"));
  m_guideAct->setText(tr("BTView &User Guide"));
  m_panelDock->setWindowTitle(tr("Controls"));
  m_toolBar->setWindowTitle(tr("Main toolbar"));
  m_openAct->setToolTip(
      tr("Open a scan file (%1)").arg(m_openAct->shortcut().toString(QKeySequence::NativeText)));
  m_openSampleAct->setToolTip(tr("Open the built-in sample head CT"));
  m_logDock->setWindowTitle(tr("Log"));
  m_cancel->setText(tr("Cancel"));
  for (ViewWidget *v : m_views)
    v->setPlaceholder(tr("Open a scan (Ctrl+O), a DICOM folder (Ctrl+Shift+O), drop a file "
                         "here, or open the sample scan (Ctrl+Alt+O)."));
  updateRecentMenu();
  updateCaptions();
  updateStatus();
}

void MainWindow::changeEvent(QEvent *event) {
  if (event->type() == QEvent::LanguageChange)
    retranslateUi();
  QMainWindow::changeEvent(event);
}

void MainWindow::setLanguage(const QString &code) {
  qApp->removeTranslator(&m_translator);
  qApp->removeTranslator(&m_qtTranslator);
  m_language = QStringLiteral("en");
  if (code != QLatin1String("en")) {
    if (m_translator.load(QStringLiteral(":/i18n/btview_") + code)) {
      qApp->installTranslator(&m_translator);
      m_language = code;
      // Qt's own strings (standard buttons and dialogs), when the system has them.
      if (m_qtTranslator.load(QStringLiteral("qtbase_") + code,
                              QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        qApp->installTranslator(&m_qtTranslator);
    } else {
      log(tr("No translation for '%1'; using English.").arg(code));
    }
  }
  // Numbers follow the interface language too (0,7 beside 544,4 in German).
  QLocale locale(m_language);
  locale.setNumberOptions(QLocale::OmitGroupSeparator); // isovalues read as 1433.9, not 1,433.9
  QLocale::setDefault(locale);
  for (QWidget *w : findChildren<QWidget *>())
    if (qobject_cast<QAbstractSpinBox *>(w))
      w->setLocale(locale);
  setLocale(locale);
  for (std::size_t i = 0; i < m_languageActs.size(); ++i)
    m_languageActs[i]->setChecked(m_language == QLatin1String(kLanguages[i]));
  // Installing a translator sends LanguageChange; English needs an explicit refresh.
  retranslateUi();
  QSettings().setValue(QStringLiteral("language"), m_language);
}

void MainWindow::loadSettings() {
  QSettings s;
  restoreGeometry(s.value(QStringLiteral("geometry")).toByteArray());
  restoreState(s.value(QStringLiteral("windowState")).toByteArray());
  m_recent = s.value(QStringLiteral("recentFiles")).toStringList();
  // A layout id; older settings kept the count of 3D views, or 5 for the MPR layout.
  const QString saved = s.value(QStringLiteral("layout"), QStringLiteral("1")).toString();
  m_savedLayout = findLayout(saved)             ? saved
                  : saved == QLatin1String("5") ? QStringLiteral("mpr")
                                                : volumeLayout(saved.toInt()).id;
  m_model->session().setLayout(findLayout(m_savedLayout)->volumeViews());
  m_model->session().setLinked(s.value(QStringLiteral("linkCameras"), true).toBool());
  m_linkAct->setChecked(session().linked());
  ViewConfig c = view(0)->config();
  if (auto f = FilterChoice::parse(s.value(QStringLiteral("filter")).toString()); f && f->usable())
    c.choice = *f;
  const QStringList colors = s.value(QStringLiteral("colors")).toStringList();
  for (int i = 0; i < colors.size() && i < 4; ++i)
    if (QColor col = QColor::fromString(colors[i]); col.isValid())
      c.surfaces[static_cast<std::size_t>(i)].color = toColor(col);
  c.phong = s.value(QStringLiteral("phong"), false).toBool();
  const bool perspective = s.value(QStringLiteral("perspective"), false).toBool();
  for (int i = 0; i < static_cast<int>(m_views.size()); ++i) {
    m_model->setConfig(i, c);
    view(i)->setPerspective(perspective);
  }
  // The other views of a comparison layout: their own filter, reference and lighting.
  for (int i = 1; i < Session::kMaxViews; ++i) {
    const QString key = QStringLiteral("views/%1/").arg(i);
    const auto f = FilterChoice::parse(s.value(key + QStringLiteral("filter")).toString());
    if (!f || !f->usable())
      continue;
    ViewConfig vc = c;
    vc.choice = *f;
    vc.marchingCubes = s.value(key + QStringLiteral("marchingCubes"), false).toBool();
    vc.phong = s.value(key + QStringLiteral("phong"), c.phong).toBool();
    m_model->setConfig(i, vc);
    view(i)->setPerspective(s.value(key + QStringLiteral("perspective"), perspective).toBool());
    m_model->setRestored(i, true);
  }
  m_panel->setConfig(c);
  // Automatic unless the user chose: the CPU ray caster on software OpenGL, the GPU otherwise.
  setBackend(RenderWorker::parseBackend(s.value(QStringLiteral("renderer")).toString())
                 .value_or(RenderWorker::Backend::Auto));
  const QString lang = s.value(QStringLiteral("language"), QStringLiteral("en")).toString();
  setLanguage(lang);
}

void MainWindow::saveSettings() {
  QSettings s;
  s.setValue(QStringLiteral("geometry"), saveGeometry());
  s.setValue(QStringLiteral("windowState"), saveState());
  s.setValue(QStringLiteral("recentFiles"), m_recent);
  s.setValue(QStringLiteral("layout"), viewLayout().id);
  s.setValue(QStringLiteral("linkCameras"), session().linked());
  const ViewConfig &c = view(0)->config();
  s.setValue(QStringLiteral("filter"), FilterChoice(c.askedChoice()).id());
  QStringList colors;
  for (const Surface &surface : c.surfaces)
    colors << toQColor(surface.color).name();
  s.setValue(QStringLiteral("colors"), colors);
  s.setValue(QStringLiteral("phong"), c.phong);
  s.setValue(QStringLiteral("perspective"), view(0)->perspective());
  for (int i = 1; i < Session::kMaxViews; ++i) {
    const QString key = QStringLiteral("views/%1/").arg(i);
    const ViewConfig &vc = view(i)->config();
    s.setValue(key + QStringLiteral("filter"), FilterChoice(vc.askedChoice()).id());
    s.setValue(key + QStringLiteral("marchingCubes"), vc.marchingCubes);
    s.setValue(key + QStringLiteral("phong"), vc.phong);
    s.setValue(key + QStringLiteral("perspective"), view(i)->perspective());
  }
  s.setValue(QStringLiteral("language"), m_language);
}

void MainWindow::addRecent(const QString &path) {
  m_recent.removeAll(path);
  m_recent.prepend(path);
  while (m_recent.size() > kMaxRecent)
    m_recent.removeLast();
  QSettings().setValue(QStringLiteral("recentFiles"), m_recent);
  updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
  m_recentMenu->clear();
  for (int i = 0; i < m_recent.size(); ++i) {
    const QString path = m_recent[i];
    QAction *a = m_recentMenu->addAction(QStringLiteral("&%1 %2").arg(i + 1).arg(path));
    connect(a, &QAction::triggered, this, [this, path] { openPath(path); });
  }
  m_recentMenu->setEnabled(!m_recent.isEmpty());
}

void MainWindow::closeEvent(QCloseEvent *event) {
  saveSettings();
  cancelBackgroundWork();
  m_model->converter().waitForWorker();
  m_dicomWatcher.waitForFinished();
  m_meshWatcher.waitForFinished();
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent *event) {
  if (event->mimeData()->hasUrls())
    event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent *event) {
  const QList<QUrl> urls = event->mimeData()->urls();
  if (!urls.isEmpty() && urls.first().isLocalFile()) {
    openPath(urls.first().toLocalFile());
    event->acceptProposedAction();
  }
}

void MainWindow::showUserGuide() {
  // The guide is compiled in, so it is there without the source tree or a network.
  QFile file(QStringLiteral(":/docs/user-guide.md"));
  if (!file.open(QIODevice::ReadOnly)) {
    showError(tr("The user guide is missing from this build."));
    return;
  }
  auto *dialog = new QDialog(this);
  dialog->setObjectName(QStringLiteral("userGuide"));
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setWindowTitle(tr("BTView User Guide"));
  auto *layout = new QVBoxLayout(dialog);
  auto *text = new QTextBrowser(dialog);
  text->setOpenExternalLinks(true);
  text->setMarkdown(QString::fromUtf8(file.readAll()));
  layout->addWidget(text);
  auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
  connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::reject);
  layout->addWidget(buttons);
  dialog->resize(760, 640);
  dialog->show();
}

void MainWindow::updateStatus() {
  noteSoftwareGl();
  const std::uint64_t gpu = m_renderer->gpuBytes(); // each upload once, however many views
  const ViewWidget::FrameStats &s = view(session().active())->stats();
  QStringList tets;
  for (std::size_t n : s.survivors)
    tets << QLocale().toString(static_cast<qulonglong>(n));
  m_gpuLabel->setText(
      m_renderer->cpuBackend()
          ? tr("CPU ray caster: %1 threads").arg(omp_get_max_threads())
          : tr("GPU: %1 MiB")
                .arg(QLocale().toString(static_cast<double>(gpu) / (1 << 20), 'f', 1)));
  // The real figure: the process's resident memory (the scan, its volumes and, on software
  // OpenGL, the GPU buffers too).
  m_memoryLabel->setText(
      tr("Memory: %1 MiB")
          .arg(QLocale().toString(static_cast<double>(btv::residentMemoryBytes()) / (1 << 20), 'f',
                                  0)));
  const QString counts = tets.isEmpty() ? QStringLiteral("–") : tets.join(QStringLiteral(" + "));
  m_tetLabel->setText(view(session().active())->config().marchingCubes
                          ? tr("Triangles: %1").arg(counts)
                          : tr("Tetrahedra: %1").arg(counts));
  m_timeLabel->setText(tr("Frame: %1 ms").arg(QLocale().toString(s.milliseconds, 'f', 1)));
}

} // namespace btview
