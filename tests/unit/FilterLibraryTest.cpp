#include "filters/FilterLibrary.h"

#include "core/Kernels.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace btv;

namespace {
// Documented MSE of each fit (docs/filters.md, 120³ midpoint grid over the 6³ support).
const std::map<std::string, double> &documentedMse() {
  static const std::map<std::string, double> table = {
    {"bspline_freudenthal_c0", 1.441e-07},
    {"bspline_freudenthal_c1", 5.100e-04},
    {"bspline_freudenthal_c1-soft", 3.215e-05},
    {"bspline_face-divided_c0", 1.995e-08},
    {"bspline_face-divided_c1", 5.100e-04},
    {"bspline_face-divided_c1-soft", 8.638e-06},
    {"bspline_face-centered_c0", 1.998e-09},
    {"bspline_face-centered_c1", 1.401e-06},
    {"bspline_face-centered_c1-soft", 2.078e-07},
    {"catmull-rom_freudenthal_c0", 7.663e-06},
    {"catmull-rom_freudenthal_c1", 2.500e-03},
    {"catmull-rom_freudenthal_c1-soft", 6.527e-04},
    {"catmull-rom_face-divided_c0", 1.259e-06},
    {"catmull-rom_face-divided_c1", 2.500e-03},
    {"catmull-rom_face-divided_c1-soft", 2.860e-04},
    {"catmull-rom_face-centered_c0", 6.305e-08},
    {"catmull-rom_face-centered_c1", 1.521e-04},
    {"catmull-rom_face-centered_c1-soft", 2.279e-05},
    {"gauss0.5_freudenthal_c0", 1.264e-06},
    {"gauss0.5_freudenthal_c1", 8.314e-04},
    {"gauss0.5_freudenthal_c1-soft", 1.179e-04},
    {"gauss0.5_face-divided_c0", 2.175e-07},
    {"gauss0.5_face-divided_c1", 8.314e-04},
    {"gauss0.5_face-divided_c1-soft", 4.599e-05},
    {"gauss0.5_face-centered_c0", 1.315e-08},
    {"gauss0.5_face-centered_c1", 1.798e-05},
    {"gauss0.5_face-centered_c1-soft", 3.048e-06},
    {"gauss0.6_freudenthal_c0", 1.766e-07},
    {"gauss0.6_freudenthal_c1", 4.811e-04},
    {"gauss0.6_freudenthal_c1-soft", 3.117e-05},
    {"gauss0.6_face-divided_c0", 2.651e-08},
    {"gauss0.6_face-divided_c1", 4.811e-04},
    {"gauss0.6_face-divided_c1-soft", 9.011e-06},
    {"gauss0.6_face-centered_c0", 2.407e-09},
    {"gauss0.6_face-centered_c1", 1.697e-06},
    {"gauss0.6_face-centered_c1-soft", 2.638e-07},
    {"gauss0.7_freudenthal_c0", 3.405e-08},
    {"gauss0.7_freudenthal_c1", 3.030e-04},
    {"gauss0.7_freudenthal_c1-soft", 8.417e-06},
    {"gauss0.7_face-divided_c0", 5.008e-09},
    {"gauss0.7_face-divided_c1", 3.030e-04},
    {"gauss0.7_face-divided_c1-soft", 1.801e-06},
    {"gauss0.7_face-centered_c0", 6.337e-10},
    {"gauss0.7_face-centered_c1", 1.549e-07},
    {"gauss0.7_face-centered_c1-soft", 3.475e-08},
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
        const FitError e = fitError(*v.value(), [f](const Eigen::Vector3d &x) { return kernelValue(f, x); }, 10);
        const double bound = 1.15 * std::sqrt(documentedMse().at(n));
        EXPECT_LE(std::sqrt(e.mse), bound) << n;
      }
}

// Independent check against the thesis: every C0 and c1-soft fit is within 5% of Table 5.1.
TEST(FilterLibrary, MatchesThesisTable51) {
  for (FilterKind f : kAllFilters)
    for (PartitionKind p : kAllPartitions)
      for (Continuity c : {Continuity::C0, Continuity::C1Soft}) {
        const double mse = documentedMse().at(FilterLibrary::name(f, p, c));
        const double thesis = *FilterLibrary::thesisTable51(f, p, c);
        EXPECT_NEAR(mse / thesis, 1.0, 0.05) << FilterLibrary::name(f, p, c);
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
    worst = std::max(worst, static_cast<double>(std::abs(fresh->weight(s) - emb.value()->weight(s))));
  EXPECT_LT(worst, 1e-6);
}

TEST(FilterLibrary, ExportedFilterProbesTheKernel) {
  auto v = FilterLibrary::get(FilterKind::Gauss07, PartitionKind::FaceCentered, Continuity::C0);
  ASSERT_TRUE(v);
  for (const Eigen::Vector3d x : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.5, -0.5, 1)})
    EXPECT_NEAR(v.value()->value(x), kernelValue(FilterKind::Gauss07, x), 1e-3);
}
