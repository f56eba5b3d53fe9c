// MainWindow: what it tells the user. The log, error boxes, the About dialog, the scan's import
// warnings in the status bar, and the note that OpenGL is software.
#include "MainWindow.h"

#include "AboutDialog.h"

#include <QDateTime>
#include <QLabel>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QStatusBar>

namespace btview {

void MainWindow::log(const QString &message) {
  m_log->appendPlainText(QDateTime::currentDateTime().toString(QStringLiteral("HH:mm:ss  ")) +
                         message);
}

QString MainWindow::logText() const {
  return m_log->toPlainText();
}

void MainWindow::showError(const QString &message) {
  log(tr("Error: %1").arg(message));
  // Non-modal for the event loop: open() returns at once, so background work and tests go on.
  auto *box = new QMessageBox(QMessageBox::Warning, tr("BTView"), message, QMessageBox::Ok, this);
  box->setObjectName(QStringLiteral("errorBox"));
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
  emit errorShown(message);
}

void MainWindow::showAbout() {
  AboutDialog d(m_renderer->glDescription(), this);
  d.exec();
}

void MainWindow::showScanWarnings() {
  // Tilt, uneven spacing, missing slices: in the status bar (all of them in its tooltip) and in
  // the log, so that nobody reads the surface without knowing the slices were resampled.
  m_warningLabel->setVisible(!session().scan().warnings.isEmpty());
  if (session().scan().warnings.isEmpty())
    return;
  m_warningLabel->setText(QStringLiteral("⚠ ") +
                          (session().scan().warnings.size() == 1
                               ? session().scan().warnings.front()
                               : tr("%n import warnings (hover for all)", nullptr,
                                    static_cast<int>(session().scan().warnings.size()))));
  m_warningLabel->setToolTip(session().scan().warnings.join(QLatin1Char('\n')));
  m_warningLabel->setStyleSheet(QStringLiteral("color: #b36b00;"));
}

void MainWindow::noteSoftwareGl() {
  if (m_softwareGlNoted)
    return;
  const QString gl = m_renderer->glDescription();
  if (gl.isEmpty())
    return;
  m_softwareGlNoted = true;
  if (m_renderer->softwareRendering()) {
    const QString note = tr("OpenGL is software rendering here (%1): exact frames take "
                            "seconds, drags show a preview. A GPU driver makes the views "
                            "interactive.")
                             .arg(gl);
    log(note);
    statusBar()->showMessage(note, 15000);
  }
}

} // namespace btview
