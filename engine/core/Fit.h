#pragma once
/// @file Fit.h
/// @brief Constrained least-squares fit of a continuous function onto a BT volume (thesis §4.2).
///
/// The function is sampled at the 20 domain points of every tetrahedron. The unknowns are the
/// C0-shared weights. The two outermost layers of weights (the domain boundary and the next layer
/// of domain points inward) are fixed at zero, so the result falls to zero with its gradient at
/// the border. C1 is imposed exactly (equality constraints, solved as a KKT system by the augmented
/// Lagrangian method on a sparse Cholesky factorisation) or softly (penalty rows of weight
/// `softWeight`).
///
/// Usage:
/// @code
///   FitOptions o; o.continuity = Continuity::C1Soft;
///   auto r = fitFunction([](const Eigen::Vector3d &p) { return kernelValue(FilterKind::BSpline,
///   p); },
///                        PartitionKind::FaceCentered, {6, 6, 6}, {-3, -3, -3}, o);
/// @endcode

#include "core/BTVolume.h"
#include "core/Result.h"

#include <functional>

namespace btv {

struct FitOptions {
  Continuity continuity = Continuity::C0;
  double softWeight = 10.0; ///< row weight of the C1 penalty rows (c1-soft)
  int zeroLayers = 2;       ///< layers of boundary weights fixed at zero (0, 1 or 2)
};

struct FitReport {
  BTVolume volume;
  double seconds = 0.0;
  double c1Residual = 0.0; ///< max |C w| over the C1 conditions after the fit
  int unknowns = 0;
  int conditions = 0;
};

Result<FitReport> fitFunction(const std::function<double(const Eigen::Vector3d &)> &f,
                              PartitionKind partition, const IVec3 &dims,
                              const IVec3 &latticeOffset, const FitOptions &options);

struct FitError {
  double mse = 0.0; ///< mean of (fit - f)² over the grid = ∫(fit - f)² / volume (midpoint rule)
  double maxAbs = 0.0; ///< max |fit - f| over the grid
  int gridPerVoxel = 0;
};
/// Error of a volume against f on a uniform midpoint grid with `perVoxel` cells per voxel edge.
FitError fitError(const BTVolume &v, const std::function<double(const Eigen::Vector3d &)> &f,
                  int perVoxel);

} // namespace btv
