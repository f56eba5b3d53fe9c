#pragma once
/// @file FilterLibrary.h
/// @brief The prefit reconstruction-filter library: 5 filters × 3 partitions × 3 continuity
/// modes, fitted once by constrained least squares and embedded in the binaries.
///
/// Usage:
/// @code
///   auto f = FilterLibrary::get(FilterKind::BSpline, PartitionKind::FaceCentered, Continuity::C0);
///   if (!f) { show(f.error().message); }
///   Result<BTVolume> r = convolve(scan, *f.value(), options);
/// @endcode

#include "core/BTVolume.h"
#include "core/Fit.h"
#include "core/Kernels.h"
#include "core/Result.h"

#include <optional>
#include <string>
#include <vector>

namespace btv::FilterLibrary {

/// Support of every library filter: 6×6×6 voxels centred on the origin.
inline constexpr int kSupport = 6;
/// Midpoint grid used for the reported errors: cells per voxel edge (240³ over the support).
inline constexpr int kErrorGridPerVoxel = 40;
/// Row weight of the C1 penalty rows for `c1-soft`.
inline constexpr double kSoftWeight = 10.0;

/// Resource name, e.g. "bspline_face-centered_c1-soft".
std::string name(FilterKind f, PartitionKind p, Continuity c);

/// The embedded fit; cached after the first call; thread-safe. Fails if the fit is missing from
/// this build or unusable (see unusableReason()).
Result<const BTVolume *> get(FilterKind f, PartitionKind p, Continuity c);
/// Like get(), but also returns degenerate fits (for inspection and export).
Result<const BTVolume *> getAny(FilterKind f, PartitionKind p, Continuity c);
/// Why a fit cannot be used for rendering, or nullopt if it can.
std::optional<std::string> unusableReason(const BTVolume &fit);

/// Runs the library's canonical fit (thesis §4.2 setup; see docs/filters.md) and fills the
/// metadata (errors, timing, usability).
Result<BTVolume> fit(FilterKind f, PartitionKind p, Continuity c);

/// Table 5.1 of the thesis (squared error), for the C0 and C1 columns; nullopt for exact c1,
/// which the thesis did not compute.
std::optional<double> thesisTable51(FilterKind f, PartitionKind p, Continuity c);

/// Number of fits embedded in this build.
int embeddedCount();

} // namespace btv::FilterLibrary
