#pragma once
// Helpers shared by the unit tests.

#include "core/BTVolume.h"
#include "core/BezierTet.h"
#include "core/Progress.h"
#include "core/Result.h"
#include "core/ScalarVolume.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace btv::test {

/// Test-name suffix for a partition parameter ("facecentered").
struct PartitionName {
  std::string operator()(const ::testing::TestParamInfo<PartitionKind> &info) const {
    std::string s(toString(info.param));
    std::erase(s, '-');
    return s;
  }
};

/// Test-name suffix for a (partition, continuity) parameter ("facecentered_c1soft").
struct PartitionContinuityName {
  std::string
  operator()(const ::testing::TestParamInfo<std::tuple<PartitionKind, Continuity>> &info) const {
    std::string s = std::string(toString(std::get<0>(info.param))) + "_" +
                    std::string(toString(std::get<1>(info.param)));
    std::erase(s, '-');
    return s;
  }
};

/// Folder of the shared real-data sets: $BTV_SHARED_DATA, else ../shared/data beside the
/// source tree. It may not exist; tests that need it skip with this path in their message.
inline std::string sharedDataDir() {
  if (const char *env = std::getenv("BTV_SHARED_DATA"))
    return env;
  return (std::filesystem::path(BTV_SOURCE_DIR) / ".." / "shared" / "data")
      .lexically_normal()
      .string();
}

/// A fresh folder under the system temp directory, removed when the object goes out of scope.
class TempDir {
public:
  TempDir() {
    std::random_device rd;
    m_path = std::filesystem::temp_directory_path() /
             ("btv-test-" + std::to_string(rd()) + "-" + std::to_string(rd()));
    std::filesystem::create_directories(m_path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(m_path, ec);
  }
  TempDir(const TempDir &) = delete;
  TempDir &operator=(const TempDir &) = delete;

  [[nodiscard]] const std::filesystem::path &path() const { return m_path; }
  [[nodiscard]] std::string str() const { return m_path.string(); }
  [[nodiscard]] std::string file(const std::string &name) const { return (m_path / name).string(); }

private:
  std::filesystem::path m_path;
};

/// Bernstein weights of a polynomial on tetrahedron h of the voxel at `voxelOrigin`, found by
/// collocation at the 20 domain points (exact for polynomials of degree ≤ 3).
template <typename F>
BezierTet::Weights collocate(const Partition &part, int h, const Eigen::Vector3d &voxelOrigin,
                             F f) {
  static const auto b = BezierTet::collocationMatrix();
  Eigen::Matrix<double, kCubicCount, 1> g;
  for (int r = 0; r < kCubicCount; ++r)
    g[r] = f(voxelOrigin + part.domainPoint(h, r).cast<double>() / 6.0);
  const Eigen::Matrix<double, kCubicCount, 1> w = b.fullPivLu().solve(g);
  BezierTet::Weights out{};
  for (int i = 0; i < kCubicCount; ++i)
    out[i] = w[i];
  return out;
}

/// A random cubic polynomial in three variables.
struct RandomCubic {
  double c[20];
  explicit RandomCubic(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (double &x : c)
      x = u(rng);
  }
  double operator()(const Eigen::Vector3d &p) const {
    double s = 0.0;
    int n = 0;
    for (int a = 0; a <= 3; ++a)
      for (int b = 0; a + b <= 3; ++b)
        for (int d = 0; a + b + d <= 3; ++d)
          s += c[n++] * std::pow(p[0], a) * std::pow(p[1], b) * std::pow(p[2], d);
    return s;
  }
};

/// Fills every in-domain slot of v with the BT weights of polynomial f (shared points agree).
template <typename F> void fillWithPolynomial(BTVolume &v, F f) {
  const Partition &part = v.partition();
  for (int z = 0; z < v.dims()[2]; ++z)
    for (int y = 0; y < v.dims()[1]; ++y)
      for (int x = 0; x < v.dims()[0]; ++x) {
        const IVec3 vox(x, y, z);
        const Eigen::Vector3d o = (v.latticeOffset() + vox).cast<double>();
        const auto base = static_cast<std::int64_t>(v.voxelBase(vox));
        for (int h = 0; h < part.tetCount(); ++h) {
          const auto w = collocate(part, h, o, f);
          for (int a = 0; a < kCubicCount; ++a)
            v.setWeight(static_cast<std::size_t>(base + v.gatherDelta(h, a)),
                        static_cast<float>(w[a]));
        }
      }
}

/// Trilinear sample of a scan at lattice coordinates; NaN outside the lattice.
inline double trilinear(const ScalarVolume &v, const Eigen::Vector3d &p) {
  Eigen::Vector3i i0;
  Eigen::Vector3d t;
  for (int a = 0; a < 3; ++a) {
    if (!(p[a] >= -1e-5 && p[a] <= v.dims[a] - 1 + 1e-5)) // DS strings round positions
      return std::nan("");
    i0[a] = std::clamp(static_cast<int>(std::floor(p[a])), 0, std::max(0, v.dims[a] - 2));
    t[a] = std::clamp(p[a] - i0[a], 0.0, 1.0);
  }
  double sum = 0;
  for (int c = 0; c < 8; ++c) {
    double w = 1;
    int ijk[3];
    for (int a = 0; a < 3; ++a) {
      const int bit = (c >> a) & 1;
      ijk[a] = std::min(i0[a] + bit, v.dims[a] - 1);
      w *= bit ? t[a] : 1 - t[a];
    }
    if (w != 0)
      sum += w * v.at(ijk[0], ijk[1], ijk[2]);
  }
  return sum;
}

/// Lattice coordinates of a patient-space point.
inline Eigen::Vector3d toLattice(const Placement &p, const Eigen::Vector3d &patient) {
  return (p.direction * p.spacing.asDiagonal()).inverse() * (patient - p.origin);
}

/// The two runs of a reader in a progress-and-cancel test.
struct ProgressRuns {
  Result<ScalarVolume> first;     ///< with a progress callback: must succeed
  Result<ScalarVolume> cancelled; ///< with a cancelled token: the caller checks the error
};

/// Runs `read(sink)` with a progress callback and checks what it reported: at least `minReports`
/// fractions, never decreasing, ending at exactly 1. Then runs it again with a cancelled token.
template <typename Read> ProgressRuns runWithProgressThenCancel(Read read, std::size_t minReports) {
  std::vector<double> fractions;
  ProgressSink sink;
  sink.onProgress = [&](double f) { fractions.push_back(f); };
  Result<ScalarVolume> first = read(sink);
  EXPECT_TRUE(first) << (first ? std::string() : first.error().message);
  EXPECT_GE(fractions.size(), minReports);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_FALSE(fractions.empty());
  if (!fractions.empty())
    EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
  CancelToken token;
  token.cancel();
  sink.cancel = &token;
  return {std::move(first), read(sink)};
}

} // namespace btv::test
