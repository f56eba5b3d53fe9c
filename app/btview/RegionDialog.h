#pragma once
/// @file RegionDialog.h
/// @brief Crops the scan to a box of samples and sets the near-background pruning: the two ways
/// to make a large scan fit the GPU without leaving the workstation.

#include "core/Region.h"
#include "render/Renderer.h"

#include <QDialog>

#include <array>
#include <optional>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace btview {

/// @brief Edits the crop (inclusive sample ranges per axis of the whole scan, with the size in
/// samples and millimetres) and the pruning (on or off, epsilon automatic or given).
///
/// Usage:
/// @code
///   RegionDialog d(scan->dims, scan->placement.spacing, currentCrop, uploadOptions, this);
///   if (d.exec() == QDialog::Accepted) { window.cropScan(d.crop());
///   window.setPruning(d.pruning()); }
/// @endcode
class RegionDialog : public QDialog {
  Q_OBJECT

public:
  /// `dims` and `spacing` are the whole scan's; `crop` the current one (none: all of it).
  RegionDialog(const Eigen::Vector3i &dims, const Eigen::Vector3d &spacing,
               const std::optional<btv::Region> &crop, const btv::UploadOptions &pruning,
               QWidget *parent = nullptr);
  /// The region chosen; none when it is the whole scan.
  [[nodiscard]] std::optional<btv::Region> crop() const;
  /// The upload options with the pruning chosen (the others as given).
  [[nodiscard]] btv::UploadOptions pruning() const;
  /// Sets one axis' range (for tests and scripting).
  void setRange(int axis, int lo, int hi);
  void setEpsilon(std::optional<float> epsilon);

private:
  void updateSizes();
  Eigen::Vector3i m_dims;
  Eigen::Vector3d m_spacing;
  btv::UploadOptions m_options;
  std::array<QSpinBox *, 3> m_lo{}, m_hi{};
  std::array<QLabel *, 3> m_size{};
  QCheckBox *m_prune = nullptr, *m_autoEpsilon = nullptr;
  QDoubleSpinBox *m_epsilon = nullptr;
};

} // namespace btview
