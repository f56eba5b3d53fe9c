#pragma once
/// @file ViewConfig.h
/// @brief The workstation's names for the engine's view model (scene/ViewState.h), and the
/// colour conversions between it and Qt.

#include "FilterChoice.h"

#include "scene/ViewState.h"

#include <QColor>

namespace btview {

/// One isosurface as the user edits it (btv::Surface).
using Surface = btv::Surface;
/// What distinguishes one view of a layout from another, except the camera and its projection,
/// which live in btv::Camera alone (cameras can be linked across views). The view itself holds
/// both in one btv::ViewState.
///
/// Usage:
/// @code
///   ViewConfig c = view->config();
///   c.surfaces = SurfacePresets::make(SurfacePresets::SkinOverBone, stats);
///   view->setConfig(c);
/// @endcode
using ViewConfig = btv::ViewSettings;

/// A surface colour as Qt shows it.
[[nodiscard]] inline QColor toQColor(const glm::vec3 &c) {
  return QColor::fromRgbF(c.r, c.g, c.b);
}
/// A Qt colour as a surface holds it.
[[nodiscard]] inline glm::vec3 toColor(const QColor &c) {
  return {static_cast<float>(c.redF()), static_cast<float>(c.greenF()),
          static_cast<float>(c.blueF())};
}

} // namespace btview
