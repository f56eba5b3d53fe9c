#include "render/Caps.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace btv {

bool Capper::wanted(const ScalarVolume *scan, const RenderOptions &o) {
  return o.clipping.caps && !o.clipping.empty() && scan != nullptr && !scan->data.empty();
}

Capper::Capper(std::shared_ptr<const ScalarVolume> scan, const IVec3 &dims,
               const glm::dmat4 &latticeToPatient, const Clipping &clipping)
    : m_scan(std::move(scan)), m_dims(dims[0], dims[1], dims[2]),
      m_clip(clipping.latticeHalfSpaces(latticeToPatient)),
      m_width(std::max(clipping.capWidth, 1e-6)), m_level(clipping.capLevel) {
  if (m_scan)
    m_latticeToScan = glm::inverse(btv::latticeToPatient(m_scan->placement)) * latticeToPatient;
}

std::optional<CapHit> Capper::at(const PixelRay &ray) const {
  if (!m_scan || m_clip.empty())
    return std::nullopt;
  const glm::dvec3 o = ray.origin, d = ray.direction;
  // The ray's segment within the lattice.
  const auto [t0, t1] = segmentInBox(o, d, glm::dvec3(0.0), m_dims, 0.0, ray.length);
  if (t0 > t1)
    return std::nullopt;
  // Within the planes' kept region: the entry is a plane's where one of them raises it.
  const std::optional<std::pair<double, double>> kept =
      keptInterval(o, d, m_clip, -std::numeric_limits<double>::infinity(), ray.length);
  if (!kept)
    return std::nullopt;
  const auto [c0, c1] = *kept;
  if (!(c0 > t0) || c0 > std::min(t1, c1))
    return std::nullopt;
  const glm::dvec3 p = o + c0 * d;
  const glm::dvec4 s = m_latticeToScan * glm::dvec4(p, 1.0);
  const std::optional<float> v = m_scan->trilinear(Eigen::Vector3d(s.x, s.y, s.z));
  if (!v)
    return std::nullopt;
  return CapHit{c0, *v};
}

float Capper::grey(float value) const {
  const double g = (value - (m_level - 0.5 * m_width)) / m_width;
  return static_cast<float>(std::clamp(g, 0.0, 1.0));
}

void Capper::layer(const ViewMatrices &vm, int width, int height, std::vector<float> &value,
                   std::vector<float> &distance) const {
  const std::size_t n = static_cast<std::size_t>(width) * height;
  value.assign(n, std::numeric_limits<float>::quiet_NaN());
  distance.assign(n, std::numeric_limits<float>::quiet_NaN());
#pragma omp parallel for schedule(static)
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (const auto c = at(pixelRay(vm, x, y, width, height))) {
        const std::size_t i = static_cast<std::size_t>(y) * width + x;
        value[i] = c->value;
        distance[i] = static_cast<float>(c->distance);
      }
}

} // namespace btv
