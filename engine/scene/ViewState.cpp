#include "scene/ViewState.h"

#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace btv {

ViewSettings ViewSettings::forNewScan() const {
  ViewSettings s = *this;
  s.choice = askedChoice();
  s.requested.reset();
  return s;
}

void ViewSettings::substitute(const FilterSpec &asked, const FilterSpec &used) {
  if (choice != asked)
    return;
  requested = askedChoice();
  choice = used;
}

float ViewSettings::lowestValue() const {
  float lo = std::numeric_limits<float>::infinity();
  for (const IsoSurface &s : renderSurfaces())
    lo = std::min(lo, s.value);
  return lo;
}

std::vector<IsoSurface> ViewSettings::renderSurfaces() const {
  std::vector<IsoSurface> out;
  for (const Surface &s : surfaces)
    if (s.visible && out.size() < static_cast<std::size_t>(kMaxSurfaces))
      out.push_back(IsoSurface{s.value, {s.color.r, s.color.g, s.color.b}, s.opacity});
  return out;
}

void ViewState::drag(Manipulator m, double dx, double dy, int viewHeight) {
  if (m == Manipulator::Pan) {
    camera.pan(dx, dy, viewHeight);
    return;
  }
  // Turntable: horizontal motion turns about the image's up axis, vertical about its right
  // axis, half a degree per pixel.
  camera.orbit(-glm::radians(0.5 * dx), -glm::radians(0.5 * dy));
}

void ViewState::wheel(double steps) {
  camera.zoomBy(std::pow(1.15, steps));
}

void ViewState::setHome(const BTVolume &volume, const CameraHome &h) {
  home = h;
  const bool perspective = camera.perspective;
  camera = Camera::standard(volume, home.view, home.azimuth, home.elevation);
  camera.zoom = home.zoom;
  camera.perspective = perspective;
}

RenderOptions ViewState::renderOptions(int width, int height, const glm::vec4 &background) const {
  RenderOptions o;
  o.width = width;
  o.height = height;
  settings.applyTo(o);
  o.background = {background.r, background.g, background.b, background.a};
  return o;
}

void ViewSettings::applyTo(RenderOptions &o) const {
  o.surfaces = renderSurfaces();
  o.phong = phong;
  o.clipping = clipping;
}

} // namespace btv
