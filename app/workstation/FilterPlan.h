#pragma once
/// @file FilterPlan.h
/// @brief The engine's conversion plan (btv::Planner) in the workstation's words, and the
/// GL-budget views of it that the panel and the tests ask for.

#include "FilterChoice.h"

#include "core/Kernels.h"
#include "core/ScalarVolume.h"
#include "scene/Pipeline.h"
#include "scene/Planner.h"

#include <QString>

#include <cstdint>
#include <vector>

namespace btview {

/// @brief What one (filter, partition, precision) costs on a scan.
struct FilterCost {
  FilterChoice choice;
  bool fp16 = false;
  std::uint64_t weightBytes = 0; ///< the converted weights (also what the GPU holds, unpruned)
  std::uint64_t cpuBytes = 0;    ///< the convolution's peak (padded scan plus weights)
  bool fitsGpu = true, fitsCpu = true;
  [[nodiscard]] bool fits() const { return fitsGpu && fitsCpu; }
};

/// @brief The plan for converting a scan: the choice to use, and why.
struct FilterPlan {
  FilterCost chosen;
  bool changed = false; ///< the requested choice did not fit; `chosen` is the one that does
  bool possible = true; ///< something fits at all
  /// For the user: what was chosen and why, or why nothing fits, with the alternatives.
  QString message;
  /// For a choice the user made explicitly, which is not replaced: why it cannot be converted.
  QString refusal;
  std::vector<FilterCost> alternatives; ///< every partition, with its cost
};

/// @brief The plan for converting a scan on demand (only the bricks its isosurfaces meet), for a
/// scan whose whole conversion does not fit.
struct OnDemandChoice {
  FilterChoice choice;
  btv::OnDemandPlan plan;
  bool possible = false;
  bool changed = false; ///< a coarser partition than requested
  QString message;      ///< for the user: what is converted and why, or why nothing fits
};

/// @brief The planner for the workstation: btv::Planner's decision, in its words. plan() and
/// planOnDemand() weigh the GL backend's budgets; the converter plans for its backend with
/// btv::Planner::plan and says why with message().
///
/// From the scan's dims alone (no convolution) plan() picks a whole conversion that fits. The GPU
/// holds at most `gpuBytes` of weights (0: unknown, not checked); the convolution may use at most
/// `cpuBytes` (0: unknown). Weights above `btv::Pipeline::kFp32LimitBytes` are stored as fp16. The
/// estimate is of the unpruned volume, so it never promises what cannot be uploaded.
///
/// Usage:
/// @code
///   FilterPlan p = FilterPlanner::plan(dims, requested, worker->weightCapacity(), avail / 2);
///   if (!p.possible) showError(p.message);
///   else if (p.changed) log(p.message);
/// @endcode
class FilterPlanner {
public:
  static FilterCost cost(const btv::IVec3 &scanDims, const FilterChoice &choice,
                         std::uint64_t gpuBytes, std::uint64_t cpuBytes);
  static FilterPlan plan(const btv::IVec3 &scanDims, const FilterChoice &requested,
                         std::uint64_t gpuBytes, std::uint64_t cpuBytes);
  /// On demand: the requested choice when its active set for `isovalues` fits `gpuBytes`, else
  /// (with `adapt`) the finest partition whose does; bricks of `brickSize` (0: 4³, or 2³ where
  /// 4³ would not fit). Bounds the scan's bricks once per partition
  /// tried (a fraction of a second to a few seconds for a full clinical series).
  static OnDemandChoice planOnDemand(const btv::ScalarVolume &scan, const FilterChoice &requested,
                                     const std::vector<float> &isovalues, std::uint64_t gpuBytes,
                                     bool adapt, int brickSize = 0);
  /// "1180 MiB"
  static QString mib(std::uint64_t bytes);
  /// What a plan chose and why, for the log (empty where the asked choice converts whole), or
  /// why nothing fits, with the options weighed: the same reasons as btv::Planner::describe.
  static QString message(const btv::ConversionPlan &plan);
};

} // namespace btview
