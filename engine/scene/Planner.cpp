#include "scene/Planner.h"

#include "core/Bricks.h"
#include "core/Convolve.h"
#include "filters/FilterLibrary.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace btv {

namespace {

/// Finest first: the order in which partitions are weighed.
constexpr PartitionKind kPartitions[] = {PartitionKind::FaceCentered, PartitionKind::FaceDivided,
                                         PartitionKind::Freudenthal};

/// The specs a request weighs: the asked one, then (with adapt) each coarser partition, C0
/// where the asked continuity has no fit in it (exact C1 exists only face-centred).
std::vector<FilterSpec> specsFor(const PlanRequest &request) {
  std::vector<FilterSpec> out;
  bool past = false;
  for (PartitionKind kind : kPartitions) {
    past = past || kind == request.asked.partition;
    if (!past || (!request.adapt && kind != request.asked.partition))
      continue;
    FilterSpec s = request.asked;
    s.partition = kind;
    if (kind != request.asked.partition && !FilterLibrary::get(s.filter, s.partition, s.continuity))
      s.continuity = Continuity::C0;
    out.push_back(s);
  }
  return out;
}

std::string partitionWords(const FilterSpec &s) {
  return std::string(toString(s.partition)) + " (" + std::string(toString(s.continuity)) + ")";
}

/// Why an option was not taken, in btvol's words.
std::string whyNot(const PlanOption &o, const PlanBudget &b) {
  std::vector<std::string> why;
  if (!o.fitsGpu)
    why.push_back(Planner::mib(o.weightBytes) + " on the GPU, which holds " +
                  Planner::mib(b.gpuBytes));
  if (!o.fitsMemory)
    why.push_back(Planner::mib(o.memoryBytes) + " of memory, beyond its share of " +
                  Planner::mib(b.memoryShare()));
  if (!o.wholeSizeOk)
    why.push_back(Planner::mib(o.weightBytes) + " of weights, above the " +
                  Planner::mib(b.cpuWholeBytes) + " the CPU backend converts whole");
  std::string s;
  for (std::size_t i = 0; i < why.size(); ++i)
    s += (i > 0 ? " and " : "") + why[i];
  return s;
}

std::string optionWords(const PlanOption &o) {
  std::string s = partitionWords(o.spec) + (o.onDemand ? " on demand" : " whole");
  return s;
}

} // namespace

std::string_view toString(RenderBackend backend) {
  return backend == RenderBackend::Cpu ? "cpu" : "gl";
}

std::uint64_t PlanBudget::memoryShare() const {
  return memoryBytes / static_cast<std::uint64_t>(std::max(shares, 1));
}

std::uint64_t PlanBudget::freeMemory() {
  return availableMemoryBytes() / 4 * 3;
}

std::string Planner::mib(std::uint64_t bytes) {
  return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB";
}

PlanOption Planner::whole(const IVec3 &dims, const FilterSpec &spec, const PlanBudget &budget,
                          PrecisionPolicy precision) {
  PlanOption o;
  o.spec = spec;
  auto filter = FilterLibrary::get(spec.filter, spec.partition, spec.continuity);
  if (!filter) {
    o.fitsGpu = o.fitsMemory = false;
    return o;
  }
  const std::uint64_t bytes32 = Pipeline::weightBytes(dims, *filter.value(), Precision::Float32);
  o.precision = Pipeline::precisionFor(bytes32, precision);
  o.weightBytes = o.precision == Precision::Float16 ? bytes32 / 2 : bytes32;
  o.memoryBytes = estimateConvolutionBytes(dims, *filter.value(), o.precision) +
                  (budget.gpuInMemory && budget.backend == RenderBackend::Gl ? o.weightBytes : 0);
  // Whole bricks per buffer leave a little of each buffer unused.
  o.fitsGpu = budget.backend == RenderBackend::Cpu || budget.gpuBytes == 0 ||
              o.weightBytes + o.weightBytes / 50 <= budget.gpuBytes;
  o.fitsMemory = budget.memoryBytes == 0 || o.memoryBytes <= budget.memoryShare();
  o.wholeSizeOk = budget.backend == RenderBackend::Gl || o.weightBytes <= budget.cpuWholeBytes;
  return o;
}

namespace {

/// The on-demand option for `spec`: bounds the scan's bricks (`bricks` receives the plan).
std::optional<PlanOption> onDemandOption(const ScalarVolume &scan, const FilterSpec &spec,
                                         const PlanRequest &request, const PlanBudget &budget,
                                         OnDemandPlan &bricks) {
  auto filter = FilterLibrary::get(spec.filter, spec.partition, spec.continuity);
  if (!filter)
    return std::nullopt;
  Pipeline::Options po;
  po.precision = request.precision;
  po.padding = request.padding;
  const bool gl = budget.backend == RenderBackend::Gl;
  auto p = Pipeline::planOnDemand(scan, spec, request.isovalues, po, gl ? budget.gpuBytes : 0,
                                  request.brickSize);
  if (!p)
    return std::nullopt;
  PlanOption o;
  o.spec = spec;
  o.onDemand = true;
  o.precision = p->precision;
  o.weightBytes = p->gpuBytes;
  o.neededBricks = p->neededCount;
  o.totalBricks = p->total;
  o.brickSize = p->brickSize;
  o.fitsGpu = p->fitsGpu;
  // The pages the needed bricks' weights take (what convertOnDemand holds), the buffers, and
  // on software GL the upload beside them.
  const IVec3 brickDims = brickGrid(scan.dims - IVec3::Ones(), p->brickSize);
  o.memoryBytes = touchedWeightBytes(*p->needed, brickDims, p->brickSize, scan.dims,
                                     filter.value()->partition().pointTypeCount(),
                                     p->precision == Precision::Float16 ? 2 : 4) +
                  convolutionBufferBytes(scan.dims, *filter.value()) +
                  (gl && budget.gpuInMemory ? p->gpuBytes : 0);
  o.fitsMemory = budget.memoryBytes == 0 || o.memoryBytes <= budget.memoryShare();
  bricks = std::move(p).value();
  return o;
}

ConversionPlan planWith(const ScalarVolume *scan, const IVec3 &dims, const PlanRequest &request,
                        const PlanBudget &budget) {
  ConversionPlan out;
  out.request = request;
  out.budget = budget;
  out.dims = dims;
  out.source = scan != nullptr ? scan->source : std::string();
  const std::vector<FilterSpec> specs = specsFor(request);
  const bool wholeToo = request.mode != PlanMode::OnDemand;
  const bool onDemandToo =
      scan != nullptr && request.mode != PlanMode::Whole && !request.isovalues.empty();
  auto take = [&](const PlanOption &o) {
    out.weighed.push_back(o);
    if (!o.fits())
      return false;
    out.chosen = o;
    const bool asked = o.spec.partition == request.asked.partition;
    out.outcome = o.onDemand ? (asked ? PlanOutcome::AskedOnDemand : PlanOutcome::CoarserOnDemand)
                             : (asked ? PlanOutcome::AsAsked : PlanOutcome::Coarser);
    return true;
  };
  auto tryWhole = [&](const FilterSpec &s) {
    PlanOption o = Planner::whole(dims, s, budget, request.precision);
    if (request.mode == PlanMode::Whole || !onDemandToo)
      o.wholeSizeOk = true; // nothing else to do: the size alone does not refuse it
    return take(o);
  };
  auto tryOnDemand = [&](const FilterSpec &s) {
    OnDemandPlan bricks;
    auto o = onDemandOption(*scan, s, request, budget, bricks);
    if (!o || !take(*o))
      return false;
    out.bricks = std::move(bricks);
    return true;
  };
  if (budget.backend == RenderBackend::Cpu) {
    for (const FilterSpec &s : specs)
      if ((wholeToo && tryWhole(s)) || (onDemandToo && tryOnDemand(s)))
        return out;
  } else {
    if (wholeToo)
      for (const FilterSpec &s : specs)
        if (tryWhole(s))
          return out;
    if (onDemandToo)
      for (const FilterSpec &s : specs)
        if (tryOnDemand(s))
          return out;
  }
  out.outcome = PlanOutcome::Refused;
  return out;
}

} // namespace

ConversionPlan Planner::plan(const ScalarVolume &scan, const PlanRequest &request,
                             const PlanBudget &budget) {
  return planWith(&scan, scan.dims, request, budget);
}

ConversionPlan Planner::planWhole(const IVec3 &dims, const PlanRequest &request,
                                  const PlanBudget &budget) {
  PlanRequest whole = request;
  whole.mode = PlanMode::Whole;
  return planWith(nullptr, dims, whole, budget);
}

std::string Planner::describe(const ConversionPlan &p) {
  std::ostringstream s;
  const std::string name = p.source.empty() ? std::string("the scan") : p.source;
  s << name << " (" << p.dims[0] << " x " << p.dims[1] << " x " << p.dims[2] << " samples, "
    << toString(p.budget.backend) << " backend";
  if (p.budget.backend == RenderBackend::Gl && p.budget.gpuBytes > 0)
    s << ", the GPU holds " << mib(p.budget.gpuBytes);
  if (p.budget.memoryBytes > 0)
    s << ", " << mib(p.budget.memoryShare()) << " of memory"
      << (p.budget.shares > 1 ? " per volume of " + std::to_string(p.budget.shares) : "");
  s << "): ";
  // What was passed over, and why.
  std::vector<std::string> passed;
  for (const PlanOption &o : p.weighed)
    if (!o.fits())
      passed.push_back(optionWords(o) + " needs " + whyNot(o, p.budget));
  if (!p.possible()) {
    s << "nothing fits";
    for (const std::string &w : passed)
      s << "; " << w;
    s << ". Crop the scan, use fewer isosurfaces, or choose a coarser partition.";
    return s.str();
  }
  const PlanOption &c = p.chosen;
  s << "converting " << toString(c.spec.filter) << ", " << optionWords(c) << " ("
    << (c.precision == Precision::Float16 ? "fp16" : "fp32") << ")";
  if (c.onDemand) {
    char share[32];
    std::snprintf(share, sizeof share, "%.1f",
                  100.0 * static_cast<double>(c.neededBricks) /
                      static_cast<double>(std::max<std::size_t>(c.totalBricks, 1)));
    s << ": " << c.neededBricks << " of " << c.totalBricks << " bricks of " << c.brickSize << "^3 ("
      << share << " %), those the isosurfaces at";
    for (std::size_t i = 0; i < p.request.isovalues.size(); ++i)
      s << (i > 0 ? ", " : " ") << p.request.isovalues[i];
    s << " can meet";
  }
  s << "; about " << mib(c.weightBytes) << " of weights, " << mib(c.memoryBytes)
    << " of memory at the peak";
  if (!passed.empty()) {
    s << ". Passed over:";
    for (std::size_t i = 0; i < passed.size(); ++i)
      s << (i > 0 ? "; " : " ") << passed[i];
  }
  s << ".";
  return s.str();
}

} // namespace btv
