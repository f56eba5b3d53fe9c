#pragma once
/// @file SurfacePresets.h
/// @brief Isosurface presets: skin, bone, and skin over bone.

#include "ScanStats.h"
#include "ViewConfig.h"

#include <QCoreApplication>
#include <QString>

#include <vector>

namespace btview {

/// @brief Builds the surfaces of a preset for a scan. CT in Hounsfield units gets fixed values
/// (skin at -500 HU, bone at +300 HU). MR, 8-bit and other data have no such scale, so their
/// values are percentiles of the histogram. The foreground is the samples above 10% of the robust
/// range (2nd to 98th percentile); skin lies halfway between the background level (the 2nd
/// percentile) and the foreground's median, and bone at the foreground's 85th percentile (in MR,
/// the brightest tissue). On VTK's head CT in scanner units this gives skin 544 and bone 1434,
/// near the 500 and 1150 of VTK's own example.
///
/// Usage:
/// @code
///   view.surfaces = SurfacePresets::make(SurfacePresets::SkinOverBone, stats);
/// @endcode
class SurfacePresets {
  Q_DECLARE_TR_FUNCTIONS(btview::SurfacePresets)

public:
  enum Preset { Skin, Bone, SkinOverBone };
  static constexpr Preset kAll[] = {Skin, Bone, SkinOverBone};

  static std::vector<Surface> make(Preset preset, const ScanStats &stats);
  static QString name(Preset preset);
  static float skinValue(const ScanStats &stats);
  static float boneValue(const ScanStats &stats);
  static const QColor kSkinColor, kBoneColor;
  /// Colours given to the third and fourth surfaces a user adds.
  static QColor extraColor(int index);
};

} // namespace btview
