#include "scene/SurfacePresets.h"

#include "scene/IsoSpec.h"

#include <algorithm>

namespace btv {

namespace {
glm::vec3 rgb(int r, int g, int b) {
  return {static_cast<float>(r) / 255.0f, static_cast<float>(g) / 255.0f,
          static_cast<float>(b) / 255.0f};
}
glm::vec3 preset(const char *name) {
  const auto c = presetColor(name).value();
  return rgb(c[0], c[1], c[2]);
}
} // namespace

glm::vec3 SurfacePresets::skinColor() {
  return preset("skin");
}
glm::vec3 SurfacePresets::boneColor() {
  return preset("bone");
}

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

std::vector<Surface> SurfacePresets::make(Preset p, const ScanStats &stats) {
  const Surface skin{skinValue(stats), skinColor(), 1.0f, true};
  const Surface bone{boneValue(stats), boneColor(), 1.0f, true};
  switch (p) {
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

std::vector<Surface> SurfacePresets::inFourSlots(std::vector<Surface> surfaces) {
  while (surfaces.size() < static_cast<std::size_t>(kMaxSurfaces)) {
    Surface s;
    s.visible = false;
    s.color = extraColor(static_cast<int>(surfaces.size()));
    surfaces.push_back(s);
  }
  surfaces.resize(static_cast<std::size_t>(kMaxSurfaces));
  return surfaces;
}

glm::vec3 SurfacePresets::extraColor(int index) {
  const glm::vec3 colors[] = {skinColor(), boneColor(), rgb(230, 90, 80), rgb(90, 150, 230)};
  return colors[std::clamp(index, 0, 3)];
}

} // namespace btv
