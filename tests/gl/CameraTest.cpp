// The camera and its matrices (GLM): projections against hand-computed points, the manipulators
// the views use (turntable, pan, zoom) and tiles. No GL context is needed.
#include "render/Camera.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace btv {
namespace {

BTVolume cube(int n, const Eigen::Vector3d &spacing = Eigen::Vector3d::Ones()) {
  BTVolume v(PartitionKind::Freudenthal, IVec3(n, n, n), IVec3::Zero());
  v.placement.spacing = spacing;
  return v;
}

/// Pixel coordinates (from the top left, pixel centres at .5) of patient point p.
glm::dvec2 project(const ViewMatrices &vm, const glm::dvec3 &patient, int w, int h) {
  const glm::dvec4 lattice = glm::inverse(vm.latticeToPatient) * glm::dvec4(patient, 1.0);
  const glm::dvec4 clip = vm.latticeToClip * lattice;
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  return {(ndc.x + 1.0) * 0.5 * w, (1.0 - ndc.y) * 0.5 * h};
}

TEST(Camera, AnteriorOrthographicPutsPatientLeftOnImageRight) {
  const BTVolume v = cube(10);
  const Camera c = Camera::standard(v, StandardView::Anterior);
  const ViewMatrices vm = viewMatrices(c, v, 200, 100);
  const glm::dvec2 centre = project(vm, c.target, 200, 100);
  EXPECT_NEAR(centre.x, 100.0, 1e-9);
  EXPECT_NEAR(centre.y, 50.0, 1e-9);
  // Looking from the front, the patient's left (+x in LPS) is on the image's right, superior
  // (+z) at the top; one mm is 50 / halfHeight pixels at zoom 1.
  const double pxPerMm = 50.0 / c.halfHeight;
  const glm::dvec2 left = project(vm, c.target + glm::dvec3(1, 0, 0), 200, 100);
  const glm::dvec2 head = project(vm, c.target + glm::dvec3(0, 0, 1), 200, 100);
  EXPECT_NEAR(left.x - centre.x, pxPerMm, 1e-9);
  EXPECT_NEAR(head.y - centre.y, -pxPerMm, 1e-9);
  // Depth does not move an orthographic projection.
  const glm::dvec2 deep = project(vm, c.target + glm::dvec3(0, 5, 0), 200, 100);
  EXPECT_NEAR(glm::distance(deep, centre), 0.0, 1e-9);
}

TEST(Camera, PerspectiveShrinksWithDistanceAndZoomMagnifies) {
  const BTVolume v = cube(10);
  Camera c = Camera::standard(v, StandardView::Anterior);
  c.perspective = true;
  const ViewMatrices vm = viewMatrices(c, v, 100, 100);
  const auto offset = [&](const ViewMatrices &m, double depth) {
    return project(m, c.target + glm::dvec3(1, depth, 0), 100, 100).x - 50.0;
  };
  EXPECT_GT(offset(vm, -2.0), offset(vm, 0.0)); // nearer the eye: larger
  EXPECT_LT(offset(vm, 2.0), offset(vm, 0.0));
  // Zoom divides the tangent of the half field of view, so sizes at the target double.
  Camera zoomed = c;
  zoomed.zoomBy(2.0);
  EXPECT_NEAR(offset(viewMatrices(zoomed, v, 100, 100), 0.0) / offset(vm, 0.0), 2.0, 1e-9);
}

TEST(Camera, OrbitKeepsAnOrthonormalFrameAndFullTurnsReturn) {
  const BTVolume v = cube(8);
  Camera c = Camera::standard(v, StandardView::Left, 20, 30);
  const Camera start = c;
  for (int i = 0; i < 720; ++i)
    c.orbit(glm::radians(0.5), 0.0); // a full turn about the image's up axis
  EXPECT_LT(glm::distance(c.forward, start.forward), 1e-9);
  EXPECT_LT(glm::distance(c.up, start.up), 1e-9);
  c.orbit(glm::radians(10.0), glm::radians(-25.0));
  EXPECT_NEAR(glm::length(c.forward), 1.0, 1e-12);
  EXPECT_NEAR(glm::length(c.up), 1.0, 1e-12);
  EXPECT_NEAR(glm::dot(c.forward, c.up), 0.0, 1e-12);
  // Pitch turns forward towards up: +90° looks along the old up.
  Camera p = start;
  const glm::dvec3 oldUp = start.imageUp();
  p.orbit(0.0, glm::radians(90.0));
  EXPECT_LT(glm::distance(p.forward, oldUp), 1e-9);
}

TEST(Camera, PanFollowsThePointer) {
  const BTVolume v = cube(12, {0.5, 0.5, 2.0});
  Camera c = Camera::standard(v, StandardView::Anterior, 35, 10);
  const glm::dvec3 point = c.target + glm::dvec3(1.0, -2.0, 3.0);
  const glm::dvec2 before = project(viewMatrices(c, v, 300, 200), point, 300, 200);
  c.pan(12.0, -7.0, 200);
  const glm::dvec2 after = project(viewMatrices(c, v, 300, 200), point, 300, 200);
  EXPECT_NEAR(after.x - before.x, 12.0, 1e-9);
  EXPECT_NEAR(after.y - before.y, -7.0, 1e-9);
}

TEST(Camera, ZoomIsClamped) {
  Camera c;
  c.zoomBy(1e6);
  EXPECT_DOUBLE_EQ(c.zoom, 50.0);
  c.zoomBy(1e-9);
  EXPECT_DOUBLE_EQ(c.zoom, 0.05);
}

TEST(Camera, TilesHaveTheWholeImagesRays) {
  const BTVolume v = cube(9);
  for (bool perspective : {false, true}) {
    Camera c = Camera::standard(v, StandardView::Superior, 40, -15);
    c.perspective = perspective;
    const ViewMatrices whole = viewMatrices(c, v, 120, 80);
    const PixelRect tile{30, 20, 40, 25};
    const ViewMatrices part = cropToTile(whole, 120, 80, tile);
    for (auto [x, y] : {std::pair{0, 0}, {39, 24}, {17, 9}}) {
      const PixelRay a = pixelRay(whole, tile.x + x, tile.y + y, 120, 80);
      const PixelRay b = pixelRay(part, x, y, tile.width, tile.height);
      EXPECT_LT(glm::distance(a.origin, b.origin), 1e-9) << perspective;
      EXPECT_LT(glm::distance(a.direction, b.direction), 1e-9) << perspective;
      EXPECT_NEAR(a.length, b.length, 1e-9) << perspective;
    }
  }
}

TEST(Camera, StandardViewsMatchGlmLookAt) {
  // latticeToEye is GLM's lookAt from an eye two radii in front of the target.
  const BTVolume v = cube(6);
  const Camera c = Camera::standard(v, StandardView::Posterior, 10, 5);
  const ViewMatrices vm = viewMatrices(c, v, 64, 64);
  const glm::dvec3 eye = c.target - 2.0 * c.halfHeight * c.forward;
  const glm::dmat4 expected = glm::lookAt(eye, c.target, c.up) * latticeToPatient(v);
  for (int col = 0; col < 4; ++col)
    EXPECT_LT(glm::distance(vm.latticeToEye[col], expected[col]), 1e-9);
}

// The views from above look down the lattice's z where the slices run feet to head, and up it
// where they run head to feet; the views from the side look along neither way.
TEST(Camera, LooksDownZFollowsTheSliceOrder) {
  BTVolume feetToHead = cube(8, Eigen::Vector3d(0.7, 0.7, 2.5));
  BTVolume headToFeet = feetToHead;
  headToFeet.placement.direction.col(2) = -headToFeet.placement.direction.col(2);
  auto down = [](const BTVolume &v, StandardView view, double azimuth, double elevation) {
    return looksDownZ(Camera::standard(v, view, azimuth, elevation), latticeToPatient(v));
  };
  EXPECT_TRUE(down(feetToHead, StandardView::Superior, 0, 0));
  EXPECT_FALSE(down(feetToHead, StandardView::Inferior, 0, 0));
  EXPECT_FALSE(down(headToFeet, StandardView::Superior, 0, 0));
  EXPECT_TRUE(down(headToFeet, StandardView::Inferior, 0, 0));
  // From the front, tilted: looking down (towards the feet) or up.
  for (const double tilt : {0.3, -0.3}) {
    Camera c = Camera::standard(feetToHead, StandardView::Anterior);
    c.forward = glm::normalize(glm::dvec3(0.0, 1.0, -tilt));
    EXPECT_EQ(looksDownZ(c, latticeToPatient(feetToHead)), tilt > 0) << tilt;
    EXPECT_EQ(looksDownZ(c, latticeToPatient(headToFeet)), tilt < 0) << tilt;
  }
  for (StandardView side :
       {StandardView::Anterior, StandardView::Posterior, StandardView::Left, StandardView::Right})
    EXPECT_FALSE(down(feetToHead, side, 40, 0)) << static_cast<int>(side);
}

} // namespace
} // namespace btv
