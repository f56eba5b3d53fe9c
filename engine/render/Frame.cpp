#include "render/Frame.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace btv {

std::vector<ClipPlane> Clipping::planes() const {
  std::vector<ClipPlane> out;
  if (box) {
    const auto &[lo, hi] = *box;
    for (int a = 0; a < 3; ++a) {
      const Eigen::Vector3d u = Eigen::Vector3d::Unit(a);
      out.push_back({u, hi[a]});   // x_a ≤ hi
      out.push_back({-u, -lo[a]}); // x_a ≥ lo
    }
  }
  if (plane)
    out.push_back(*plane);
  return out;
}

bool Clipping::keeps(const Eigen::Vector3d &patient, double tolerance) const {
  for (const ClipPlane &p : planes())
    if (p.normal.dot(patient) > p.offset + tolerance)
      return false;
  return true;
}

std::vector<Eigen::Vector4d> Clipping::latticeHalfSpaces(const glm::dmat4 &m) const {
  // patient = L v + o: n · (L v + o) ≤ d  ⇔  (−Lᵀ n) · v + (d − n · o) ≥ 0.
  Eigen::Matrix3d linear;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      linear(r, c) = m[c][r];
  const Eigen::Vector3d origin(m[3][0], m[3][1], m[3][2]);
  std::vector<Eigen::Vector4d> out;
  for (const ClipPlane &p : planes()) {
    const Eigen::Vector3d a = -(linear.transpose() * p.normal);
    out.emplace_back(a.x(), a.y(), a.z(), p.offset - p.normal.dot(origin));
  }
  return out;
}

Result<Clipping> Clipping::fromArguments(const std::vector<double> &box,
                                         const std::vector<double> &plane) {
  Clipping c;
  if (!box.empty()) {
    if (box.size() != 6)
      return makeError("--clip-box takes X0 X1 Y0 Y1 Z0 Z1 (mm)");
    Eigen::Vector3d lo, hi;
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(box[2 * a], box[2 * a + 1]);
      hi[a] = std::max(box[2 * a], box[2 * a + 1]);
      if (!(hi[a] > lo[a]) || !std::isfinite(lo[a]) || !std::isfinite(hi[a]))
        return makeError("--clip-box: the box is empty along axis " + std::string(1, "xyz"[a]));
    }
    c.box = {lo, hi};
  }
  if (!plane.empty()) {
    if (plane.size() != 4)
      return makeError("--clip-plane takes NX NY NZ D: it keeps NX x + NY y + NZ z <= D");
    const Eigen::Vector3d n(plane[0], plane[1], plane[2]);
    const double norm = n.norm();
    if (!(norm > 0.0) || !std::isfinite(norm) || !std::isfinite(plane[3]))
      return makeError("--clip-plane: the normal is zero");
    c.plane = ClipPlane{n / norm, plane[3] / norm};
  }
  return c;
}

FrameSpec FrameSpec::of(const Camera &camera, const RenderOptions &o) {
  FrameSpec f;
  f.camera = camera;
  f.width = o.width;
  f.height = o.height;
  f.tile = o.tile.empty() ? PixelRect{0, 0, o.width, o.height} : o.tile;
  f.surfaces = o.surfaces;
  f.clipping = o.clipping;
  f.background = o.background;
  f.phong = o.phong;
  return f;
}

bool FrameSpec::sameGeometry(const FrameSpec &o) const {
  if (!(camera == o.camera) || width != o.width || height != o.height || !(tile == o.tile) ||
      surfaces.size() != o.surfaces.size())
    return false;
  for (std::size_t k = 0; k < surfaces.size(); ++k)
    if (surfaces[k].value != o.surfaces[k].value)
      return false;
  // The planes bound the rays; the caps are shading.
  return clipping.box == o.clipping.box && clipping.plane == o.clipping.plane;
}

std::pair<double, double> segmentInBox(const glm::dvec3 &o, const glm::dvec3 &d,
                                       const glm::dvec3 &lo, const glm::dvec3 &hi, double t0,
                                       double t1) {
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (o[a] < lo[a] || o[a] > hi[a])
        return {1.0, 0.0};
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb)
      std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return {t0, t1};
}

std::optional<std::pair<double, double>> keptInterval(const glm::dvec3 &o, const glm::dvec3 &d,
                                                      const std::vector<Eigen::Vector4d> &clip,
                                                      double c0, double c1) {
  for (const Eigen::Vector4d &h : clip) {
    const double at = h.x() * o.x + h.y() * o.y + h.z() * o.z + h.w();
    const double rate = h.x() * d.x + h.y() * d.y + h.z() * d.z;
    if (rate == 0.0) {
      if (at < 0.0)
        return std::nullopt; // parallel, and outside
    } else if (rate > 0.0) {
      c0 = std::max(c0, -at / rate);
    } else {
      c1 = std::min(c1, -at / rate);
    }
  }
  return std::pair{c0, c1};
}

} // namespace btv
