#include "core/Kernels.h"

#include <cmath>
#include <numbers>

namespace btv {

std::string_view toString(FilterKind f) {
  switch (f) {
  case FilterKind::BSpline:
    return "bspline";
  case FilterKind::CatmullRom:
    return "catmull-rom";
  case FilterKind::Gauss05:
    return "gauss0.5";
  case FilterKind::Gauss06:
    return "gauss0.6";
  case FilterKind::Gauss07:
    return "gauss0.7";
  }
  return "?";
}

std::optional<FilterKind> parseFilter(std::string_view name) {
  for (FilterKind f : kAllFilters)
    if (toString(f) == name)
      return f;
  return std::nullopt;
}

std::string_view describe(FilterKind f) {
  switch (f) {
  case FilterKind::BSpline:
    return "cubic B-spline (tensor product): smooth, C2, slightly blurring";
  case FilterKind::CatmullRom:
    return "Catmull-Rom (tensor product): interpolating and sharp, with small overshoot";
  case FilterKind::Gauss05:
    return "Gaussian sigma 0.5 (isotropic): sharpest Gaussian, hardest to fit";
  case FilterKind::Gauss06:
    return "Gaussian sigma 0.6 (isotropic): balanced smoothing";
  case FilterKind::Gauss07:
    return "Gaussian sigma 0.7 (isotropic): smoothest, lowest fit error";
  }
  return "?";
}

double bspline1(double t) {
  t = std::abs(t);
  if (t < 1.0)
    return (4.0 - 6.0 * t * t + 3.0 * t * t * t) / 6.0;
  if (t < 2.0) {
    const double u = 2.0 - t;
    return u * u * u / 6.0;
  }
  return 0.0;
}

double catmullRom1(double t) {
  t = std::abs(t);
  if (t < 1.0)
    return 1.5 * t * t * t - 2.5 * t * t + 1.0;
  if (t < 2.0)
    return -0.5 * t * t * t + 2.5 * t * t - 4.0 * t + 2.0;
  return 0.0;
}

namespace {
double gauss(double sigma, const Eigen::Vector3d &p) {
  const double norm = std::pow(2.0 * std::numbers::pi * sigma * sigma, -1.5);
  return norm * std::exp(-p.squaredNorm() / (2.0 * sigma * sigma));
}
} // namespace

double kernelValue(FilterKind f, const Eigen::Vector3d &p) {
  switch (f) {
  case FilterKind::BSpline:
    return bspline1(p[0]) * bspline1(p[1]) * bspline1(p[2]);
  case FilterKind::CatmullRom:
    return catmullRom1(p[0]) * catmullRom1(p[1]) * catmullRom1(p[2]);
  case FilterKind::Gauss05:
    return gauss(0.5, p);
  case FilterKind::Gauss06:
    return gauss(0.6, p);
  case FilterKind::Gauss07:
    return gauss(0.7, p);
  }
  return 0.0;
}

} // namespace btv
