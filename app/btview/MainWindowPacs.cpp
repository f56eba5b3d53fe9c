// The window's PACS actions: File › Open from PACS, and Send View/Layout to PACS.
#include "MainWindow.h"

#include "PacsLink.h"
#include "Threads.h"

#include <QDir>
#include <QFileInfo>

namespace btview {

PacsDialog *MainWindow::openFromPacs() {
  if (m_pacsDialog == nullptr) {
    m_pacsDialog = new PacsDialog(this);
    connect(m_pacsDialog, &PacsDialog::retrieved, this, [this](const QString &folder) {
      log(tr("Opening the series retrieved into %1").arg(QDir::toNativeSeparators(folder)));
      m_pacsDialog->hide();
      openScan(ScanSource{folder, {}, {}}, nullptr);
    });
    connect(m_pacsDialog, &PacsDialog::finished, this, [this](bool ok, const QString &message) {
      log(ok ? message : tr("PACS: %1").arg(message));
    });
  }
  m_pacsDialog->show();
  m_pacsDialog->raise();
  return m_pacsDialog;
}

void MainWindow::sendToPacs(bool wholeLayout) {
  const auto fail = [this](const QString &why) {
    showError(why);
    emit pacsSent(false, why);
  };
  if (!view(session().active())->volume()) {
    fail(tr("Nothing to send yet: open a scan first."));
    return;
  }
  if (m_sendWatcher.isRunning()) {
    fail(tr("A picture is still being sent to the PACS."));
    return;
  }
  bool layout = false;
  const auto img = pictureAtWindowSize(wholeLayout, layout, tr("Send to PACS cancelled."), fail);
  if (!img)
    return;
  std::vector<ViewConfig> shown;
  const int views = layout ? session().layout() : 1;
  for (int i = 0; i < views; ++i)
    shown.push_back(view(layout ? i : session().active())->config());
  const std::map<std::string, std::string> metadata = session().scan().samples
                                                          ? session().scan().samples->metadata
                                                          : std::map<std::string, std::string>{};
  const btv::SecondaryCapture sc = secondaryCapture(*img, metadata, shown);
  const PacsSettings settings = PacsSettings::load();
  if (!QDir().mkpath(settings.sentFolder)) {
    fail(tr("Cannot make the folder %1 for the sent pictures").arg(settings.sentFolder));
    return;
  }
  const QString path = QDir(settings.sentFolder)
                           .filePath(QStringLiteral("btview-%1.dcm")
                                         .arg(QDateTime::currentDateTime().toString(
                                             QStringLiteral("yyyyMMdd-HHmmss-zzz"))));
  auto written = btv::writeSecondaryCapture(sc, path.toStdString());
  if (!written) {
    fail(QString::fromStdString(written.error().message));
    return;
  }
  const QString node = QString::fromStdString(settings.node.text());
  log(tr("Sending %1 to %2…").arg(QDir::toNativeSeparators(path), node));
  m_sendWatcher.disconnect(this);
  connect(&m_sendWatcher, &QFutureWatcherBase::finished, this, [this, path, node] {
    const QString error = threads::takeResult(m_sendWatcher);
    if (!error.isEmpty()) {
      showError(tr("%1 (the picture is kept in %2)").arg(error, QDir::toNativeSeparators(path)));
      emit pacsSent(false, error);
      return;
    }
    const QString message = tr("Sent %1 to %2.").arg(QDir::toNativeSeparators(path), node);
    log(message);
    emit pacsSent(true, message);
  });
  m_sendWatcher.setFuture(threads::runInPool(&m_sendWatcher, [settings, path] {
    auto sent = btv::PacsClient(settings.node).store({path.toStdString()});
    return sent ? QString() : QString::fromStdString(sent.error().message);
  }));
}

} // namespace btview
