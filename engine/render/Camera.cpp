// Cameras and view matrices: the standard views in patient space, the lattice -> patient ->
// eye -> clip chain, and each pixel's ray (docs/rendering.md, "Camera conventions").
#include "render/Renderer.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>

namespace btv {

namespace {
constexpr double kPi = 3.14159265358979323846;
} // namespace

Eigen::Matrix4d latticeToPatient(const BTVolume &v) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = v.placement.direction * v.placement.spacing.asDiagonal();
  m.topRightCorner<3, 1>() =
      v.placement.toPatient(v.latticeOffset().cast<double>()); // voxel coords -> patient
  return m;
}

Camera Camera::standard(const BTVolume &v, StandardView view, double azimuthDeg,
                        double elevationDeg) {
  Camera c;
  const Eigen::Matrix4d m = latticeToPatient(v);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (int corner = 0; corner < 8; ++corner) {
    Eigen::Vector4d q(corner & 1 ? v.dims()[0] : 0, corner & 2 ? v.dims()[1] : 0,
                      corner & 4 ? v.dims()[2] : 0, 1.0);
    const Eigen::Vector3d p = (m * q).head<3>();
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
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
  const Eigen::AngleAxisd az(azimuthDeg * kPi / 180.0, c.up);
  c.forward = az * c.forward;
  const Eigen::Vector3d right = c.forward.cross(c.up).normalized();
  const Eigen::AngleAxisd el(elevationDeg * kPi / 180.0, right);
  c.forward = (el * c.forward).normalized();
  c.up = (el * c.up).normalized();
  c.halfHeight = 0.5 * (hi - lo).norm() * 1.02;
  return c;
}

ViewMatrices viewMatrices(const Camera &camera, const Eigen::Matrix4d &model, int width,
                          int height) {
  // lattice -> patient -> eye -> clip
  const Eigen::Vector3d f = camera.forward.normalized();
  const Eigen::Vector3d r = f.cross(camera.up).normalized();
  const Eigen::Vector3d u = r.cross(f);
  const double radius = camera.halfHeight;
  const double distance =
      camera.perspective ? radius / std::sin(0.5 * camera.fovYDegrees * kPi / 180.0) : 2.0 * radius;
  const Eigen::Vector3d eye = camera.target - distance * f;
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = r.transpose();
  view.block<1, 3>(1, 0) = u.transpose();
  view.block<1, 3>(2, 0) = -f.transpose();
  view.block<3, 1>(0, 3) = -view.topLeftCorner<3, 3>() * eye;
  const double aspect = static_cast<double>(width) / height;
  const double nearZ = std::max(distance - 1.05 * radius, 1e-3 * radius);
  const double farZ = distance + 1.05 * radius;
  Eigen::Matrix4d proj = Eigen::Matrix4d::Zero();
  if (camera.perspective) {
    const double t = std::tan(0.5 * camera.fovYDegrees * kPi / 180.0) / camera.zoom;
    proj(0, 0) = 1.0 / (aspect * t);
    proj(1, 1) = 1.0 / t;
    proj(2, 2) = -(farZ + nearZ) / (farZ - nearZ);
    proj(2, 3) = -2.0 * farZ * nearZ / (farZ - nearZ);
    proj(3, 2) = -1.0;
  } else {
    proj(0, 0) = camera.zoom / (aspect * radius);
    proj(1, 1) = camera.zoom / radius;
    proj(2, 2) = -2.0 / (farZ - nearZ);
    proj(2, 3) = -(farZ + nearZ) / (farZ - nearZ);
    proj(3, 3) = 1.0;
  }
  ViewMatrices vm;
  vm.latticeToPatient = model;
  vm.latticeToEye = view * model;
  vm.latticeToClip = proj * vm.latticeToEye;
  const Eigen::Matrix4d patientToLattice = model.inverse();
  vm.directionLattice = (patientToLattice.topLeftCorner<3, 3>() * f).normalized();
  vm.eyeLattice = (patientToLattice * eye.homogeneous()).head<3>();
  return vm;
}

PixelRay pixelRay(const ViewMatrices &vm, int x, int y, int width, int height) {
  const Eigen::Matrix4d clipToLattice = vm.latticeToClip.inverse();
  const double nx = (x + 0.5) / width * 2 - 1, ny = 1 - (y + 0.5) / height * 2;
  const Eigen::Vector4d a = clipToLattice * Eigen::Vector4d(nx, ny, -1, 1);
  const Eigen::Vector4d b = clipToLattice * Eigen::Vector4d(nx, ny, 1, 1);
  const Eigen::Vector3d p0 = a.head<3>() / a.w(), p1 = b.head<3>() / b.w();
  return {p0, (p1 - p0).normalized(), (p1 - p0).norm()};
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
  Eigen::Matrix4d crop = Eigen::Matrix4d::Identity();
  crop(0, 0) = 1.0 / sx;
  crop(0, 3) = -cx / sx;
  crop(1, 1) = 1.0 / sy;
  crop(1, 3) = -cy / sy;
  // Acting on homogeneous clip coordinates, the shift multiplies w: x' = (x - cx w) / sx.
  vm.latticeToClip = crop * vm.latticeToClip;
  return vm;
}

} // namespace btv
