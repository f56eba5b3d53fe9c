// MainWindow: what the actions do. Opening scans, layouts and cameras, screenshots, clipboard
// and mesh export (the background conversion is in MainWindowConversion.cpp).
#include "MainWindow.h"

#include "Compositor.h"
#include "MeshExport.h"
#include "RawDialog.h"
#include "SampleScan.h"
#include "SceneOverlay.h"
#include "SceneRender.h"
#include "ScreenshotDialog.h"
#include "SeriesDialog.h"
#include "SliceRender.h"
#include "SurfacePresets.h"
#include "Threads.h"

#include "core/Convolve.h"

#include <QApplication>
#include <QClipboard>
#include <QDate>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QInputDialog>
#include <QLabel>
#include <QLocale>
#include <QPainter>
#include <QProgressBar>
#include <QProgressDialog>
#include <QPushButton>
#include <QRegularExpression>
#include <QStatusBar>

#include <functional>

namespace btview {

namespace {
/// A progress callback for background work that sets `bar` (0..1000) from the GUI thread,
/// through the window's mailbox.
std::function<void(double)> reportTo(threads::Mailbox *inbox, QProgressBar *bar) {
  return [inbox, bar](double f) {
    inbox->post([bar, f] { bar->setValue(static_cast<int>(f * 1000.0)); });
  };
}
} // namespace

// --- opening ---------------------------------------------------------------------------------

void MainWindow::openSample() {
  QString why;
  const QString path = SampleScan::path(&why);
  if (path.isEmpty()) {
    showError(why);
    return;
  }
  m_pendingName = SampleScan::displayName();
  openScan(ScanSource{path, {}, {}});
}

void MainWindow::openPath(const QString &path) {
  if (SampleScan::isAlias(path)) {
    openSample();
    return;
  }
  const QFileInfo info(path);
  if (btv::detectFormat(path.toStdString()) == btv::ScanFormat::Synthetic) {
    m_pendingName = path; // ml:N, sphere:N
    openScan(ScanSource{path, {}, {}});
    return;
  }
  if (!info.exists()) {
    showError(tr("%1: no such file or folder").arg(path));
    return;
  }
  const std::string p = path.toStdString();
  const btv::ScanFormat format = btv::detectFormat(p);
  m_pendingName = info.fileName();
  if (format == btv::ScanFormat::Dicom) {
    if (m_dicomWatcher.isRunning())
      return;
    log(tr("Looking for DICOM series in %1").arg(path));
    m_dicomPath = path;
    m_dicomCancel = std::make_shared<btv::CancelToken>();
    // A large folder takes a while: the status bar shows the search's progress and Cancel.
    m_progress->setValue(0);
    m_stage->setText(tr("Looking for DICOM series in %1…").arg(info.fileName()));
    setProgressShown(true);
    // The window waits for the search before it goes, so the bar and mailbox outlive it.
    QProgressBar *bar = m_progress;
    threads::Mailbox *inbox = &m_inbox;
    m_dicomWatcher.setFuture(
        threads::runInPool(&m_dicomWatcher, [p, bar, inbox, cancel = m_dicomCancel] {
          btv::ProgressSink sink;
          sink.cancel = cancel.get();
          sink.onProgress = reportTo(inbox, bar);
          return std::make_shared<btv::Result<btv::DicomScan>>(btv::scanDicom(p, sink));
        }));
    return;
  }
  if (format == btv::ScanFormat::Raw || format == btv::ScanFormat::Unknown) {
    RawDialog d(path, this);
    if (d.exec() != QDialog::Accepted)
      return;
    ScanSource s{path, {}, {}};
    s.load.raw = d.description();
    openScan(s);
    return;
  }
  openScan(ScanSource{path, {}, {}});
}

void MainWindow::onDicomScanned() {
  auto r = threads::takeResult(m_dicomWatcher);
  setProgressShown(m_model->converter().busy() || m_meshWatcher.isRunning());
  if (m_dicomCancel && m_dicomCancel->cancelled()) {
    log(tr("DICOM search in %1 cancelled").arg(m_dicomPath));
    return;
  }
  if (!*r) {
    showError(QString::fromStdString(r->error().message));
    return;
  }
  const btv::DicomScan &scan = r->value();
  for (const std::string &s : scan.skipped)
    log(tr("Skipped %1").arg(QString::fromStdString(s)));
  int index = 0;
  if (scan.series.size() > 1) {
    SeriesDialog d(scan, this);
    if (d.exec() != QDialog::Accepted || d.selectedIndex() < 0)
      return;
    index = d.selectedIndex();
  }
  ScanSource s{m_dicomPath, {}, {}};
  s.load.series = std::to_string(index + 1);
  const btv::DicomSeries &series = scan.series[static_cast<std::size_t>(index)];
  s.series = std::make_shared<const btv::DicomSeries>(series);
  m_pendingName = QFileInfo(m_dicomPath).fileName() + QStringLiteral(" — ") +
                  QString::fromStdString(series.modality + " " + series.description).trimmed();
  openScan(s);
}

void MainWindow::openScan(const ScanSource &source) {
  openScan(source, nullptr);
}

void MainWindow::openScan(const ScanSource &source,
                          std::shared_ptr<const btv::ScalarVolume> inMemory) {
  m_model->openScan(source, std::move(inMemory), m_pendingName);
  m_pendingName.clear();
}

void MainWindow::applyCommandLine(const CommandLine &cl) {
  if (cl.backend == QLatin1String("cpu"))
    setBackend(RenderWorker::Backend::Cpu);
  else if (cl.backend == QLatin1String("auto"))
    setBackend(RenderWorker::Backend::Auto);
  else if (cl.backend == QLatin1String("gl"))
    setBackend(RenderWorker::Backend::Gl);
  std::vector<FilterChoice> choices = cl.filters;
  if (cl.filter && choices.empty())
    choices.push_back(*cl.filter);
  for (std::size_t i = 0; i < m_views.size(); ++i) {
    ViewConfig c = m_views[i]->config();
    if (!choices.empty()) {
      c.choice = choices[std::min(i, choices.size() - 1)];
      c.requested.reset();
    }
    c.phong = cl.phong;
    m_model->setConfig(static_cast<int>(i), c);
    m_views[i]->setPerspective(cl.perspective);
    m_views[i]->setStandardView(cl.view, cl.azimuth, cl.elevation, cl.zoom);
  }
  if (!cl.surfaces.empty())
    m_model->setPendingSurfaces(cl.surfaces);
  if (!cl.orientation.isEmpty())
    m_model->setAssumedOrientation(cl.orientation.toStdString());
  m_model->setPendingView(cl.cursor, cl.window);
  m_model->setPendingClipping(cl.clipping);
  setViewLayout(cl.layout);
  m_panel->setConfig(view(session().active())->config());
  if (!cl.session.isEmpty()) {
    restoreSession(cl.session);
  } else if (!cl.path.isEmpty()) {
    if (!cl.series.isEmpty()) {
      ScanSource s{cl.path, {}, {}};
      s.load.series = cl.series.toStdString();
      m_pendingName = QFileInfo(cl.path).fileName();
      openScan(s);
    } else {
      openPath(cl.path);
    }
  }
}

// --- views ----------------------------------------------------------------------------------

std::vector<ViewWidget *> MainWindow::shownViews() const {
  return {m_views.begin(), m_views.begin() + session().layout()};
}

SliceWidget *MainWindow::sliceView(btv::SliceAxis axis) const {
  SliceWidget *first = nullptr;
  for (SliceWidget *s : m_slices)
    if (s->axis() == axis) {
      if (m_model->showsSliceView(s->view()))
        return s;
      first = first ? first : s;
    }
  return first;
}

bool MainWindow::setViewLayout(const QString &id) {
  const Layout *layout = findLayout(id);
  if (layout == nullptr)
    return false;
  setViewLayout(*layout);
  return true;
}

void MainWindow::setViewLayout(const Layout &layout) {
  for (ViewWidget *v : m_views)
    m_grid->removeWidget(v);
  for (SliceWidget *s : m_slices)
    m_grid->removeWidget(s);
  // Each view of the layout at its cell, whatever its kind; the others hidden.
  std::vector<QWidget *> shown;
  for (const LayoutView &lv : layout.views) {
    QWidget *w = nullptr;
    if (lv.kind != ViewKind::Volume)
      w = sliceViewAt(lv.index);
    else
      w = view(lv.index);
    m_grid->addWidget(w, lv.row, lv.column);
    shown.push_back(w);
  }
  const auto place = [&](QWidget *w) {
    w->setVisible(std::find(shown.begin(), shown.end(), w) != shown.end());
  };
  for (ViewWidget *v : m_views)
    place(v);
  for (SliceWidget *s : m_slices)
    place(s);
  for (QAction *a : m_layoutActs)
    a->setChecked(a->data().toString() == layout.id);
  m_model->setViewLayout(layout);
  updateCaptions();
}

void MainWindow::setActiveView(int index) {
  m_model->setActive(index);
}

void MainWindow::onActiveChanged() {
  for (int i = 0; i < Session::kMaxViews; ++i)
    view(i)->setActive(session().layout() > 1 && i == session().active());
  const ViewConfig &c = view(session().active())->config();
  m_panel->setConfig(c);
  m_panel->setPerspective(view(session().active())->perspective());
  m_perspectiveAct->setChecked(view(session().active())->perspective());
  (c.phong ? m_phongAct : m_goochAct)->setChecked(true);
  updateStatus();
}

void MainWindow::onViewActivated(ViewWidget *v) {
  for (int i = 0; i < session().layout(); ++i)
    if (view(i) == v && i != session().active())
      setActiveView(i);
}

void MainWindow::applyConfig(int index, const ViewConfig &config) {
  m_model->editConfig(index, config);
}

void MainWindow::setStandardView(btv::StandardView sv) {
  ViewWidget *active = view(session().active());
  active->setStandardView(sv);
  if (session().linked())
    for (ViewWidget *v : shownViews())
      if (v != active) {
        v->setStandardView(sv);
        v->setCamera(active->camera());
      }
}

void MainWindow::setPerspective(bool perspective) {
  // Linked views share their camera, projection included.
  for (ViewWidget *v :
       session().linked() ? shownViews() : std::vector<ViewWidget *>{view(session().active())})
    v->setPerspective(perspective);
  m_perspectiveAct->setChecked(perspective);
  m_panel->setPerspective(perspective);
}

void MainWindow::setBackend(RenderWorker::Backend backend) {
  m_renderer->setBackend(backend);
  for (QAction *a : m_backendActs)
    a->setChecked(a->data().toInt() == static_cast<int>(backend));
  // Every shown view draws again, by the backend now in charge.
  for (ViewWidget *v : shownViews())
    v->setCamera(v->camera());
  updatePartitionFit(); // what fits whole depends on who draws
  updateStatus();
}

void MainWindow::setCamerasLinked(bool linked) {
  m_model->setLinked(linked);
  m_linkAct->setChecked(linked);
}

void MainWindow::updateCaptions() {
  for (std::size_t i = 0; i < m_views.size(); ++i) {
    ViewWidget *v = m_views[i];
    const FilterChoice c = v->config().choice;
    const std::optional<FilterChoice> shownWith = session().shownChoice(static_cast<int>(i));
    const bool other = shownWith && !(c == *shownWith); // a new filter is converting
    QString caption;
    if (session().layout() > 1 || other)
      caption = v->config().marchingCubes ? tr("Marching cubes (VTK flying edges)") : c.caption();
    if (other)
      caption += QLatin1Char('\n') + tr("(converting; showing the previous filter)");
    v->setCaption(caption);
  }
}

// --- export ---------------------------------------------------------------------------------

btv::Result<QImage> MainWindow::renderScreenshot(QSize size, bool wholeLayout, bool transparent,
                                                 std::map<QString, QString> *metadata) {
  const QColor background = transparent ? QColor(0, 0, 0, 0) : QColor(0, 0, 0);
  // A large screenshot on a slow GPU takes a while: after half a second a progress dialog
  // offers Cancel (it renders tile by tile, so Cancel takes effect at the next tile).
  // A layout with slices: each 3D view at its cell (composed alone), the slices in theirs.
  const Layout &layout = viewLayout();
  const bool slices = wholeLayout && layout.hasSlices();
  const int views = wholeLayout ? session().layout() : 1;
  const std::vector<QSize> cells = slices ? layout.volumeCells(size) : std::vector<QSize>{};
  QProgressDialog dialog(tr("Rendering the screenshot…"), tr("Cancel"), 0, 1000, this);
  dialog.setWindowModality(Qt::WindowModal);
  dialog.setMinimumDuration(m_progressDelayMs);
  dialog.setAutoClose(false);
  dialog.setValue(0);
  int done = 0; // views finished
  const auto poll = [&](double fraction) {
    dialog.setValue(static_cast<int>(1000.0 * (done + fraction) / views));
    // User input only once the dialog is up: it is window-modal, so it is the only target.
    QCoreApplication::processEvents(
        dialog.isVisible() ? QEventLoop::AllEvents : QEventLoop::ExcludeUserInputEvents, 10);
    return !dialog.wasCanceled();
  };
  std::vector<ComposedView> parts;
  const bool drawnByCpu = m_renderer->cpuBackend(); // the PNG's "Software" names who drew
  for (int i = 0; i < views; ++i) {
    ViewWidget *v = views == 1 && !slices ? view(session().active()) : view(i);
    const QRect tile = slices ? QRect(QPoint(0, 0), cells[static_cast<std::size_t>(i)])
                              : Compositor::tile(i, views, size);
    auto img = v->renderOffscreen(tile.width(), tile.height(), background, 2048, poll);
    if (dialog.wasCanceled()) // also when it came too late to stop the last tile
      return btv::makeError(SceneRender::kCancelled);
    if (!img)
      return img.error();
    ++done;
    // The cursor, the measurements and the slices' planes, as the view shows them (not the crop
    // box's handles: a tool, not the picture).
    SceneOverlay overlay = v->overlay();
    overlay.cropBox.reset();
    if (!overlay.empty() && v->volume()) {
      QPainter p(&img.value());
      drawSceneOverlay(p, v->camera(), *v->volume(), img->size(), overlay);
    }
    parts.push_back(ComposedView{std::move(img).value(), v->camera(), v->config(),
                                 v->volume() && v->volume()->placement.assumed});
  }
  if (metadata)
    *metadata = Compositor::metadata(session().scan().name, parts,
                                     views == 1 ? 0 : session().active(), drawnByCpu);
  // The measurements, as the list names them.
  if (metadata && !m_model->measurements().empty()) {
    QStringList ms;
    for (const Measurement &m : m_model->measurements())
      ms << (m.isAngle() ? QStringLiteral("angle ") : QStringLiteral("distance ")) + m.text();
    (*metadata)[QStringLiteral("Measurements")] = ms.join(QStringLiteral("; "));
  }
  if (!slices)
    return Compositor::compose(size, background, parts);
  std::vector<MprSlice> drawn;
  for (int k = 0; k < m_model->sliceViews(); ++k)
    drawn.push_back(MprSlice{m_model->sliceScene(k), m_model->slice(k)});
  QStringList names;
  QImage out = composeLayout(layout, size, background, parts, drawn, true, &names);
  if (metadata) {
    (*metadata)[QStringLiteral("Layout")] = layout.id;
    (*metadata)[QStringLiteral("Slices")] = names.join(QStringLiteral(", "));
    (*metadata)[QStringLiteral("Window")] =
        QStringLiteral("%1/%2").arg(m_model->window().width).arg(m_model->window().level);
  }
  return out;
}

bool MainWindow::saveScreenshot(const QString &path, QSize size, bool wholeLayout, bool transparent,
                                QString *error) {
  std::map<QString, QString> text;
  auto img = renderScreenshot(size, wholeLayout, transparent, &text);
  QString why;
  if (img) {
    QImage png = img.value();
    SceneRender::setMetadata(png, text);
    if (png.save(path, "PNG")) {
      log(tr("Saved %1 (%2 × %3)").arg(path).arg(size.width()).arg(size.height()));
      return true;
    }
    why = tr("screenshot: cannot write %1").arg(path);
  } else {
    why = QString::fromStdString(img.error().message);
  }
  if (error)
    *error = why;
  if (why == QLatin1String(SceneRender::kCancelled))
    log(tr("Screenshot cancelled; nothing was written."));
  else
    showError(why);
  return false;
}

void MainWindow::saveScreenshotDialog() {
  if (!view(session().active())->volume()) {
    showError(tr("Nothing to save yet: open a scan first."));
    return;
  }
  const qreal dpr = devicePixelRatioF();
  ScreenshotDialog d(view(session().active())->size() * dpr, centralWidget()->size() * dpr, this);
  if (d.exec() != QDialog::Accepted)
    return;
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Save screenshot"),
      suggestedFileName(d.wholeLayout() && viewLayout().views.size() > 1 ? QStringLiteral("layout")
                                                                         : QString(),
                        QStringLiteral("png")),
      tr("PNG images (*.png)"));
  if (path.isEmpty())
    return;
  m_lastSaveDir = QFileInfo(path).absolutePath();
  saveScreenshot(path.endsWith(QLatin1String(".png"), Qt::CaseInsensitive) ? path : path + ".png",
                 d.imageSize(), d.wholeLayout(), d.transparent());
}

QString MainWindow::suggestedFileName(const QString &what, const QString &extension) const {
  // "<scan>_<filter>[_<what>]_<date>.<ext>" in the last folder used (or the home folder), with
  // only characters every file system takes.
  QString scan = session().scan().name.isEmpty() ? QStringLiteral("btview") : session().scan().name;
  const FilterChoice &c = view(session().active())->config().choice;
  QStringList parts{scan, view(session().active())->config().marchingCubes
                              ? QStringLiteral("marching-cubes")
                              : c.id().replace(':', '-')};
  if (!what.isEmpty())
    parts << what;
  parts << QDate::currentDate().toString(QStringLiteral("yyyy-MM-dd"));
  QString name = parts.join(QLatin1Char('_'));
  name.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9._+-]+")), QStringLiteral("-"));
  const QString dir = m_lastSaveDir.isEmpty() ? QDir::homePath() : m_lastSaveDir;
  return QDir(dir).filePath(name + QLatin1Char('.') + extension);
}

std::optional<QImage> MainWindow::pictureAtWindowSize(bool wholeLayout, bool &layout,
                                                      const QString &cancelled,
                                                      const std::function<void(QString)> &fail) {
  const qreal dpr = devicePixelRatioF();
  layout = wholeLayout && viewLayout().views.size() > 1;
  const QSize size = (layout ? centralWidget()->size() : view(session().active())->size()) * dpr;
  auto img = renderScreenshot(size, layout, false);
  if (!img) {
    const QString why = QString::fromStdString(img.error().message);
    if (why == QLatin1String(SceneRender::kCancelled))
      log(cancelled);
    else
      fail(why);
    return std::nullopt;
  }
  return std::move(img).value();
}

void MainWindow::copyToClipboard(bool wholeLayout) {
  if (!view(session().active())->volume())
    return;
  bool layout = false;
  const auto img = pictureAtWindowSize(wholeLayout, layout, tr("Copy cancelled."),
                                       [this](const QString &why) { showError(why); });
  if (!img)
    return;
  QGuiApplication::clipboard()->setImage(*img);
  log(layout ? tr("Copied the layout to the clipboard.") : tr("Copied the view to the clipboard."));
}

void MainWindow::exportMeshDialog() {
  auto vol = view(session().active())->volume();
  const auto surfaces = view(session().active())->config().renderSurfaces();
  if (!vol || surfaces.empty()) {
    showError(tr("Nothing to export: open a scan and show an isosurface first."));
    return;
  }
  if (m_meshWatcher.isRunning())
    return;
  // With several surfaces, ask which first (the file name can then say it); the first opaque
  // one (bone under translucent skin) is the default.
  std::size_t chosen = 0;
  for (std::size_t i = 0; i < surfaces.size(); ++i)
    if (surfaces[i].opacity >= 1.0f) {
      chosen = i;
      break;
    }
  if (surfaces.size() > 1) {
    QStringList items;
    for (std::size_t i = 0; i < surfaces.size(); ++i)
      items << tr("Isosurface %1 at %2").arg(i + 1).arg(QLocale().toString(surfaces[i].value));
    bool ok = false;
    const QString item =
        QInputDialog::getItem(this, tr("Export isosurface mesh"), tr("Isosurface to export:"),
                              items, static_cast<int>(chosen), false, &ok);
    if (!ok)
      return;
    chosen = static_cast<std::size_t>(items.indexOf(item));
  }
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Export isosurface mesh"),
      suggestedFileName(QStringLiteral("iso%1").arg(static_cast<double>(surfaces[chosen].value)),
                        QStringLiteral("stl")),
      tr("Meshes (*.stl *.ply *.obj);;STL (*.stl);;PLY (*.ply);;OBJ (*.obj)"));
  if (path.isEmpty())
    return;
  m_lastSaveDir = QFileInfo(path).absolutePath();
  const float iso = surfaces[chosen].value;
  log(tr("Exporting the isosurface at %1 to %2…").arg(QLocale().toString(iso), path));
  m_meshCancel = std::make_shared<btv::CancelToken>();
  m_progress->setValue(0);
  m_stage->setText(tr("Exporting the isosurface at %1…").arg(QLocale().toString(iso)));
  setProgressShown(true);
  // The window waits for the export before it goes, so the bar and mailbox outlive it.
  QProgressBar *bar = m_progress;
  threads::Mailbox *inbox = &m_inbox;
  m_meshWatcher.setFuture(
      threads::runInPool(&m_meshWatcher, [vol, iso, path, bar, inbox, cancel = m_meshCancel,
                                          clipping = view(session().active())->config().clipping] {
        btv::ProgressSink sink;
        sink.cancel = cancel.get();
        sink.onProgress = reportTo(inbox, bar);
        auto n = MeshExport::write(*vol, iso, path, 2, sink, clipping);
        if (!n && cancel->cancelled())
          return QStringLiteral("-"); // stopped before anything was written
        return n ? tr("Wrote %1 triangles to %2").arg(n.value()).arg(path)
                 : QStringLiteral("!") + QString::fromStdString(n.error().message);
      }));
}

void MainWindow::openFileDialog() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open scan"), QString(),
      tr("Scans (*.nrrd *.nhdr *.mhd *.mha *.nii *.nii.gz *.slc *.btv *.dcm *.raw *.img *.dat);;"
         "All files (*)"));
  if (!path.isEmpty())
    openPath(path);
}

void MainWindow::openFolderDialog() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Open DICOM folder"));
  if (!dir.isEmpty())
    openPath(dir);
}

} // namespace btview
