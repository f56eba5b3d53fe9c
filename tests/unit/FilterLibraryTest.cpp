#include "filters/FilterLibrary.h"

#include "core/Kernels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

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

// The error of an embedded fit against its kernel on a midpoint grid of `perVoxel` cells per
// voxel edge over the 6³ support, computed here (once per fit and grid).
const FitError &computedError(FilterKind f, PartitionKind p, Continuity c, int perVoxel) {
  static std::map<std::pair<std::string, int>, FitError> errors;
  const auto key = std::make_pair(FilterLibrary::name(f, p, c), perVoxel);
  auto it = errors.find(key);
  if (it == errors.end()) {
    auto v = FilterLibrary::getAny(f, p, c);
    EXPECT_TRUE(v) << key.first;
    const FitError e =
        v ? fitError(
                *v.value(), [f](const Eigen::Vector3d &x) { return kernelValue(f, x); }, perVoxel)
          : FitError{};
    it = errors.emplace(key, e).first;
  }
  return it->second;
}

// Every fit's RMS error, computed on a coarser grid than the documented one (120³ instead of
// 240³; both estimate the same integral), stays within 10% of the documented RMS.
TEST(FilterLibrary, RmsErrorStaysUnderTheDocumentedBound) {
  for (FilterKind f : kAllFilters)
    for (PartitionKind p : kAllPartitions)
      for (Continuity c : kAllContinuities) {
        const std::string n = FilterLibrary::name(f, p, c);
        const FitError &e = computedError(f, p, c, 20);
        EXPECT_EQ(e.gridPerVoxel, 20) << n;
        EXPECT_LE(std::sqrt(e.mse), 1.10 * std::sqrt(documentedMse().at(n))) << n;
      }
}

// Against the thesis: the MSE of every C0 and c1-soft fit (the thesis's C1 column is the soft
// one), computed on the documented 240³ grid, is the documented figure and within 3% of Table
// 5.1, so the fits are as good as the thesis's.
TEST(FilterLibrary, ComputedErrorsMatchThesisTable51) {
  double worst = 0.0;
  for (FilterKind f : kAllFilters)
    for (PartitionKind p : kAllPartitions)
      for (Continuity c : {Continuity::C0, Continuity::C1Soft}) {
        const std::string n = FilterLibrary::name(f, p, c);
        const double mse = computedError(f, p, c, 40).mse;
        EXPECT_NEAR(mse / documentedMse().at(n), 1.0, 1e-4) << n << ": computed " << mse;
        const std::optional<double> thesis = FilterLibrary::thesisTable51(f, p, c);
        ASSERT_TRUE(thesis) << n;
        worst = std::max(worst, std::abs(mse / *thesis - 1.0));
        EXPECT_NEAR(mse / *thesis, 1.0, 0.03)
            << n << ": computed " << mse << ", thesis " << *thesis;
      }
  std::printf("computed MSE against Table 5.1: at most %.1f%% apart\n", 100.0 * worst);
}

// The table above is the one docs/filters.md publishes: every fit's row, the same MSE.
TEST(FilterLibrary, DocumentedTableIsTheDocs) {
  std::ifstream in(std::string(BTV_SOURCE_DIR) + "/docs/filters.md");
  ASSERT_TRUE(in) << "docs/filters.md";
  std::map<std::string, double> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, '|');) {
      const auto b = cell.find_first_not_of(' '), e = cell.find_last_not_of(' ');
      cells.push_back(b == std::string::npos ? std::string() : cell.substr(b, e - b + 1));
    }
    // "| filter | partition | continuity | MSE | ...": cells[0] is what precedes the first bar.
    if (cells.size() > 4 && cells[0].empty() && !cells[4].empty() &&
        std::isdigit(static_cast<unsigned char>(cells[4][0])) &&
        cells[4].find("e-") != std::string::npos)
      rows[cells[1] + "_" + cells[2] + "_" + cells[3]] = std::stod(cells[4]);
  }
  EXPECT_EQ(rows.size(), documentedMse().size());
  for (const auto &[name, mse] : documentedMse()) {
    ASSERT_EQ(rows.count(name), 1u) << name << " has no row in docs/filters.md";
    EXPECT_DOUBLE_EQ(rows.at(name), mse) << name;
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
