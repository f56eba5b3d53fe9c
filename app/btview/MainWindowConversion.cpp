// MainWindow: what the window shows of the model's background conversions: the progress, the
// views' busy state, a new scan's statistics and warnings, and the views' changes.
#include "MainWindow.h"

#include "SampleScan.h"

#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>

namespace btview {

void MainWindow::onConversionStarted(const QString &what) {
  for (ViewWidget *v : m_views)
    v->setConverting(true);
  m_stage->setText(what);
  m_progress->setValue(0);
  setProgressShown(true);
}

void MainWindow::setProgressShown(bool shown) {
  for (QWidget *w : {static_cast<QWidget *>(m_stage), static_cast<QWidget *>(m_progress),
                     static_cast<QWidget *>(m_cancel)})
    w->setVisible(shown);
}

void MainWindow::onProgress(double fraction, double eta, const QString &stage) {
  m_progress->setValue(static_cast<int>(fraction * 1000.0));
  m_stage->setText(
      eta >= 0.0 ? tr("%1, about %2 s left").arg(stage, QLocale().toString(std::ceil(eta), 'f', 0))
                 : stage);
}

void MainWindow::onConversionFinished() {
  for (ViewWidget *v : m_views)
    v->setConverting(m_model->converter().busy());
  if (!m_model->converter().busy() && !m_dicomWatcher.isRunning() && !m_meshWatcher.isRunning())
    setProgressShown(false);
}

void MainWindow::onScanAdopted() {
  m_panel->setStats(session().scan().stats);
  updatePartitionFit();
  // The sample lives in a temporary folder; remember it by its alias.
  addRecent(SampleScan::isExtracted(session().scan().source.path) ? QStringLiteral(":sample")
                                                                  : session().scan().source.path);
  showScanWarnings();
  retranslateUi(); // window title, the scan's window presets
}

void MainWindow::onViewChanged(int index, const ViewChange &change) {
  view(index)->apply(change);
}

} // namespace btview

namespace btview {

void MainWindow::onMeasurementsChanged() {
  std::vector<Measurement> shown = m_model->measurements();
  if (!m_model->measurePending().empty())
    shown.push_back(Measurement{m_model->measurePending()});
  for (ViewWidget *v : m_views)
    v->setMeasurements(shown);
  m_measureList->clear();
  for (const Measurement &m : m_model->measurements())
    m_measureList->addItem(m.isAngle() ? tr("Angle %1").arg(m.text())
                                       : tr("Distance %1").arg(m.text()));
  m_removeMeasure->setEnabled(!m_model->measurements().empty());
}

} // namespace btview
