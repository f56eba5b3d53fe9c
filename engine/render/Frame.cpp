#include "render/Frame.h"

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

} // namespace btv
