#pragma once
/// @file ViewConfig.h
/// @brief What one view shows: its filter choice, its isosurfaces and its lighting.

#include "FilterChoice.h"

#include "render/Renderer.h"

#include <QColor>

#include <algorithm>
#include <limits>
#include <optional>
#include <vector>

namespace btview {

/// @brief One isosurface as the user edits it. Hidden surfaces keep their settings.
struct Surface {
  float value = 0.0f;
  QColor color{230, 217, 191};
  float opacity = 1.0f;
  bool visible = true;
  bool operator==(const Surface &) const = default;
};

/// @brief Everything that distinguishes one view of a layout from another, except the camera
/// and its projection, which live in btv::Camera alone (cameras can be linked across views).
///
/// Usage:
/// @code
///   ViewConfig c = view->config();
///   c.surfaces = SurfacePresets::make(SurfacePresets::SkinOverBone, stats);
///   view->setConfig(c);
/// @endcode
struct ViewConfig {
  FilterChoice choice; ///< what the view's volume is converted with
  /// The user's choice, where the plan replaced it for the current scan (it did not fit): the
  /// next scan is planned from this again, so one large scan's fallback does not stick.
  std::optional<FilterChoice> requested;
  std::vector<Surface> surfaces; ///< at most btv::kMaxSurfaces
  bool phong = false;
  /// Show VTK's marching-cubes surface of the scan's samples instead of the BT volume's.
  bool marchingCubes = false;
  bool operator==(const ViewConfig &) const = default;

  /// What the user asked for (the choice a new scan is planned from).
  [[nodiscard]] FilterChoice askedChoice() const { return requested.value_or(choice); }

  /// The configuration for a newly opened scan: the user's own choice, before any plan.
  [[nodiscard]] ViewConfig forNewScan() const {
    ViewConfig c = *this;
    c.choice = askedChoice();
    c.requested.reset();
    return c;
  }

  /// The plan replaced `asked` by `used` for this scan: a view that asked for it shows `used`
  /// and remembers what it asked for.
  void substitute(const FilterChoice &asked, const FilterChoice &used) {
    if (choice != asked)
      return;
    requested = askedChoice();
    choice = used;
  }

  /// The lowest visible isovalue (+infinity when none is visible): what the upload must be able
  /// to draw (btv::uploadFor, Renderer::canDraw).
  [[nodiscard]] float lowestValue() const {
    float lo = std::numeric_limits<float>::infinity();
    for (const btv::IsoSurface &s : renderSurfaces())
      lo = std::min(lo, s.value);
    return lo;
  }

  /// The visible surfaces, as the renderer takes them.
  [[nodiscard]] std::vector<btv::IsoSurface> renderSurfaces() const {
    std::vector<btv::IsoSurface> out;
    for (const Surface &s : surfaces)
      if (s.visible && out.size() < static_cast<std::size_t>(btv::kMaxSurfaces))
        out.push_back(btv::IsoSurface{s.value,
                                      {static_cast<float>(s.color.redF()),
                                       static_cast<float>(s.color.greenF()),
                                       static_cast<float>(s.color.blueF())},
                                      s.opacity});
    return out;
  }
};

} // namespace btview
