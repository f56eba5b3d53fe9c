#include "SampleScan.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QTemporaryDir>

#include <memory>

namespace btview {

QString SampleScan::displayName() {
  return QStringLiteral("vtk-headsq/quarter-lps.nhdr");
}

namespace {
QString &extractedHeader() {
  static QString header;
  return header;
}
} // namespace

bool SampleScan::isExtracted(const QString &path) {
  return !path.isEmpty() && path == extractedHeader();
}

QString SampleScan::path(QString *error) {
  static std::unique_ptr<QTemporaryDir> dir;
  QString &header = extractedHeader();
  if (!header.isEmpty())
    return header;
  dir = std::make_unique<QTemporaryDir>(QDir::tempPath() + QStringLiteral("/btview-sample-XXXXXX"));
  if (!dir->isValid()) {
    if (error)
      *error =
          QStringLiteral("sample: cannot create a temporary folder: %1").arg(dir->errorString());
    return {};
  }
  QDirIterator it(QStringLiteral(":/sample"));
  int copied = 0;
  while (it.hasNext()) {
    const QString source = it.next();
    const QString target = dir->filePath(it.fileName());
    if (!QFile::copy(source, target)) {
      if (error)
        *error = QStringLiteral("sample: cannot write %1").arg(target);
      return {};
    }
    ++copied;
  }
  if (copied == 0) {
    if (error)
      *error = QStringLiteral("sample: this build carries no sample scan");
    return {};
  }
  header = dir->filePath(QStringLiteral("quarter-lps.nhdr"));
  return header;
}

} // namespace btview
