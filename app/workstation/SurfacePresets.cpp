#include "SurfacePresets.h"

namespace btview {

const QColor SurfacePresets::kSkinColor = toQColor(btv::SurfacePresets::skinColor());
const QColor SurfacePresets::kBoneColor = toQColor(btv::SurfacePresets::boneColor());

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

} // namespace btview
