#pragma once
/// @file RawDialog.h
/// @brief Asks how to read a headerless file: dimensions, sample type, byte order, spacing.

#include "io/RawReader.h"

#include <QDialog>

class QComboBox;
class QSpinBox;
class QDoubleSpinBox;
class QLabel;

namespace btview {

/// @brief The description of a raw volume file, with the file size checked as the user types.
///
/// Usage:
/// @code
///   RawDialog d(path, this);
///   if (d.exec() == QDialog::Accepted) options.raw = d.description();
/// @endcode
class RawDialog : public QDialog {
  Q_OBJECT

public:
  explicit RawDialog(const QString &path, QWidget *parent = nullptr);
  [[nodiscard]] btv::RawDescription description() const;

private:
  void check();
  qint64 m_fileSize = 0;
  QSpinBox *m_dims[3]{};
  QDoubleSpinBox *m_spacing[3]{};
  QComboBox *m_type = nullptr, *m_endian = nullptr;
  QSpinBox *m_skip = nullptr;
  QLabel *m_status = nullptr;
  QWidget *m_ok = nullptr;
};

} // namespace btview
