#pragma once
/// @file Bricks.h
/// @brief Per-brick weight ranges of a BT volume, for hierarchical culling and near-background
/// pruning.
///
/// A brick is a cube of B×B×B voxels (B a power of two; the last brick on each axis may be
/// smaller). Its range bounds every Bernstein weight of every tetrahedron of its voxels, so by
/// the convex hull property (thesis §3.3.1) no isosurface outside [lo, hi] passes through it.
///
/// Usage:
/// @code
///   BrickRanges r = brickRanges(volume, 4);
///   BTVolume::Pruning p = pruneBackground(r, defaultBackground(volume), 0.01f * span);
///   // p.keep[b] == 0: brick b holds no isosurface above background + epsilon.
/// @endcode

#include "core/BTVolume.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace btv {

/// @brief The weight range of each brick of a BT volume.
struct BrickRanges {
  int brickSize = 4;
  IVec3 brickDims = IVec3::Zero(); ///< bricks per axis: ceil(dims / brickSize)
  std::vector<float> lo, hi;       ///< per brick, X fastest
  float volumeLo = 0.0f, volumeHi = 0.0f;

  [[nodiscard]] std::size_t count() const { return lo.size(); }
  [[nodiscard]] std::size_t index(const IVec3 &b) const {
    return (static_cast<std::size_t>(b[2]) * brickDims[1] + b[1]) * brickDims[0] + b[0];
  }
};

/// Computes the range of the weights each brick's tetrahedra use (a conservative bound: every
/// in-domain slot of the brick's storage voxels and their +1 neighbours). `brickSize` must be a
/// power of two from 1 to 64. With `present` (an on-demand volume's converted bricks, of
/// `brickSize`³), only those are read: the others hold zeros and get the range [0, 0].
BrickRanges brickRanges(const BTVolume &volume, int brickSize,
                        const std::vector<std::uint8_t> *present = nullptr);
/// brickRanges(volume, earlier.brickSize, &present), with the ranges of the bricks present in
/// both `earlierPresent` and `present` taken from `earlier`: for an on-demand extension that
/// shares the earlier volume's weights (BTVolume::shareWeights), whose kept bricks are unchanged.
/// Only the new bricks are read.
BrickRanges extendBrickRanges(const BTVolume &volume, const BrickRanges &earlier,
                              const std::vector<std::uint8_t> &earlierPresent,
                              const std::vector<std::uint8_t> &present);

/// The background value a scan's BT volume is pruned against: −1000 (air in HU) for CT, 0
/// otherwise (8-bit and MR scans). CT is recognised from the metadata's modality or from weights
/// below −500.
float defaultBackground(const BTVolume &volume, const BrickRanges &ranges);

/// Marks bricks whose weights all lie at or below background + epsilon as pruned: no isosurface
/// above that value passes through them. The band includes everything below the background too,
/// so CT padding outside the field of view (−2000, −3024 HU) is pruned with the air.
BTVolume::Pruning pruneBackground(const BrickRanges &ranges, float background, float epsilon);

/// Bricks of `brickSize`³ (≥ 1) per axis over `voxels` voxels: at least one, the last one partial.
inline IVec3 brickGrid(const IVec3 &voxels, int brickSize) {
  IVec3 g;
  for (int c = 0; c < 3; ++c)
    g[c] = std::max(1, (voxels[c] + brickSize - 1) / brickSize);
  return g;
}

/// Inclusive input ranges [first, second] along one axis, one per output index.
using AxisWindows = std::vector<std::pair<int, int>>;

/// The minimum and maximum of `values` (`dims`, X fastest) over boxes: output (i, j, k) is the
/// box windows[0][i] × windows[1][j] × windows[2][k] (each within [0, dims[c] − 1] and not
/// empty). Separable, in three passes on all cores, in z-slabs: the work is about the input's
/// size times the windows' overlap, and the memory a few slices. `lo` and `hi` are resized to
/// the output (X fastest); `lo` may be null when only the maximum is needed.
void boxMinMax(const float *values, const IVec3 &dims, const std::array<AxisWindows, 3> &windows,
               std::vector<float> *lo, std::vector<float> &hi);

/// The runs [x0, x1) of storage row (y, z) of a volume `nx` storage voxels wide that the
/// selected voxel bricks (`bricks`, nonzero, of B³ voxels, `brickDims` per axis, X fastest)
/// hold, each brick with the +1 layer it shares with its neighbours: sorted and merged. What an
/// on-demand conversion computes, copies and stores.
void brickRowSegments(const std::vector<std::uint8_t> &bricks, const IVec3 &brickDims, int B,
                      int nx, int y, int z, std::vector<std::pair<int, int>> &segments);

/// Removes from the sorted, disjoint half-open runs `runs` every point of the sorted, disjoint
/// runs `remove` (what brickRowSegments gives): the runs left, sorted.
void subtractSegments(std::vector<std::pair<int, int>> &runs,
                      const std::vector<std::pair<int, int>> &remove);

/// The system's page size in bytes (4096 where it does not say).
std::uint64_t pageBytes();
/// The memory the weights of the selected voxel bricks (`bricks`, as for brickRowSegments)
/// take in a volume's storage of `storageDims` storage voxels of `types` weights of
/// `elementBytes` each: whole pages (pageBytes(); the weights lie on page-aligned ordinary
/// pages of their own, allocateZeroed), as the system hands them out, since an on-demand
/// volume's other weights are never written (nor read) and take none. Bricks whose rows meet
/// in a page share it; a storage row of 2³ bricks is often a page or two, so this can be a few
/// times the selected bricks' own share of the weights.
std::uint64_t touchedWeightBytes(const std::vector<std::uint8_t> &bricks, const IVec3 &brickDims,
                                 int B, const IVec3 &storageDims, int types, int elementBytes);

/// @brief Converted bricks on their way to the renderer while the rest still convert
/// (ConvolveOptions::onSlab, Renderer::append): the voxel bricks' weight ranges, and the weights
/// of the storage bricks the ones that hold an isovalue read, packed as the renderer stores them
/// (storage voxels X fastest inside each storage brick, every point type of a voxel together).
/// An immutable copy: the conversion goes on writing the volume meanwhile.
struct BrickBatch {
  int brickSize = 4;
  Precision precision = Precision::Float32;
  int types = 0;                      ///< weights per storage voxel
  std::vector<std::uint32_t> bricks;  ///< voxel bricks, in the layout of brickRanges
  std::vector<float> lo, hi;          ///< per voxel brick: the range of its weights
  std::vector<std::uint8_t> holds;    ///< per voxel brick: its range contains an isovalue
  std::vector<std::uint32_t> storage; ///< storage bricks (of brickSize³ storage voxels, X fastest)
  std::vector<std::uint64_t> start;   ///< per storage brick: its first byte in `data`
  std::vector<std::uint8_t> data;     ///< the storage bricks' weights, one after the other
  [[nodiscard]] std::uint64_t bytes() const {
    return data.size() + (bricks.size() + storage.size()) * 16u;
  }
};

/// The storage bricks per axis of a volume of `voxels` voxels: its (voxels + 1) storage voxels in
/// bricks of `brickSize`³ (a voxel brick reads its own and, on its last layer, the next ones').
inline IVec3 storageBrickGrid(const IVec3 &voxels, int brickSize) {
  IVec3 g;
  for (int c = 0; c < 3; ++c)
    g[c] = (voxels[c] + 1 + brickSize - 1) / brickSize;
  return g;
}

/// The storage voxels in storage brick `s` (of `brickSize`³, X fastest over storageBrickGrid) of
/// `volume`: fewer on the last layer of each axis.
std::uint64_t storageBrickVoxels(const BTVolume &volume, int brickSize, std::size_t s);
/// Copies the weights of storage brick `s` of `volume` to `dst` as the renderer stores them:
/// storage voxels X fastest, every point type of a voxel together (storageBrickVoxels times a
/// voxel's weights, in the volume's precision).
void copyStorageBrick(const BTVolume &volume, int brickSize, std::size_t s, std::uint8_t *dst);

/// The storage bricks voxel brick `b` reads (its own and its +1 neighbours that exist), appended
/// to `out` as indices X fastest.
void storageBricksOf(const IVec3 &b, const IVec3 &storageBricks, std::vector<std::uint32_t> &out);

/// The voxel bricks (of `brickSize`³, nonzero in `selected`, which may be null: all) whose
/// weights lie wholly in the storage slices [zFrom, zTo) of `volume`'s storage: a voxel brick
/// reads the storage slices from its first to one past its last voxel.
std::vector<std::uint32_t> bricksInSlices(const IVec3 &voxels, int brickSize,
                                          const std::vector<std::uint8_t> *selected, int zFrom,
                                          int zTo);

/// Packs `bricks` of `volume` (voxel bricks of `brickSize`³, their weights final) for the
/// renderer: their ranges and, for those whose range contains one of `isovalues`, the storage
/// bricks they read.
BrickBatch packBricks(const BTVolume &volume, int brickSize,
                      const std::vector<std::uint32_t> &bricks,
                      const std::vector<float> &isovalues);

} // namespace btv
