#include "core/Orientation.h"

#include <cmath>
#include <numbers>

namespace btv {

namespace {
constexpr char kPositive[3] = {'L', 'P', 'S'};
constexpr char kNegative[3] = {'R', 'A', 'I'};

int dominantAxis(const Eigen::Vector3d &v) {
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(v[a]) > std::abs(v[axis]))
      axis = a;
  return axis;
}
} // namespace

char dominantLetter(const Eigen::Vector3d &lps) {
  const int a = dominantAxis(lps);
  return lps[a] >= 0 ? kPositive[a] : kNegative[a];
}

std::string axisLabel(const Eigen::Vector3d &lps) {
  const char to = dominantLetter(lps);
  const char from = dominantLetter(-lps);
  std::string s;
  s += from;
  s += "\u2192";
  s += to;
  const double n = lps.norm();
  const double cos10 = std::cos(10.0 * std::numbers::pi / 180.0);
  if (n > 0 && std::abs(lps[dominantAxis(lps)]) / n < cos10)
    s += " (oblique)";
  return s;
}

std::string orientationSummary(const Placement &placement) {
  std::string s;
  for (int c = 0; c < 3; ++c) {
    if (c > 0)
      s += "  ";
    s += "xyz"[c];
    s += ": ";
    s += axisLabel(placement.direction.col(c));
  }
  return s;
}

std::string orientationCode(const Placement &placement) {
  std::string s;
  for (int c = 0; c < 3; ++c)
    s += dominantLetter(placement.direction.col(c));
  return s;
}

} // namespace btv
