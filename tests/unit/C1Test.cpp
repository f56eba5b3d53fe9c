#include "core/C1Conditions.h"

#include "TestUtil.h"
#include "filters/FilterLibrary.h"

#include <gtest/gtest.h>

#include <random>

using namespace btv;

class C1P : public ::testing::TestWithParam<PartitionKind> {};

TEST_P(C1P, EveryFaceHasAPartner) {
  const Partition &p = Partition::get(GetParam());
  // Each tetrahedron has 4 faces; each adjacency is listed once: 4·H/2 pairs per voxel.
  EXPECT_EQ(faceAdjacencies(GetParam()).size(), static_cast<std::size_t>(2 * p.tetCount()));
}

TEST_P(C1P, GlobalCubicsSatisfyTheConditions) {
  BTVolume v(GetParam(), {3, 3, 3}, {0, 0, 0}, Continuity::C1);
  for (unsigned seed : {1u, 2u, 3u}) {
    const test::RandomCubic f(seed);
    test::fillWithPolynomial(v, [&](const Eigen::Vector3d &x) { return f(x / 3.0); });
    const auto c = c1ConditionMatrix(v);
    ASSERT_GT(c.rows(), 0);
    Eigen::VectorXd w(v.weightCount());
    for (std::size_t s = 0; s < v.weightCount(); ++s)
      w[static_cast<Eigen::Index>(s)] = v.weight(s);
    EXPECT_LT((c * w).cwiseAbs().maxCoeff(), 1e-5);
  }
}

TEST_P(C1P, PiecewiseCubicViolatesThem) {
  // Random shared weights give a C0 volume that is almost surely not C1: the check can fail.
  BTVolume v(GetParam(), {2, 2, 2}, {0, 0, 0});
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-1, 1);
  for (std::size_t s = 0; s < v.weightCount(); ++s)
    v.setWeight(s, u(rng));
  const auto c = c1ConditionMatrix(v);
  Eigen::VectorXd w(v.weightCount());
  for (std::size_t s = 0; s < v.weightCount(); ++s)
    w[static_cast<Eigen::Index>(s)] = v.weight(s);
  EXPECT_GT((c * w).cwiseAbs().maxCoeff(), 1e-2);
}

INSTANTIATE_TEST_SUITE_P(All, C1P, ::testing::ValuesIn(kAllPartitions), test::PartitionName());

// The exact-C1 library fits that are usable have a continuous gradient across every face.
TEST(C1, FittedC1VolumeHasContinuousGradient) {
  int checked = 0;
  for (FilterKind fk : kAllFilters) {
    auto f = FilterLibrary::get(fk, PartitionKind::FaceCentered, Continuity::C1);
    ASSERT_TRUE(f) << f.error().message;
    const BTVolume &v = *f.value();
    const Partition &p = v.partition();
    double gmax = 0.0, jump = 0.0;
    std::mt19937 rng(9);
    std::exponential_distribution<double> e(1.0);
    for (int z = 0; z < v.dims()[2]; ++z)
      for (int y = 0; y < v.dims()[1]; ++y)
        for (int x = 0; x < v.dims()[0]; ++x)
          for (const FaceAdjacency &a : faceAdjacencies(p.kind())) {
            const IVec3 vox(x, y, z);
            const IVec3 vox2 = vox + a.neighbourVoxel;
            if ((vox2.array() < 0).any() || (vox2.array() >= v.dims().array()).any())
              continue;
            Eigen::Vector4d b(e(rng), e(rng), e(rng), e(rng));
            b[a.apex] = 0.0;
            b /= b.sum();
            Eigen::Vector3d q = Eigen::Vector3d::Zero();
            for (int m = 0; m < 4; ++m)
              q += b[m] * p.tet(a.tet)[m].cast<double>() / 6.0;
            const Eigen::Vector3d g1 =
                BezierTet::gradient(v.gather(vox, a.tet), b, p.baryGradient(a.tet));
            const Eigen::Vector4d b2 =
                p.barycentric(a.neighbourTet, q - a.neighbourVoxel.cast<double>());
            const Eigen::Vector3d g2 = BezierTet::gradient(v.gather(vox2, a.neighbourTet), b2,
                                                           p.baryGradient(a.neighbourTet));
            gmax = std::max(gmax, g1.norm());
            jump = std::max(jump, (g1 - g2).norm());
            ++checked;
          }
    EXPECT_LT(jump, 1e-5 * gmax) << toString(fk) << ": gradient jump " << jump << " vs max "
                                 << gmax;
  }
  EXPECT_GT(checked, 1000);
}
