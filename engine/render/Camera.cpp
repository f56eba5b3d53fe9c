// Cameras and view matrices: the standard views in patient space, the lattice -> patient ->
// eye -> clip chain, and each pixel's ray (docs/rendering.md, "Camera conventions"). GLM does the
// matrix math; the placement (direction cosines, spacing) comes from the volume, in Eigen.
#include "render/Camera.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace btv {

glm::dmat4 latticeToPatient(const Placement &p) {
  const Eigen::Matrix3d linear = p.direction * p.spacing.asDiagonal();
  glm::dmat4 m(1.0);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      m[c][r] = linear(r, c);
  m[3] = glm::dvec4(p.origin.x(), p.origin.y(), p.origin.z(), 1.0);
  return m;
}

glm::dmat4 latticeToPatient(const BTVolume &v) {
  // Voxel coordinates start at the volume's lattice offset within the scan's lattice.
  const Eigen::Vector3d o = v.latticeOffset().cast<double>();
  return latticeToPatient(v.placement) *
         glm::translate(glm::dmat4(1.0), glm::dvec3(o.x(), o.y(), o.z()));
}

Camera Camera::standard(const BTVolume &v, StandardView view, double azimuthDeg,
                        double elevationDeg) {
  Camera c;
  const glm::dmat4 m = latticeToPatient(v);
  glm::dvec3 lo(1e300), hi(-1e300);
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec4 q(corner & 1 ? v.dims()[0] : 0, corner & 2 ? v.dims()[1] : 0,
                       corner & 4 ? v.dims()[2] : 0, 1.0);
    const glm::dvec3 p(m * q);
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  c.target = 0.5 * (lo + hi);
  switch (view) {
  case StandardView::Anterior:
    c.forward = {0, 1, 0}, c.up = {0, 0, 1};
    break;
  case StandardView::Posterior:
    c.forward = {0, -1, 0}, c.up = {0, 0, 1};
    break;
  case StandardView::Left:
    c.forward = {-1, 0, 0}, c.up = {0, 0, 1};
    break;
  case StandardView::Right:
    c.forward = {1, 0, 0}, c.up = {0, 0, 1};
    break;
  case StandardView::Superior:
    c.forward = {0, 0, -1}, c.up = {0, -1, 0};
    break;
  case StandardView::Inferior:
    c.forward = {0, 0, 1}, c.up = {0, -1, 0};
    break;
  }
  c.forward = glm::angleAxis(glm::radians(azimuthDeg), c.up) * c.forward;
  const glm::dquat elevation = glm::angleAxis(glm::radians(elevationDeg), c.right());
  c.forward = glm::normalize(elevation * c.forward);
  c.up = glm::normalize(elevation * c.up);
  c.halfHeight = 0.5 * glm::length(hi - lo) * 1.02;
  return c;
}

glm::dvec3 Camera::right() const {
  return glm::normalize(glm::cross(glm::normalize(forward), up));
}

glm::dvec3 Camera::imageUp() const {
  return glm::cross(right(), glm::normalize(forward));
}

double Camera::mmPerPixel(int viewHeight) const {
  return 2.0 * halfHeight / zoom / std::max(1, viewHeight);
}

void Camera::orbit(double yaw, double pitch) {
  const glm::dvec3 f = glm::normalize(forward), r = right(), u = imageUp();
  const glm::dquat turn = glm::angleAxis(pitch, r) * glm::angleAxis(yaw, u);
  forward = glm::normalize(turn * f);
  up = glm::normalize(turn * u);
}

void Camera::pan(double dx, double dy, int viewHeight) {
  target += (-dx * right() + dy * imageUp()) * mmPerPixel(viewHeight);
}

void Camera::zoomBy(double factor) {
  zoom = std::clamp(zoom * factor, 0.05, 50.0);
}

ViewMatrices viewMatrices(const Camera &camera, const glm::dmat4 &model, int width, int height) {
  // lattice -> patient -> eye -> clip
  const glm::dvec3 f = glm::normalize(camera.forward);
  const double radius = camera.halfHeight;
  const double halfFov = glm::radians(0.5 * camera.fovYDegrees);
  const double distance = camera.perspective ? radius / std::sin(halfFov) : 2.0 * radius;
  const glm::dvec3 eye = camera.target - distance * f;
  const glm::dmat4 view = glm::lookAt(eye, camera.target, camera.up);
  const double aspect = static_cast<double>(width) / height;
  const double nearZ = std::max(distance - 1.05 * radius, 1e-3 * radius);
  const double farZ = distance + 1.05 * radius;
  glm::dmat4 proj;
  if (camera.perspective) {
    const double t = std::tan(halfFov) / camera.zoom * nearZ;
    proj = glm::frustum(-aspect * t, aspect * t, -t, t, nearZ, farZ);
  } else {
    const double h = radius / camera.zoom;
    proj = glm::ortho(-aspect * h, aspect * h, -h, h, nearZ, farZ);
  }
  ViewMatrices vm;
  vm.latticeToPatient = model;
  vm.latticeToEye = view * model;
  vm.latticeToClip = proj * vm.latticeToEye;
  const glm::dmat4 patientToLattice = glm::inverse(model);
  vm.directionLattice = glm::normalize(glm::dmat3(patientToLattice) * f);
  vm.eyeLattice = glm::dvec3(patientToLattice * glm::dvec4(eye, 1.0));
  return vm;
}

bool looksDownZ(const ViewMatrices &vm) {
  return vm.directionLattice.z < -1e-9; // a view across z, within rounding: either way
}

bool looksDownZ(const Camera &camera, const glm::dmat4 &latticeToPatient) {
  return looksDownZ(viewMatrices(camera, latticeToPatient, 1, 1));
}

glm::dmat3 normalToEye(const ViewMatrices &vm) {
  return glm::transpose(glm::inverse(glm::dmat3(vm.latticeToEye)));
}

PixelRay pixelRay(const ViewMatrices &vm, int x, int y, int width, int height) {
  const glm::dmat4 clipToLattice = glm::inverse(vm.latticeToClip);
  const double nx = (x + 0.5) / width * 2 - 1, ny = 1 - (y + 0.5) / height * 2;
  const glm::dvec4 a = clipToLattice * glm::dvec4(nx, ny, -1, 1);
  const glm::dvec4 b = clipToLattice * glm::dvec4(nx, ny, 1, 1);
  const glm::dvec3 p0 = glm::dvec3(a) / a.w, p1 = glm::dvec3(b) / b.w;
  return {p0, glm::normalize(p1 - p0), glm::length(p1 - p0)};
}

ViewMatrices viewMatrices(const Camera &camera, const BTVolume &volume, int width, int height) {
  return viewMatrices(camera, latticeToPatient(volume), width, height);
}

ViewMatrices cropToTile(ViewMatrices vm, int width, int height, const PixelRect &tile) {
  // A 2D scale and shift after the projection, so it holds for both projections: NDC x of the
  // tile's span [x0, x0 + w] / width * 2 - 1 maps to [-1, 1], and y likewise from the top.
  const double sx = static_cast<double>(tile.width) / width;
  const double sy = static_cast<double>(tile.height) / height;
  const double cx = (2.0 * tile.x + tile.width) / width - 1.0;
  const double cy = 1.0 - (2.0 * tile.y + tile.height) / height;
  // Acting on homogeneous clip coordinates, the shift multiplies w: x' = (x - cx w) / sx.
  glm::dmat4 crop(1.0);
  crop[0][0] = 1.0 / sx;
  crop[3][0] = -cx / sx;
  crop[1][1] = 1.0 / sy;
  crop[3][1] = -cy / sy;
  vm.latticeToClip = crop * vm.latticeToClip;
  return vm;
}

} // namespace btv
