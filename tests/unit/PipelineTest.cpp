// The scan -> BT volume pipeline that btvol, the workstation and its batch mode share: its size
// estimate, precision policy, metadata and keys.
#include "scene/Pipeline.h"

#include "filters/FilterLibrary.h"
#include "io/Synthetic.h"

#include <gtest/gtest.h>

namespace btv {
namespace {

TEST(Pipeline, WeightBytesAreKnownBeforeConverting) {
  auto scan = makeSynthetic("sphere:12");
  ASSERT_TRUE(scan) << scan.error().message;
  for (PartitionKind p : kAllPartitions)
    for (PrecisionPolicy policy : {PrecisionPolicy::Float32, PrecisionPolicy::Float16}) {
      const FilterSpec spec{FilterKind::CatmullRom, p, Continuity::C0};
      Pipeline::Options o;
      o.precision = policy;
      auto vol = Pipeline::convert(scan.value(), spec, o);
      ASSERT_TRUE(vol) << vol.error().message;
      auto filter = FilterLibrary::get(spec.filter, spec.partition, spec.continuity);
      ASSERT_TRUE(filter);
      EXPECT_EQ(Pipeline::weightBytes(scan->dims, *filter.value(), vol->precision()),
                vol->weightBytes())
          << spec.id();
      EXPECT_EQ(vol->precision(),
                policy == PrecisionPolicy::Float16 ? Precision::Float16 : Precision::Float32);
    }
}

TEST(Pipeline, AutoPrecisionHalvesLargeVolumes) {
  EXPECT_EQ(Pipeline::precisionFor(Pipeline::kFp32LimitBytes, PrecisionPolicy::Auto),
            Precision::Float32);
  EXPECT_EQ(Pipeline::precisionFor(Pipeline::kFp32LimitBytes + 1, PrecisionPolicy::Auto),
            Precision::Float16);
  EXPECT_EQ(Pipeline::precisionFor(1, PrecisionPolicy::Float16), Precision::Float16);
  EXPECT_EQ(Pipeline::precisionFor(Pipeline::kFp32LimitBytes * 4, PrecisionPolicy::Float32),
            Precision::Float32);
}

TEST(Pipeline, TheScansMetadataTravelsWithTheVolume) {
  auto scan = makeSynthetic("sphere:10");
  ASSERT_TRUE(scan);
  scan->metadata["modality"] = "CT";
  scan->metadata["units"] = "HU";
  scan->metadata["empty"] = "";
  Pipeline::Options o;
  o.source = "/data/head";
  auto vol = Pipeline::convert(scan.value(), FilterSpec{FilterKind::Gauss06}, o);
  ASSERT_TRUE(vol) << vol.error().message;
  EXPECT_EQ(vol->metadata.at("modality"), "CT");
  EXPECT_EQ(vol->metadata.at("units"), "HU");
  EXPECT_EQ(vol->metadata.count("empty"), 0u);
  EXPECT_EQ(vol->metadata.at("filter"), "gauss0.6");
  EXPECT_EQ(vol->metadata.at("source"), "/data/head");
}

TEST(Pipeline, AnUnusableFitIsRefusedByName) {
  auto scan = makeSynthetic("sphere:8");
  ASSERT_TRUE(scan);
  // Exact C1 exists only on the face-centred partition.
  auto vol = Pipeline::convert(
      scan.value(), FilterSpec{FilterKind::BSpline, PartitionKind::Freudenthal, Continuity::C1},
      {});
  ASSERT_FALSE(vol);
  EXPECT_FALSE(vol.error().message.empty());
}

TEST(Pipeline, KeysNameTheSourceAndTheWholeSpec) {
  const FilterSpec a{FilterKind::BSpline, PartitionKind::FaceCentered, Continuity::C0};
  FilterSpec b = a;
  b.continuity = Continuity::C1Soft;
  EXPECT_EQ(a.id(), "bspline:face-centered:c0");
  EXPECT_NE(Pipeline::cacheKey("scan", a), Pipeline::cacheKey("scan", b));
  EXPECT_NE(Pipeline::cacheKey("scan", a), Pipeline::cacheKey("other", a));
  EXPECT_EQ(Pipeline::cacheKey("scan", a), Pipeline::cacheKey("scan", a));
}

} // namespace
} // namespace btv
