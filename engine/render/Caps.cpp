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
  double t0 = 0.0, t1 = ray.length;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (o[a] < 0.0 || o[a] > m_dims[a])
        return std::nullopt;
      continue;
    }
    double ta = (0.0 - o[a]) / d[a], tb = (m_dims[a] - o[a]) / d[a];
    if (ta > tb)
      std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  // Within the planes' kept region: the entry is a plane's where one of them raises it.
  double c0 = -std::numeric_limits<double>::infinity(), c1 = ray.length;
  for (const Eigen::Vector4d &h : m_clip) {
    const double at = h.x() * o.x + h.y() * o.y + h.z() * o.z + h.w();
    const double rate = h.x() * d.x + h.y() * d.y + h.z() * d.z;
    if (rate == 0.0) {
      if (at < 0.0)
        return std::nullopt;
    } else if (rate > 0.0) {
      c0 = std::max(c0, -at / rate);
    } else {
      c1 = std::min(c1, -at / rate);
    }
  }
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
