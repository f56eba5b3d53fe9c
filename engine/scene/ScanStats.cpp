#include "scene/ScanStats.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numeric>

namespace btv {

ScanStats ScanStats::compute(const ScalarVolume &scan) {
  ScanStats s;
  float lo = INFINITY, hi = -INFINITY;
  for (float v : scan.data)
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (!(lo <= hi)) {
    lo = 0.0f;
    hi = 1.0f;
  }
  if (hi == lo)
    hi = lo + 1.0f;
  s.minimum = lo;
  s.maximum = hi;
  s.bins.assign(kBins, 0.0);
  const float scale = kBins / (hi - lo);
  for (float v : scan.data)
    if (std::isfinite(v))
      s.bins[static_cast<std::size_t>(
          std::clamp(static_cast<int>((v - lo) * scale), 0, kBins - 1))] += 1.0;
  if (auto it = scan.metadata.find("modality"); it != scan.metadata.end())
    s.modality = it->second;
  // CT in HU has air near -1000; other CT (e.g. raw scanner units starting at 0) does not.
  std::string upper = s.modality;
  for (char &c : upper)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  s.hounsfield = upper == "CT" && lo < -500.0f;
  if (s.modality.empty() && lo <= -900.0f && lo >= -3100.0f && hi > 300.0f)
    s.hounsfield = true;
  return s;
}

float ScanStats::percentile(double p, float from) const {
  int first = 0;
  while (first < kBins - 1 && binCentre(first) < from)
    ++first;
  const double total = std::accumulate(bins.begin() + first, bins.end(), 0.0);
  double acc = 0.0;
  for (int i = first; i < kBins; ++i) {
    acc += bins[static_cast<std::size_t>(i)];
    if (acc >= total * p / 100.0)
      return binCentre(i);
  }
  return maximum;
}

float ScanStats::foregroundThreshold() const {
  const float lo = percentile(2.0), hi = percentile(98.0);
  return lo + 0.1f * (hi - lo);
}

} // namespace btv
