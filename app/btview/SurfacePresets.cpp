#include "SurfacePresets.h"

#include "scene/IsoSpec.h"

#include <algorithm>

namespace btview {

namespace {
QColor preset(const char *name) {
  const auto c = btv::presetColor(name).value();
  return {c[0], c[1], c[2]};
}
} // namespace

const QColor SurfacePresets::kSkinColor = preset("skin");
const QColor SurfacePresets::kBoneColor = preset("bone");

float SurfacePresets::skinValue(const ScanStats &stats) {
  if (stats.hounsfield)
    return -500.0f;
  // Halfway between the background level and the foreground's median (the typical tissue).
  const float background = stats.percentile(2.0);
  const float tissue = stats.percentile(50.0, stats.foregroundThreshold());
  return 0.5f * (background + tissue);
}

float SurfacePresets::boneValue(const ScanStats &stats) {
  if (stats.hounsfield)
    return 300.0f;
  // The brightest sixth of the foreground: bone in CT without Hounsfield units, the brightest
  // tissue (fat, white matter) in MR.
  return stats.percentile(85.0, stats.foregroundThreshold());
}

std::vector<Surface> SurfacePresets::make(Preset preset, const ScanStats &stats) {
  const Surface skin{skinValue(stats), toColor(kSkinColor), 1.0f, true};
  const Surface bone{boneValue(stats), toColor(kBoneColor), 1.0f, true};
  switch (preset) {
  case Skin:
    return {skin};
  case Bone:
    return {bone};
  case SkinOverBone: {
    Surface translucent = skin;
    translucent.opacity = 0.3f;
    return {translucent, bone};
  }
  }
  return {skin};
}

QString SurfacePresets::name(Preset preset) {
  switch (preset) {
  case Skin:
    return tr("Skin");
  case Bone:
    return tr("Bone");
  case SkinOverBone:
    return tr("Skin over bone");
  }
  return {};
}

QColor SurfacePresets::extraColor(int index) {
  static const QColor colors[] = {kSkinColor, kBoneColor, QColor(230, 90, 80),
                                  QColor(90, 150, 230)};
  return colors[std::clamp(index, 0, 3)];
}

} // namespace btview
