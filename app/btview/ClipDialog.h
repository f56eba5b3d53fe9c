#pragma once
/// @file ClipDialog.h
/// @brief View > Clipping: the crop box (six planes, in patient millimetres) and one free
/// plane, placed facing the view and moved along its normal, and whether the cuts are filled with
/// the scan's values (caps). Each change applies at once and is one undoable edit; moving them
/// runs no cull.

#include "render/Frame.h"

#include <Eigen/Core>
#include <QDialog>

#include <array>
#include <functional>

class QCheckBox;
class QDoubleSpinBox;
class QSlider;

namespace btview {

/// @brief Edits a btv::Clipping within a scan's patient-space bounding box.
///
/// Usage:
/// @code
///   ClipDialog d(lo, hi, view->config().clipping, this);
///   d.setFacing([&] { return -view->camera().forward; });
///   connect(&d, &ClipDialog::clippingEdited, window, &apply);
///   d.show();
/// @endcode
class ClipDialog : public QDialog {
  Q_OBJECT

public:
  /// `lo` and `hi`: the scan's bounding box in patient space (mm).
  ClipDialog(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi, const btv::Clipping &clipping,
             QWidget *parent = nullptr);
  /// The unit normal "Facing the View" gives the plane (towards the viewer).
  void setFacing(std::function<Eigen::Vector3d()> facing) { m_facing = std::move(facing); }
  [[nodiscard]] btv::Clipping clipping() const;
  /// Shows `clipping` without emitting clippingEdited.
  void setClipping(const btv::Clipping &clipping);

signals:
  /// An edit of its own: one undo step.
  void clippingEdited(const btv::Clipping &clipping);
  /// A step of the clip plane's slider drag (not undoable), then the drag's end: one undo step
  /// from where it began.
  void clippingDragged(const btv::Clipping &clipping);
  void clippingDragEnded(const btv::Clipping &before, const btv::Clipping &after);

private:
  void emitEdited();
  void updatePlaneRange();

  Eigen::Vector3d m_lo, m_hi;
  QCheckBox *m_boxOn = nullptr, *m_planeOn = nullptr, *m_capsOn = nullptr;
  std::array<QDoubleSpinBox *, 6> m_box{};
  QSlider *m_offset = nullptr;
  Eigen::Vector3d m_normal = Eigen::Vector3d::UnitY();
  double m_planeLo = 0.0, m_planeHi = 1.0;
  std::function<Eigen::Vector3d()> m_facing;
  bool m_updating = false;
  btv::Clipping m_atPress; ///< the clipping when the slider's drag began
};

} // namespace btview
