#include "scene/Pipeline.h"

#include "filters/FilterLibrary.h"

#include <algorithm>
#include <chrono>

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
                             int brickSize) {
  ConvolveOptions co;
  co.padding = options.padding;
  co.precision = Pipeline::precisionFor(
      Pipeline::weightBytes(scan.dims, filter, Precision::Float32), options.precision);
  co.bricks = bricks;
  co.brickSize = brickSize;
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

Result<OnDemandVolume> Pipeline::convertFor(const ScalarVolume &scan, const FilterSpec &spec,
                                            const std::vector<float> &isovalues,
                                            const Options &options, const ProgressSink &progress,
                                            int brickSize) {
  auto filter = FilterLibrary::get(spec.filter, spec.partition, spec.continuity);
  if (!filter)
    return filter.error();
  const auto t0 = std::chrono::steady_clock::now();
  const BrickRanges bound = convolutionBounds(scan, *filter.value(), brickSize, options.padding);
  auto present = std::make_shared<std::vector<std::uint8_t>>(bricksFor(bound, isovalues));
  OnDemandVolume out{BTVolume{}, present, 0, bound.count(), 0.0};
  out.converted = static_cast<std::size_t>(std::count(present->begin(), present->end(), 1));
  out.boundSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  auto vol = convertWith(scan, spec, *filter.value(), options, progress, present.get(), brickSize);
  if (!vol)
    return vol.error();
  out.volume = std::move(vol).value();
  out.volume.metadata["converted"] =
      std::to_string(out.converted) + " of " + std::to_string(out.total) + " bricks";
  return out;
}

std::string Pipeline::cacheKey(const std::string &sourceId, const FilterSpec &spec) {
  return sourceId + "|" + spec.id();
}

} // namespace btv
