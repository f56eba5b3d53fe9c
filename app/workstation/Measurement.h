#pragma once
/// @file Measurement.h
/// @brief A distance between two points or the angle at the middle one of three, picked on the
/// exact surfaces or on the slices, in patient space (LPS, mm).

#include <Eigen/Core>
#include <QString>

#include <vector>

namespace btview {

/// @brief One measurement: two points (a distance, mm) or three (the angle at the second, °).
struct Measurement {
  std::vector<Eigen::Vector3d> points;
  bool operator==(const Measurement &) const = default;
  [[nodiscard]] bool isAngle() const { return points.size() == 3; }
  /// The distance in mm, or the angle in degrees.
  [[nodiscard]] double value() const;
  /// "12.34 mm" or "45.6°".
  [[nodiscard]] QString text() const;
};

/// What a pick adds to: nothing, a distance or an angle.
enum class MeasureTool { None, Distance, Angle };

} // namespace btview
