#pragma once
/// @file Region.h
/// @brief A box of samples to keep from a scan (a crop), in sample indices.

#include "core/Result.h"
#include "core/ScalarVolume.h"

#include <Eigen/Core>

#include <string>

namespace btv {

/// @brief The samples [lo, hi] (inclusive, per axis) of a scan: what a crop keeps.
///
/// Usage:
/// @code
///   auto r = Region::parse("40:471,60:420,0:274");   // x, y, z ranges of sample indices
///   auto cut = cropScan(scan, r.value());             // placement moved to the first sample
/// @endcode
struct Region {
  Eigen::Vector3i lo = Eigen::Vector3i::Zero(), hi = Eigen::Vector3i::Zero();
  bool operator==(const Region &) const = default;

  /// The whole of a scan of `dims` samples.
  static Region whole(const Eigen::Vector3i &dims);
  /// "X0:X1,Y0:Y1,Z0:Z1", inclusive sample indices; an empty range ("X0:") runs to the edge.
  static Result<Region> parse(const std::string &text);
  /// The same form as parse() accepts.
  [[nodiscard]] std::string text() const;
  /// Samples per axis.
  [[nodiscard]] Eigen::Vector3i dims() const { return hi - lo + Eigen::Vector3i::Ones(); }
  /// Whether it covers all of a scan of `dims` samples.
  [[nodiscard]] bool isWhole(const Eigen::Vector3i &dims) const { return *this == whole(dims); }
};

/// @brief The samples of `region` as a scan of their own, placed where they were in patient
/// space (the origin moves to the region's first sample), with the metadata and warnings of
/// `scan` and "crop" set to the region. A region that reaches beyond the scan, is reversed or
/// keeps fewer than 2 samples along an axis is an error naming the scan and the region. An
/// open end (from parse()) is the scan's edge.
Result<ScalarVolume> cropScan(const ScalarVolume &scan, const Region &region);

/// `region` with its open ends (negative hi, from parse()) set to the edge of `dims`.
Region closedRegion(Region region, const Eigen::Vector3i &dims);

} // namespace btv
