#pragma once
/// @file Camera.h
/// @brief Cameras in patient space and the matrices of the lattice -> patient -> eye -> clip chain
/// (GLM, double precision), with the turntable, pan and zoom manipulators the views use.
///
/// Usage:
/// @code
///   Camera c = Camera::standard(volume, StandardView::Anterior, 30, 20);
///   c.orbit(glm::radians(5.0), 0.0);              // turn 5 degrees about the image's up axis
///   const ViewMatrices vm = viewMatrices(c, volume, 256, 256);
///   const PixelRay ray = pixelRay(vm, 128, 128, 256, 256);
/// @endcode

#include "core/BTVolume.h"

#include <Eigen/Core>
#include <glm/glm.hpp>

namespace btv {

/// @brief The six standard views, named after the side of the patient the camera looks from.
enum class StandardView { Anterior, Posterior, Left, Right, Superior, Inferior };

/// @brief A camera in patient space (LPS, mm) looking at a BT volume.
struct Camera {
  glm::dvec3 target{0.0};            ///< look-at point
  glm::dvec3 forward{0.0, 1.0, 0.0}; ///< unit view direction
  glm::dvec3 up{0.0, 0.0, 1.0};      ///< unit image-up direction
  double halfHeight = 100.0;         ///< orthographic: half the visible height, mm
  /// Magnification: the image shows halfHeight / zoom (orthographic) or fovY narrowed by the same
  /// factor (perspective), while the near and far planes keep framing the halfHeight sphere, so
  /// zooming in never clips the volume in depth.
  double zoom = 1.0;
  bool perspective = false;
  double fovYDegrees = 30.0;

  bool operator==(const Camera &) const = default;

  /// A standard view of the whole volume, then rotated by azimuth (about up) and elevation (about
  /// the image's right axis), in degrees.
  static Camera standard(const BTVolume &v, StandardView view, double azimuthDeg = 0.0,
                         double elevationDeg = 0.0);

  /// The image's right axis, in patient space (unit).
  [[nodiscard]] glm::dvec3 right() const;
  /// The image's up axis made orthogonal to forward (unit).
  [[nodiscard]] glm::dvec3 imageUp() const;
  /// Millimetres in patient space per pixel of a view `viewHeight` pixels high (orthographic; at
  /// the target for perspective).
  [[nodiscard]] double mmPerPixel(int viewHeight) const;

  /// Turntable: turns the camera about the target by `yaw` radians about the image's up axis,
  /// then `pitch` radians about its right axis.
  void orbit(double yaw, double pitch);
  /// Moves the target by (dx, dy) pixels of a view `viewHeight` pixels high (x right, y down), so
  /// the scene follows the pointer.
  void pan(double dx, double dy, int viewHeight);
  /// Multiplies the zoom by `factor`, within [0.05, 50].
  void zoomBy(double factor);
};

/// @brief The matrices of a camera for one BT volume and image size.
struct ViewMatrices {
  glm::dmat4 latticeToPatient{1.0}; ///< voxel coordinates of the BT volume -> patient (mm)
  glm::dmat4 latticeToEye{1.0};
  glm::dmat4 latticeToClip{1.0};
  glm::dvec3 eyeLattice{0.0};       ///< perspective: the eye, in voxel coordinates
  glm::dvec3 directionLattice{0.0}; ///< orthographic: unit view direction, in voxel coordinates
};

/// The matrix that takes normals (gradients) in voxel coordinates to eye space: the
/// inverse-transpose of latticeToEye's linear part.
glm::dmat3 normalToEye(const ViewMatrices &vm);

/// Voxel coordinates of the BT volume (lattice minus latticeOffset()) -> patient (LPS, mm).
glm::dmat4 latticeToPatient(const BTVolume &volume);
/// Lattice coordinates placed by `placement` (sample (i, j, k) at (i, j, k)) -> patient (mm).
glm::dmat4 latticeToPatient(const Placement &placement);

/// The view matrices for `camera` and a lattice -> patient matrix at `width` x `height`.
ViewMatrices viewMatrices(const Camera &camera, const glm::dmat4 &latticeToPatient, int width,
                          int height);

/// Whether `camera` looks down the lattice's z axis, so that the volume's last slices are nearest
/// it. The bricks go nearest first in that order: the renderer refines a frame from the end
/// (RenderOptions::onRefine), and an on-demand conversion streamed to the view converts from the
/// end (ConvolveOptions::fromTheEnd).
bool looksDownZ(const Camera &camera, const glm::dmat4 &latticeToPatient);
/// The same for a camera's view matrices.
bool looksDownZ(const ViewMatrices &vm);

/// The view matrices the renderer uses for `camera` on `volume` at `width` x `height`. Pixel
/// (x, y) (from the top left) has its ray through NDC ((x + 0.5) / width * 2 - 1,
/// 1 - (y + 0.5) / height * 2) from the near plane (NDC z = -1) to the far plane.
ViewMatrices viewMatrices(const Camera &camera, const BTVolume &volume, int width, int height);

/// @brief A sub-rectangle of an image, in pixels from the top left.
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
  [[nodiscard]] bool empty() const { return width <= 0 || height <= 0; }
  bool operator==(const PixelRect &) const = default;
};

/// @brief A pixel's view ray in the BT volume's voxel coordinates (lattice coordinates minus
/// latticeOffset()): from the near plane, unit direction, and its length to the far plane.
struct PixelRay {
  glm::dvec3 origin{0.0}, direction{0.0};
  double length = 0.0;
  /// The point at parameter t, for the engine's Eigen-based evaluators.
  [[nodiscard]] Eigen::Vector3d at(double t) const {
    const glm::dvec3 p = origin + t * direction;
    return {p.x, p.y, p.z};
  }
};

/// The ray of pixel (x, y) (from the top left) of a `width` x `height` image: the one the renderer
/// intersects, and along which RenderedImage::distance is measured.
PixelRay pixelRay(const ViewMatrices &vm, int x, int y, int width, int height);

/// The matrices of `tile` of a `width` x `height` image, as if it were an image of its own: its
/// pixel (x, y) has the ray of pixel (tile.x + x, tile.y + y) of the whole image.
ViewMatrices cropToTile(ViewMatrices vm, int width, int height, const PixelRect &tile);

} // namespace btv
