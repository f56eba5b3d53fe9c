#pragma once
/// @file SurfacePresets.h
/// @brief Isosurface presets: skin, bone, and skin over bone, for both programs.

#include "scene/ScanStats.h"
#include "scene/ViewState.h"

#include <vector>

namespace btv {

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
///   state.settings.surfaces = btv::SurfacePresets::make(btv::SurfacePresets::SkinOverBone, stats);
/// @endcode
struct SurfacePresets {
  enum Preset { Skin, Bone, SkinOverBone };
  static constexpr Preset kAll[] = {Skin, Bone, SkinOverBone};

  static std::vector<Surface> make(Preset preset, const ScanStats &stats);
  static float skinValue(const ScanStats &stats);
  static float boneValue(const ScanStats &stats);
  /// The preset's colours (IsoSpec's "skin" and "bone"), 0..1.
  static glm::vec3 skinColor();
  static glm::vec3 boneColor();
  /// The colours given to surfaces 1 to 4 a user adds: skin, bone, red, blue.
  static glm::vec3 extraColor(int index);
  /// `surfaces` in exactly four slots (kMaxSurfaces): those beyond are dropped, missing ones
  /// added hidden in the extra colours (the rows a user edits).
  static std::vector<Surface> inFourSlots(std::vector<Surface> surfaces);
};

} // namespace btv
