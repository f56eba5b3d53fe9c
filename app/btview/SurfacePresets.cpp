#include "SurfacePresets.h"

#include <algorithm>

namespace btview {

const QColor SurfacePresets::kSkinColor{242, 191, 158};
const QColor SurfacePresets::kBoneColor{242, 235, 214};

float SurfacePresets::skinValue(const ScanStats &stats) {
  return stats.hounsfield ? -500.0f : stats.otsu();
}

float SurfacePresets::boneValue(const ScanStats &stats) {
  if (stats.hounsfield)
    return 300.0f;
  // A second Otsu split above the skin threshold separates soft tissue from the brightest class.
  return stats.otsu(skinValue(stats));
}

std::vector<Surface> SurfacePresets::make(Preset preset, const ScanStats &stats) {
  const Surface skin{skinValue(stats), kSkinColor, 1.0f, true};
  const Surface bone{boneValue(stats), kBoneColor, 1.0f, true};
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
