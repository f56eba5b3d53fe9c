#pragma once
/// @file ScreenshotDialog.h
/// @brief Options of a screenshot: one view or the layout, size, transparent background.

#include <QDialog>
#include <QSize>

class QCheckBox;
class QComboBox;
class QSpinBox;

namespace btview {

/// @brief Asks for the screenshot's size (the window's, or a chosen one up to 16384²), whether
/// it shows the active view or the whole layout, and whether the background is transparent.
///
/// Usage:
/// @code
///   ScreenshotDialog d(view->size(), layoutSize, this);
///   if (d.exec() == QDialog::Accepted) save(path, d.imageSize(), d.wholeLayout(),
///   d.transparent());
/// @endcode
class ScreenshotDialog : public QDialog {
  Q_OBJECT

public:
  ScreenshotDialog(QSize viewSize, QSize layoutSize, QWidget *parent = nullptr);
  [[nodiscard]] QSize imageSize() const;
  [[nodiscard]] bool wholeLayout() const;
  [[nodiscard]] bool transparent() const;

private:
  void update();
  QSize m_viewSize, m_layoutSize;
  QComboBox *m_what = nullptr, *m_sizeMode = nullptr;
  QSpinBox *m_width = nullptr, *m_height = nullptr;
  QCheckBox *m_transparent = nullptr;
};

} // namespace btview
