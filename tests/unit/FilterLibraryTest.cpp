#include "filters/FilterLibrary.h"

#include "core/Kernels.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace btv;

namespace {
// Documented MSE of each fit (docs/filters.md, 240³ midpoint grid over the 6³ support).
const std::map<std::string, double> &documentedMse() {
  static const std::map<std::string, double> table = {
      {"bspline_freudenthal_c0", 1.422144e-07},
      {"bspline_freudenthal_c1", 5.099709e-04},
      {"bspline_freudenthal_c1-soft", 3.214630e-05},
      {"bspline_face-divided_c0", 2.004883e-08},
      {"bspline_face-divided_c1", 5.099709e-04},
      {"bspline_face-divided_c1-soft", 8.637369e-06},
      {"bspline_face-centered_c0", 1.947934e-09},
      {"bspline_face-centered_c1", 1.401284e-06},
      {"bspline_face-centered_c1-soft", 2.078190e-07},
      {"catmull-rom_freudenthal_c0", 7.579374e-06},
      {"catmull-rom_freudenthal_c1", 2.499635e-03},
      {"catmull-rom_freudenthal_c1-soft", 6.527103e-04},
      {"catmull-rom_face-divided_c0", 1.265648e-06},
      {"catmull-rom_face-divided_c1", 2.499635e-03},
      {"catmull-rom_face-divided_c1-soft", 2.859317e-04},
      {"catmull-rom_face-centered_c0", 5.984988e-08},
      {"catmull-rom_face-centered_c1", 1.520970e-04},
      {"catmull-rom_face-centered_c1-soft", 2.279355e-05},
      {"gauss0.5_freudenthal_c0", 1.251718e-06},
      {"gauss0.5_freudenthal_c1", 8.314219e-04},
      {"gauss0.5_freudenthal_c1-soft", 1.178804e-04},
      {"gauss0.5_face-divided_c0", 2.192227e-07},
      {"gauss0.5_face-divided_c1", 8.314219e-04},
      {"gauss0.5_face-divided_c1-soft", 4.598331e-05},
      {"gauss0.5_face-centered_c0", 1.282302e-08},
      {"gauss0.5_face-centered_c1", 1.798168e-05},
      {"gauss0.5_face-centered_c1-soft", 3.048778e-06},
      {"gauss0.6_freudenthal_c0", 1.745741e-07},
      {"gauss0.6_freudenthal_c1", 4.811469e-04},
      {"gauss0.6_freudenthal_c1-soft", 3.116692e-05},
      {"gauss0.6_face-divided_c0", 2.663915e-08},
      {"gauss0.6_face-divided_c1", 4.811469e-04},
      {"gauss0.6_face-divided_c1-soft", 9.010462e-06},
      {"gauss0.6_face-centered_c0", 2.354532e-09},
      {"gauss0.6_face-centered_c1", 1.697498e-06},
      {"gauss0.6_face-centered_c1-soft", 2.638132e-07},
      {"gauss0.7_freudenthal_c0", 3.361872e-08},
      {"gauss0.7_freudenthal_c1", 3.029963e-04},
      {"gauss0.7_freudenthal_c1-soft", 8.417036e-06},
      {"gauss0.7_face-divided_c0", 5.037643e-09},
      {"gauss0.7_face-divided_c1", 3.029963e-04},
      {"gauss0.7_face-divided_c1-soft", 1.800485e-06},
      {"gauss0.7_face-centered_c0", 6.223593e-10},
      {"gauss0.7_face-centered_c1", 1.548709e-07},
      {"gauss0.7_face-centered_c1-soft", 3.476120e-08},
  };
  return table;
}
} // namespace

TEST(FilterLibrary, AllFortyFiveFitsAreEmbedded) {
  EXPECT_EQ(FilterLibrary::embeddedCount(), 45);
  for (FilterKind f : kAllFilters)
    for (PartitionKind p : kAllPartitions)
      for (Continuity c : kAllContinuities) {
        auto v = FilterLibrary::getAny(f, p, c);
        ASSERT_TRUE(v) << v.error().message;
        EXPECT_EQ(v.value()->dims(), IVec3(6, 6, 6));
        EXPECT_EQ(v.value()->latticeOffset(), IVec3(-3, -3, -3));
        EXPECT_EQ(v.value()->partitionKind(), p);
        EXPECT_EQ(v.value()->continuity(), c);
      }
}

// RMS error of every fit, recomputed here on a 60³ midpoint grid, stays within 15% of the
// documented RMS (which used a 120³ grid; the two grids estimate the same integral).
TEST(FilterLibrary, RmsErrorStaysUnderTheDocumentedBound) {
  for (FilterKind f : kAllFilters)
    for (PartitionKind p : kAllPartitions)
      for (Continuity c : kAllContinuities) {
        const std::string n = FilterLibrary::name(f, p, c);
        auto v = FilterLibrary::getAny(f, p, c);
        ASSERT_TRUE(v);
        const FitError e = fitError(
            *v.value(), [f](const Eigen::Vector3d &x) { return kernelValue(f, x); }, 20);
        const double bound = 1.10 * std::sqrt(documentedMse().at(n));
        EXPECT_LE(std::sqrt(e.mse), bound) << n;
      }
}

// Independent check against the thesis: every C0 and c1-soft fit is within 3% of Table 5.1.
TEST(FilterLibrary, MatchesThesisTable51) {
  for (FilterKind f : kAllFilters)
    for (PartitionKind p : kAllPartitions)
      for (Continuity c : {Continuity::C0, Continuity::C1Soft}) {
        const double mse = documentedMse().at(FilterLibrary::name(f, p, c));
        const double thesis = *FilterLibrary::thesisTable51(f, p, c);
        EXPECT_NEAR(mse / thesis, 1.0, 0.03) << FilterLibrary::name(f, p, c);
      }
}

TEST(FilterLibrary, ExactC1IsUnusableExceptOnFaceCentered) {
  for (FilterKind f : kAllFilters) {
    for (PartitionKind p : {PartitionKind::Freudenthal, PartitionKind::FaceDivided}) {
      auto v = FilterLibrary::get(f, p, Continuity::C1);
      ASSERT_FALSE(v);
      EXPECT_NE(v.error().message.find("zero function"), std::string::npos) << v.error().message;
    }
    auto fc = FilterLibrary::get(f, PartitionKind::FaceCentered, Continuity::C1);
    ASSERT_TRUE(fc) << fc.error().message;
    EXPECT_LT(std::stod(fc.value()->metadata.at("c1_residual")), 1e-9);
  }
}

// `btvol fit` regenerates the embedded files: a fresh fit equals the embedded one.
TEST(FilterLibrary, RefitReproducesTheEmbeddedWeights) {
  auto fresh = FilterLibrary::fit(FilterKind::BSpline, PartitionKind::Freudenthal, Continuity::C0);
  ASSERT_TRUE(fresh);
  auto emb = FilterLibrary::getAny(FilterKind::BSpline, PartitionKind::Freudenthal, Continuity::C0);
  ASSERT_TRUE(emb);
  ASSERT_EQ(fresh->weightCount(), emb.value()->weightCount());
  double worst = 0.0;
  for (std::size_t s = 0; s < fresh->weightCount(); ++s)
    worst =
        std::max(worst, static_cast<double>(std::abs(fresh->weight(s) - emb.value()->weight(s))));
  EXPECT_LT(worst, 1e-6);
}

TEST(FilterLibrary, ExportedFilterProbesTheKernel) {
  auto v = FilterLibrary::get(FilterKind::Gauss07, PartitionKind::FaceCentered, Continuity::C0);
  ASSERT_TRUE(v);
  for (const Eigen::Vector3d x :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.5, -0.5, 1)})
    EXPECT_NEAR(v.value()->value(x), kernelValue(FilterKind::Gauss07, x), 1e-3);
}
