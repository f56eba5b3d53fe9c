#pragma once
/// @file SurfacePresets.h
/// @brief The engine's isosurface presets (scene/SurfacePresets.h) with their translated names
/// and Qt colours.

#include "ScanStats.h"
#include "ViewConfig.h"

#include "scene/SurfacePresets.h"

#include <QCoreApplication>
#include <QString>

#include <vector>

namespace btview {

/// @brief btv::SurfacePresets for the workstation.
///
/// Usage:
/// @code
///   view.surfaces = SurfacePresets::make(SurfacePresets::SkinOverBone, stats);
/// @endcode
class SurfacePresets : public btv::SurfacePresets {
  Q_DECLARE_TR_FUNCTIONS(btview::SurfacePresets)

public:
  /// "Skin", "Bone", "Skin over bone", translated.
  static QString name(Preset preset);
  static const QColor kSkinColor, kBoneColor;
  /// Colours given to the third and fourth surfaces a user adds.
  static QColor extraColor(int index) { return toQColor(btv::SurfacePresets::extraColor(index)); }
};

} // namespace btview
