// Tests of the synthetic signals.
#include "ReaderTestSupport.h"

namespace btv {
namespace {

using namespace test;

double marschnerLobb(double x, double y, double z) {
  const double pi = std::numbers::pi;
  const double fM = 6.0;
  const double alpha = 0.25;
  const double r = std::sqrt(x * x + y * y);
  return (1.0 - std::sin(pi * z / 2.0) +
          alpha * (1.0 + std::cos(2.0 * pi * fM * std::cos(pi * r / 2.0)))) /
         (2.0 * (1.0 + alpha));
}

TEST(Synthetic, SpecsAreRecognised) {
  EXPECT_TRUE(isSyntheticSpec("ml:41"));
  EXPECT_TRUE(isSyntheticSpec("sphere:64"));
  EXPECT_TRUE(isSyntheticSpec("ml:abc"));
  EXPECT_FALSE(isSyntheticSpec("ml"));
  EXPECT_TRUE(isSyntheticSpec("ml:")); // recognised, so that its bad size is reported
  EXPECT_FALSE(isSyntheticSpec("mlx:3"));
  EXPECT_FALSE(isSyntheticSpec("head.nrrd"));
  EXPECT_FALSE(isSyntheticSpec("C:/scans/head.nrrd"));
  EXPECT_FALSE(isSyntheticSpec(""));
}

TEST(Synthetic, MarschnerLobbValues) {
  Result<ScalarVolume> r = makeSynthetic("ml:41");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(41, 41, 41));
  EXPECT_EQ(r->source, "ml:41");
  EXPECT_EQ(r->metadata["modality"], "synthetic");
  EXPECT_DOUBLE_EQ(r->placement.spacing[0], 0.05);
  EXPECT_EQ(r->placement.spacing, Eigen::Vector3d::Constant(2.0 / 40));
  EXPECT_EQ(r->placement.origin, Eigen::Vector3d::Constant(-1));
  EXPECT_EQ(r->placement.direction, Eigen::Matrix3d::Identity());
  const int points[][3] = {{0, 0, 0},   {40, 40, 40}, {20, 20, 20},
                           {3, 17, 29}, {40, 0, 11},  {25, 31, 8}};
  for (const auto &p : points) {
    const auto coord = [](int i) { return -1.0 + 2.0 * i / 40; };
    SCOPED_TRACE(::testing::Message() << p[0] << "," << p[1] << "," << p[2]);
    EXPECT_NEAR(r->at(p[0], p[1], p[2]), marschnerLobb(coord(p[0]), coord(p[1]), coord(p[2])),
                1e-6);
  }
  // At the centre r = 0 and z = 0: (1 - 0 + 0.25 * (1 + cos(12 pi))) / 2.5 = 0.6.
  EXPECT_NEAR(r->at(20, 20, 20), 0.6, 1e-7);
  // The lattice point (i,j,k) sits at x_i = -1 + 2i/40 in patient space.
  EXPECT_TRUE(r->placement.toPatient({40, 0, 20}).isApprox(Eigen::Vector3d(1, -1, 0)));
  const auto [lo, hi] = std::minmax_element(r->data.begin(), r->data.end());
  EXPECT_GE(*lo, 0.0f);
  EXPECT_LE(*hi, 1.0f);
}

TEST(Synthetic, SphereDistances) {
  Result<ScalarVolume> r = makeSynthetic("sphere:5");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(5, 5, 5));
  EXPECT_EQ(r->at(2, 2, 2), 0.0f);
  EXPECT_EQ(r->at(0, 2, 2), 2.0f);
  EXPECT_EQ(r->at(2, 4, 2), 2.0f);
  EXPECT_FLOAT_EQ(r->at(0, 0, 0), static_cast<float>(std::sqrt(12.0)));
  EXPECT_EQ(r->placement, Placement{});
  EXPECT_EQ(r->metadata["modality"], "synthetic");
  EXPECT_EQ(r->source, "sphere:5");

  r = makeSynthetic("sphere:4"); // centre 1.5
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_FLOAT_EQ(r->at(0, 0, 0), static_cast<float>(std::sqrt(3 * 2.25)));
  EXPECT_FLOAT_EQ(r->at(1, 2, 1), static_cast<float>(std::sqrt(0.75)));
  EXPECT_FLOAT_EQ(r->at(3, 3, 3), r->at(0, 0, 0));
}

TEST(Synthetic, BadSpecsGiveClearErrors) {
  for (const char *spec :
       {"ml:abc", "ml:1", "ml:1025", "ml:", "ml:-3", "sphere:0", "ml:99999999", "sphere:4.5"}) {
    SCOPED_TRACE(spec);
    expectError(makeSynthetic(spec), "synthetic signal '" + std::string(spec) + "': ",
                "size must be a whole number from 2 to 1024");
  }
  for (const char *spec : {"foo:3", "ml", "", "cube:8"}) {
    SCOPED_TRACE(spec);
    Result<ScalarVolume> r = makeSynthetic(spec);
    expectError(r, "synthetic signal '" + std::string(spec) + "': ", "unknown signal");
    if (!r) {
      EXPECT_NE(r.error().message.find("ml:N"), std::string::npos);
      EXPECT_NE(r.error().message.find("sphere:N"), std::string::npos);
    }
  }
}

TEST(Synthetic, ReportsProgressAndHonoursCancel) {
  auto runs = test::runWithProgressThenCancel(
      [](const ProgressSink &s) { return makeSynthetic("ml:16", s); }, 16);
  expectError(runs.cancelled, "synthetic signal 'ml:16': ", "cancelled");
  CancelToken token;
  token.cancel();
  expectError(makeSynthetic("sphere:16", ProgressSink{nullptr, &token}),
              "synthetic signal 'sphere:16': ", "cancelled");
}

} // namespace
} // namespace btv
