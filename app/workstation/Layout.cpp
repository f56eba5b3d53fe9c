#include "Layout.h"

#include <algorithm>

namespace btview {

std::optional<btv::SliceAxis> sliceAxisOf(ViewKind kind) {
  switch (kind) {
  case ViewKind::Axial:
    return btv::SliceAxis::Axial;
  case ViewKind::Coronal:
    return btv::SliceAxis::Coronal;
  case ViewKind::Sagittal:
    return btv::SliceAxis::Sagittal;
  case ViewKind::Volume:
    break;
  }
  return std::nullopt;
}

ViewKind sliceKind(btv::SliceAxis axis) {
  switch (axis) {
  case btv::SliceAxis::Axial:
    return ViewKind::Axial;
  case btv::SliceAxis::Coronal:
    return ViewKind::Coronal;
  case btv::SliceAxis::Sagittal:
    break;
  }
  return ViewKind::Sagittal;
}

int Layout::volumeViews() const {
  return static_cast<int>(std::count_if(
      views.begin(), views.end(), [](const LayoutView &v) { return v.kind == ViewKind::Volume; }));
}

bool Layout::shows(btv::SliceAxis axis) const {
  const ViewKind kind = sliceKind(axis);
  return std::any_of(views.begin(), views.end(),
                     [&](const LayoutView &v) { return v.kind == kind; });
}

bool Layout::hasSlices() const {
  return std::any_of(views.begin(), views.end(),
                     [](const LayoutView &v) { return v.kind != ViewKind::Volume; });
}

bool Layout::showsSliceView(int index) const {
  return std::any_of(views.begin(), views.end(), [&](const LayoutView &v) {
    return v.kind != ViewKind::Volume && v.index == index;
  });
}

int Layout::rows() const {
  int n = 0;
  for (const LayoutView &v : views)
    n = std::max(n, v.row + 1);
  return n;
}

int Layout::columns() const {
  int n = 0;
  for (const LayoutView &v : views)
    n = std::max(n, v.column + 1);
  return n;
}

QRect Layout::cell(const LayoutView &view, QSize size) const {
  const int w = size.width() / std::max(1, columns()), h = size.height() / std::max(1, rows());
  return {view.column * w, view.row * h, w, h};
}

std::vector<QSize> Layout::volumeCells(QSize size) const {
  std::vector<QSize> cells(static_cast<std::size_t>(volumeViews()), size);
  for (const LayoutView &v : views)
    if (v.kind == ViewKind::Volume && v.index >= 0 && v.index < volumeViews())
      cells[static_cast<std::size_t>(v.index)] = cell(v, size).size();
  return cells;
}

const std::vector<Layout> &layouts() {
  using K = ViewKind;
  static const std::vector<Layout> all{
      {QStringLiteral("1"), {{K::Volume, 0, 0, 0}}},
      {QStringLiteral("1x2"), {{K::Volume, 0, 0, 0}, {K::Volume, 1, 0, 1}}},
      {QStringLiteral("2x2"),
       {{K::Volume, 0, 0, 0}, {K::Volume, 1, 0, 1}, {K::Volume, 2, 1, 0}, {K::Volume, 3, 1, 1}}},
      // As 3D Slicer's four-up: axial | 3D over sagittal | coronal.
      {QStringLiteral("mpr"),
       {{K::Axial, 0, 0, 0}, {K::Volume, 0, 0, 1}, {K::Sagittal, 2, 1, 0}, {K::Coronal, 1, 1, 1}}},
      // One slice beside the 3D view: the axial slice and the surface it cuts.
      {QStringLiteral("slice"), {{K::Axial, 0, 0, 0}, {K::Volume, 0, 0, 1}}},
      // The filter compared on the slice: the axial samples, the same slice of the BT
      // reconstruction, and the 3D view.
      {QStringLiteral("compare"),
       {{K::Axial, 0, 0, 0}, {K::Axial, 3, 0, 1, true}, {K::Volume, 0, 0, 2}}},
  };
  return all;
}

const Layout *findLayout(const QString &id) {
  for (const Layout &l : layouts())
    if (l.id == id)
      return &l;
  return nullptr;
}

const Layout &volumeLayout(int views) {
  return *findLayout(views >= 4   ? QStringLiteral("2x2")
                     : views >= 2 ? QStringLiteral("1x2")
                                  : QStringLiteral("1"));
}

} // namespace btview
