#pragma once
/// @file SceneOverlay.h
/// @brief What is drawn over a 3D view's frame, in patient space: the crop box, the cursor, the
/// measurements and the slice views' planes (each an outline in its view's colour). The
/// window's 3D views and batch mode's screenshots draw it alike; it needs no widget.

#include "Measurement.h"

#include "core/BTVolume.h"
#include "core/Placement.h"
#include "render/Camera.h"
#include "scene/Slice.h"

#include <Eigen/Core>
#include <QColor>
#include <QPainter>
#include <QPointF>
#include <QSize>

#include <array>
#include <optional>
#include <utility>
#include <vector>

namespace btview {

/// @brief A slice view's plane: its axis, its slice and the view's colour (none: its axis's,
/// sliceColor).
struct SlicePlane {
  btv::SliceAxis axis = btv::SliceAxis::Axial;
  int index = 0;
  QColor color;
  bool operator==(const SlicePlane &) const = default;
};

/// @brief A slice view's plane where it cuts the scan: a rectangle in patient space, drawn in
/// the view's colour.
struct PlaneOutline {
  btv::SliceAxis axis = btv::SliceAxis::Axial;
  std::array<Eigen::Vector3d, 4> corners; ///< patient (LPS, mm), in order around it
  QColor color;
  bool operator==(const PlaneOutline &) const = default;
};

/// The outlines of the slices `planes` of a scan of `dims` samples placed by `placement`: each
/// slice's pixel grid's outer edges, as the slice views show it.
std::vector<PlaneOutline> planeOutlines(const Eigen::Vector3i &dims,
                                        const btv::Placement &placement,
                                        const std::vector<SlicePlane> &planes);

/// @brief Everything drawn over a 3D frame.
struct SceneOverlay {
  std::optional<Eigen::Vector3d> cursor; ///< patient (LPS, mm)
  std::vector<Measurement> measurements;
  std::vector<PlaneOutline> planes;
  /// The crop box (Clipping::box, patient mm): its edges dashed, a handle on each face.
  std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> cropBox;
  [[nodiscard]] bool empty() const {
    return !cursor && measurements.empty() && planes.empty() && !cropBox;
  }
};

/// @brief A face of the crop box: the patient axis it is normal to, which end, and its centre.
struct CropFace {
  int axis = 0;
  bool high = false;
  Eigen::Vector3d centre;
};
/// The six faces of `box` (lo, hi corners in patient mm), where their handles are drawn.
std::vector<CropFace> cropFaces(const std::pair<Eigen::Vector3d, Eigen::Vector3d> &box);
/// Moves the face of `box` normal to patient `axis` (its high or low end) to `to` (mm), at least
/// 1 mm from the opposite face: what a drag of a crop handle does, in 3D and on the slices.
void moveCropFace(std::pair<Eigen::Vector3d, Eigen::Vector3d> &box, int axis, bool high, double to);

/// Where `patient` (LPS, mm) lies in a frame of `size` pixels of `volume` seen by `camera` (none:
/// behind the camera).
std::optional<QPointF> projectToView(const btv::Camera &camera, const btv::BTVolume &volume,
                                     QSize size, const Eigen::Vector3d &patient);

/// Draws `overlay` over a frame of `size` pixels of `volume` seen by `camera`: the planes'
/// outlines in their slice views' colours, the measurements, and the cursor as a ring with a
/// cross (dark under light, so that it shows on any surface).
void drawSceneOverlay(QPainter &painter, const btv::Camera &camera, const btv::BTVolume &volume,
                      QSize size, const SceneOverlay &overlay);

} // namespace btview
