// The scan -> BT volume pipeline that btvol, the workstation and its batch mode share: its size
// estimate, precision policy, metadata and keys.
#include "scene/Pipeline.h"
#include "scene/IsoSpec.h"

#include "filters/FilterLibrary.h"
#include "io/Synthetic.h"

#include "core/Bricks.h"
#include "core/Convolve.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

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

namespace {
// The process's peak resident memory since resetPeak(), in bytes (0 where Linux does not say).
std::uint64_t peakResident() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key)
    if (key == "VmHWM:") {
      std::uint64_t kb = 0;
      in >> kb;
      return kb * 1024;
    }
  return 0;
}
bool resetPeak() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  out.flush();
  return out.good();
}
} // namespace

TEST(Pipeline, OnDemandStaysWithinTheMemoryBudget) {
  // The process's peak memory (VmHWM, reset before each conversion) stays within the budget:
  // what it held at the start, the convolution's buffers and the bricks' pages. An extension
  // keeps its earlier volume alive beside the new one and evicts to fit; a budget that leaves no
  // room is refused before any work, with the numbers.
  auto scan = makeSynthetic("sphere:112");
  ASSERT_TRUE(scan);
  const FilterSpec spec{FilterKind::BSpline, PartitionKind::Freudenthal, Continuity::C0};
  Pipeline::Options o;
  o.precision = PrecisionPolicy::Float32;
  auto planA = Pipeline::planOnDemand(scan.value(), spec, {20.0f}, o, 0, 4);
  auto planB = Pipeline::planOnDemand(scan.value(), spec, {45.0f}, o, 0, 4);
  ASSERT_TRUE(planA && planB);
  auto filter = FilterLibrary::get(spec.filter, spec.partition, spec.continuity);
  ASSERT_TRUE(filter);
  const std::uint64_t buffers = convolutionBufferBytes(scan->dims, *filter.value());
  const IVec3 brickDims = brickGrid(scan->dims - IVec3::Ones(), 4);
  auto pagesOf = [&](const std::vector<std::uint8_t> &b) {
    return touchedWeightBytes(b, brickDims, 4, scan->dims, 27, 4);
  };
  ASSERT_EQ(filter.value()->partition().pointTypeCount(), 27);
  const std::uint64_t pagesA = pagesOf(*planA->needed), pagesB = pagesOf(*planB->needed);
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "under AddressSanitizer freed memory stays in its quarantine and the shadow "
                  "memory grows with every allocation: the process's resident size does not "
                  "measure what the conversion holds (the Release build runs this test)";
#endif
  if (!resetPeak() || peakResident() == 0)
    GTEST_SKIP() << "this system does not let a process reset and read its peak memory "
                    "(/proc/self/clear_refs, VmHWM)";
  constexpr std::uint64_t kSlack = 16u << 20; // the allocator's and the threads' own
  returnFreedMemory();
  const std::uint64_t start = residentMemoryBytes();
  // The extension to b holds a beside it: room for a, and halfway between b's pages and those
  // of a and b together, so that it must drop some of a's bricks.
  std::vector<std::uint8_t> both = *planA->needed;
  for (std::size_t i = 0; i < both.size(); ++i)
    both[i] |= (*planB->needed)[i];
  const std::uint64_t pagesBoth = pagesOf(both);
  ASSERT_GT(pagesBoth, pagesB);
  o.memoryBudgetBytes = start + buffers + pagesA + (pagesB + pagesBoth) / 2;
  resetPeak();
  auto a = Pipeline::convertOnDemand(scan.value(), spec, planA.value(), {20.0f}, o);
  ASSERT_TRUE(a) << a.error().message;
  EXPECT_EQ(a->coverage->evicted, 0u);
  // Tighter than the budget: what a alone should take, its bricks' pages and the buffers.
  EXPECT_LE(peakResident(), start + buffers + pagesA + kSlack);
  std::printf("a: peak %.1f MiB above the start, budget %.1f MiB; bricks %.1f MiB\n",
              static_cast<double>(peakResident() - start) / 1048576.0,
              static_cast<double>(o.memoryBudgetBytes - start) / 1048576.0,
              static_cast<double>(a->coverage->residentBytes) / 1048576.0);
  resetPeak();
  auto b = Pipeline::convertOnDemand(scan.value(), spec, planB.value(), {45.0f}, o, {}, &a.value());
  ASSERT_TRUE(b) << b.error().message;
  EXPECT_GT(b->coverage->evicted, 0u);
  EXPECT_TRUE(b->coverage->covers(45.0f));
  EXPECT_LE(peakResident(), o.memoryBudgetBytes + kSlack);
  std::printf("b beside a: peak %.1f MiB above the start, budget %.1f MiB; evicted %zu bricks\n",
              static_cast<double>(peakResident() - start) / 1048576.0,
              static_cast<double>(o.memoryBudgetBytes - start) / 1048576.0, b->coverage->evicted);
  // No room beside what is held: refused, naming the budget.
  Pipeline::Options none = o;
  none.memoryBudgetBytes = residentMemoryBytes();
  auto refused = Pipeline::convertOnDemand(scan.value(), spec, planA.value(), {20.0f}, none);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("memory budget"), std::string::npos)
      << refused.error().message;
  EXPECT_NE(refused.error().message.find("MiB"), std::string::npos);
}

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
