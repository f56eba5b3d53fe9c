#pragma once
/// @file ScalarVolume.h
/// @brief A regular scalar volume (a scan): samples on the integer lattice, X fastest.

#include "core/Placement.h"

#include <Eigen/Core>

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace btv {

/// @brief Scan samples as float, with their patient-space placement.
///
/// Sample (i,j,k) is at lattice point (i,j,k) and is stored at index i + nx*(j + ny*k).
struct ScalarVolume {
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();
  std::vector<float> data;
  Placement placement;
  std::string source; ///< file or signal the volume came from, for messages
  /// Things the reader corrected or could not honour (resampled slices, dropped 4-D volumes, ...),
  /// one sentence each, for the user to see.
  std::vector<std::string> warnings;
  /// Descriptive fields from the file (modality, series description, units, ...), by name.
  std::map<std::string, std::string> metadata;

  [[nodiscard]] std::size_t sampleCount() const {
    return static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
  }
  [[nodiscard]] std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(dims[0]) *
               (static_cast<std::size_t>(j) + static_cast<std::size_t>(dims[1]) * k);
  }
  [[nodiscard]] float at(int i, int j, int k) const { return data[index(i, j, k)]; }
  /// The samples interpolated trilinearly at lattice point `l` (sample (i, j, k) at (i, j, k));
  /// none outside them (within 1e-6 of the edge counts as on it).
  [[nodiscard]] std::optional<float> trilinear(const Eigen::Vector3d &l) const;
};

} // namespace btv
