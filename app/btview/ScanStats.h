#pragma once
/// @file ScanStats.h
/// @brief A scan's value histogram and percentiles, for the histogram widget and the presets.

#include "core/ScalarVolume.h"

#include <QString>

#include <cmath>

#include <vector>

namespace btview {

/// @brief Summary statistics of a scan's samples, computed once per loaded scan.
///
/// Usage:
/// @code
///   ScanStats s = ScanStats::compute(scan);
///   float median = s.percentile(50);
/// @endcode
struct ScanStats {
  float minimum = 0.0f, maximum = 1.0f;
  std::vector<double> bins; ///< kBins equal-width bins over [minimum, maximum]
  bool hounsfield = false;  ///< CT in Hounsfield units: presets use fixed HU values
  QString modality;

  static constexpr int kBins = 256;
  static ScanStats compute(const btv::ScalarVolume &scan);
  /// Value below which `p` percent of the samples lie (bin resolution).
  [[nodiscard]] float percentile(double p) const;
  /// Otsu's threshold between the background and the rest, over the values above `from`
  /// (a second call above the first threshold separates soft tissue from bone).
  [[nodiscard]] float otsu(float from = -INFINITY) const;
  [[nodiscard]] float binCentre(int i) const {
    return minimum + (maximum - minimum) * (static_cast<float>(i) + 0.5f) / kBins;
  }
};

} // namespace btview
