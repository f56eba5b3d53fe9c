// Crops: the region grammar, the samples and the placement they keep, and loading with a crop.
#include "core/Region.h"
#include "io/LoadScan.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace btv {
namespace {

ScalarVolume ramp(const Eigen::Vector3i &dims) {
  ScalarVolume v;
  v.dims = dims;
  v.source = "ramp";
  v.data.resize(v.sampleCount());
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
        v.data[v.index(i, j, k)] = static_cast<float>(i + 100 * j + 10000 * k);
  v.placement.spacing = {0.7, 0.8, 2.5};
  v.placement.direction = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  v.placement.origin = {-120.0, 40.0, 7.0};
  v.metadata["modality"] = "CT";
  return v;
}

TEST(Region, ParsesAndPrintsInclusiveRanges) {
  auto r = Region::parse("4:10,0:5,2:3");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->lo, Eigen::Vector3i(4, 0, 2));
  EXPECT_EQ(r->hi, Eigen::Vector3i(10, 5, 3));
  EXPECT_EQ(r->dims(), Eigen::Vector3i(7, 6, 2));
  EXPECT_EQ(r->text(), "4:10,0:5,2:3");
  auto open = Region::parse("3:,:,:9");
  ASSERT_TRUE(open) << open.error().message;
  EXPECT_EQ(open->text(), "3:,0:,0:9");
  const Region closed = closedRegion(open.value(), {20, 30, 40});
  EXPECT_EQ(closed.hi, Eigen::Vector3i(19, 29, 9));
  EXPECT_TRUE(Region::whole({5, 6, 7}).isWhole({5, 6, 7}));
  EXPECT_FALSE(closed.isWhole({20, 30, 40}));
}

TEST(Region, RejectsMalformedRangesWithTheText) {
  for (const char *bad : {"", "1:2", "1:2,3:4", "1:2,3:4,5:6,7:8", "a:2,0:1,0:1", "5:2,0:1,0:1",
                          "1-2,0:1,0:1", "-1:2,0:1,0:1"}) {
    auto r = Region::parse(bad);
    ASSERT_FALSE(r) << bad;
    EXPECT_NE(r.error().message.find(std::string("\"") + bad + "\""), std::string::npos)
        << r.error().message;
  }
}

TEST(Region, CropKeepsTheSamplesWhereTheyWere) {
  const ScalarVolume scan = ramp({12, 9, 7});
  auto cut = cropScan(scan, Region{{3, 2, 1}, {10, 6, 5}});
  ASSERT_TRUE(cut) << cut.error().message;
  EXPECT_EQ(cut->dims, Eigen::Vector3i(8, 5, 5));
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 8; ++i) {
        ASSERT_EQ(cut->at(i, j, k), scan.at(i + 3, j + 2, k + 1));
        // The same sample sits at the same point of patient space.
        const Eigen::Vector3d a = cut->placement.toPatient(Eigen::Vector3d(i, j, k));
        const Eigen::Vector3d b = scan.placement.toPatient(Eigen::Vector3d(i + 3, j + 2, k + 1));
        ASSERT_LT((a - b).norm(), 1e-9);
      }
  EXPECT_EQ(cut->metadata.at("modality"), "CT");
  EXPECT_EQ(cut->metadata.at("crop"), "3:10,2:6,1:5");
  EXPECT_EQ(cut->placement.spacing, scan.placement.spacing);
  EXPECT_EQ(cut->placement.direction, scan.placement.direction);
}

TEST(Region, CropOutsideTheScanIsAnErrorNamingTheScan) {
  const ScalarVolume scan = ramp({6, 6, 6});
  for (const Region &r : {Region{{0, 0, 0}, {6, 5, 5}}, Region{{2, 0, 0}, {2, 5, 5}},
                          Region{{0, 0, -1}, {5, 5, 5}}}) {
    auto cut = cropScan(scan, r);
    ASSERT_FALSE(cut) << r.text();
    EXPECT_NE(cut.error().message.find("ramp"), std::string::npos) << cut.error().message;
    EXPECT_NE(cut.error().message.find(r.text()), std::string::npos) << cut.error().message;
  }
}

TEST(Region, LoadScanCropsWhatItReads) {
  auto whole = loadScan("ml:24");
  ASSERT_TRUE(whole) << whole.error().message;
  LoadOptions o;
  o.crop = Region::parse("2:,5:20,:11").value();
  auto cut = loadScan("ml:24", o);
  ASSERT_TRUE(cut) << cut.error().message;
  EXPECT_EQ(cut->dims, Eigen::Vector3i(whole->dims[0] - 2, 16, 12));
  EXPECT_EQ(cut->at(0, 0, 0), whole->at(2, 5, 0));
  EXPECT_EQ(cut->at(cut->dims[0] - 1, 15, 11), whole->at(whole->dims[0] - 1, 20, 11));
  o.crop = Region::parse("0:99,0:1,0:1").value();
  auto bad = loadScan("ml:24", o);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("beyond"), std::string::npos) << bad.error().message;
}

} // namespace
} // namespace btv
