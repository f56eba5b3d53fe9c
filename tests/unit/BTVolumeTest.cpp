#include "core/BTVolume.h"

#include "TestUtil.h"

#include <gtest/gtest.h>

#include <random>

using namespace btv;

class BTVolumeP : public ::testing::TestWithParam<PartitionKind> {};

namespace {
void randomize(BTVolume &v, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-100.0f, 100.0f);
  for (std::size_t s = 0; s < v.weightCount(); ++s)
    if (v.slotInDomain(s))
      v.setWeight(s, u(rng));
}

// Points on faces shared by two tetrahedra (inside a voxel and across voxel faces), evaluated
// through each tetrahedron's own weights: C0 means the values agree.
double maxFaceJump(const BTVolume &v, std::mt19937 &rng) {
  const Partition &p = v.partition();
  std::uniform_int_distribution<int> vx(0, v.dims()[0] - 2), vy(0, v.dims()[1] - 2),
      vz(0, v.dims()[2] - 2);
  std::exponential_distribution<double> e(1.0);
  double worst = 0.0;
  for (int n = 0; n < 300; ++n) {
    const IVec3 vox(vx(rng), vy(rng), vz(rng));
    for (int h = 0; h < p.tetCount(); ++h)
      for (int apex = 0; apex < 4; ++apex) {
        Eigen::Vector4d b(e(rng), e(rng), e(rng), e(rng));
        b[apex] = 0.0;
        b /= b.sum();
        Eigen::Vector3d q = Eigen::Vector3d::Zero();
        for (int m = 0; m < 4; ++m)
          q += b[m] * p.tet(h)[m].cast<double>() / 6.0;
        const double a = BezierTet::evaluate(v.gather(vox, h), b);
        // The other side: whichever tetrahedron (possibly in the next voxel) contains q + tiny
        // step.
        const Eigen::Vector3d outward = (q - p.tet(h)[apex].cast<double>() / 6.0).normalized();
        const Eigen::Vector3d q2 = q + 1e-9 * outward;
        IVec3 vox2 = vox;
        Eigen::Vector3d local = q2;
        for (int c = 0; c < 3; ++c)
          if (local[c] >= 1.0) {
            vox2[c] += 1;
            local[c] -= 1.0;
          } else if (local[c] < 0.0) {
            vox2[c] -= 1;
            local[c] += 1.0;
          }
        if ((vox2.array() < 0).any() || (vox2.array() >= v.dims().array()).any())
          continue;
        const Location loc = p.locate(local);
        // Evaluate the neighbour exactly on the face (project its barycentrics back).
        const Eigen::Vector4d b2 = p.barycentric(loc.tet, (q - (vox2 - vox).cast<double>()));
        const double c2 = BezierTet::evaluate(v.gather(vox2, loc.tet), b2);
        worst = std::max(worst, std::abs(a - c2) / 100.0);
      }
  }
  return worst;
}
} // namespace

TEST_P(BTVolumeP, SharedStorageCounts) {
  BTVolume v(GetParam(), {4, 5, 6}, {0, 0, 0});
  const int types = v.partition().pointTypeCount();
  EXPECT_EQ(v.weightCount(), static_cast<std::size_t>(5 * 6 * 7 * types));
  // Slots inside the closed domain: each distinct domain point exactly once.
  std::size_t inDomain = 0;
  for (std::size_t s = 0; s < v.weightCount(); ++s)
    inDomain += v.slotInDomain(s);
  std::set<std::array<int, 3>> distinct;
  for (int z = 0; z < 6; ++z)
    for (int y = 0; y < 5; ++y)
      for (int x = 0; x < 4; ++x)
        for (int h = 0; h < v.partition().tetCount(); ++h)
          for (int a = 0; a < kCubicCount; ++a) {
            const IVec3 g = 6 * IVec3(x, y, z) + v.partition().domainPoint(h, a);
            distinct.insert({g[0], g[1], g[2]});
            EXPECT_EQ(v.slotOfPoint(g),
                      static_cast<std::int64_t>(v.voxelBase({x, y, z}) + v.gatherDelta(h, a)));
          }
  EXPECT_EQ(inDomain, distinct.size());
}

TEST_P(BTVolumeP, ValuesAgreeOnSharedFaces) {
  BTVolume v(GetParam(), {4, 4, 4}, {-2, 0, 3});
  randomize(v, 11);
  std::mt19937 rng(12);
  EXPECT_LT(maxFaceJump(v, rng), 1e-6);
}

TEST_P(BTVolumeP, Fp16KeepsC0) {
  BTVolume v(GetParam(), {4, 4, 4}, {0, 0, 0});
  randomize(v, 13);
  v.setPrecision(Precision::Float16);
  EXPECT_EQ(v.weights32().size(), 0u);
  EXPECT_EQ(v.weightBytes(), v.weightCount() * 2);
  std::mt19937 rng(14);
  EXPECT_LT(maxFaceJump(v, rng), 1e-6);
}

TEST_P(BTVolumeP, ReproducesGlobalCubicEverywhere) {
  BTVolume v(GetParam(), {3, 3, 3}, {1, -1, 0});
  const test::RandomCubic f(21);
  test::fillWithPolynomial(v, [&](const Eigen::Vector3d &x) { return f(x / 3.0); });
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> ux(1, 4), uy(-1, 2), uz(0, 3);
  for (int n = 0; n < 500; ++n) {
    const Eigen::Vector3d x(ux(rng), uy(rng), uz(rng));
    const auto s = v.sample(x);
    EXPECT_NEAR(s.value, f(x / 3.0), 1e-5);
  }
  // Lattice corners and faces exactly (robust location).
  EXPECT_NEAR(v.value({4, 2, 3}), f(Eigen::Vector3d(4, 2, 3) / 3.0), 1e-5);
  EXPECT_NEAR(v.value({1, -1, 0}), f(Eigen::Vector3d(1, -1, 0) / 3.0), 1e-5);
}

TEST_P(BTVolumeP, NaNOutsideTheDomain) {
  BTVolume v(GetParam(), {2, 2, 2}, {0, 0, 0});
  EXPECT_TRUE(std::isnan(v.value({-0.01, 1, 1})));
  EXPECT_TRUE(std::isnan(v.value({1, 2.01, 1})));
  EXPECT_FALSE(std::isnan(v.value({2, 2, 2})));
  EXPECT_TRUE(std::isnan(v.sample({3, 0, 0}).gradient[0]));
}

INSTANTIATE_TEST_SUITE_P(All, BTVolumeP, ::testing::ValuesIn(kAllPartitions),
                         test::PartitionName());

TEST(BTVolume, HalfConversionRoundsToNearest) {
  EXPECT_EQ(halfToFloat(floatToHalf(1.0f)), 1.0f);
  EXPECT_EQ(halfToFloat(floatToHalf(-1000.0f)), -1000.0f);
  EXPECT_NEAR(halfToFloat(floatToHalf(0.1f)), 0.1f, 1e-4f);
}

TEST(BTVolume, PlacementMapsToPatientSpace) {
  Placement pl;
  pl.spacing = {0.5, 0.5, 2.0};
  pl.direction << -1, 0, 0, 0, 0, 1, 0, -1, 0;
  pl.origin = {10, 20, 30};
  const Eigen::Vector3d p = pl.toPatient({2, 4, 1});
  EXPECT_NEAR(p[0], 9.0, 1e-12);
  EXPECT_NEAR(p[1], 22.0, 1e-12);
  EXPECT_NEAR(p[2], 28.0, 1e-12);
}
