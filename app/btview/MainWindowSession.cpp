// MainWindow: sessions. File > Save Session writes what reproduces the views (SessionFile,
// docs/session.md); File > Open Session (and btview --session) opens its scan and, once it is
// converted, gives the views back their settings, cameras, slices, window and cursor.
#include "MainWindow.h"

#include "SampleScan.h"

#include "io/LoadScan.h"

#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QSaveFile>

namespace btview {

SessionFile MainWindow::currentSession() const {
  SessionFile s;
  const SessionScan &scan = session().scan();
  s.scanPath =
      SampleScan::isExtracted(scan.source.path) ? QStringLiteral(":sample") : scan.source.path;
  s.series = QString::fromStdString(scan.source.load.series);
  s.crop = scan.source.load.crop;
  s.orientation = QString::fromStdString(scan.source.load.orientation);
  if (scan.samples)
    if (auto it = scan.samples->metadata.find("series.uid"); it != scan.samples->metadata.end())
      s.seriesUid = QString::fromStdString(it->second);
  s.layout = viewLayout().id;
  s.active = session().active();
  s.linked = session().linked();
  for (int i = 0; i < Session::kMaxViews; ++i)
    s.views[static_cast<std::size_t>(i)] = {session().view(i).settings, session().view(i).camera};
  s.slices.clear();
  for (int i = 0; i < m_model->sliceViews(); ++i)
    s.slices.push_back(m_model->slice(i));
  s.window = m_model->window();
  s.cursor = m_model->cursor();
  s.measurements = m_model->measurements();
  return s;
}

bool MainWindow::saveSession(const QString &path, QString *error) {
  if (!session().scan().samples && !session().scan().source.isBtv()) {
    if (error)
      *error = tr("There is no scan to save a session of.");
    return false;
  }
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(currentSession().toJson()) < 0 || !f.commit()) {
    if (error)
      *error = tr("session: cannot write %1").arg(path);
    return false;
  }
  log(tr("Saved the session to %1").arg(path));
  return true;
}

bool MainWindow::restoreSession(const QString &path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) {
    showError(tr("session %1: cannot read it").arg(path));
    return false;
  }
  auto s = SessionFile::fromJson(f.readAll(), path);
  if (!s) {
    showError(QString::fromStdString(s.error().message));
    return false;
  }
  // Its scan must be there; otherwise the views stay as they are.
  const QString scan = s->scanPath;
  if (!SampleScan::isAlias(scan) &&
      btv::detectFormat(scan.toStdString()) != btv::ScanFormat::Synthetic &&
      !QFileInfo::exists(scan)) {
    showError(tr("session %1: its scan %2 is missing; the views are unchanged").arg(path, scan));
    return false;
  }
  m_pendingRestore = s.value();
  m_restorePath = path;
  m_model->setPendingSurfaces(s->views[0].config.surfaces);
  log(tr("Opening the session %1").arg(path));
  if (SampleScan::isAlias(scan)) {
    openSample();
  } else {
    ScanSource source = s->source();
    m_pendingName = QFileInfo(scan).fileName();
    openScan(source);
  }
  return true;
}

void MainWindow::applyRestore() {
  const SessionFile s = *std::exchange(m_pendingRestore, std::nullopt);
  if (!s.seriesUid.isEmpty() && session().scan().samples) {
    const auto &m = session().scan().samples->metadata;
    const auto it = m.find("series.uid");
    if (it == m.end() || QString::fromStdString(it->second) != s.seriesUid)
      log(tr("Warning: the series opened for the session is not the one it was saved with (%1)")
              .arg(s.seriesUid));
  }
  setViewLayout(s.layout);
  m_model->setLinked(false); // the cameras come back one by one
  for (int i = 0; i < Session::kMaxViews; ++i) {
    m_model->applyConfig(i, s.views[static_cast<std::size_t>(i)].config);
    m_model->setCamera(i, s.views[static_cast<std::size_t>(i)].camera);
  }
  m_model->setLinked(s.linked);
  m_linkAct->setChecked(s.linked);
  if (s.active < session().layout())
    setActiveView(s.active);
  // The cursor first: it moves the slices, which the session then sets as they were.
  m_model->setCursor(s.cursor);
  for (std::size_t i = 0; i < s.slices.size(); ++i)
    m_model->setSlice(static_cast<int>(i), s.slices[i]);
  if (s.window)
    m_model->setWindow(*s.window);
  m_model->setMeasurements(s.measurements);
  log(tr("Restored the session %1").arg(m_restorePath));
  emit sessionRestored();
}

void MainWindow::saveSessionDialog() {
  if (!session().scan().samples) {
    showError(tr("Nothing to save yet: open a scan first."));
    return;
  }
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Save session"),
      suggestedFileName(QStringLiteral("session"), QStringLiteral("json")),
      tr("BTView sessions (*.json)"));
  if (path.isEmpty())
    return;
  QString error;
  if (!saveSession(path, &error))
    showError(error);
}

void MainWindow::openSessionDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open session"), QString(),
                                                    tr("BTView sessions (*.json)"));
  if (!path.isEmpty())
    restoreSession(path);
}

} // namespace btview
