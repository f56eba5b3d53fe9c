#include "scene/Slice.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

namespace btv {

const char *sliceAxisName(SliceAxis axis) {
  switch (axis) {
  case SliceAxis::Axial:
    return "axial";
  case SliceAxis::Coronal:
    return "coronal";
  case SliceAxis::Sagittal:
    return "sagittal";
  }
  return "axial";
}

std::optional<SliceAxis> parseSliceAxis(const std::string &name) {
  for (SliceAxis a : {SliceAxis::Axial, SliceAxis::Coronal, SliceAxis::Sagittal})
    if (name == sliceAxisName(a))
      return a;
  return std::nullopt;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The patient axis (0 x → L, 1 y → P, 2 z → S) along each slice axis' normal.
int normalAxis(SliceAxis axis) {
  return axis == SliceAxis::Axial ? 2 : (axis == SliceAxis::Coronal ? 1 : 0);
}

/// The sample spacing along patient axis `a`: that of the lattice axis nearest it.
double spacingAlong(const Placement &p, int a) {
  int best = 0;
  for (int j = 1; j < 3; ++j)
    if (std::abs(p.direction(a, j)) > std::abs(p.direction(a, best)))
      best = j;
  return p.spacing[best] * std::abs(p.direction(a, best));
}

} // namespace

Eigen::Vector3d patientToLattice(const Placement &placement, const Eigen::Vector3d &patient) {
  const Eigen::Matrix3d m = placement.direction * placement.spacing.asDiagonal();
  return m.inverse() * (patient - placement.origin);
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> patientBounds(const Eigen::Vector3i &dims,
                                                          const Placement &placement) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d l((c & 1) ? dims[0] - 1 : 0, (c & 2) ? dims[1] - 1 : 0,
                            (c & 4) ? dims[2] - 1 : 0);
    const Eigen::Vector3d p = placement.toPatient(l);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo, hi};
}

Eigen::Vector3d patientToVoxel(const BTVolume &volume, const Eigen::Vector3d &patient) {
  return patientToLattice(volume.placement, patient) - volume.latticeOffset().cast<double>();
}

SliceGeometry SliceGeometry::of(const Eigen::Vector3i &dims, const Placement &placement,
                                SliceAxis axis, int index) {
  SliceGeometry g;
  g.axis = axis;
  g.assumed = placement.assumed;
  const auto [lo, hi] = patientBounds(dims, placement);
  const int n = normalAxis(axis);
  g.spacingMm = std::max(spacingAlong(placement, n), 1e-6);
  g.count = static_cast<int>(std::floor((hi[n] - lo[n]) / g.spacingMm + 1e-6)) + 1;
  g.index = std::clamp(index, 0, g.count - 1);
  // The image's axes: right and down in patient space, as radiologists read each plane.
  int across = 0, vertical = 1;
  double downSign = 1.0; // +1: down the screen is +axis (posterior); -1: inferior
  switch (axis) {
  case SliceAxis::Axial: // from the feet: right → L (+x), down → P (+y)
    across = 0, vertical = 1, downSign = 1.0;
    g.letters = {'R', 'L', 'A', 'P'};
    break;
  case SliceAxis::Coronal: // from the front: right → L (+x), down → I (−z)
    across = 0, vertical = 2, downSign = -1.0;
    g.letters = {'R', 'L', 'S', 'I'};
    break;
  case SliceAxis::Sagittal: // from the left: right → P (+y), down → I (−z)
    across = 1, vertical = 2, downSign = -1.0;
    g.letters = {'A', 'P', 'S', 'I'};
    break;
  }
  g.pixelMm =
      std::max(std::min(spacingAlong(placement, across), spacingAlong(placement, vertical)), 1e-6);
  g.width = static_cast<int>(std::floor((hi[across] - lo[across]) / g.pixelMm + 1e-6)) + 1;
  g.height = static_cast<int>(std::floor((hi[vertical] - lo[vertical]) / g.pixelMm + 1e-6)) + 1;
  g.right = Eigen::Vector3d::Unit(across) * g.pixelMm;
  g.down = Eigen::Vector3d::Unit(vertical) * (downSign * g.pixelMm);
  g.normal = Eigen::Vector3d::Unit(n);
  g.origin = Eigen::Vector3d::Zero();
  g.origin[across] = lo[across];
  g.origin[vertical] = downSign > 0 ? lo[vertical] : hi[vertical];
  g.origin[n] = lo[n] + g.index * g.spacingMm;
  return g;
}

SliceGeometry SliceGeometry::through(const Eigen::Vector3i &dims, const Placement &placement,
                                     SliceAxis axis, const Eigen::Vector3d &patient) {
  const SliceGeometry first = of(dims, placement, axis, 0);
  const int n = normalAxis(axis);
  const int index = static_cast<int>(std::lround((patient[n] - first.origin[n]) / first.spacingMm));
  return of(dims, placement, axis, index);
}

Eigen::Vector2d SliceGeometry::pixel(const Eigen::Vector3d &patient) const {
  const Eigen::Vector3d d = patient - origin;
  return {d.dot(right) / right.squaredNorm(), d.dot(down) / down.squaredNorm()};
}

std::vector<float> sliceSamples(const ScalarVolume &scan, const SliceGeometry &g) {
  std::vector<float> out(static_cast<std::size_t>(g.width) * g.height,
                         std::numeric_limits<float>::quiet_NaN());
  const Eigen::Matrix3d toLattice =
      (scan.placement.direction * scan.placement.spacing.asDiagonal()).inverse();
#pragma omp parallel for schedule(static)
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c)
      if (const auto v = scan.trilinear(toLattice * (g.patient(c, r) - scan.placement.origin)))
        out[static_cast<std::size_t>(r) * g.width + c] = *v;
  return out;
}

namespace {
/// Whether voxel point `v` of `volume` lies in a converted brick (always, for a volume converted
/// whole): an on-demand volume's other weights are zero, not the function, and reading them
/// would make their pages resident beyond its memory budget.
bool convertedAt(const BTVolume &volume, const Eigen::Vector3d &v) {
  if (!volume.coverage || !volume.coverage->present || volume.coverage->present->empty())
    return true;
  const BTVolume::Coverage &cov = *volume.coverage;
  const IVec3 &d = volume.dims();
  const int bs = cov.brickSize;
  const IVec3 nb = (d + IVec3::Constant(bs - 1)) / bs;
  IVec3 b;
  for (int a = 0; a < 3; ++a)
    b[a] = std::clamp(static_cast<int>(std::floor(v[a])), 0, d[a] - 1) / bs;
  return (*cov.present)[static_cast<std::size_t>(b[0]) +
                        static_cast<std::size_t>(nb[0]) *
                            (static_cast<std::size_t>(b[1]) +
                             static_cast<std::size_t>(nb[1]) * b[2])] != 0;
}
} // namespace

std::vector<float> sliceReconstruction(const BTVolume &volume, const SliceGeometry &g) {
  // NaN outside the converted bricks too (convertedAt).
  std::vector<float> out(static_cast<std::size_t>(g.width) * g.height);
#pragma omp parallel for schedule(dynamic, 8)
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c) {
      const Eigen::Vector3d v = patientToVoxel(volume, g.patient(c, r));
      out[static_cast<std::size_t>(r) * g.width + c] =
          volume.contains(v) && convertedAt(volume, v) ? static_cast<float>(volume.value(v))
                                                       : std::numeric_limits<float>::quiet_NaN();
    }
  return out;
}

std::vector<WindowPreset> windowPresets(const ScalarVolume &scan, const ScanStats &stats) {
  std::vector<WindowPreset> out;
  const auto c = scan.metadata.find("window.center"), w = scan.metadata.find("window.width");
  if (c != scan.metadata.end() && w != scan.metadata.end()) {
    try {
      const Window series{std::stod(w->second), std::stod(c->second)};
      if (series.width > 0.0)
        out.push_back({"series", series});
    } catch (const std::exception &) {
      // not numbers: no series window
    }
  }
  if (stats.hounsfield) {
    out.push_back({"abdomen", {350.0, 40.0}});
    out.push_back({"brain", {100.0, 50.0}});
    out.push_back({"bone", {1000.0, 400.0}});
    out.push_back({"lung", {1400.0, -500.0}});
  } else {
    const float from = stats.foregroundThreshold();
    const double lo = stats.percentile(1.0, from), hi = stats.percentile(99.0, from);
    out.push_back({"histogram", {std::max(hi - lo, 1e-6), (hi + lo) / 2.0}});
  }
  return out;
}

Result<Window> chooseWindow(const std::vector<WindowPreset> &presets, const std::string &text) {
  if (text.empty() && !presets.empty())
    return presets.front().window;
  return parseWindow(text, presets);
}

Result<Window> parseWindow(const std::string &text, const std::vector<WindowPreset> &presets) {
  for (const WindowPreset &p : presets)
    if (p.name == text)
      return p.window;
  const std::size_t slash = text.find('/');
  if (slash != std::string::npos) {
    try {
      std::size_t a = 0, b = 0;
      const std::string ws = text.substr(0, slash), ls = text.substr(slash + 1);
      const double width = std::stod(ws, &a), level = std::stod(ls, &b);
      if (a == ws.size() && b == ls.size() && width > 0.0 && std::isfinite(width) &&
          std::isfinite(level))
        return Window{width, level};
    } catch (const std::exception &) {
      // falls through to the error
    }
  }
  std::string names;
  for (const WindowPreset &p : presets)
    names += (names.empty() ? "" : ", ") + p.name;
  return makeError("window '" + text + "' is not WIDTH/LEVEL (such as 400/40)" +
                   (names.empty() ? std::string() : " or one of " + names));
}

std::vector<std::uint8_t> windowed(const std::vector<float> &values, const Window &window) {
  std::vector<std::uint8_t> out(values.size());
  const double width = std::max(window.width, 1e-9);
  const double lo = window.level - width / 2.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    out[i] = std::isnan(v) ? 0
                           : static_cast<std::uint8_t>(
                                 std::lround(std::clamp((v - lo) / width, 0.0, 1.0) * 255.0));
  }
  return out;
}

namespace {

/// The BT volume's function on the slice, minus the isovalue, at pixel coordinates.
struct PlaneFunction {
  const BTVolume &volume;
  const SliceGeometry &g;
  double iso;
  [[nodiscard]] double operator()(const Eigen::Vector2d &px) const {
    const Eigen::Vector3d v = patientToVoxel(volume, g.patient(px.x(), px.y()));
    return volume.contains(v) ? volume.value(v) - iso : kNaN;
  }
};

/// The root of f between a (fa) and b (fb) of opposite signs: the Illinois variant of regula
/// falsi, to 1e-6 pixel or an exact zero.
Eigen::Vector2d edgeRoot(const PlaneFunction &f, Eigen::Vector2d a, double fa, Eigen::Vector2d b,
                         double fb) {
  if (fa == 0.0)
    return a;
  if (fb == 0.0)
    return b;
  int side = 0;
  Eigen::Vector2d x = a;
  for (int it = 0; it < 100 && (b - a).norm() > 1e-6; ++it) {
    x = (fb * a - fa * b) / (fb - fa);
    const double fx = f(x);
    if (std::isnan(fx) || fx == 0.0)
      break;
    if ((fx > 0.0) == (fb > 0.0)) {
      b = x, fb = fx;
      if (side == -1)
        fa /= 2.0;
      side = -1;
    } else {
      a = x, fa = fx;
      if (side == 1)
        fb /= 2.0;
      side = 1;
    }
  }
  return x;
}

} // namespace

std::vector<ContourSegment> contours(const BTVolume &volume, const SliceGeometry &g, float isovalue,
                                     const std::vector<float> *values) {
  std::vector<float> own;
  if (!values || values->size() != static_cast<std::size_t>(g.width) * g.height) {
    own = sliceReconstruction(volume, g);
    values = &own;
  }
  const PlaneFunction f{volume, g, static_cast<double>(isovalue)};
  const auto at = [&](int c, int r) {
    return static_cast<double>((*values)[static_cast<std::size_t>(r) * g.width + c]) -
           static_cast<double>(isovalue);
  };
  // Only cells whose four corners lie in converted bricks: the reconstruction is NaN at the
  // others (an on-demand volume's other weights are zero, not the function).
  std::vector<std::vector<ContourSegment>> rows(
      static_cast<std::size_t>(std::max(g.height - 1, 0)));
#pragma omp parallel for schedule(dynamic, 4)
  for (int r = 0; r < g.height - 1; ++r) {
    std::vector<ContourSegment> &out = rows[static_cast<std::size_t>(r)];
    for (int c = 0; c < g.width - 1; ++c) {
      // Corners counter-clockwise on screen from the top left: (c,r) (c+1,r) (c+1,r+1) (c,r+1).
      const std::array<Eigen::Vector2d, 4> p{Eigen::Vector2d(c, r), Eigen::Vector2d(c + 1, r),
                                             Eigen::Vector2d(c + 1, r + 1),
                                             Eigen::Vector2d(c, r + 1)};
      const std::array<double, 4> v{at(c, r), at(c + 1, r), at(c + 1, r + 1), at(c, r + 1)};
      if (std::any_of(v.begin(), v.end(), [](double x) { return std::isnan(x); }))
        continue;
      int mask = 0;
      for (int k = 0; k < 4; ++k)
        mask |= (v[k] > 0.0 ? 1 : 0) << k;
      if (mask == 0 || mask == 15)
        continue;
      // The crossings on the edges k → k+1 whose ends differ in sign.
      std::array<std::optional<Eigen::Vector2d>, 4> x;
      for (int k = 0; k < 4; ++k) {
        const int l = (k + 1) % 4;
        if ((v[k] > 0.0) != (v[l] > 0.0))
          x[static_cast<std::size_t>(k)] = edgeRoot(f, p[k], v[k], p[l], v[l]);
      }
      const auto emit = [&](int e0, int e1) {
        ContourSegment s;
        s.a = *x[static_cast<std::size_t>(e0)];
        s.b = *x[static_cast<std::size_t>(e1)];
        s.patientA = g.patient(s.a.x(), s.a.y());
        s.patientB = g.patient(s.b.x(), s.b.y());
        out.push_back(s);
      };
      std::vector<int> edges;
      for (int k = 0; k < 4; ++k)
        if (x[static_cast<std::size_t>(k)])
          edges.push_back(k);
      if (edges.size() == 2) {
        emit(edges[0], edges[1]);
      } else if (edges.size() == 4) {
        // A saddle: the centre's sign says which corners the surface separates.
        const double centre = f(Eigen::Vector2d(c + 0.5, r + 0.5));
        const bool centrePositive = std::isnan(centre) ? v[0] > 0.0 : centre > 0.0;
        if (centrePositive == (v[0] > 0.0)) {
          emit(0, 1); // corner 1 cut off, and corner 3
          emit(2, 3);
        } else {
          emit(3, 0); // corner 0 cut off, and corner 2
          emit(1, 2);
        }
      }
    }
  }
  std::vector<ContourSegment> all;
  for (auto &r : rows)
    all.insert(all.end(), r.begin(), r.end());
  return all;
}

} // namespace btv
