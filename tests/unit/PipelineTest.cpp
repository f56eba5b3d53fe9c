// The scan -> BT volume pipeline that btvol, the workstation and its batch mode share: its size
// estimate, precision policy, metadata and keys.
#include "scene/Pipeline.h"
#include "scene/IsoSpec.h"

#include "filters/FilterLibrary.h"
#include "io/Synthetic.h"

#include "core/Bricks.h"
#include "core/Convolve.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>

#if defined(__linux__)
#include <sys/mman.h>
#endif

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

// The bytes of the volume's weights that the system has handed pages for, whether they were
// written or only read (mincore; the weights lie on page-aligned pages of their own). Unlike the
// process's resident size it depends neither on the allocator nor on how the kernel counts a
// read of an untouched page. nullopt where mincore is not available.
std::optional<std::uint64_t> residentWeightBytes(const BTVolume &v) {
#if defined(__linux__)
  const void *data = v.precision() == Precision::Float16
                         ? static_cast<const void *>(v.weights16().data())
                         : static_cast<const void *>(v.weights32().data());
  const std::size_t bytes = v.weightBytes();
  const std::size_t page = pageBytes();
  if (bytes < kPagedBlockBytes || reinterpret_cast<std::uintptr_t>(data) % page != 0)
    return std::nullopt;
  std::vector<unsigned char> in((bytes + page - 1) / page);
  if (mincore(const_cast<void *>(data), bytes, in.data()) != 0)
    return std::nullopt;
  std::uint64_t pages = 0;
  for (unsigned char c : in)
    pages += c & 1u;
  return pages * page;
#else
  (void)v;
  return std::nullopt;
#endif
}

double mib(std::uint64_t bytes) {
  return static_cast<double>(bytes) / 1048576.0;
}
} // namespace

// What the memory budget promises, measured independently of the system's memory accounting:
// an on-demand conversion hands out pages for exactly the weights of the bricks it converts, and
// these are what the budget counts (touchedWeightBytes); nothing else of the weights is written
// or read. An extension continues its earlier volume's weights and adds only its new bricks'
// pages; within a brick budget it evicts into weights of its own, within the same count; a
// budget that leaves no room is refused before any work, with the numbers.
TEST(Pipeline, OnDemandTouchesOnlyWhatTheBudgetCounts) {
  auto scan = makeSynthetic("sphere:112");
  ASSERT_TRUE(scan);
  for (const PrecisionPolicy precision : {PrecisionPolicy::Float32, PrecisionPolicy::Float16}) {
    SCOPED_TRACE(precision == PrecisionPolicy::Float32 ? "fp32" : "fp16");
    const FilterSpec spec{FilterKind::BSpline, PartitionKind::Freudenthal, Continuity::C0};
    Pipeline::Options o;
    o.precision = precision;
    const int bytesPerWeight = precision == PrecisionPolicy::Float32 ? 4 : 2;
    auto planA = Pipeline::planOnDemand(scan.value(), spec, {20.0f}, o, 0, 4);
    auto planB = Pipeline::planOnDemand(scan.value(), spec, {45.0f}, o, 0, 4);
    ASSERT_TRUE(planA && planB);
    auto filter = FilterLibrary::get(spec.filter, spec.partition, spec.continuity);
    ASSERT_TRUE(filter);
    const IVec3 brickDims = brickGrid(scan->dims - IVec3::Ones(), 4);
    ASSERT_EQ(filter.value()->partition().pointTypeCount(), 27);
    auto pagesOf = [&](const std::vector<std::uint8_t> &b) {
      return touchedWeightBytes(b, brickDims, 4, scan->dims, 27, bytesPerWeight);
    };
    const std::uint64_t pagesA = pagesOf(*planA->needed), pagesB = pagesOf(*planB->needed);
    std::vector<std::uint8_t> both = *planA->needed;
    for (std::size_t i = 0; i < both.size(); ++i)
      both[i] |= (*planB->needed)[i];

    auto a = Pipeline::convertOnDemand(scan.value(), spec, planA.value(), {20.0f}, o);
    ASSERT_TRUE(a) << a.error().message;
    EXPECT_EQ(a->coverage->evicted, 0u);
    EXPECT_EQ(a->coverage->residentBytes, pagesA);
    const auto residentA = residentWeightBytes(a.value());
    if (!residentA)
      GTEST_SKIP() << "the weights' pages cannot be counted here (mincore)";
    std::printf("%s: a's weights %.1f MiB resident, %.1f MiB counted\n",
                bytesPerWeight == 4 ? "fp32" : "fp16", mib(*residentA), mib(pagesA));
    // Exactly the counted pages: none beyond them (the budget holds), none short of them (the
    // count is not an overestimate that hides a page touched elsewhere).
    EXPECT_EQ(*residentA, pagesA) << mib(*residentA) << " MiB resident, " << mib(pagesA)
                                  << " MiB counted";

    // The extension to b continues a's weights (they are shared, not copied): within a memory
    // budget that leaves room beside what the process holds (a included) for b's new pages
    // alone, it keeps every brick of a, writes only the new ones, and the weights' pages are
    // exactly a's and b's together. a's weights are not changed by it.
    if (precision == PrecisionPolicy::Float16)
      continue;
    ASSERT_GT(pagesOf(both) - pagesB, 4u << 20);
    // a's own bricks' weights, read by rows of its bricks only: a read of the other pages
    // would make them resident here.
    const auto ownWeights = [&](const BTVolume &v, const std::vector<std::uint8_t> &bricks) {
      std::vector<float> out;
      std::vector<std::pair<int, int>> segments;
      const IVec3 sd = v.storageDims();
      for (int z = 0; z < sd[2]; ++z)
        for (int y = 0; y < sd[1]; ++y) {
          brickRowSegments(bricks, brickDims, 4, sd[0], y, z, segments);
          const std::size_t base = v.slot(IVec3(0, y, z), 0);
          for (const auto &[x0, x1] : segments)
            out.insert(out.end(),
                       v.weights32().begin() + static_cast<std::ptrdiff_t>(base + x0 * 27u),
                       v.weights32().begin() + static_cast<std::ptrdiff_t>(base + x1 * 27u));
        }
      return out;
    };
    const std::vector<float> aBefore = ownWeights(a.value(), *planA->needed);
    {
      Pipeline::Options tight = o;
      returnFreedMemory();
      const std::uint64_t held = residentMemoryBytes();
      const std::uint64_t buffers = convolutionBufferBytes(scan->dims, *filter.value());
      const std::uint64_t added = pagesOf(both) - pagesA;
      // 8 MiB beside them for what the process allocates meanwhile (as in the peak test).
      tight.memoryBudgetBytes = held + buffers + added + (8u << 20);
      auto b = Pipeline::convertOnDemand(scan.value(), spec, planB.value(), {45.0f}, tight, {},
                                         &a.value());
      ASSERT_TRUE(b) << b.error().message;
      EXPECT_TRUE(b->sharesWeightsWith(a.value()));
      EXPECT_EQ(b->coverage->evicted, 0u);
      EXPECT_TRUE(b->coverage->covers(20.0f) && b->coverage->covers(45.0f));
      const auto residentB = residentWeightBytes(b.value());
      ASSERT_TRUE(residentB);
      EXPECT_EQ(*residentB, pagesOf(both)) << mib(*residentB) << " MiB resident";
      EXPECT_EQ(b->coverage->residentBytes, pagesOf(both));
      std::printf("b continues a's weights: %.1f MiB resident (a's %.1f and %.1f new)\n",
                  mib(*residentB), mib(pagesA), mib(added));
    }
    EXPECT_TRUE(ownWeights(a.value(), *planA->needed) == aBefore)
        << "the extension changed the earlier volume's bricks";

    // The extension to b within a brick budget of b's pages and half of what a and b would take
    // together beyond b alone: it must drop some of a's bricks (into weights of its own), and
    // what it keeps and adds stays within that budget.
    {
      const std::uint64_t room = pagesB + (pagesOf(both) - pagesB) / 2;
      Pipeline::Options tight = o;
      tight.brickBudgetBytes = room;
      auto b = Pipeline::convertOnDemand(scan.value(), spec, planB.value(), {45.0f}, tight, {},
                                         &a.value());
      ASSERT_TRUE(b) << b.error().message;
      EXPECT_FALSE(b->sharesWeightsWith(a.value()));
      EXPECT_GT(b->coverage->evicted, 0u);
      EXPECT_TRUE(b->coverage->covers(45.0f));
      const auto residentB = residentWeightBytes(b.value());
      ASSERT_TRUE(residentB);
      EXPECT_EQ(*residentB, b->coverage->residentBytes);
      EXPECT_LE(*residentB, room) << mib(*residentB) << " MiB resident, room " << mib(room);
      std::printf("a: %.1f MiB of weights resident (%.1f counted); b beside a: %.1f MiB (room "
                  "%.1f), %zu bricks evicted\n",
                  mib(*residentA), mib(pagesA), mib(*residentB), mib(room), b->coverage->evicted);
    }
  }
  {
    // No room beside what is held: refused, naming the budget. The budget is half of what the
    // process holds, not all of it: what the allocator gives back to the system between the
    // reading and the conversion's own (earlier tests in the process leave freed memory) would
    // otherwise leave room.
    const FilterSpec spec{FilterKind::BSpline, PartitionKind::Freudenthal, Continuity::C0};
    Pipeline::Options o;
    auto planA = Pipeline::planOnDemand(scan.value(), spec, {20.0f}, o, 0, 4);
    ASSERT_TRUE(planA);
    Pipeline::Options none = o;
    none.memoryBudgetBytes = residentMemoryBytes() / 2;
    auto refused = Pipeline::convertOnDemand(scan.value(), spec, planA.value(), {20.0f}, none);
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().message.find("memory budget"), std::string::npos)
        << refused.error().message;
    EXPECT_NE(refused.error().message.find("MiB"), std::string::npos);
  }
}

// The process's peak memory during an on-demand conversion (VmHWM, reset before it), against
// the budget's figure for it: the convolution's buffers and the bricks' pages, above what the
// process held at the start. The process's resident size also counts what the allocator keeps
// and the threads' stacks, so this is a figure to agree with, not one to match: measured on a
// 2-core machine (kernel 6.18, 1, 2 and 8 threads) the peak was 19.4-19.5 MiB against a figure
// of 20.5 MiB. The margin, 8 MiB, leaves room for more threads' stacks and arenas and is under
// half the bricks' 17 MiB: a page per storage row read by mistake (50 MiB here) fails it.
TEST(Pipeline, OnDemandPeakAgreesWithTheBudgetsFigure) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "under AddressSanitizer freed memory stays in its quarantine and the shadow "
                  "memory grows with every allocation: the process's resident size does not "
                  "measure what the conversion holds (the Release build runs this test)";
#endif
  if (!resetPeak() || peakResident() == 0)
    GTEST_SKIP() << "this system does not let a process reset and read its peak memory "
                    "(/proc/self/clear_refs, VmHWM)";
  auto scan = makeSynthetic("sphere:112");
  ASSERT_TRUE(scan);
  const FilterSpec spec{FilterKind::BSpline, PartitionKind::Freudenthal, Continuity::C0};
  Pipeline::Options o;
  o.precision = PrecisionPolicy::Float32;
  auto plan = Pipeline::planOnDemand(scan.value(), spec, {20.0f}, o, 0, 4);
  ASSERT_TRUE(plan);
  auto filter = FilterLibrary::get(spec.filter, spec.partition, spec.continuity);
  ASSERT_TRUE(filter);
  const std::uint64_t buffers = convolutionBufferBytes(scan->dims, *filter.value());
  const IVec3 brickDims = brickGrid(scan->dims - IVec3::Ones(), 4);
  const std::uint64_t pages = touchedWeightBytes(*plan->needed, brickDims, 4, scan->dims, 27, 4);
  constexpr std::uint64_t kMargin = 8u << 20;
  returnFreedMemory();
  const std::uint64_t start = residentMemoryBytes();
  resetPeak();
  auto a = Pipeline::convertOnDemand(scan.value(), spec, plan.value(), {20.0f}, o);
  ASSERT_TRUE(a) << a.error().message;
  const std::uint64_t figure = buffers + pages;
  const std::uint64_t peak = peakResident() - std::min(peakResident(), start);
  std::printf("peak %.1f MiB above the start; the budget's figure %.1f MiB (bricks %.1f, "
              "buffers %.1f)\n",
              mib(peak), mib(figure), mib(pages), mib(buffers));
  EXPECT_LE(peak, figure + kMargin);
  EXPECT_GE(peak, pages); // the bricks' weights were written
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
  EXPECT_EQ(presetColor("skin"), (std::array<std::uint8_t, 3>{235, 156, 125}));
  EXPECT_EQ(presetColor("bone"), (std::array<std::uint8_t, 3>{242, 238, 223}));
  EXPECT_FALSE(presetColor("red"));
}

TEST(IsoSpec, ColoursOfBothCommandLines) {
  using Rgb = std::array<std::uint8_t, 3>;
  EXPECT_EQ(parseColor("skin"), (Rgb{235, 156, 125}));
  EXPECT_EQ(parseColor("Red"), (Rgb{255, 0, 0}));
  EXPECT_EQ(parseColor("steelblue"), (Rgb{70, 130, 180}));
  EXPECT_EQ(parseColor("#3366ff"), (Rgb{0x33, 0x66, 0xff}));
  EXPECT_EQ(parseColor("#36F"), (Rgb{0x33, 0x66, 0xff}));
  for (const char *bad : {"", "#", "#12345", "#gggggg", "reddish", "#1234567"})
    EXPECT_FALSE(parseColor(bad)) << bad;
}

} // namespace btv
