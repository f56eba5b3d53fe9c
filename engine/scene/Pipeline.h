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
#include <functional>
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

/// @brief Which bricks an on-demand conversion converts (Pipeline::planOnDemand): known from
/// the scan alone, before any convolution, with the size of what the GPU will hold.
struct OnDemandPlan {
  int brickSize = 4;
  /// The voxel bricks whose bound contains an isovalue (nonzero), X fastest.
  std::shared_ptr<const std::vector<std::uint8_t>> needed;
  std::size_t neededCount = 0, total = 0;
  Precision precision = Precision::Float32;
  /// An estimate of the active set's weights on the GPU: the needed bricks' storage voxels with
  /// the +1 neighbours their tetrahedra read (measured at most 1.25 times the needed voxels).
  std::uint64_t gpuBytes = 0;
  bool fitsGpu = true;       ///< gpuBytes within the capacity the plan was made for
  double boundSeconds = 0.0; ///< the bound's time (convolutionBounds), all brick sizes tried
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
    /// On demand: the most bytes of converted bricks a volume holds (0: no limit). Extending
    /// an earlier conversion beyond it drops the least recently needed bricks first; bricks the
    /// isovalues asked for now are never dropped, and when they alone exceed the budget the
    /// conversion is refused before any work.
    std::uint64_t brickBudgetBytes = 0;
    /// On demand: the most memory the process may hold while it converts (0: no limit): what
    /// it holds when the conversion starts (the scan, an extension's earlier volume, everything
    /// else), the convolution's buffers and the converted bricks' pages together. The bricks
    /// get what the rest leaves, evicted within it like the brick budget.
    std::uint64_t memoryBudgetBytes = 0;
    /// On demand, with a memory budget: the upload that follows the conversion, where it lands
    /// in this process's memory (software OpenGL: the plan's OnDemandPlan::gpuBytes), counted
    /// beside the buffers, at most half the budget.
    std::uint64_t uploadBytes = 0;
    /// On demand: called after each slab of converted storage slices (ConvolveOptions::onSlab),
    /// for a BrickStream to hand the finished bricks to the renderer while the rest convert.
    /// An extension's earlier bricks are copied in before the first slab: the bricks of a slab
    /// that lie wholly in the slices converted so far are final, kept or converted.
    std::function<void(const BTVolume &partial, int zFrom, int zTo)> onSlab;
    /// On demand: convert the slabs from the last slice down (ConvolveOptions::fromTheEnd).
    bool fromTheEnd = false;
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

  /// On demand, the plan: bounds every brick from the scan alone (convolutionBounds) and keeps
  /// those whose bound contains one of `isovalues`. With `brickSize` 0 the bricks are 4³, or 2³
  /// when the 4³ bricks' active set would exceed `gpuBytes` (finer bricks follow a surface more
  /// closely; 0 bytes: not checked, 4³).
  static Result<OnDemandPlan> planOnDemand(const ScalarVolume &scan, const FilterSpec &spec,
                                           const std::vector<float> &isovalues,
                                           const Options &options, std::uint64_t gpuBytes = 0,
                                           int brickSize = 0);
  /// On demand, the conversion: convolves only the plan's bricks (ConvolveOptions::bricks; the
  /// same weights as convert(), bit for bit) and marks the volume's coverage (the bricks and
  /// `isovalues`), which the renderer uploads the active set of. With `base`, an earlier
  /// on-demand conversion of the same scan and filter at the same brick size, its bricks are
  /// copied rather than convolved again and its isovalues stay covered (unless bricks are
  /// evicted under `options.brickBudgetBytes`: then only `isovalues` are). The other weights
  /// are zero and take no memory.
  static Result<BTVolume> convertOnDemand(const ScalarVolume &scan, const FilterSpec &spec,
                                          const OnDemandPlan &plan,
                                          const std::vector<float> &isovalues,
                                          const Options &options, const ProgressSink &progress = {},
                                          const BTVolume *base = nullptr);
  /// planOnDemand() with bricks of `brickSize`, then convertOnDemand().
  static Result<BTVolume> convertFor(const ScalarVolume &scan, const FilterSpec &spec,
                                     const std::vector<float> &isovalues, const Options &options,
                                     const ProgressSink &progress = {}, int brickSize = 4);

  /// The memory budget the workstation, its batch mode and `btvol render` convert on demand
  /// within (Options::memoryBudgetBytes): what the process holds now and three quarters of the
  /// memory free now. 0 when the free memory is unknown.
  static std::uint64_t memoryBudget();

  /// The key of `spec`'s conversion of the source `sourceId` (a path plus series or raw
  /// description), for caches.
  static std::string cacheKey(const std::string &sourceId, const FilterSpec &spec);
};

} // namespace btv
