#pragma once
/// @file Slice.h
/// @brief Slices of a scan in patient orientation (multiplanar reformatting): the plane and
/// its pixel grid, the scan's samples or a BT volume's reconstruction on it, a window/level
/// ramp, and the exact contours of an isosurface on the plane.
///
/// The planes are the patient's axial, coronal and sagittal planes (LPS), whatever the scan's
/// lattice: a tilted or oblique scan is resampled. They are shown as radiologists read them:
/// axial from the feet (the patient's right on the screen's left, anterior up), coronal from
/// the front (right on the left, superior up), sagittal from the patient's left (anterior on
/// the left, superior up).
///
/// Usage:
/// @code
///   SliceGeometry g = SliceGeometry::of(scan.dims, scan.placement, SliceAxis::Axial, 40);
///   std::vector<float> v = sliceSamples(scan, g);             // NaN outside the scan
///   std::vector<std::uint8_t> grey = windowed(v, {400, 40});   // width, level
///   std::vector<ContourSegment> c = contours(volume, g, 300.0f);
/// @endcode

#include "core/BTVolume.h"
#include "core/Placement.h"
#include "core/Result.h"
#include "core/ScalarVolume.h"
#include "scene/ScanStats.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace btv {

enum class SliceAxis { Axial, Coronal, Sagittal };

/// "axial", "coronal", "sagittal".
const char *sliceAxisName(SliceAxis axis);
std::optional<SliceAxis> parseSliceAxis(const std::string &name);

/// @brief One slice plane and its pixel grid, in patient space (LPS, mm).
///
/// Pixel (c, r) is centred at origin + c·right + r·down; the image's rows run down the screen.
struct SliceGeometry {
  SliceAxis axis = SliceAxis::Axial;
  int index = 0; ///< the slice, 0 … count-1 along the axis
  int count = 0; ///< slices through the scan along the axis
  int width = 0, height = 0;
  double pixelMm = 1.0;                              ///< the pixels are square, this many mm a side
  double spacingMm = 1.0;                            ///< between neighbouring slices
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< centre of pixel (0, 0)
  Eigen::Vector3d right = Eigen::Vector3d::UnitX();  ///< one pixel to the right (mm)
  Eigen::Vector3d down = Eigen::Vector3d::UnitY();   ///< one pixel down (mm)
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); ///< unit, towards higher indices
  /// The patient directions at the image's left, right, top and bottom edges ('R', 'L', …).
  std::array<char, 4> letters{'R', 'L', 'A', 'P'};
  /// The scan's orientation is not given by its file (Placement::assumed): so are the letters.
  bool assumed = false;

  /// The slices of a scan of `dims` samples placed by `placement` along `axis`: they cover
  /// the scan's patient-space bounding box, one slice per sample spacing along the lattice axis
  /// nearest the plane's normal, and pixels of the finest in-plane spacing. `index` is clamped.
  static SliceGeometry of(const Eigen::Vector3i &dims, const Placement &placement, SliceAxis axis,
                          int index);
  /// The slice through `patient` (the nearest one).
  static SliceGeometry through(const Eigen::Vector3i &dims, const Placement &placement,
                               SliceAxis axis, const Eigen::Vector3d &patient);

  [[nodiscard]] Eigen::Vector3d patient(double column, double row) const {
    return origin + column * right + row * down;
  }
  /// Where `patient` projects on the image (pixel units, the centre of pixel 0 at 0).
  [[nodiscard]] Eigen::Vector2d pixel(const Eigen::Vector3d &patient) const;
  /// The plane's position along its normal (mm; normal · point).
  [[nodiscard]] double position() const { return normal.dot(origin); }
};

/// The scan's samples at the pixels' centres, trilinearly interpolated; NaN outside the scan.
std::vector<float> sliceSamples(const ScalarVolume &scan, const SliceGeometry &geometry);
/// The BT volume's reconstruction at the pixels' centres (`placement`: the scan's, which the
/// volume's lattice offset is counted from); NaN outside its domain and, for an on-demand
/// volume, outside its converted bricks (whose weights are not the function's; they are not
/// read, so that their pages stay out of memory).
std::vector<float> sliceReconstruction(const BTVolume &volume, const SliceGeometry &geometry);

/// @brief A window/level ramp: `level` ± width/2 maps to black … white.
struct Window {
  double width = 400.0, level = 40.0;
};
/// @brief A named window: a preset of the modality, or the series' own.
struct WindowPreset {
  std::string name; ///< "abdomen", "brain", "bone", "lung", "series", "histogram"
  Window window;
};
/// The windows a scan offers, the default first: for CT in Hounsfield units the series' own
/// (DICOM WindowCenter/WindowWidth, metadata "window.center"/"window.width") where given, then
/// 3D Slicer's CT presets (level/width: abdomen 40/350, brain 50/100, bone 400/1000, lung
/// −500/1400); for any other scan the series' own, then one from the histogram (the 1st to the
/// 99th percentile of the foreground).
std::vector<WindowPreset> windowPresets(const ScalarVolume &scan, const ScanStats &stats);
/// "W/L" (width/level, the form of `btview --window` and `btvol slice --window`), or a
/// preset's name among `presets`.
Result<Window> parseWindow(const std::string &text, const std::vector<WindowPreset> &presets = {});

/// The window `text` names among `presets` (as parseWindow), or the first of them when `text` is
/// empty: the choice of `--window` on both command lines.
Result<Window> chooseWindow(const std::vector<WindowPreset> &presets, const std::string &text);

/// Grey levels of `values` under `window` (NaN: 0).
std::vector<std::uint8_t> windowed(const std::vector<float> &values, const Window &window);

/// @brief A piece of a contour: both ends lie on the isosurface, in the slice's plane.
struct ContourSegment {
  Eigen::Vector2d a, b; ///< pixel coordinates (SliceGeometry::pixel)
  Eigen::Vector3d patientA, patientB;
};
/// The intersection of `volume`'s isosurface at `isovalue` with the slice plane. The grid of
/// the pixels' centres finds the cells the surface crosses (marching squares, saddles decided by
/// the cell's centre); each crossing is then the root of the BT volume's exact function on the
/// cell's edge, found to 1e-6 pixel, so every end point lies on the smooth surface itself, not
/// on a piecewise-linear approximation of it. `values`: the reconstruction on the grid when the
/// caller has it (sliceReconstruction), else computed. Where `volume` converted only some bricks
/// (BTVolume::coverage), only cells inside converted bricks are followed: the reconstruction is
/// NaN at the others' corners.
std::vector<ContourSegment> contours(const BTVolume &volume, const SliceGeometry &geometry,
                                     float isovalue, const std::vector<float> *values = nullptr);

/// The patient-space bounding box (lo, hi corners, mm) of a scan of `dims` samples placed by
/// `placement`: its eight corner samples'.
std::pair<Eigen::Vector3d, Eigen::Vector3d> patientBounds(const Eigen::Vector3i &dims,
                                                          const Placement &placement);

/// Patient (mm) → the volume's voxel coordinates (BTVolume::sample's argument).
Eigen::Vector3d patientToVoxel(const BTVolume &volume, const Eigen::Vector3d &patient);
/// Patient (mm) → the scan's lattice coordinates (sample (i, j, k) at (i, j, k)).
Eigen::Vector3d patientToLattice(const Placement &placement, const Eigen::Vector3d &patient);

} // namespace btv
