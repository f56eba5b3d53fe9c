#pragma once
/// @file HistogramWidget.h
/// @brief The scan's value histogram with one draggable marker per isosurface.

#include "ScanStats.h"
#include "ViewConfig.h"

#include <QWidget>

#include <memory>
#include <vector>

namespace btview {

/// @brief Shows log-scaled bin counts over the scan's value range. Each visible isosurface is a
/// marker in its colour; dragging a marker emits isoDragged continuously, so the view follows
/// (only the cull pass reruns for a new isovalue).
///
/// Usage:
/// @code
///   histogram->setStats(stats);
///   histogram->setSurfaces(config.surfaces);
///   connect(histogram, &HistogramWidget::isoDragged, this, [](int i, float v) { ... });
/// @endcode
class HistogramWidget : public QWidget {
  Q_OBJECT

public:
  explicit HistogramWidget(QWidget *parent = nullptr);
  void setStats(std::shared_ptr<const ScanStats> stats);
  void setSurfaces(const std::vector<Surface> &surfaces);
  /// Value at a widget x coordinate, and back.
  [[nodiscard]] float valueAt(double x) const;
  [[nodiscard]] double xOf(float value) const;
  [[nodiscard]] QSize sizeHint() const override { return {240, 90}; }

signals:
  void isoDragged(int index, float value);

protected:
  void paintEvent(QPaintEvent *event) override;
  void mousePressEvent(QMouseEvent *event) override;
  void mouseMoveEvent(QMouseEvent *event) override;
  void mouseReleaseEvent(QMouseEvent *event) override;

private:
  [[nodiscard]] QRectF plotRect() const;
  std::shared_ptr<const ScanStats> m_stats;
  std::vector<Surface> m_surfaces;
  int m_dragging = -1;
};

} // namespace btview
