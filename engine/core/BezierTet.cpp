#include "core/BezierTet.h"

#include <algorithm>

namespace btv::BezierTet {

namespace {

// Multinomial 3!/(i!j!k!l!) for each cubic multi-index.
const std::array<double, kCubicCount> &multinomials() {
  static const auto table = [] {
    std::array<double, kCubicCount> t{};
    const int fact[4] = {1, 1, 2, 6};
    const auto &mi = cubicMultiIndices();
    for (int n = 0; n < kCubicCount; ++n)
      t[n] = 6.0 / (fact[mi[n][0]] * fact[mi[n][1]] * fact[mi[n][2]] * fact[mi[n][3]]);
    return t;
  }();
  return table;
}

double ipow(double x, int e) {
  double r = 1.0;
  for (int i = 0; i < e; ++i)
    r *= x;
  return r;
}

// Quadratic multi-indices (sum 2), used by de Casteljau steps.
struct Quad {
  std::array<std::array<int, 4>, 10> mi{};
  std::array<std::array<int, 4>, 10> up{}; // index of (mi + e_m) in the cubic table
};
const Quad &quadratics() {
  static const Quad q = [] {
    Quad t;
    int n = 0;
    for (int i = 2; i >= 0; --i)
      for (int j = 2 - i; j >= 0; --j)
        for (int k = 2 - i - j; k >= 0; --k) {
          t.mi[n] = {i, j, k, 2 - i - j - k};
          const auto &m = t.mi[n];
          t.up[n] = {cubicIndex(m[0] + 1, m[1], m[2], m[3]), cubicIndex(m[0], m[1] + 1, m[2], m[3]),
                     cubicIndex(m[0], m[1], m[2] + 1, m[3]),
                     cubicIndex(m[0], m[1], m[2], m[3] + 1)};
          ++n;
        }
    return t;
  }();
  return q;
}

int quadIndex(const std::array<int, 4> &m) {
  const auto &q = quadratics();
  for (int n = 0; n < 10; ++n)
    if (q.mi[n] == m)
      return n;
  return -1;
}

// One de Casteljau step from cubic to quadratic weights with barycentric point u.
std::array<double, 10> stepCubic(const Weights &w, const Eigen::Vector4d &u) {
  const auto &q = quadratics();
  std::array<double, 10> out{};
  for (int n = 0; n < 10; ++n)
    out[n] =
        u[0] * w[q.up[n][0]] + u[1] * w[q.up[n][1]] + u[2] * w[q.up[n][2]] + u[3] * w[q.up[n][3]];
  return out;
}

// One de Casteljau step from quadratic to linear weights.
std::array<double, 4> stepQuadratic(const std::array<double, 10> &w, const Eigen::Vector4d &u) {
  static const auto up = [] {
    std::array<std::array<int, 4>, 4> t{};
    for (int m = 0; m < 4; ++m)
      for (int r = 0; r < 4; ++r) {
        std::array<int, 4> mi{0, 0, 0, 0};
        mi[m] += 1;
        mi[r] += 1;
        t[m][r] = quadIndex(mi);
      }
    return t;
  }();
  std::array<double, 4> out{};
  for (int m = 0; m < 4; ++m)
    out[m] = u[0] * w[up[m][0]] + u[1] * w[up[m][1]] + u[2] * w[up[m][2]] + u[3] * w[up[m][3]];
  return out;
}

} // namespace

std::array<double, kCubicCount> basis(const Eigen::Vector4d &b) {
  const auto &mi = cubicMultiIndices();
  const auto &mn = multinomials();
  std::array<double, kCubicCount> out{};
  for (int n = 0; n < kCubicCount; ++n)
    out[n] = mn[n] * ipow(b[0], mi[n][0]) * ipow(b[1], mi[n][1]) * ipow(b[2], mi[n][2]) *
             ipow(b[3], mi[n][3]);
  return out;
}

Eigen::Matrix<double, kCubicCount, kCubicCount> collocationMatrix() {
  Eigen::Matrix<double, kCubicCount, kCubicCount> b;
  const auto &mi = cubicMultiIndices();
  for (int r = 0; r < kCubicCount; ++r) {
    const auto row = basis(Eigen::Vector4d(mi[r][0], mi[r][1], mi[r][2], mi[r][3]) / 3.0);
    for (int c = 0; c < kCubicCount; ++c)
      b(r, c) = row[c];
  }
  return b;
}

double evaluate(const Weights &w, const Eigen::Vector4d &b) {
  return blossom(w, b, b, b);
}

Eigen::Vector4d baryDerivatives(const Weights &w, const Eigen::Vector4d &b) {
  // d/db_m f = 3 * (quadratic de Casteljau of the weights shifted by e_m), evaluated at b.
  const auto lin = stepQuadratic(stepCubic(w, b), b);
  return 3.0 * Eigen::Vector4d(lin[0], lin[1], lin[2], lin[3]);
}

Eigen::Vector3d gradient(const Weights &w, const Eigen::Vector4d &b,
                         const Eigen::Matrix<double, 4, 3> &baryGrad) {
  return baryGrad.transpose() * baryDerivatives(w, b);
}

double blossom(const Weights &w, const Eigen::Vector4d &u1, const Eigen::Vector4d &u2,
               const Eigen::Vector4d &u3) {
  const auto lin = stepQuadratic(stepCubic(w, u1), u2);
  return u3[0] * lin[0] + u3[1] * lin[1] + u3[2] * lin[2] + u3[3] * lin[3];
}

std::array<double, 4> restrictToSegment(const Weights &w, const Eigen::Vector4d &p,
                                        const Eigen::Vector4d &q) {
  return {blossom(w, p, p, p), blossom(w, p, p, q), blossom(w, p, q, q), blossom(w, q, q, q)};
}

Bounds bounds(const Weights &w) {
  const auto [mn, mx] = std::minmax_element(w.begin(), w.end());
  return {*mn, *mx};
}

} // namespace btv::BezierTet
