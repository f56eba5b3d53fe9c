// The one planner (btv::Planner) that btvol render, the workstation's batch mode and its
// converter decide a conversion with: per backend, within the GPU's and the memory's budgets.
#include "scene/Planner.h"

#include "core/Convolve.h"
#include "io/Synthetic.h"

#include <gtest/gtest.h>

namespace btv {
namespace {

constexpr FilterSpec kFaceCentred{FilterKind::BSpline, PartitionKind::FaceCentered, Continuity::C0};

ScalarVolume sphere(int n) {
  auto scan = makeSynthetic("sphere:" + std::to_string(n));
  EXPECT_TRUE(scan) << scan.error().message;
  return std::move(scan).value();
}

/// A sphere of a third of the scan's size (the samples are the distance from the centre).
std::vector<float> isovalues(const ScalarVolume &scan) {
  return {static_cast<float>(scan.dims[0]) / 3.0f};
}

PlanRequest asking(const FilterSpec &spec, const ScalarVolume &scan) {
  PlanRequest q;
  q.asked = spec;
  q.isovalues = isovalues(scan);
  return q;
}

FilterSpec withPartition(FilterSpec s, PartitionKind p) {
  s.partition = p;
  return s;
}

TEST(Planner, GpuTakesACoarserPartitionWholeBeforeOnDemand) {
  const ScalarVolume scan = sphere(48);
  PlanBudget b;
  const FilterSpec faceDivided = withPartition(kFaceCentred, PartitionKind::FaceDivided);
  b.gpuBytes = Planner::whole(scan.dims, faceDivided, b).weightBytes * 21 / 20;
  const ConversionPlan p = Planner::plan(scan, asking(kFaceCentred, scan), b);
  ASSERT_TRUE(p.possible()) << Planner::describe(p);
  EXPECT_EQ(p.outcome, PlanOutcome::Coarser);
  EXPECT_EQ(p.chosen.spec, faceDivided);
  EXPECT_FALSE(p.onDemand());
  ASSERT_EQ(p.weighed.size(), 2u);
  EXPECT_FALSE(p.weighed[0].fitsGpu);
  // The reasons name what was passed over, with the numbers.
  const std::string why = Planner::describe(p);
  EXPECT_NE(why.find("face-centered (c0) whole needs"), std::string::npos) << why;
  EXPECT_NE(why.find(Planner::mib(b.gpuBytes)), std::string::npos) << why;
  EXPECT_NE(why.find("converting bspline, face-divided (c0) whole"), std::string::npos) << why;
}

TEST(Planner, TheCpuBackendKeepsTheAskedPartition) {
  // The same budget on the CPU ray caster: no GPU bound, so the asked partition converts.
  const ScalarVolume scan = sphere(48);
  PlanBudget b;
  b.backend = RenderBackend::Cpu;
  b.gpuBytes = 1024; // not a bound here
  const ConversionPlan p = Planner::plan(scan, asking(kFaceCentred, scan), b);
  ASSERT_TRUE(p.possible()) << Planner::describe(p);
  EXPECT_EQ(p.outcome, PlanOutcome::AsAsked);
  EXPECT_EQ(p.chosen.spec, kFaceCentred);
  EXPECT_EQ(p.weighed.size(), 1u);
}

TEST(Planner, NothingWholeFitsTheGpuConvertsOnDemand) {
  const ScalarVolume scan = sphere(80);
  PlanRequest q = asking(kFaceCentred, scan);
  q.brickSize = 2;
  PlanBudget b;
  // A GPU that holds the asked partition's active set but no whole conversion.
  PlanRequest onDemand = q;
  onDemand.mode = PlanMode::OnDemand;
  const std::uint64_t active = Planner::plan(scan, onDemand, b).chosen.weightBytes;
  b.gpuBytes = active + active / 20;
  const FilterSpec freudenthal = withPartition(kFaceCentred, PartitionKind::Freudenthal);
  ASSERT_LT(b.gpuBytes, Planner::whole(scan.dims, freudenthal, b).weightBytes);
  const ConversionPlan p = Planner::plan(scan, q, b);
  ASSERT_TRUE(p.possible()) << Planner::describe(p);
  EXPECT_EQ(p.outcome, PlanOutcome::AskedOnDemand) << Planner::describe(p);
  ASSERT_TRUE(p.bricks.has_value());
  EXPECT_GT(p.chosen.neededBricks, 0u);
  EXPECT_LT(p.chosen.neededBricks, p.chosen.totalBricks);
  EXPECT_LE(p.chosen.weightBytes, b.gpuBytes);
  // Every whole conversion was weighed first, on the GPU.
  ASSERT_EQ(p.weighed.size(), 4u);
  for (int i = 0; i < 3; ++i)
    EXPECT_FALSE(p.weighed[static_cast<std::size_t>(i)].onDemand);
}

TEST(Planner, ANamedPartitionIsKeptOrRefusedWithTheNumbers) {
  const ScalarVolume scan = sphere(32);
  PlanBudget b;
  b.gpuBytes = 64 << 10; // nothing fits, whole or on demand
  PlanRequest q = asking(kFaceCentred, scan);
  q.adapt = false;
  const ConversionPlan p = Planner::plan(scan, q, b);
  EXPECT_FALSE(p.possible());
  ASSERT_EQ(p.weighed.size(), 2u); // the asked partition alone, whole and on demand
  for (const PlanOption &o : p.weighed)
    EXPECT_EQ(o.spec, kFaceCentred);
  const std::string why = Planner::describe(p);
  EXPECT_NE(why.find("nothing fits"), std::string::npos) << why;
  EXPECT_NE(why.find("which holds 1 MiB"), std::string::npos) << why; // 64 KiB, rounded up
}

TEST(Planner, OnTheCpuALargeWholeConversionIsDoneOnDemand) {
  // Above the CPU backend's whole-conversion size the asked partition converts on demand (the
  // same image, converted faster); --dense (PlanMode::Whole) still converts it whole.
  const ScalarVolume scan = sphere(48);
  PlanBudget b;
  b.backend = RenderBackend::Cpu;
  b.cpuWholeBytes = Planner::whole(scan.dims, kFaceCentred, b).weightBytes - 1;
  PlanRequest q = asking(kFaceCentred, scan);
  ConversionPlan p = Planner::plan(scan, q, b);
  ASSERT_TRUE(p.possible()) << Planner::describe(p);
  EXPECT_EQ(p.outcome, PlanOutcome::AskedOnDemand) << Planner::describe(p);
  EXPECT_FALSE(p.weighed.front().wholeSizeOk);
  q.mode = PlanMode::Whole;
  p = Planner::plan(scan, q, b);
  EXPECT_EQ(p.outcome, PlanOutcome::AsAsked) << Planner::describe(p);
}

TEST(Planner, VolumesConvertedTogetherShareTheMemory) {
  // A 2x2 comparison converts four volumes: each gets a quarter of the memory. Where the asked
  // partition fits one share but not a quarter of it, the views take a coarser one, on the
  // CPU backend as on the GPU.
  const ScalarVolume scan = sphere(48);
  PlanBudget b;
  b.backend = RenderBackend::Cpu;
  const std::uint64_t asked = Planner::whole(scan.dims, kFaceCentred, b).memoryBytes;
  b.memoryBytes = asked + asked / 10;
  ConversionPlan one = Planner::plan(scan, asking(kFaceCentred, scan), b);
  EXPECT_EQ(one.outcome, PlanOutcome::AsAsked) << Planner::describe(one);
  b.shares = 4;
  ConversionPlan four = Planner::plan(scan, asking(kFaceCentred, scan), b);
  ASSERT_TRUE(four.possible()) << Planner::describe(four);
  EXPECT_TRUE(four.changed()) << Planner::describe(four);
  EXPECT_LE(four.chosen.memoryBytes, b.memoryBytes / 4);
  EXPECT_FALSE(four.weighed.front().fitsMemory);
  const std::string why = Planner::describe(four);
  EXPECT_NE(why.find("per volume of 4"), std::string::npos) << why;
  EXPECT_NE(why.find("beyond its share"), std::string::npos) << why;
}

TEST(Planner, OnDemandMemoryIsWhatTheConversionHolds) {
  // The on-demand option's memory is the needed bricks' pages and the convolution's buffers,
  // the figure convertOnDemand holds itself to: a conversion within it succeeds under a budget
  // of exactly what it held at its start plus that figure.
  const ScalarVolume scan = sphere(48);
  PlanBudget b;
  b.backend = RenderBackend::Cpu;
  PlanRequest q = asking(kFaceCentred, scan);
  q.mode = PlanMode::OnDemand;
  const ConversionPlan p = Planner::plan(scan, q, b);
  ASSERT_TRUE(p.onDemand()) << Planner::describe(p);
  EXPECT_GT(p.chosen.memoryBytes, 0u);
  Pipeline::Options po;
  po.memoryBudgetBytes = residentMemoryBytes() + p.chosen.memoryBytes + (64u << 20);
  auto vol = Pipeline::convertOnDemand(scan, p.chosen.spec, *p.bricks, q.isovalues, po);
  ASSERT_TRUE(vol) << vol.error().message;
  ASSERT_TRUE(vol->coverage);
  EXPECT_EQ(vol->coverage->converted, p.chosen.neededBricks);
  EXPECT_LE(vol->coverage->residentBytes, p.chosen.memoryBytes);
}

TEST(Planner, AContinuityOnlyOnePartitionHasFallsBackToC0) {
  const ScalarVolume scan = sphere(48);
  PlanBudget b;
  FilterSpec c1 = kFaceCentred;
  c1.continuity = Continuity::C1;
  b.gpuBytes = Planner::whole(scan.dims, c1, b).weightBytes / 2;
  const ConversionPlan p = Planner::plan(scan, asking(c1, scan), b);
  ASSERT_TRUE(p.possible()) << Planner::describe(p);
  EXPECT_TRUE(p.changed());
  EXPECT_EQ(p.chosen.spec.continuity, Continuity::C0);
}

} // namespace
} // namespace btv
