#pragma once
/// @file Layout.h
/// @brief The window's layouts as lists of views of mixed kinds (3D, axial, coronal,
/// sagittal), each at its place in a grid. The window builds its grid from them, and its
/// screenshots, sessions, batch mode and --layout name them by id.
///
/// Usage:
/// @code
///   const Layout *l = findLayout(QStringLiteral("mpr"));
///   for (const LayoutView &v : l->views)
///     place(v.kind, v.index, v.row, v.column);
/// @endcode

#include "scene/Slice.h"

#include <QRect>
#include <QSize>
#include <QString>

#include <optional>
#include <vector>

namespace btview {

/// @brief What a view of a layout shows.
enum class ViewKind { Volume, Axial, Coronal, Sagittal };

/// The slice axis of a slice kind (none for Volume).
std::optional<btv::SliceAxis> sliceAxisOf(ViewKind kind);
/// The kind of the slice view of `axis`.
ViewKind sliceKind(btv::SliceAxis axis);

/// @brief One view of a layout at its cell of the grid.
struct LayoutView {
  ViewKind kind = ViewKind::Volume;
  /// Volume: which 3D view (0 to 3), in the order a layout with fewer views keeps. Slices:
  /// which slice view of the model (WorkstationModel::slice), so that a layout may show two
  /// views of one axis; every layout gives a slice view the same axis (kSliceViewAxes).
  int index = 0;
  int row = 0, column = 0;
  /// A slice view's first content: the BT reconstruction rather than the samples.
  bool reconstruction = false;
  bool operator==(const LayoutView &) const = default;
};

/// The axis of each slice view, by its index: the layouts agree on them, so that a slice view
/// keeps its slice and framing from one layout to the next.
inline constexpr btv::SliceAxis kSliceViewAxes[] = {btv::SliceAxis::Axial, btv::SliceAxis::Coronal,
                                                    btv::SliceAxis::Sagittal,
                                                    btv::SliceAxis::Axial};
inline constexpr int kSliceViews = 4;

/// @brief A layout: its views of mixed kinds, in a grid of equal cells.
struct Layout {
  /// How sessions, settings and --layout name it: "1", "1x2", "2x2", "mpr", "slice", "compare".
  QString id;
  std::vector<LayoutView> views;

  /// The 3D views it shows (those are views 0 .. volumeViews() - 1).
  [[nodiscard]] int volumeViews() const;
  /// Whether it shows the slice view of `axis`.
  [[nodiscard]] bool shows(btv::SliceAxis axis) const;
  /// Whether it shows a slice view.
  [[nodiscard]] bool hasSlices() const;
  /// Whether it shows slice view `index`.
  [[nodiscard]] bool showsSliceView(int index) const;
  [[nodiscard]] int rows() const;
  [[nodiscard]] int columns() const;
  /// The rectangle of `view` in a picture of the whole layout at `size` (cells of equal size,
  /// the picture's remainder, if any, on the right and at the bottom).
  [[nodiscard]] QRect cell(const LayoutView &view, QSize size) const;
  /// The size of each 3D view's cell (by its index, 0 .. volumeViews() - 1) in a picture of the
  /// layout at `size`.
  [[nodiscard]] std::vector<QSize> volumeCells(QSize size) const;
  bool operator==(const Layout &) const = default;
};

/// The layouts the window offers, in the order of its View › Layout menu.
const std::vector<Layout> &layouts();
/// The layout named `id`, or null.
const Layout *findLayout(const QString &id);
/// The 3D layout of `views` 3D views: 1, 2 (side by side) or 4 (2x2); 3 counts as 2.
const Layout &volumeLayout(int views);

} // namespace btview
