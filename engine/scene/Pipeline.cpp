#include "scene/Pipeline.h"
#include "scene/Planner.h"

#include "filters/FilterLibrary.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace btv {

std::string FilterSpec::id() const {
  return std::string(toString(filter)) + ":" + std::string(toString(partition)) + ":" +
         std::string(toString(continuity));
}

std::uint64_t Pipeline::weightBytes(const IVec3 &scanDims, const BTVolume &filter,
                                    Precision precision) {
  // The result has one storage voxel per scan sample along each axis (convolve's output grid).
  std::uint64_t storage = 1;
  for (int a = 0; a < 3; ++a)
    storage *= static_cast<std::uint64_t>(std::max(scanDims[a], 1));
  const auto types = static_cast<std::uint64_t>(filter.partition().pointTypeCount());
  return storage * types * (precision == Precision::Float16 ? 2u : 4u);
}

Precision Pipeline::precisionFor(std::uint64_t fp32Bytes, PrecisionPolicy policy) {
  switch (policy) {
  case PrecisionPolicy::Float32:
    return Precision::Float32;
  case PrecisionPolicy::Float16:
    return Precision::Float16;
  case PrecisionPolicy::Auto:
    break;
  }
  return fp32Bytes > kFp32LimitBytes ? Precision::Float16 : Precision::Float32;
}

namespace {

Result<BTVolume> convertWith(const ScalarVolume &scan, const FilterSpec &spec,
                             const BTVolume &filter, const Pipeline::Options &options,
                             const ProgressSink &progress, const std::vector<std::uint8_t> *bricks,
                             int brickSize, const std::function<Status(BTVolume &)> &prefill = {},
                             const std::vector<std::uint8_t> *skip = nullptr) {
  ConvolveOptions co;
  co.padding = options.padding;
  co.precision = Pipeline::precisionFor(
      Pipeline::weightBytes(scan.dims, filter, Precision::Float32), options.precision);
  co.bricks = bricks;
  co.brickSize = brickSize;
  if (bricks != nullptr) {
    co.onSlab = options.onSlab;
    co.fromTheEnd = options.fromTheEnd;
    co.prefill = prefill;
    co.skip = skip;
  }
  auto vol = convolve(scan, filter, co, progress);
  if (!vol)
    return vol.error();
  // What the scan said (modality, units, series) travels with the volume: the workstation's
  // background detection and the file's provenance read it.
  for (const auto &[key, value] : scan.metadata)
    if (!value.empty())
      vol->metadata[key] = value;
  vol->metadata["filter"] = std::string(toString(spec.filter));
  if (!options.source.empty())
    vol->metadata["source"] = options.source;
  return vol;
}

} // namespace

Result<BTVolume> Pipeline::convert(const ScalarVolume &scan, const FilterSpec &spec,
                                   const Options &options, const ProgressSink &progress) {
  auto filter = FilterLibrary::get(spec.filter, spec.partition, spec.continuity);
  if (!filter)
    return filter.error();
  return convertWith(scan, spec, *filter.value(), options, progress, nullptr, 4);
}

Result<OnDemandPlan> Pipeline::planOnDemand(const ScalarVolume &scan, const FilterSpec &spec,
                                            const std::vector<float> &isovalues,
                                            const Options &options, std::uint64_t gpuBytes,
                                            int brickSize) {
  auto filter = FilterLibrary::get(spec.filter, spec.partition, spec.continuity);
  if (!filter)
    return filter.error();
  if (isovalues.empty())
    return makeError("plan " + scan.source + ": an on-demand conversion needs its isovalues");
  OnDemandPlan plan;
  plan.precision =
      precisionFor(weightBytes(scan.dims, *filter.value(), Precision::Float32), options.precision);
  const double perVoxel =
      static_cast<double>(weightBytes(scan.dims, *filter.value(), plan.precision)) /
      static_cast<double>(std::max<std::size_t>(scan.sampleCount(), 1));
  const auto t0 = std::chrono::steady_clock::now();
  auto planFor = [&](int b) {
    const BrickRanges bound = convolutionBounds(scan, *filter.value(), b, options.padding);
    OnDemandPlan p = plan;
    auto needed = std::make_shared<std::vector<std::uint8_t>>(bricksFor(bound, isovalues));
    p.brickSize = b;
    p.total = bound.count();
    p.neededCount = static_cast<std::size_t>(std::count(needed->begin(), needed->end(), 1));
    p.needed = std::move(needed);
    p.gpuBytes = static_cast<std::uint64_t>(static_cast<double>(p.neededCount) * b * b * b * 1.25 *
                                            perVoxel);
    p.fitsGpu = gpuBytes == 0 || p.gpuBytes <= gpuBytes;
    return p;
  };
  if (brickSize > 0 || gpuBytes == 0) {
    plan = planFor(brickSize > 0 ? brickSize : 4);
  } else {
    // 4³ where it fits, else 2³. A 2³ brick is needed only where its 4³ parent is (the parent
    // reads every sample the child does), so when 2³ does not fit, 4³ does not either: 2³ is
    // bounded first, and 4³ only when 2³ fits.
    plan = planFor(2);
    if (plan.fitsGpu)
      if (OnDemandPlan coarse = planFor(4); coarse.fitsGpu)
        plan = std::move(coarse);
  }
  plan.boundSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return plan;
}

Result<BTVolume> Pipeline::convertOnDemand(const ScalarVolume &scan, const FilterSpec &spec,
                                           const OnDemandPlan &plan,
                                           const std::vector<float> &isovalues,
                                           const Options &options, const ProgressSink &progress,
                                           const BTVolume *base) {
  auto filter = FilterLibrary::get(spec.filter, spec.partition, spec.continuity);
  if (!filter)
    return filter.error();
  if (!plan.needed)
    return makeError("convert " + scan.source + ": the on-demand plan is empty");
  const BTVolume::Coverage *had = base != nullptr && base->coverage ? &*base->coverage : nullptr;
  if (had != nullptr &&
      (had->brickSize != plan.brickSize || !had->present ||
       had->present->size() != plan.needed->size() || base->partitionKind() != spec.partition ||
       base->precision() != plan.precision))
    had = nullptr; // not the same bricks: convert afresh
  const std::size_t n = plan.needed->size();
  const std::vector<std::uint8_t> &needed = *plan.needed;
  // The bricks kept from the earlier conversion, and when each was last needed.
  std::vector<std::uint8_t> keep = had != nullptr ? *had->present : std::vector<std::uint8_t>(n, 0);
  const std::uint32_t generation = had != nullptr ? had->generation + 1 : 1;
  auto lastUsed = std::make_shared<std::vector<std::uint32_t>>(
      had != nullptr && had->lastUsed && had->lastUsed->size() == n
          ? *had->lastUsed
          : std::vector<std::uint32_t>(n, 0));
  for (std::size_t i = 0; i < n; ++i)
    if (needed[i] != 0)
      (*lastUsed)[i] = generation;
  // The memory the selected bricks' weights take: whole pages (the rest is never written).
  const IVec3 brickDims = brickGrid(scan.dims - IVec3::Ones(), plan.brickSize);
  const int types = filter.value()->partition().pointTypeCount();
  const int elementBytes = plan.precision == Precision::Float16 ? 2 : 4;
  auto pagesOf = [&](const std::vector<std::uint8_t> &selection) {
    return touchedWeightBytes(selection, brickDims, plan.brickSize, scan.dims, types, elementBytes);
  };
  auto mib = [](std::uint64_t bytes) { return std::to_string((bytes + (1u << 19)) >> 20); };
  // The room for converted bricks: the brick budget, and what the memory budget leaves beside
  // what the process holds now, the convolution's buffers and the upload that follows.
  std::uint64_t room = options.brickBudgetBytes;
  std::uint64_t held = 0, buffers = 0, upload = 0;
  if (options.memoryBudgetBytes > 0) {
    returnFreedMemory();
    held = residentMemoryBytes();
    buffers = convolutionBufferBytes(scan.dims, *filter.value());
    upload = std::min(options.uploadBytes, options.memoryBudgetBytes / 2);
    if (held + buffers + upload >= options.memoryBudgetBytes)
      return makeError("convert " + scan.source + ": " + mib(held) +
                       " MiB are held already and the convolution's buffers need " + mib(buffers) +
                       " MiB" + (upload > 0 ? " and the upload " + mib(upload) + " MiB" : "") +
                       ", beyond the memory budget of " + mib(options.memoryBudgetBytes) +
                       " MiB (close other scans, or crop this one)");
    const std::uint64_t left = options.memoryBudgetBytes - held - buffers - upload;
    room = room == 0 ? left : std::min(room, left);
  }
  // An extension that keeps every earlier brick continues the earlier volume's weights instead
  // of copying them: it writes only the storage no volume sharing them has written, so the
  // earlier volume, which the views may be drawing, sees no write. It holds, beyond what the
  // process holds already, only the new bricks' pages.
  WeightStorage::Written *sharedRecord = had != nullptr ? base->storage().written() : nullptr;
  std::vector<std::uint8_t> writtenBefore; // the bricks the shared weights hold
  bool share = false;
  std::uint64_t residentBytes = 0; // of the bricks the new volume holds, when known
  if (sharedRecord != nullptr && n > 0) {
    writtenBefore = sharedRecord->brickSize == plan.brickSize && sharedRecord->bricks.size() == n
                        ? sharedRecord->bricks
                        : *had->present; // its own weights: what it holds is what it wrote
    std::vector<std::uint8_t> holds = needed;
    for (std::size_t i = 0; i < n; ++i)
      holds[i] = holds[i] != 0 || keep[i] != 0 ? 1 : 0;
    const std::uint64_t all = pagesOf(holds), added = all - std::min(all, pagesOf(writtenBefore));
    share = (options.brickBudgetBytes == 0 || all <= options.brickBudgetBytes) &&
            (options.memoryBudgetBytes == 0 ||
             held + buffers + upload + added <= options.memoryBudgetBytes);
    if (share)
      residentBytes = all;
  }
  std::size_t evicted = 0;
  if (!share && room > 0 && n > 0) {
    const std::uint64_t neededBytes = pagesOf(needed);
    if (neededBytes > room)
      return makeError("convert " + scan.source + ": the isosurfaces need " +
                       std::to_string(plan.neededCount) + " bricks, whose weights take about " +
                       mib(neededBytes) + " MiB, beyond the " + mib(room) +
                       " MiB the memory budget leaves for converted bricks (fewer isosurfaces, a "
                       "coarser partition or fp16 need less)");
    std::vector<std::uint8_t> holds = needed; // what the new volume will hold
    std::vector<std::size_t> spare;           // kept but not needed now: candidates for eviction
    for (std::size_t i = 0; i < n; ++i)
      if (needed[i] == 0 && keep[i] != 0) {
        holds[i] = 1;
        spare.push_back(i);
      }
    residentBytes = spare.empty() ? neededBytes : pagesOf(holds);
    if (residentBytes > room) {
      // Least recently needed first; ties by position, so the choice is reproducible. A page
      // is freed only with every brick on it, so evict by the average and check again.
      std::sort(spare.begin(), spare.end(), [&](std::size_t a, std::size_t b) {
        return std::pair((*lastUsed)[a], a) < std::pair((*lastUsed)[b], b);
      });
      while (residentBytes > room && evicted < spare.size()) {
        const std::size_t count = plan.neededCount + spare.size() - evicted;
        const double perBrick = static_cast<double>(residentBytes) / static_cast<double>(count);
        const auto more =
            std::min(spare.size() - evicted,
                     static_cast<std::size_t>(std::ceil(static_cast<double>(residentBytes - room) /
                                                        std::max(perBrick, 1.0))));
        for (std::size_t k = evicted; k < evicted + more; ++k) {
          keep[spare[k]] = 0;
          holds[spare[k]] = 0;
          (*lastUsed)[spare[k]] = 0;
        }
        evicted += more;
        residentBytes = pagesOf(holds);
      }
    }
  }
  // Convolve what the plan needs and the earlier conversion does not hold.
  std::vector<std::uint8_t> todo = needed;
  auto present = std::make_shared<std::vector<std::uint8_t>>(needed);
  for (std::size_t i = 0; i < n; ++i)
    if (keep[i] != 0) {
      todo[i] = 0;
      (*present)[i] = 1;
    }
  Options o = options;
  o.precision =
      plan.precision == Precision::Float16 ? PrecisionPolicy::Float16 : PrecisionPolicy::Float32;
  // The kept bricks are copied in before the first slab: a slab's partial volume (onSlab, the
  // stream to the views) holds them with the bricks it converted.
  std::function<Status(BTVolume &)> prefill;
  if (share)
    prefill = [&](BTVolume &to) -> Status {
      if (!to.shareWeights(*base))
        return makeError("convert " + scan.source + ": the earlier volume's weights differ");
      return Ok{};
    };
  else if (had != nullptr)
    prefill = [&](BTVolume &to) { return copyBricks(*base, to, keep, plan.brickSize); };
  auto vol = convertWith(scan, spec, *filter.value(), o, progress, &todo, plan.brickSize, prefill,
                         share ? &writtenBefore : nullptr);
  if (!vol)
    return vol.error();
  // What the weights now hold, for the next extension that shares them.
  if (WeightStorage::Written *record = vol->storage().written()) {
    if (!share) {
      record->bricks = *present;
    } else {
      record->bricks = std::move(writtenBefore);
      for (std::size_t i = 0; i < n; ++i)
        if (todo[i] != 0)
          record->bricks[i] = 1;
    }
    record->brickSize = plan.brickSize;
  }
  BTVolume::Coverage c;
  c.brickSize = plan.brickSize;
  c.converted = static_cast<std::size_t>(std::count(present->begin(), present->end(), 1));
  c.present = std::move(present);
  c.generation = generation;
  c.lastUsed = std::move(lastUsed);
  c.evicted = evicted;
  c.residentBytes = residentBytes > 0 ? residentBytes : pagesOf(*c.present);
  // After an eviction only the isovalues asked for now are known to be whole.
  c.isovalues = had != nullptr && evicted == 0 ? had->isovalues : std::vector<float>{};
  for (float iso : isovalues)
    if (!c.covers(iso))
      c.isovalues.push_back(iso);
  vol->metadata["converted"] =
      std::to_string(c.converted) + " of " + std::to_string(plan.total) + " bricks";
  vol->coverage = std::move(c);
  return vol;
}

Result<BTVolume> Pipeline::convertFor(const ScalarVolume &scan, const FilterSpec &spec,
                                      const std::vector<float> &isovalues, const Options &options,
                                      const ProgressSink &progress, int brickSize) {
  auto plan = planOnDemand(scan, spec, isovalues, options, 0, brickSize);
  if (!plan)
    return plan.error();
  return convertOnDemand(scan, spec, plan.value(), isovalues, options, progress);
}

std::uint64_t Pipeline::memoryBudget() {
  // The conversions' share of the free memory is the planner's (PlanBudget::freeMemory).
  const std::uint64_t free = PlanBudget::freeMemory();
  return free == 0 ? 0 : residentMemoryBytes() + free;
}

std::string Pipeline::cacheKey(const std::string &sourceId, const FilterSpec &spec) {
  return sourceId + "|" + spec.id();
}

} // namespace btv
