#include "io/Dicom.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

// The geometry of a DICOM series from its headers alone: slice order, spacing, gaps, uneven steps
// and gantry tilt, and the regular grid the series is loaded onto.

namespace btv {

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

std::string fmt(double v, int precision = 4) {
  std::ostringstream o;
  o.precision(precision);
  o << v;
  return o.str();
}

std::string sliceName(const DicomSlice &s, std::size_t index) {
  std::string n = "slice " + std::to_string(index + 1);
  if (s.instanceNumber != 0)
    n += " (instance " + std::to_string(s.instanceNumber) + ")";
  return n;
}

} // namespace

Result<DicomGeometry> planGeometry(std::vector<DicomSlice> &slices) {
  if (slices.empty())
    return makeError("no slices");
  const DicomSlice &a = slices.front();
  for (const DicomSlice &s : slices) {
    if (s.rows != a.rows || s.columns != a.columns)
      return makeError("slices differ in size: " + a.file + " is " + std::to_string(a.columns) +
                       "x" + std::to_string(a.rows) + " but " + s.file + " is " +
                       std::to_string(s.columns) + "x" + std::to_string(s.rows));
    if ((s.rowDir - a.rowDir).norm() > 1e-3 || (s.columnDir - a.columnDir).norm() > 1e-3)
      return makeError("slices have different orientations (" + a.file + " and " + s.file +
                       "); a series that mixes orientations (e.g. localizers) cannot be stacked");
    if ((s.pixelSpacing - a.pixelSpacing).norm() > 1e-3 * a.pixelSpacing.norm())
      return makeError("slices have different pixel spacings (" + a.file + " and " + s.file + ")");
    if (!s.hasPosition)
      return makeError(s.file + " has no ImagePositionPatient; the series cannot be placed");
  }
  if (slices.size() < 2)
    return makeError("only one slice (" + a.file +
                     "); a volume needs at least two. Open the folder that holds the whole "
                     "series");
  if (a.pixelSpacing.minCoeff() <= 0)
    return makeError("non-positive PixelSpacing in " + a.file);

  DicomGeometry g;
  Eigen::Vector3d r = a.rowDir, c = a.columnDir;
  if (!a.hasOrientation) {
    g.warnings.push_back("no ImageOrientationPatient: slices assumed axial (x: R→L, y: A→P)");
  }
  if (r.norm() < 1e-6 || c.norm() < 1e-6 || r.normalized().cross(c.normalized()).norm() < 0.5)
    return makeError("degenerate ImageOrientationPatient in " + a.file);
  r.normalize();
  c = (c - c.dot(r) * r).normalized();
  const Eigen::Vector3d n = r.cross(c);

  std::stable_sort(slices.begin(), slices.end(), [&](const DicomSlice &x, const DicomSlice &y) {
    const double wx = x.position.dot(n), wy = y.position.dot(n);
    if (wx != wy)
      return wx < wy;
    return x.instanceNumber < y.instanceNumber;
  });
  const std::size_t count = slices.size();
  const Eigen::Vector3d p0 = slices.front().position;
  std::vector<double> w(count), su(count), sv(count), steps;
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Vector3d d = slices[k].position - p0;
    w[k] = d.dot(n);
    su[k] = d.dot(r);
    sv[k] = d.dot(c);
  }
  const double dx = a.pixelSpacing[0], dy = a.pixelSpacing[1];
  for (std::size_t k = 0; k + 1 < count; ++k) {
    const double step = w[k + 1] - w[k];
    if (step < 1e-3 * std::min(dx, dy))
      return makeError("slices " + slices[k].file + " and " + slices[k + 1].file +
                       " lie at the same position; the series holds several images per "
                       "position (echoes, phases or time points), which cannot form one volume");
    steps.push_back(step);
  }
  const double m = median(steps);
  const double length = w.back() - w.front();

  // Uneven spacing and gaps, reported as runs of equal steps.
  bool uneven = false;
  std::vector<std::string> gaps, irregular;
  auto sameStep = [&](double x, double y) { return std::abs(x - y) <= 0.01 * m + 1e-4; };
  for (std::size_t k = 0; k < steps.size();) {
    std::size_t end = k + 1;
    while (end < steps.size() && sameStep(steps[end], steps[k]))
      ++end;
    if (sameStep(steps[k], m)) {
      k = end;
      continue;
    }
    uneven = true;
    const double ratio = steps[k] / m;
    const std::string between =
        end == k + 1 ? sliceName(slices[k], k) + " and " + sliceName(slices[k + 1], k + 1)
                     : "slices " + std::to_string(k + 1) + " to " + std::to_string(end + 1) + " (" +
                           std::to_string(end - k) + " steps)";
    if (ratio > 1.5 && ratio < 1e6 && std::abs(ratio - std::round(ratio)) < 0.15)
      gaps.push_back(std::to_string(std::lround(ratio) - 1) + " missing " +
                     (end == k + 1 ? "between " : "in each step of ") + between + " (gap " +
                     fmt(steps[k]) + " mm)");
    else
      irregular.push_back(between + ": " + fmt(steps[k]) + " mm");
    k = end;
  }
  auto joinList = [](const std::vector<std::string> &v, std::size_t max) {
    std::string s;
    for (std::size_t i = 0; i < v.size() && i < max; ++i)
      s += (i ? "; " : "") + v[i];
    if (v.size() > max)
      s += "; and " + std::to_string(v.size() - max) + " more";
    return s;
  };
  if (!gaps.empty())
    g.warnings.push_back("missing slices: " + joinList(gaps, 8) + "; resampled every " + fmt(m) +
                         " mm");
  if (!irregular.empty())
    g.warnings.push_back("uneven slice spacing (usual step " + fmt(m) +
                         " mm): " + joinList(irregular, 8) + "; resampled every " + fmt(m) + " mm");

  // Gantry tilt: slice origins drift within the slice plane.
  double maxShift = 0;
  for (std::size_t k = 0; k < count; ++k)
    maxShift = std::max(maxShift, std::hypot(su[k], sv[k]));
  const bool tilted = maxShift > 0.01 * std::min(dx, dy);
  if (tilted) {
    const double drift = std::hypot(su.back(), sv.back());
    g.tiltDegrees = std::atan2(drift, length) * 180.0 / std::numbers::pi;
  }

  const Eigen::Vector3d delta = slices.back().position - p0;
  g.resampled = uneven || tilted;
  Eigen::Vector3d origin = p0;
  if (!g.resampled) {
    g.dims = {a.columns, a.rows, static_cast<int>(count)};
    g.placement.spacing = {dx, dy, length / static_cast<double>(count - 1)};
  } else {
    const double umin = *std::min_element(su.begin(), su.end());
    const double vmin = *std::min_element(sv.begin(), sv.end());
    const double umax = *std::max_element(su.begin(), su.end()) + (a.columns - 1) * dx;
    const double vmax = *std::max_element(sv.begin(), sv.end()) + (a.rows - 1) * dy;
    const double nz = std::round(length / m) + 1;
    // Whole pixels that cover every slice's footprint.
    const double nu = std::ceil((umax - umin) / dx - 1e-6) + 1;
    const double nv = std::ceil((vmax - vmin) / dy - 1e-6) + 1;
    if (nz > 65536 || nu > 65536 || nv > 65536)
      return makeError("implausible series extent (" + fmt(length) + " mm in " +
                       std::to_string(count) + " slices)");
    g.dims = {static_cast<int>(nu), static_cast<int>(nv), static_cast<int>(nz)};
    g.placement.spacing = {dx, dy, length / (nz - 1)};
    origin = p0 + umin * r + vmin * c;
    if (tilted)
      g.warnings.push_back("gantry tilt of " + fmt(g.tiltDegrees, 3) +
                           "° corrected: slices resampled onto an orthogonal grid of " +
                           std::to_string(g.dims[0]) + "x" + std::to_string(g.dims[1]) + "x" +
                           std::to_string(g.dims[2]));
  }
  (void)delta;
  g.placement.direction.col(0) = r;
  g.placement.direction.col(1) = c;
  g.placement.direction.col(2) = n;
  g.placement.origin = origin;
  g.placement.assumed = !a.hasOrientation;
  return g;
}

} // namespace btv
