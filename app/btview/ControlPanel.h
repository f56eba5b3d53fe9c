#pragma once
/// @file ControlPanel.h
/// @brief The side panel that edits the active view: filter choice, isosurfaces, lighting.

#include "HistogramWidget.h"
#include "ScanStats.h"
#include "SurfacePresets.h"
#include "ViewConfig.h"

#include <QWidget>

#include <array>
#include <map>
#include <memory>
#include <utility>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QPushButton;
class QToolButton;

namespace btview {

/// @brief Edits one ViewConfig. The window gives it the active view's configuration with
/// setConfig() and applies configEdited() to that view. Four surface rows are always present;
/// a hidden row keeps its value and colour. A filter triple that the library cannot provide
/// (exact C1 outside the face-centred partition) is shown disabled.
///
/// Usage:
/// @code
///   panel->setStats(stats);
///   panel->setConfig(view->config());
///   connect(panel, &ControlPanel::configEdited, view, &ViewWidget::setConfig);
/// @endcode
class ControlPanel : public QWidget {
  Q_OBJECT

public:
  explicit ControlPanel(QWidget *parent = nullptr);
  void setConfig(const ViewConfig &config);
  [[nodiscard]] ViewConfig config() const;
  void setStats(std::shared_ptr<const ScanStats> stats);
  /// Shows the active view's projection (its camera's), without emitting projectionEdited.
  void setPerspective(bool perspective);
  /// Marks the partitions the current scan does not fit whole: `notes` (by partition, empty for
  /// one that fits) is shown after its name, `details` in its tooltip.
  void setPartitionFit(const std::map<btv::PartitionKind, std::pair<QString, QString>> &notes);
  /// Pads a configuration to the panel's four surface rows.
  static ViewConfig withFourSurfaces(ViewConfig config);

public slots:
  void applyPreset(btview::SurfacePresets::Preset preset);

signals:
  void configEdited(const btview::ViewConfig &config);
  /// The perspective box was toggled: the projection is the camera's, not the configuration's.
  void projectionEdited(bool perspective);
  /// The texts changed language (and with them the panel's size hint).
  void retranslated();

protected:
  void changeEvent(QEvent *event) override;

private:
  void retranslateUi();
  void fillCombos();
  void updateAvailability();
  void updateTradeOffs();
  void emitEdited();
  void pickColor(int row);

  struct Row {
    QCheckBox *visible = nullptr;
    QDoubleSpinBox *value = nullptr;
    QToolButton *color = nullptr;
    QDoubleSpinBox *opacity = nullptr;
    QColor currentColor;
  };
  QGroupBox *m_filterBox = nullptr, *m_surfaceBox = nullptr, *m_viewBox = nullptr;
  QLabel *m_filterLabel = nullptr, *m_partitionLabel = nullptr, *m_continuityLabel = nullptr;
  QComboBox *m_filter = nullptr, *m_partition = nullptr, *m_continuity = nullptr;
  std::map<btv::PartitionKind, std::pair<QString, QString>> m_partitionFit;
  QLabel *m_tradeOff = nullptr;
  HistogramWidget *m_histogram = nullptr;
  std::array<QPushButton *, 3> m_presets{};
  std::array<Row, 4> m_rows;
  QComboBox *m_shading = nullptr;
  QCheckBox *m_perspective = nullptr, *m_marchingCubes = nullptr;
  QLabel *m_shadingLabel = nullptr, *m_surfaceHeader = nullptr;
  std::shared_ptr<const ScanStats> m_stats;
  bool m_updating = false;
};

} // namespace btview
