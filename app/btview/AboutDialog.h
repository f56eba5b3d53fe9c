#pragma once
/// @file AboutDialog.h
/// @brief Help > About: versions of BTView, Qt, VTK and DCMTK, and the OpenGL renderer in use.

#include <QDialog>

namespace btview {

/// @brief A small dialog with the program's versions.
///
/// Usage:
/// @code
///   AboutDialog d(view->glDescription(), this);
///   d.exec();
/// @endcode
class AboutDialog : public QDialog {
  Q_OBJECT

public:
  explicit AboutDialog(const QString &glDescription, QWidget *parent = nullptr);
  /// The versions as plain text lines (also written to the log).
  static QString versions(const QString &glDescription);
};

} // namespace btview
