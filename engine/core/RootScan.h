#pragma once
/// @file RootScan.h
/// @brief The first sign change of a function on an interval, by dense sampling and bisection: the
/// reference root finder of the renderer's tests and quality benchmark (not of the renderer).
///
/// Usage:
/// @code
///   double t = firstCrossing([&](double t) { return v.value(o + t * d) - iso; }, 0, len, 0.05);
///   if (!std::isnan(t)) ...
/// @endcode

#include <cmath>

namespace btv {

/// The first sign change of f on [t0, t1], sampled every `step` and refined by 60 bisections;
/// NaN if none. NaN samples (outside a domain) never count as a sign change. A pair of roots
/// closer than `step` is missed.
template <class F> double firstCrossing(const F &f, double t0, double t1, double step) {
  double tPrev = t0, fPrev = std::nan("");
  for (double t = t0; t <= t1; t += step) {
    const double ft = f(t);
    if (!std::isnan(ft) && !std::isnan(fPrev) && (ft >= 0) != (fPrev >= 0)) {
      double lo = tPrev, hi = t, flo = fPrev;
      for (int i = 0; i < 60; ++i) {
        const double m = 0.5 * (lo + hi), fm = f(m);
        if ((fm >= 0) == (flo >= 0)) {
          lo = m;
          flo = fm;
        } else {
          hi = m;
        }
      }
      return 0.5 * (lo + hi);
    }
    tPrev = t;
    fPrev = ft;
  }
  return std::nan("");
}

} // namespace btv
