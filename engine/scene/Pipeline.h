#pragma once
/// @file Pipeline.h
/// @brief The one path from a scan to a BT volume: the filter choice, the precision policy, the
/// convolution and the metadata the volume carries. `btvol convert`, the workstation's
/// converter and its batch mode all convert through it.
///
/// Usage:
/// @code
///   auto scan = loadScan("head.nrrd");
///   Pipeline::Options o;                         // fp16 above 128 MiB of fp32 weights
///   o.source = "head.nrrd";
///   auto vol = Pipeline::convert(scan.value(), FilterSpec{}, o, progress);
///   // vol->metadata: the scan's (modality, units, series) plus "filter" and "source"
/// @endcode

#include "core/BTVolume.h"
#include "core/Convolve.h"
#include "core/Kernels.h"
#include "core/Partition.h"
#include "core/Progress.h"
#include "core/Result.h"
#include "core/ScalarVolume.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace btv {

/// @brief A (filter, partition, continuity) triple of the prefit library.
struct FilterSpec {
  FilterKind filter = FilterKind::BSpline;
  PartitionKind partition = PartitionKind::FaceCentered;
  Continuity continuity = Continuity::C0;
  bool operator==(const FilterSpec &) const = default;
  /// "bspline:face-centered:c0".
  [[nodiscard]] std::string id() const;
};

/// @brief How the weights are stored.
enum class PrecisionPolicy {
  Auto,    ///< fp16 when the fp32 weights would exceed Pipeline::kFp32LimitBytes
  Float32, ///< always fp32
  Float16  ///< always fp16
};

/// @brief A BT volume converted only where some isosurfaces can be (Pipeline::convertFor).
struct OnDemandVolume {
  BTVolume volume; ///< the converted bricks' weights; zero elsewhere
  /// The voxel bricks converted (nonzero), for the upload (UploadOptions::present).
  std::shared_ptr<const std::vector<std::uint8_t>> present;
  std::size_t converted = 0, total = 0; ///< bricks converted, and of how many
  double boundSeconds = 0.0;            ///< the bound's time (convolutionBounds)
};

/// @brief Scan -> BT volume, one way for every program.
struct Pipeline {
  /// Above this many bytes of fp32 weights the Auto policy stores fp16: half the memory on the
  /// GPU, for a relative error (about 5e-4) below the filters' own fit error.
  static constexpr std::uint64_t kFp32LimitBytes = 128ull << 20;

  /// @brief How to convert.
  struct Options {
    PrecisionPolicy precision = PrecisionPolicy::Auto;
    Padding padding;    ///< how samples beyond the scan's edge are read
    std::string source; ///< recorded as metadata "source" (a path or a name)
  };

  /// Bytes of the weights of a scan of `scanDims` samples converted with `filter`, at
  /// `precision`: one weight per distinct domain point per storage voxel. Exact, and known
  /// before any work.
  static std::uint64_t weightBytes(const IVec3 &scanDims, const BTVolume &filter,
                                   Precision precision);
  /// The precision `policy` gives weights of `fp32Bytes` (their fp32 size).
  static Precision precisionFor(std::uint64_t fp32Bytes, PrecisionPolicy policy);

  /// Convolves `scan` with the library's `spec` fit (thesis eq. 4.1) at the precision the
  /// policy picks (written directly, never halved after), and copies the scan's metadata into
  /// the volume with "filter" (the filter's name) and "source".
  static Result<BTVolume> convert(const ScalarVolume &scan, const FilterSpec &spec,
                                  const Options &options, const ProgressSink &progress = {});

  /// On demand: bounds every brick of `brickSize`³ voxels from the scan alone
  /// (convolutionBounds), then convolves only the bricks whose bound contains one of
  /// `isovalues` (ConvolveOptions::bricks). Their weights equal the dense conversion's exactly,
  /// so isosurfaces at those values render exactly as from convert(); drawing other isovalues
  /// needs another conversion.
  static Result<OnDemandVolume> convertFor(const ScalarVolume &scan, const FilterSpec &spec,
                                           const std::vector<float> &isovalues,
                                           const Options &options,
                                           const ProgressSink &progress = {}, int brickSize = 4);

  /// The key of `spec`'s conversion of the source `sourceId` (a path plus series or raw
  /// description), for caches.
  static std::string cacheKey(const std::string &sourceId, const FilterSpec &spec);
};

} // namespace btv
