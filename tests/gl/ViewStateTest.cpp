// The engine's view model (scene/ViewState): the manipulators move only the camera, a reset
// returns to the home and keeps the projection, and the renderer's options carry the visible
// surfaces only. No GL context is needed.
#include "scene/ViewState.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>

namespace btv {
namespace {

BTVolume cube(int n) {
  return BTVolume(PartitionKind::Freudenthal, IVec3(n, n, n), IVec3::Zero());
}

TEST(ViewState, OrbitTurnsHalfADegreePerPixelAboutTheTarget) {
  const BTVolume v = cube(8);
  ViewState s;
  s.setHome(v, {StandardView::Anterior});
  const ViewSettings before = s.settings;
  const glm::dvec3 forward = s.camera.forward, target = s.camera.target;
  s.drag(Manipulator::Orbit, 180.0, 0.0, 400); // 90 degrees
  EXPECT_NEAR(glm::dot(forward, s.camera.forward), 0.0, 1e-9);
  EXPECT_NEAR(glm::distance(target, s.camera.target), 0.0, 1e-9);
  EXPECT_EQ(s.settings, before);
  s.drag(Manipulator::Orbit, -180.0, 0.0, 400);
  EXPECT_NEAR(glm::distance(forward, s.camera.forward), 0.0, 1e-9);
}

TEST(ViewState, PanMovesTheTargetAndWheelZooms) {
  const BTVolume v = cube(8);
  ViewState s;
  s.setHome(v, {});
  const Camera home = s.camera;
  s.drag(Manipulator::Pan, 10.0, 0.0, 100);
  // The scene follows the pointer: the target moves against the image's right axis.
  const double moved = glm::dot(s.camera.target - home.target, home.right());
  EXPECT_NEAR(moved, -10.0 * home.mmPerPixel(100), 1e-9);
  EXPECT_EQ(s.camera.forward, home.forward);
  s.wheel(2.0);
  EXPECT_NEAR(s.camera.zoom, 1.15 * 1.15, 1e-12);
  s.wheel(-2.0);
  EXPECT_NEAR(s.camera.zoom, 1.0, 1e-12);
}

TEST(ViewState, ResetReturnsHomeAndKeepsTheProjection) {
  const BTVolume v = cube(8);
  ViewState s;
  s.setHome(v, {StandardView::Left, 30.0, -10.0, 2.0});
  const Camera home = s.camera;
  EXPECT_DOUBLE_EQ(home.zoom, 2.0);
  s.camera.perspective = true;
  s.drag(Manipulator::Orbit, 40.0, 25.0, 300);
  s.drag(Manipulator::Pan, 5.0, 7.0, 300);
  s.wheel(3.0);
  ASSERT_NE(s.camera.forward, home.forward);
  s.resetCamera(v);
  EXPECT_TRUE(s.camera.perspective); // the projection is the user's, not the home's
  s.camera.perspective = false;
  EXPECT_EQ(s.camera, home);
}

TEST(ViewState, RenderOptionsCarryTheVisibleSurfacesOnly) {
  ViewState s;
  s.settings.phong = true;
  s.settings.surfaces = {{-500.0f, {1.0f, 0.0f, 0.0f}, 0.3f, true},
                         {100.0f, {0.0f, 1.0f, 0.0f}, 1.0f, false},
                         {300.0f, {0.0f, 0.0f, 1.0f}, 1.0f, true},
                         {400.0f},
                         {500.0f},
                         {600.0f}};
  const RenderOptions o = s.renderOptions(64, 32, {0.1f, 0.2f, 0.3f, 1.0f});
  EXPECT_EQ(o.width, 64);
  EXPECT_EQ(o.height, 32);
  EXPECT_TRUE(o.phong);
  ASSERT_EQ(o.surfaces.size(), static_cast<std::size_t>(kMaxSurfaces));
  EXPECT_FLOAT_EQ(o.surfaces[0].value, -500.0f);
  EXPECT_FLOAT_EQ(o.surfaces[0].opacity, 0.3f);
  EXPECT_FLOAT_EQ(o.surfaces[1].value, 300.0f); // the hidden one is left out
  EXPECT_FLOAT_EQ(o.surfaces[1].color.z(), 1.0f);
  EXPECT_FLOAT_EQ(o.surfaces[3].value, 500.0f);
  EXPECT_FLOAT_EQ(o.background.y(), 0.2f);
  EXPECT_FLOAT_EQ(s.settings.lowestValue(), -500.0f);
  s.settings.surfaces.clear();
  EXPECT_TRUE(std::isinf(s.settings.lowestValue()));
}

TEST(ViewState, SubstitutionRemembersTheAskedFilter) {
  ViewSettings s;
  const FilterSpec asked{FilterKind::BSpline, PartitionKind::FaceCentered, Continuity::C0};
  const FilterSpec used{FilterKind::BSpline, PartitionKind::Freudenthal, Continuity::C0};
  s.choice = asked;
  s.substitute(used, asked); // not what the view shows: no change
  EXPECT_FALSE(s.requested);
  s.substitute(asked, used);
  EXPECT_EQ(s.choice, used);
  EXPECT_EQ(s.askedChoice(), asked);
  const ViewSettings next = s.forNewScan();
  EXPECT_EQ(next.choice, asked);
  EXPECT_FALSE(next.requested);
}

} // namespace
} // namespace btv
