#pragma once
/// @file BezierTet.h
/// @brief Cubic Bézier tetrahedra: evaluation (thesis eq. 3.2), gradient, restriction to a
/// segment via the blossom (thesis eq. 3.5) and convex-hull bounds (thesis §3.3.1).
///
/// Weights are indexed in the order of cubicMultiIndices(). Barycentric coordinates refer to the
/// tetrahedron's four vertices in order.
///
/// Usage:
/// @code
///   BezierTet::Weights w = ...;
///   double f = BezierTet::evaluate(w, bary);
///   auto coeffs = BezierTet::restrictToSegment(w, baryEntry, baryExit); // cubic along a ray
/// @endcode

#include "core/Partition.h"

#include <Eigen/Core>

#include <array>

namespace btv::BezierTet {

using Weights = std::array<double, kCubicCount>;

/// Value at barycentric point b (thesis eq. 3.2).
double evaluate(const Weights &w, const Eigen::Vector4d &b);
/// Partial derivatives with respect to the four barycentric coordinates.
Eigen::Vector4d baryDerivatives(const Weights &w, const Eigen::Vector4d &b);
/// Spatial gradient, given the gradients of the barycentric coordinates (rows of baryGrad).
Eigen::Vector3d gradient(const Weights &w, const Eigen::Vector4d &b,
                         const Eigen::Matrix<double, 4, 3> &baryGrad);
/// Blossom (polar form) of the cubic, evaluated at three barycentric points.
double blossom(const Weights &w, const Eigen::Vector4d &u1, const Eigen::Vector4d &u2,
               const Eigen::Vector4d &u3);
/// The four Bernstein coefficients of the cubic restricted to the segment from p to q
/// (barycentric), i.e. f(p + t(q-p)) = Σ c_k B³_k(t) for t ∈ [0,1] (thesis eq. 3.5).
std::array<double, 4> restrictToSegment(const Weights &w, const Eigen::Vector4d &p,
                                        const Eigen::Vector4d &q);
/// Bernstein basis functions B_α(b) for all 20 multi-indices.
std::array<double, kCubicCount> basis(const Eigen::Vector4d &b);

/// Collocation matrix: row α holds the Bernstein basis at the domain point α/3. It is the same for
/// every tetrahedron, and nonsingular, so solving it with the values at the 20 domain points gives
/// the cubic that interpolates them.
Eigen::Matrix<double, kCubicCount, kCubicCount> collocationMatrix();

struct Bounds {
  double min;
  double max;
};
/// Range that encloses the cubic over the whole tetrahedron (convex hull of its weights).
Bounds bounds(const Weights &w);

} // namespace btv::BezierTet
