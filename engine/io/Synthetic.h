#pragma once
/// @file Synthetic.h
/// @brief Synthetic test signals, named by a spec such as "ml:41" or "sphere:64".
///
/// Signals:
/// - "ml:N": the Marschner–Lobb signal (fM = 6, alpha = 0.25) on [-1,1]^3, sampled at N^3 points
///   including both ends (x_i = -1 + 2i/(N-1)):
///   rho(x,y,z) = (1 - sin(pi z/2) + alpha (1 + cos(2 pi fM cos(pi r/2)))) / (2 (1 + alpha)),
///   r = sqrt(x^2 + y^2). Placement: spacing 2/(N-1), origin (-1,-1,-1), identity direction.
/// - "sphere:N": N^3 samples of the distance, in lattice units, from the centre ((N-1)/2 on each
///   axis); spacing 1, zero origin. The isosurface at value R is a sphere of radius R voxels.
///
/// N is from 2 to 1024.
///
/// Usage:
/// @code
///   if (isSyntheticSpec(input)) {
///     Result<ScalarVolume> r = makeSynthetic(input, progress);
///     ...
///   }
/// @endcode

#include "core/Progress.h"
#include "core/Result.h"
#include "core/ScalarVolume.h"

#include <string_view>

namespace btv {

/// @brief True when `spec` names a synthetic signal: a known signal name followed by ':' ("ml:",
/// "sphere:"), whatever follows. Such a spec is never taken as a file path.
bool isSyntheticSpec(std::string_view spec);

/// @brief Makes the volume of a synthetic signal.
///
/// The result's `source` is the spec and its metadata "modality" is "synthetic". Errors start with
/// "synthetic signal '<spec>': " and say what is wrong (a bad size, or an unknown signal, listing
/// the known ones). Reports progress and returns "cancelled" when cancelled.
Result<ScalarVolume> makeSynthetic(std::string_view spec, const ProgressSink &progress = {});

/// The analytic Marschner–Lobb signal rho at (x, y, z) in [-1,1]^3 (what "ml:N" samples).
double marschnerLobb(double x, double y, double z);

} // namespace btv
