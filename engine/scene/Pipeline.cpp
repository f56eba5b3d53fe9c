#include "scene/Pipeline.h"

#include "filters/FilterLibrary.h"

#include <algorithm>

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

Result<BTVolume> Pipeline::convert(const ScalarVolume &scan, const FilterSpec &spec,
                                   const Options &options, const ProgressSink &progress) {
  auto filter = FilterLibrary::get(spec.filter, spec.partition, spec.continuity);
  if (!filter)
    return filter.error();
  ConvolveOptions co;
  co.padding = options.padding;
  co.precision =
      precisionFor(weightBytes(scan.dims, *filter.value(), Precision::Float32), options.precision);
  auto vol = convolve(scan, *filter.value(), co, progress);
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

std::string Pipeline::cacheKey(const std::string &sourceId, const FilterSpec &spec) {
  return sourceId + "|" + spec.id();
}

} // namespace btv
