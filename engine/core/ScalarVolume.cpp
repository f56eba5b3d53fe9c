#include "core/ScalarVolume.h"

#include <algorithm>
#include <cmath>

namespace btv {

std::optional<float> ScalarVolume::trilinear(const Eigen::Vector3d &l) const {
  const Eigen::Vector3d max = (dims - Eigen::Vector3i::Ones()).cast<double>();
  if ((l.array() < -1e-6).any() || ((l - max).array() > 1e-6).any())
    return std::nullopt;
  const Eigen::Vector3d q = l.cwiseMax(Eigen::Vector3d::Zero()).cwiseMin(max);
  Eigen::Vector3i i0;
  Eigen::Vector3d f;
  for (int a = 0; a < 3; ++a) {
    i0[a] = std::min(static_cast<int>(std::floor(q[a])), std::max(dims[a] - 2, 0));
    f[a] = q[a] - i0[a];
  }
  double v = 0.0;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3i o((k & 1) ? 1 : 0, (k & 2) ? 1 : 0, (k & 4) ? 1 : 0);
    const Eigen::Vector3i s = (i0 + o).cwiseMin(dims - Eigen::Vector3i::Ones());
    double w = 1.0;
    for (int a = 0; a < 3; ++a)
      w *= o[a] ? f[a] : 1.0 - f[a];
    if (w != 0.0)
      v += w * at(s[0], s[1], s[2]);
  }
  return static_cast<float>(v);
}

} // namespace btv
