#pragma once
/// @file SliceRender.h
/// @brief Draws one slice view of the MPR layout: the scan's samples (or the BT reconstruction)
/// on an axial, coronal or sagittal plane, windowed, with the exact contours of the
/// isosurfaces, the other slice views' planes in their colours, the cursor and the edge
/// letters. The window's slice views and batch mode draw through it; it needs no widget and
/// runs on any thread.

#include "Compositor.h"
#include "Layout.h"
#include "Measurement.h"
#include "SceneOverlay.h"
#include "ViewConfig.h"

#include "core/BTVolume.h"
#include "core/ScalarVolume.h"
#include "scene/Slice.h"

#include <Eigen/Core>
#include <QColor>
#include <QImage>
#include <QPainter>
#include <QPointF>
#include <QPolygonF>
#include <QSize>
#include <QString>
#include <QStringList>
#include <QTransform>

#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace btview {

/// @brief What one slice view shows, apart from the scan: its plane and how it is framed.
struct SliceViewState {
  btv::SliceAxis axis = btv::SliceAxis::Axial;
  int index = -1;              ///< the slice (-1: the middle one)
  double zoom = 1.0;           ///< 1: the plane fits the view
  QPointF pan{0.0, 0.0};       ///< the plane's centre moved by this many view pixels
  bool reconstruction = false; ///< the BT reconstruction instead of the samples
  bool operator==(const SliceViewState &) const = default;
};

/// The model's slice views as they start, by index: each of its axis (kSliceViewAxes), the
/// middle slice, showing what the layouts give it first (LayoutView::reconstruction).
std::vector<SliceViewState> initialSliceViews();

/// The planes of the slice views `slices` (by index) that `layout` shows, in their views'
/// colours: two views of one slice give one plane, in the first one's colour. The 3D views
/// draw them (WorkstationModel::slicePlaneOutlines, batch mode).
std::vector<SlicePlane> shownSlicePlanes(const btv::ScalarVolume &scan, const Layout &layout,
                                         const std::vector<SliceViewState> &slices);

/// The colour of each axis's first slice view's frame and plane: axial red, sagittal yellow,
/// coronal green (as 3D Slicer's).
QColor sliceColor(btv::SliceAxis axis);
/// The colour of slice view `view`'s frame and plane, its own: its axis's for the first view of
/// an axis (sliceColor), violet for the second axial one.
QColor sliceViewColor(int view);

/// @brief Everything a slice is drawn from (shared, immutable while drawn).
struct SliceScene {
  std::shared_ptr<const btv::ScalarVolume> scan;
  /// The 3D view's volume: contours and the reconstruction (none: samples only).
  std::shared_ptr<const btv::BTVolume> volume;
  std::vector<Surface> surfaces;
  btv::Window window;
  std::optional<Eigen::Vector3d> cursor; ///< patient (LPS, mm)
  /// Drawn projected onto the plane: solid where their points lie within a slice of it.
  std::vector<Measurement> measurements;
  /// The other slice views' planes, drawn as lines in their colours (those of another axis).
  std::vector<SlicePlane> planes;
  /// The view's own colour, of its frame and name (none: its axis's, sliceColor).
  QColor color;
  /// The crop box (Clipping::box, patient mm): its section with the plane, dashed, with a
  /// handle on each edge to drag it by (cropBoxEdges).
  std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> cropBox;
};

/// @brief One edge of the crop box's section with a slice: the box face it belongs to (patient
/// axis and which end) and its ends in patient space.
struct CropEdge {
  int axis = 0;      ///< the patient axis the face is normal to (0 x, 1 y, 2 z)
  bool high = false; ///< the face at the box's high end along it
  Eigen::Vector3d a, b;
};
/// The four edges of `box`'s section with `geometry`'s plane (none where the plane misses it).
std::vector<CropEdge> cropBoxEdges(const std::pair<Eigen::Vector3d, Eigen::Vector3d> &box,
                                   const btv::SliceGeometry &geometry);
/// The colour of the crop box on the slices.
QColor cropBoxColor();

/// @brief A drawn slice: the image, and where its plane lies in it.
struct SliceFrame {
  QImage image;                ///< the view's size, RGB
  btv::SliceGeometry geometry; ///< of the slice drawn
  /// Slice pixel coordinates (SliceGeometry::pixel) → view pixels.
  QTransform toView;
  std::size_t contourSegments = 0;
  bool reconstruction = false; ///< the grey values are the BT reconstruction, not the samples
  /// Some of them lie outside an on-demand volume's converted bricks: the samples, dimmed.
  bool unconverted = false;
  double milliseconds = 0.0;
};

/// Draws `m` through its points `at` (view pixels, in order): the line, a ring at each point
/// and the value beside it; dashed where `solid` is false. The 3D views and the slices alike.
void drawMeasurement(QPainter &painter, const QPolygonF &at, const Measurement &m, bool solid);

/// The geometry of `state`'s slice of `scan` (the middle one for index -1).
btv::SliceGeometry sliceGeometry(const btv::ScalarVolume &scan, const SliceViewState &state);
/// Where the slice's pixels go in a view of `size`: the plane fitted, then zoomed and panned.
QTransform sliceToView(const btv::SliceGeometry &geometry, QSize size, const SliceViewState &state);
/// Draws `state`'s slice of `scene` at `size`. `annotate`: the letters (grey with "?" where the
/// scan's orientation is a guess) and the slice's name and number.
SliceFrame renderSlice(const SliceScene &scene, const SliceViewState &state, QSize size,
                       bool annotate = true);

/// @brief One slice view of a layout, as a picture is drawn from it.
struct MprSlice {
  SliceScene scene;
  SliceViewState state;
};
/// The picture of `layout` at `size`: each of its views at its cell (Layout::cell). A 3D view
/// is `volumes[index]` (rendered at its cell's size, Layout::volumeCells), composed alone with
/// its caption and letters (Compositor::compose, `annotate`); a slice view is drawn from
/// `slices[index]` (the model's slice view). `names`, when given, gets the slices drawn, in the
/// layout's order ("axial 141/275", "axial 141/275 reconstruction"). The window's screenshots
/// and batch mode draw a layout with slices alike.
QImage composeLayout(const Layout &layout, QSize size, const QColor &background,
                     const std::vector<ComposedView> &volumes, const std::vector<MprSlice> &slices,
                     bool annotate, QStringList *names = nullptr);

} // namespace btview
