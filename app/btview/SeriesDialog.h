#pragma once
/// @file SeriesDialog.h
/// @brief Picks one series of a DICOM folder: thumbnail, series number, modality, description,
/// date and time, patient position, grid, spacing, slice count and patient ID.

#include "io/Dicom.h"

#include <QDialog>

#include <string>

class QTreeWidget;

namespace btview {

/// @brief Lists the series found by btv::scanDicom. Each row shows a thumbnail of the middle
/// slice; series that cannot be loaded as a volume are listed disabled with the reason.
///
/// Usage:
/// @code
///   SeriesDialog d(scan, this);
///   if (d.exec() == QDialog::Accepted) options.series = std::to_string(d.selectedIndex() + 1);
/// @endcode
class SeriesDialog : public QDialog {
  Q_OBJECT

public:
  explicit SeriesDialog(const btv::DicomScan &scan, QWidget *parent = nullptr);
  /// 0-based index into scan.series, or -1.
  [[nodiscard]] int selectedIndex() const;
  /// A grey-level thumbnail of one slice, windowed to its 1st..99th percentile.
  static QImage thumbnail(const btv::DicomSlice &slice, int size);
  /// A DICOM date (DA) and time (TM) in the interface's locale ("16.12.26 14:03").
  static QString dateTime(const std::string &date, const std::string &time);

private:
  QTreeWidget *m_list = nullptr;
};

} // namespace btview
