#pragma once
/// @file Convolve.h
/// @brief Exact convolution of a scan with a BT filter, giving a BT volume (thesis §4.3, eq. 4.1).
///
/// Each result weight is a sum of scan samples times filter weights at the same domain-point
/// type: R_w(6v + r) = Σ_i A(i) · F_w(6(v - i) + r). The result therefore equals
/// R(P) = Σ_i A(i) F(P - i) everywhere, to floating-point rounding.
///
/// The result covers the scan's own domain: lattice [0, n-1] per axis (n-1 voxels). Samples
/// outside the scan that the filter reaches are supplied by the padding mode. Edge padding (the
/// default) repeats the border sample, so CT air at -1000 HU stays -1000 beyond the border and
/// creates no false surface there.
///
/// Usage:
/// @code
///   ConvolveOptions o; o.padding = {PadMode::Edge};
///   Result<BTVolume> r = convolve(scan, filterVolume, o, progress);
/// @endcode

#include "core/BTVolume.h"
#include "core/Bricks.h"
#include "core/Progress.h"
#include "core/Result.h"
#include "core/ScalarVolume.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace btv {

enum class PadMode { Zero, Edge, Constant };

struct Padding {
  PadMode mode = PadMode::Edge;
  float value = 0.0f; ///< used by PadMode::Constant
};

/// @brief How the convolution's inner loop runs. Both give the same weights, bit for bit (the
/// same products summed in the same order).
enum class ConvolveKernel {
  /// Each output point's whole stencil is summed in registers, 32 points of a row at a time:
  /// the accumulators are loaded and stored once per point instead of once per four taps.
  Blocked,
  /// Four taps at a time into a row of accumulators in memory (the reference).
  Rows
};

struct ConvolveOptions {
  Padding padding;
  ConvolveKernel kernel = ConvolveKernel::Blocked;
  /// Leave out the filter's taps below 1e-10 of its largest weight: the prefit fits' zeros,
  /// which come out of the solver as values below 1e-15 (their contribution to a weight is
  /// below 1e-16 of the largest sample's magnitude). Many of them are subnormal numbers, whose
  /// products cost the processor a hundred times a normal one's.
  bool dropNegligibleTaps = true;
  Precision precision = Precision::Float32;
  /// Refuse to start when the estimate (on demand: the selected bricks' pages of the weights,
  /// touchedWeightBytes, and the buffers) exceeds this many bytes; 0 means "available memory".
  std::uint64_t memoryLimit = 0;
  /// On demand: convolve only these voxel bricks (of `brickSize`³ voxels, in the layout of
  /// brickRanges(result, brickSize); nonzero = convert), each with the +1 layer of storage
  /// voxels it shares with its neighbours, so that every tetrahedron of a converted brick holds
  /// exactly the weights of the dense conversion. The other weights stay zero. Null: all.
  const std::vector<std::uint8_t> *bricks = nullptr;
  int brickSize = 4;
  /// After each slab of output storage slices, on the calling thread while no worker writes:
  /// the volume so far, whose storage slices [zFrom, zTo) are converted (the weights of the
  /// bricks that lie wholly in them are final: bricksInSlices, packBricks). Converted bricks
  /// stream to the renderer from here while the rest convert.
  std::function<void(const BTVolume &partial, int zFrom, int zTo)> onSlab;
  /// Converts the slabs from the last storage slice down: a camera looking down −z sees those
  /// first. The weights are the same.
  bool fromTheEnd = false;
  /// Once the result is allocated, before the first slab, on the calling thread: writes the
  /// weights the convolution does not compute (an on-demand extension copies the bricks an
  /// earlier conversion holds, copyBricks), so that each slab's partial volume holds them with
  /// the new ones. A failure ends the convolution with its error.
  std::function<Status(BTVolume &result)> prefill;
  /// On demand: voxel bricks (the layout of `bricks`) whose storage, +1 layers included, the
  /// result holds already (its weights shared with an earlier volume that shows them,
  /// BTVolume::shareWeights): not computed and never written, so that a reader of the earlier
  /// volume sees no write. Null: none.
  const std::vector<std::uint8_t> *skip = nullptr;
};

/// Copies the weights of the selected voxel bricks (of `brickSize`³, with their +1 layer) from
/// one volume to another of the same size, partition and precision: an on-demand conversion
/// keeps the bricks an earlier one converted.
Status copyBricks(const BTVolume &from, BTVolume &to, const std::vector<std::uint8_t> &bricks,
                  int brickSize);

/// The bricks of `bound` (convolutionBounds) whose range contains one of `isovalues`: what an
/// on-demand conversion for those isosurfaces converts (ConvolveOptions::bricks).
std::vector<std::uint8_t> bricksFor(const BrickRanges &bound, const std::vector<float> &isovalues);

/// Bytes of the convolution's own buffers (the padded input, the workers' rows), which it
/// frees when done.
std::uint64_t convolutionBufferBytes(const IVec3 &scanDims, const BTVolume &filter);
/// Bytes the convolution will allocate (result weights, padded input, worker buffers).
std::uint64_t estimateConvolutionBytes(const IVec3 &scanDims, const BTVolume &filter,
                                       Precision precision);
/// Physical memory currently available to the process, in bytes (0 if unknown).
std::uint64_t availableMemoryBytes();
/// This process's resident memory now (its RSS), in bytes (0 if unknown). On software OpenGL it
/// includes the GPU buffers.
std::uint64_t residentMemoryBytes();
/// Hands memory that was freed back to the system (glibc keeps freed large blocks in its heap
/// otherwise, so a closed scan would stay in the resident size). Cheap; call after large frees.
void returnFreedMemory();

/// Convolves `scan` with the BT filter. Runs on all cores, reports progress, and returns an error
/// (without allocating) if the memory estimate does not fit, or "cancelled" if cancelled.
Result<BTVolume> convolve(const ScalarVolume &scan, const BTVolume &filter,
                          const ConvolveOptions &options, const ProgressSink &progress = {});

/// @brief A bound, from the scan alone, of the weights each brick of `convolve(scan, filter)`
/// will hold, in the layout of brickRanges(result, brickSize): per brick, every weight lies in
/// [lo, hi]. A weight is Σ f·s over filter weights f and padded samples s, so with the samples
/// that reach the brick in [smin, smax] it lies within [P·smin − N·smax, P·smax − N·smin], where P
/// and N are the sums of the positive and of the negative filter weights of its point type
/// (N > 0 for Catmull-Rom's negative lobes); the bound widens that by fp16's rounding. No
/// convolution is run: a fraction of a second for a full clinical series. A brick whose bound
/// does not contain an isovalue holds none of its surface, so only the others need converting.
BrickRanges convolutionBounds(const ScalarVolume &scan, const BTVolume &filter, int brickSize,
                              const Padding &padding = {});

/// Value of the padded scan at integer lattice point i (used by tests and by the reference sum).
float paddedSample(const ScalarVolume &scan, const IVec3 &i, const Padding &padding);

} // namespace btv
