// The scan -> BT volume pipeline that btvol, the workstation and its batch mode share: its size
// estimate, precision policy, metadata and keys.
#include "scene/Pipeline.h"
#include "scene/IsoSpec.h"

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

namespace btv {

TEST(IsoSpec, ParsesValueColourAndOpacity) {
  auto a = parseIsoSpec("-500:skin:0.3");
  ASSERT_TRUE(a) << a.error().message;
  EXPECT_EQ(a->value, -500.0f);
  EXPECT_EQ(a->color, "skin");
  EXPECT_FLOAT_EQ(a->opacity, 0.3f);
  auto b = parseIsoSpec("1150");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->value, 1150.0f);
  EXPECT_TRUE(b->color.empty());
  EXPECT_EQ(b->opacity, 1.0f);
  auto c = parseIsoSpec("+2.5:#ff8000");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->value, 2.5f);
  EXPECT_EQ(c->color, "#ff8000");
}

TEST(IsoSpec, RefusesMalformedText) {
  for (const char *bad : {"", "abc", "5x", "5:", "5:skin:1.5", "5:skin:-0.1", "5:skin:0.5:9", "nan",
                          "inf", "5:skin:half"}) {
    auto s = parseIsoSpec(bad);
    EXPECT_FALSE(s) << bad;
    if (!s)
      EXPECT_NE(s.error().message.find(std::string("'") + bad + "'"), std::string::npos) << bad;
  }
}

TEST(IsoSpec, PresetColoursAreSkinAndBone) {
  EXPECT_EQ(presetColor("skin"), (std::array<std::uint8_t, 3>{242, 191, 158}));
  EXPECT_EQ(presetColor("bone"), (std::array<std::uint8_t, 3>{242, 235, 214}));
  EXPECT_FALSE(presetColor("red"));
}

TEST(IsoSpec, ColoursOfBothCommandLines) {
  using Rgb = std::array<std::uint8_t, 3>;
  EXPECT_EQ(parseColor("skin"), (Rgb{242, 191, 158}));
  EXPECT_EQ(parseColor("Red"), (Rgb{255, 0, 0}));
  EXPECT_EQ(parseColor("steelblue"), (Rgb{70, 130, 180}));
  EXPECT_EQ(parseColor("#3366ff"), (Rgb{0x33, 0x66, 0xff}));
  EXPECT_EQ(parseColor("#36F"), (Rgb{0x33, 0x66, 0xff}));
  for (const char *bad : {"", "#", "#12345", "#gggggg", "reddish", "#1234567"})
    EXPECT_FALSE(parseColor(bad)) << bad;
}

} // namespace btv
