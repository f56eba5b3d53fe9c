#include "core/Fit.h"

#include "TestUtil.h"
#include "core/C1Conditions.h"
#include "core/Kernels.h"

#include <gtest/gtest.h>

using namespace btv;

class FitP : public ::testing::TestWithParam<std::tuple<PartitionKind, Continuity>> {};

// Without border constraints, every continuity mode contains the global cubics, so a cubic is
// reproduced exactly.
TEST_P(FitP, ReproducesAGlobalCubic) {
  const auto [pk, ck] = GetParam();
  const test::RandomCubic f(5);
  auto g = [&](const Eigen::Vector3d &x) { return f(x / 2.0); };
  FitOptions o;
  o.continuity = ck;
  o.zeroLayers = 0;
  auto r = fitFunction(g, pk, {2, 2, 2}, {-1, 0, 1}, o);
  ASSERT_TRUE(r) << r.error().message;
  const FitError e = fitError(r->volume, g, 6);
  EXPECT_LT(std::sqrt(e.mse), 1e-5);
  EXPECT_LT(e.maxAbs, 1e-5);
  if (ck == Continuity::C1)
    EXPECT_LT(r->c1Residual, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(All, FitP,
                         ::testing::Combine(::testing::ValuesIn(kAllPartitions),
                                            ::testing::ValuesIn(kAllContinuities)),
                         test::PartitionContinuityName());

TEST(Fit, ZeroBordersAreZero) {
  FitOptions o;
  o.continuity = Continuity::C0;
  auto g = [](const Eigen::Vector3d &x) { return kernelValue(FilterKind::Gauss07, x); };
  auto r = fitFunction(g, PartitionKind::Freudenthal, {6, 6, 6}, {-3, -3, -3}, o);
  ASSERT_TRUE(r);
  const BTVolume &v = r->volume;
  for (std::size_t s = 0; s < v.weightCount(); ++s) {
    if (!v.slotInDomain(s))
      continue;
    const IVec3 p = v.slotPoint(s);
    const int d = std::min({p.minCoeff(), 36 - p.maxCoeff()});
    if (d <= 2)
      EXPECT_EQ(v.weight(s), 0.0f);
  }
  EXPECT_NEAR(v.value({0, 0, 0}), kernelValue(FilterKind::Gauss07, Eigen::Vector3d::Zero()), 2e-3);
  EXPECT_EQ(v.value({3, 0, 0}), 0.0);
}

TEST(Fit, RejectsEmptyVolume) {
  FitOptions o;
  auto r = fitFunction([](const Eigen::Vector3d &) { return 1.0; }, PartitionKind::Freudenthal,
                       {1, 1, 1}, {0, 0, 0}, o);
  EXPECT_FALSE(r); // every weight of a single voxel lies in the two zero layers
}
