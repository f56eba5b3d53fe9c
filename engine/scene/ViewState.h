#pragma once
/// @file ViewState.h
/// @brief What one view shows, as the single source of truth both programs draw from: the
/// filter, the isosurfaces, the shading, and the camera with its projection and manipulators.
/// Qt-free: the workstation's views, the screenshots and batch mode hold one each.
///
/// Usage:
/// @code
///   btv::ViewState s;
///   s.settings.surfaces = {{-500.0f, {0.95f, 0.75f, 0.62f}, 0.3f}, {300.0f}};
///   s.setHome(volume, {btv::StandardView::Left});       // frames the volume from the left
///   s.drag(btv::Manipulator::Orbit, 10.0, 0.0, 480);   // 10 pixels of turntable
///   s.wheel(1.0);                                      // one wheel step closer
///   btv::RenderOptions o = s.renderOptions(640, 480, {0, 0, 0, 1});
/// @endcode

#include "scene/Pipeline.h"

#include "render/Camera.h"
#include "render/Renderer.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <optional>
#include <vector>

namespace btv {

/// @brief One isosurface as the user edits it. Hidden surfaces keep their settings.
struct Surface {
  float value = 0.0f;
  glm::vec3 color{230.0f / 255.0f, 217.0f / 255.0f, 191.0f / 255.0f}; ///< linear RGB, 0..1
  float opacity = 1.0f;
  bool visible = true;
  bool operator==(const Surface &) const = default;
};

/// @brief Everything that distinguishes one view of a layout from another except its camera:
/// the filter its volume is converted with, the isosurfaces and the shading.
struct ViewSettings {
  FilterSpec choice; ///< what the view's volume is converted with
  /// The user's choice, where the plan replaced it for the current scan (it did not fit): the
  /// next scan is planned from this again, so one large scan's fallback does not stick.
  std::optional<FilterSpec> requested;
  std::vector<Surface> surfaces; ///< at most kMaxSurfaces are drawn
  bool phong = false;            ///< Phong instead of Gooch cool-to-warm shading
  /// Show VTK's marching-cubes surface of the scan's samples instead of the BT volume's.
  bool marchingCubes = false;
  /// What of the volume the view keeps: a crop box and a free plane (RenderOptions::clipping).
  Clipping clipping;
  bool operator==(const ViewSettings &) const = default;
  /// Puts what these settings say of a frame into `o`: isosurfaces, shading and clipping (the
  /// one place a frame's settings are copied).
  void applyTo(RenderOptions &o) const;

  /// What the user asked for (the choice a new scan is planned from).
  [[nodiscard]] FilterSpec askedChoice() const { return requested.value_or(choice); }
  /// The settings for a newly opened scan: the user's own choice, before any plan.
  [[nodiscard]] ViewSettings forNewScan() const;
  /// The plan replaced `asked` by `used` for this scan: a view that asked for it shows `used`
  /// and remembers what it asked for.
  void substitute(const FilterSpec &asked, const FilterSpec &used);
  /// The lowest visible isovalue (+infinity when none is visible): what the upload must be able
  /// to draw (uploadFor, Renderer::canDraw).
  [[nodiscard]] float lowestValue() const;
  /// The visible surfaces (at most kMaxSurfaces), as the renderer takes them.
  [[nodiscard]] std::vector<IsoSurface> renderSurfaces() const;
};

/// @brief Where a camera reset returns to: a standard view turned by azimuth and elevation
/// (degrees), at a zoom.
struct CameraHome {
  StandardView view = StandardView::Anterior;
  double azimuth = 0.0, elevation = 0.0, zoom = 1.0;
  bool operator==(const CameraHome &) const = default;
};

/// @brief What a pointer drag does to the camera.
enum class Manipulator {
  Orbit, ///< turntable about the target, half a degree per pixel
  Pan    ///< the scene follows the pointer
};

/// @brief One view: its settings and its camera, with the manipulators that edit the camera.
struct ViewState {
  ViewSettings settings;
  Camera camera; ///< holds the projection (Camera::perspective), the one place it is stored
  CameraHome home;

  bool operator==(const ViewState &) const = default;

  /// Moves the camera by a drag of (dx, dy) pixels (x right, y down) in a view `viewHeight`
  /// pixels high.
  void drag(Manipulator m, double dx, double dy, int viewHeight);
  /// Zooms by `steps` wheel steps (one step is a factor 1.15; negative zooms out).
  void wheel(double steps);
  /// Frames `volume` from `home`, keeping the projection.
  void setHome(const BTVolume &volume, const CameraHome &home);
  /// Frames `volume` from the current home, keeping the projection.
  void resetCamera(const BTVolume &volume) { setHome(volume, home); }
  /// The renderer's options for an image of width x height on `background` (RGBA, 0..1).
  [[nodiscard]] RenderOptions renderOptions(int width, int height,
                                            const glm::vec4 &background) const;
};

} // namespace btv
