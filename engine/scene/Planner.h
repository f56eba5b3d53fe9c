#pragma once
/// @file Planner.h
/// @brief The one decision of how a scan is converted: which partition, precision and bricks
/// (whole or on demand), for the backend that draws it and within the GPU's and the memory's
/// budgets. `btvol render`, the workstation's batch mode and its converter all plan through it,
/// and each says the plan's reasons in its own words (Planner::describe is btvol's).
///
/// Usage:
/// @code
///   PlanRequest q;
///   q.asked = spec;                      // what the user asked for
///   q.isovalues = {-500.0f, 300.0f};     // what an on-demand conversion converts for
///   PlanBudget b = PlanBudget::forBackend(RenderBackend::Cpu, 0, false);
///   ConversionPlan p = Planner::plan(scan, q, b);
///   if (!p.possible()) fail(Planner::describe(p));
///   else if (p.onDemand()) Pipeline::convertOnDemand(scan, p.chosen.spec, *p.bricks, ...);
///   else Pipeline::convert(scan, p.chosen.spec, ...);
/// @endcode

#include "render/Frame.h"
#include "scene/Pipeline.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace btv {

/// "gl", "cpu" (the backend a plan's volume is drawn by: what bounds it)
std::string_view toString(RenderBackend backend);

/// @brief What the conversions of one scan may use.
struct PlanBudget {
  RenderBackend backend = RenderBackend::Gl;
  /// GL: the most weight bytes one volume's upload holds (0: unknown, not checked). Not a
  /// bound on the CPU backend.
  std::uint64_t gpuBytes = 0;
  /// The memory the conversions may take (0: unknown, not checked): PlanBudget::freeMemory().
  std::uint64_t memoryBytes = 0;
  /// GL on a software renderer: the upload lands in this process's memory too, beside the
  /// converted weights.
  bool gpuInMemory = false;
  /// The volumes converted together (a layout's views with different filters): each gets an
  /// equal share of the memory. The GPU's bound is per volume (one is drawn at a time).
  int shares = 1;
  /// On the CPU backend, in PlanMode::Auto, whole conversions above this many bytes of weights
  /// convert on demand instead: a whole conversion converts the air and soft tissue too (the
  /// full chest CT Freudenthal, measured on 2 cores: 9.4 s and 4.1 GiB whole against 4.9 s and
  /// 2.5 GiB on demand, the same image).
  std::uint64_t cpuWholeBytes = kCpuWholeLimitBytes;
  static constexpr std::uint64_t kCpuWholeLimitBytes = 1ull << 30;
  /// The memory one volume may take.
  [[nodiscard]] std::uint64_t memoryShare() const;
  /// Three quarters of the memory free now (0 when unknown), as Pipeline::memoryBudget leaves
  /// beside what the process holds.
  static std::uint64_t freeMemory();
};

/// @brief How a plan may convert.
enum class PlanMode {
  Auto,    ///< whole where it fits (and on the CPU backend is not too large), else on demand
  Whole,   ///< every brick (`btvol render --dense`; a reference)
  OnDemand ///< only the bricks the isovalues can meet (btvol's default: the same image)
};

/// @brief What is asked of a plan.
struct PlanRequest {
  FilterSpec asked;
  /// The asked partition may be replaced by a coarser one that fits (a default choice);
  /// otherwise (a choice the user made) only the asked one is weighed.
  bool adapt = true;
  PlanMode mode = PlanMode::Auto;
  /// The isosurfaces an on-demand conversion converts for (empty: whole only).
  std::vector<float> isovalues;
  /// On demand: voxels per brick edge (0: 4, or 2 where the 4³ bricks' active set would not
  /// fit the GPU).
  int brickSize = 0;
  PrecisionPolicy precision = PrecisionPolicy::Auto;
  Padding padding;
};

/// @brief One way to convert that a plan weighed, with its costs.
struct PlanOption {
  FilterSpec spec;
  bool onDemand = false;
  Precision precision = Precision::Float32;
  /// What the renderer holds: the whole weights, or on demand an estimate of the active set's
  /// (OnDemandPlan::gpuBytes). On GL this is what must fit the GPU.
  std::uint64_t weightBytes = 0;
  /// The conversion's peak in memory: whole, the convolution's allocation; on demand, the
  /// pages of the needed bricks and the convolution's buffers. With PlanBudget::gpuInMemory
  /// the upload is added.
  std::uint64_t memoryBytes = 0;
  std::size_t neededBricks = 0, totalBricks = 0; ///< on demand
  int brickSize = 0;                             ///< on demand
  bool fitsGpu = true, fitsMemory = true;
  /// Whole on the CPU backend: the weights are at most PlanBudget::cpuWholeBytes (above it
  /// the asked partition converts on demand, faster to its first image and in less memory).
  bool wholeSizeOk = true;
  [[nodiscard]] bool fits() const { return fitsGpu && fitsMemory && wholeSizeOk; }
};

/// @brief How the plan turned out.
enum class PlanOutcome {
  AsAsked,         ///< the asked partition, whole
  AskedOnDemand,   ///< the asked partition, on demand
  Coarser,         ///< a coarser partition, whole
  CoarserOnDemand, ///< a coarser partition, on demand
  Refused          ///< nothing weighed fits
};

/// @brief A plan: what to convert, and everything weighed on the way, for the reasons.
struct ConversionPlan {
  PlanOutcome outcome = PlanOutcome::Refused;
  PlanOption chosen;                  ///< where possible()
  std::optional<OnDemandPlan> bricks; ///< where chosen.onDemand: which bricks to convert
  std::vector<PlanOption> weighed;    ///< every option weighed, in order, the chosen one last
  PlanRequest request;
  PlanBudget budget;
  IVec3 dims = IVec3::Zero(); ///< the scan's samples
  std::string source;         ///< the scan's name, for messages
  [[nodiscard]] bool possible() const { return outcome != PlanOutcome::Refused; }
  [[nodiscard]] bool onDemand() const { return possible() && chosen.onDemand; }
  /// A partition other than the asked one.
  [[nodiscard]] bool changed() const {
    return outcome == PlanOutcome::Coarser || outcome == PlanOutcome::CoarserOnDemand;
  }
};

/// @brief The planner. Partitions are weighed finest first, from the asked one (with `adapt`)
/// to Freudenthal. On the GL backend every whole conversion comes before any on-demand one (a
/// coarser partition converted whole keeps its isovalues free to move); on the CPU backend the
/// asked partition comes first, whole or on demand, wherever the memory fits it.
struct Planner {
  /// Plans the conversion of `scan` (on demand bounds its bricks: a fraction of a second to a
  /// few seconds for a full clinical series, per partition weighed).
  static ConversionPlan plan(const ScalarVolume &scan, const PlanRequest &request,
                             const PlanBudget &budget);
  /// The whole conversions alone, from the scan's size (no bounds): for a choice weighed
  /// before a scan is at hand.
  static ConversionPlan planWhole(const IVec3 &scanDims, const PlanRequest &request,
                                  const PlanBudget &budget);
  /// What a whole conversion of `spec` costs on a scan of `scanDims` samples (`precision`
  /// Auto: fp16 above Pipeline::kFp32LimitBytes).
  static PlanOption whole(const IVec3 &scanDims, const FilterSpec &spec, const PlanBudget &budget,
                          PrecisionPolicy precision = PrecisionPolicy::Auto);
  /// The plan and its reasons in one paragraph, in btvol's words (English).
  static std::string describe(const ConversionPlan &plan);
  /// "1180 MiB"
  static std::string mib(std::uint64_t bytes);
};

} // namespace btv
