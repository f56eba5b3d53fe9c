#pragma once
/// @file Kernels.h
/// @brief The continuous reconstruction filters that the prefit library approximates.

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string_view>

namespace btv {

enum class FilterKind : int { BSpline = 0, CatmullRom = 1, Gauss05 = 2, Gauss06 = 3, Gauss07 = 4 };
inline constexpr std::array<FilterKind, 5> kAllFilters{FilterKind::BSpline, FilterKind::CatmullRom,
                                                       FilterKind::Gauss05, FilterKind::Gauss06,
                                                       FilterKind::Gauss07};

std::string_view toString(FilterKind f);
std::optional<FilterKind> parseFilter(std::string_view name);
/// Human-readable description, e.g. "cubic B-spline (tensor product)".
std::string_view describe(FilterKind f);

/// Kernel value at a point (lattice units, kernel centred on the origin):
///  - B-spline and Catmull-Rom are tensor products of the 1D cubic kernels (support [-2,2]³);
///  - the Gaussians are isotropic and normalised to unit integral over R³.
double kernelValue(FilterKind f, const Eigen::Vector3d &p);

/// 1D cubic B-spline and Catmull-Rom kernels.
double bspline1(double t);
double catmullRom1(double t);

} // namespace btv
