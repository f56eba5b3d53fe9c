#pragma once
/// @file
/// The shading that both backends share: the deferred pass (shade.frag, fed by GBuffer::shade)
/// and the CPU ray caster (CpuRayCaster's shadeSurface) light and composite with these, so that
/// they draw the same image.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace btv {

/// The unit vector towards the light in eye space (the deferred pass's uLightEye).
inline Eigen::Vector3f lightEye() {
  return Eigen::Vector3f(-0.4f, 0.5f, 0.77f).normalized();
}

/// @brief Gooch cool-to-warm tones that keep the surface's colour (Gooch et al. 1998, eq. 2):
/// k_cool = b·blue + α·k_d and k_warm = y·yellow + β·k_d, blended by (1 + n·l)/2. The paper's
/// b = y = 0.4, α = 0.2 let the blue and yellow drown the diffuse colour k_d (skin and bone both
/// turn yellow and blue); these keep k_d dominant and shift the temperature only a little.
/// Both backends shade with them (shade.frag's uGooch, shadeSurface).
struct GoochTones {
  float blue = 0.15f;
  float yellow = 0.10f;
  float alpha = 0.55f;
  float beta = 0.90f;
};
inline constexpr GoochTones kGooch{};

/// @brief The opacity of a translucent surface seen at the angle whose cosine is `cosView`
/// (|n·v|, eye space): a shell of opacity `opacity` seen face-on is crossed over a path 1/cos
/// longer at a slant, so it reads as a veil with a clear outline rather than as a uniform shade
/// (`1 − (1 − a)^(1/cos)`, the cosine bounded below by 0.05). Both backends composite with it.
inline float slantOpacity(float opacity, float cosView) {
  if (opacity >= 1.0f)
    return 1.0f;
  const float c = std::max(std::abs(cosView), 0.05f);
  return 1.0f - std::pow(1.0f - opacity, 1.0f / c);
}
} // namespace btv
