#pragma once
/// @file ScanStats.h
/// @brief A scan's value histogram and percentiles, for the histogram and the surface presets of
/// both programs.

#include "core/ScalarVolume.h"

#include <cmath>
#include <string>
#include <vector>

namespace btv {

/// @brief Summary statistics of a scan's samples, computed once per loaded scan.
///
/// Usage:
/// @code
///   btv::ScanStats s = btv::ScanStats::compute(scan);
///   float median = s.percentile(50);
/// @endcode
struct ScanStats {
  float minimum = 0.0f, maximum = 1.0f;
  std::vector<double> bins; ///< kBins equal-width bins over [minimum, maximum]
  bool hounsfield = false;  ///< CT in Hounsfield units: presets use fixed HU values
  std::string modality;     ///< the scan's metadata "modality" ("CT", "MR", …), or empty

  static constexpr int kBins = 256;
  static ScanStats compute(const ScalarVolume &scan);
  /// Value below which `p` percent of the samples lie (bin resolution). With `from`, only the
  /// samples at or above `from` count.
  [[nodiscard]] float percentile(double p, float from = -INFINITY) const;
  /// The threshold between background and foreground: 10% of the robust range (2nd to 98th
  /// percentile) above its bottom, as FSL's BET separates a head from the air around it.
  [[nodiscard]] float foregroundThreshold() const;
  [[nodiscard]] float binCentre(int i) const {
    return minimum + (maximum - minimum) * (static_cast<float>(i) + 0.5f) / kBins;
  }
};

} // namespace btv
