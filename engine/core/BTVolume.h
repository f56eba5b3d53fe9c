#pragma once
/// @file BTVolume.h
/// @brief A BT volume: one cubic Bézier tetrahedron per tetrahedron of a κ-partition of an
/// Nx×Ny×Nz voxel grid (thesis §4.1.3), with C0-shared weight storage.
///
/// Every distinct domain point is stored once. Weights live on a storage grid of
/// (Nx+1)×(Ny+1)×(Nz+1) voxel slots × pointTypeCount() point types; slot (v, t) holds the domain
/// point at 6·v + pointType(t) (in sixths of a voxel). Slots whose point falls outside the closed
/// domain [0, N] are kept at zero and unused.
///
/// Voxel (0,0,0) of the volume spans lattice coordinates [latticeOffset, latticeOffset + 1].
///
/// Usage:
/// @code
///   BTVolume v(PartitionKind::FaceCentered, {63, 63, 92}, {0, 0, 0});
///   v.setWeight(v.slot({1, 2, 3}, 5), 1.0f);
///   auto s = v.sample({10.5, 3.25, 7.0}); // value and gradient in lattice units
/// @endcode

#include "core/BezierTet.h"
#include "core/Partition.h"
#include "core/Placement.h"
#include "core/ScalarVolume.h"

#include <Eigen/Core>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace btv {

enum class Precision : int { Float32 = 0, Float16 = 1 };

/// Zeroed memory for `bytes`: a block of at least kPagedBlockBytes is mapped from the system on
/// its own pages, page-aligned and backed by ordinary pages rather than transparent huge pages
/// (a huge page would make one written weight take 2 MiB of an on-demand volume's memory), so
/// that its pages are exactly those touchedWeightBytes counts and use no memory until written.
/// Smaller blocks come from calloc. Null when the system refuses.
void *allocateZeroed(std::size_t bytes) noexcept;
/// Frees a block of allocateZeroed(`bytes`).
void freeZeroed(void *p, std::size_t bytes) noexcept;
/// Blocks from this size on are mapped on pages of their own (allocateZeroed).
inline constexpr std::size_t kPagedBlockBytes = std::size_t{4} << 20;

/// @brief Allocates zeroed memory from the system (allocateZeroed) and leaves new elements as they
/// are: large blocks come as fresh pages, which use no memory until written. Only for trivial
/// types grown from empty (resize on an empty vector yields zeros).
template <typename T> struct ZeroedAllocator {
  using value_type = T;
  ZeroedAllocator() = default;
  template <typename U> ZeroedAllocator(const ZeroedAllocator<U> &) noexcept {} // NOLINT
  T *allocate(std::size_t n) {
    if (n > std::numeric_limits<std::size_t>::max() / sizeof(T))
      throw std::bad_alloc();
    void *p = allocateZeroed(n * sizeof(T));
    if (p == nullptr)
      throw std::bad_alloc();
    return static_cast<T *>(p);
  }
  void deallocate(T *p, std::size_t n) noexcept { freeZeroed(p, n * sizeof(T)); }
  /// Value-initialisation writes nothing: the memory is zero already.
  template <typename U> void construct(U *) noexcept {}
  template <typename U, typename... A> void construct(U *p, A &&...args) {
    ::new (static_cast<void *>(p)) U(std::forward<A>(args)...);
  }
  template <typename U> bool operator==(const ZeroedAllocator<U> &) const noexcept { return true; }
};

/// @brief A BT volume's weights: copied with the volume, or shared with the earlier on-demand
/// volume that an extension continues (BTVolume::shareWeights). An extension writes only the
/// storage that no volume sharing it has written (`written`), so the earlier volume's weights
/// never change under a reader, and its kept bricks are not copied.
class WeightStorage {
public:
  using Floats = std::vector<float, ZeroedAllocator<float>>;
  using Halves = std::vector<std::uint16_t, ZeroedAllocator<std::uint16_t>>;
  WeightStorage() = default;
  WeightStorage(const WeightStorage &o) : m_p(o.m_p ? std::make_shared<Store>(*o.m_p) : nullptr) {}
  WeightStorage &operator=(const WeightStorage &o) {
    if (this != &o)
      m_p = o.m_p ? std::make_shared<Store>(*o.m_p) : nullptr;
    return *this;
  }
  WeightStorage(WeightStorage &&) noexcept = default;
  WeightStorage &operator=(WeightStorage &&) noexcept = default;
  ~WeightStorage() = default;

  [[nodiscard]] const Floats &w32() const { return m_p ? m_p->w32 : empty().w32; }
  Floats &w32() { return own().w32; }
  [[nodiscard]] const Halves &w16() const { return m_p ? m_p->w16 : empty().w16; }
  Halves &w16() { return own().w16; }
  /// On demand: the voxel bricks whose storage, +1 layers included, conversions have written
  /// into these weights, for every volume that shares them.
  struct Written {
    std::vector<std::uint8_t> bricks; ///< nonzero: written
    int brickSize = 0;
  };
  /// The weights' record of what is written (null: no weights). Shared, so a const volume's too:
  /// read and written by conversions only, which run one at a time.
  [[nodiscard]] Written *written() const { return m_p ? &m_p->written : nullptr; }
  /// Shares `other`'s weights (what is written here shows there, and the other way).
  void share(const WeightStorage &other) { m_p = other.m_p; }
  [[nodiscard]] bool sharedWith(const WeightStorage &other) const {
    return m_p != nullptr && m_p == other.m_p;
  }

private:
  struct Store {
    Floats w32;
    Halves w16;
    Written written;
  };
  static const Store &empty();
  Store &own() {
    if (!m_p)
      m_p = std::make_shared<Store>();
    return *m_p;
  }
  std::shared_ptr<Store> m_p;
};

class BTVolume {
public:
  BTVolume() = default;
  BTVolume(PartitionKind partition, const IVec3 &dims, const IVec3 &latticeOffset,
           Continuity continuity = Continuity::C0, Precision precision = Precision::Float32);

  [[nodiscard]] const Partition &partition() const { return *m_partition; }
  [[nodiscard]] PartitionKind partitionKind() const { return m_partition->kind(); }
  [[nodiscard]] Continuity continuity() const { return m_continuity; }
  void setContinuity(Continuity c) { m_continuity = c; }
  [[nodiscard]] const IVec3 &dims() const { return m_dims; }
  [[nodiscard]] const IVec3 &latticeOffset() const { return m_offset; }
  [[nodiscard]] IVec3 storageDims() const { return m_dims + IVec3::Ones(); }
  [[nodiscard]] Precision precision() const { return m_precision; }
  [[nodiscard]] std::int64_t voxelCount() const {
    return static_cast<std::int64_t>(m_dims[0]) * m_dims[1] * m_dims[2];
  }

  Placement placement;
  /// The scan this volume was convolved from (none: not known, as for a .btv file): what the
  /// renderers fill a clip plane's cut with (Clipping::caps), met in patient space through each
  /// one's own placement.
  std::shared_ptr<const ScalarVolume> source;
  /// Near-background pruning of bricks (see docs/format.md, chunk PRUN); empty when not pruned.
  struct Pruning {
    float background = 0.0f;
    float epsilon = 0.0f;
    int brickSize = 0;               ///< brick edge in voxels
    IVec3 brickDims = IVec3::Zero(); ///< bricks per axis
    std::vector<std::uint8_t> keep;  ///< one byte per brick, X fastest: 1 kept, 0 pruned
    bool operator==(const Pruning &) const = default;
  };
  std::optional<Pruning> pruning;
  /// @brief An on-demand conversion (Pipeline::convertOnDemand): only the voxel bricks of
  /// `brickSize`³ marked in `present` hold weights (with the +1 layer they share), converted for
  /// the isosurfaces at `isovalues`, which are the only ones it draws exactly.
  struct Coverage {
    int brickSize = 4;
    std::shared_ptr<const std::vector<std::uint8_t>> present; ///< per voxel brick, X fastest
    std::vector<float> isovalues;
    std::size_t converted = 0; ///< bricks marked in `present`
    /// The conversions of this volume's lineage so far (each extension of an earlier one counts
    /// one), and for each brick the last of them that needed it (0: none on record): the
    /// least recently used bricks are the first evicted under a memory budget.
    std::uint32_t generation = 0;
    std::shared_ptr<const std::vector<std::uint32_t>> lastUsed;
    /// Bricks the conversion that made this volume dropped to stay within its budget.
    std::size_t evicted = 0;
    /// The memory its converted bricks' weights take: whole pages (touchedWeightBytes). 0: not
    /// known, then their share of the weights.
    std::uint64_t residentBytes = 0;
    [[nodiscard]] bool covers(float iso) const {
      return std::find(isovalues.begin(), isovalues.end(), iso) != isovalues.end();
    }
  };
  /// Set for an on-demand volume; a dense one holds every brick.
  std::optional<Coverage> coverage;
  /// Free-form provenance (filter, source scan, fit errors, ...), written to .btv files.
  std::map<std::string, std::string> metadata;

  // --- storage -------------------------------------------------------------------------------
  [[nodiscard]] std::size_t weightCount() const { return m_count; }
  [[nodiscard]] std::size_t slot(const IVec3 &storageVoxel, int type) const {
    const IVec3 s = storageDims();
    return ((static_cast<std::size_t>(storageVoxel[2]) * s[1] + storageVoxel[1]) * s[0] +
            storageVoxel[0]) *
               static_cast<std::size_t>(m_types) +
           type;
  }
  /// Storage voxel and type of a slot.
  void slotCoords(std::size_t slot, IVec3 &storageVoxel, int &type) const;
  /// Position of a slot's domain point, in sixths relative to the domain's origin corner.
  [[nodiscard]] IVec3 slotPoint(std::size_t slot) const;
  /// Whether the slot's point lies inside the closed domain (otherwise it is unused).
  [[nodiscard]] bool slotInDomain(std::size_t slot) const;
  /// Slot of the domain point at `sixths` (relative to the domain origin); -1 if outside or no
  /// domain point.
  [[nodiscard]] std::int64_t slotOfPoint(const IVec3 &sixths) const;

  [[nodiscard]] float weight(std::size_t slot) const;
  void setWeight(std::size_t slot, float w);
  /// fp32 weights; empty when precision() is Float16.
  [[nodiscard]] const auto &weights32() const { return m_store.w32(); }
  auto &weights32() { return m_store.w32(); }
  /// fp16 weights as raw IEEE binary16 bits; empty when precision() is Float32.
  [[nodiscard]] const auto &weights16() const { return m_store.w16(); }
  auto &weights16() { return m_store.w16(); }
  /// The weights' storage, for an on-demand extension that continues this volume's
  /// (shareWeights) rather than copying its bricks.
  [[nodiscard]] const WeightStorage &storage() const { return m_store; }
  WeightStorage &storage() { return m_store; }
  /// Takes `earlier`'s weights as this volume's own, shared (same geometry, partition and
  /// precision): an extension writes its new bricks into them. False, and nothing changed,
  /// where the volumes differ.
  bool shareWeights(const BTVolume &earlier);
  /// Whether this volume's weights are `other`'s (shareWeights).
  [[nodiscard]] bool sharesWeightsWith(const BTVolume &other) const {
    return m_store.sharedWith(other.m_store);
  }
  /// Converts storage precision. Shared points stay shared, so C0 is kept exactly.
  void setPrecision(Precision p);
  [[nodiscard]] std::size_t weightBytes() const {
    return m_count * (m_precision == Precision::Float16 ? 2 : 4);
  }
  /// The bytes of weights that take memory: all of them, or the pages an on-demand volume's
  /// converted bricks write (the others are never written and take none).
  [[nodiscard]] std::size_t residentWeightBytes() const {
    if (!coverage || !coverage->present || coverage->present->empty())
      return weightBytes();
    if (coverage->residentBytes > 0)
      return std::min<std::size_t>(coverage->residentBytes, weightBytes());
    return static_cast<std::size_t>(static_cast<double>(weightBytes()) *
                                    static_cast<double>(coverage->converted) /
                                    static_cast<double>(coverage->present->size()));
  }

  // --- tetrahedra ------------------------------------------------------------------------------
  /// Offset (in slots) from slot(voxel, 0)'s base to the weight of tet h's multi-index a.
  [[nodiscard]] std::int64_t gatherDelta(int h, int a) const {
    return m_gather[h * kCubicCount + a];
  }
  [[nodiscard]] std::size_t voxelBase(const IVec3 &voxel) const { return slot(voxel, 0); }
  /// The 20 Bernstein weights of tetrahedron h of voxel v (0 ≤ v < dims).
  [[nodiscard]] BezierTet::Weights gather(const IVec3 &voxel, int h) const;

  // --- evaluation ------------------------------------------------------------------------------
  struct Sample {
    double value;
    Eigen::Vector3d gradient; ///< per lattice unit
  };
  /// Whether lattice point p lies in the closed domain.
  [[nodiscard]] bool contains(const Eigen::Vector3d &lattice) const;
  /// Value and gradient at lattice point p; NaN outside the domain.
  [[nodiscard]] Sample sample(const Eigen::Vector3d &lattice) const;
  [[nodiscard]] double value(const Eigen::Vector3d &lattice) const { return sample(lattice).value; }

private:
  const Partition *m_partition = &Partition::get(PartitionKind::Freudenthal);
  Continuity m_continuity = Continuity::C0;
  Precision m_precision = Precision::Float32;
  IVec3 m_dims = IVec3::Zero();
  IVec3 m_offset = IVec3::Zero();
  int m_types = 0;
  std::size_t m_count = 0;
  // Zeroed lazily by the system (allocateZeroed): an on-demand volume's unconverted weights
  // take no memory until written.
  WeightStorage m_store;
  std::vector<std::int64_t> m_gather;
};

/// The 65536 binary16 values as floats, indexed by their bits (exact).
const float *halfToFloatTable();
/// An IEEE binary16 value (its bits) as a float: a table lookup, exact.
inline float halfToFloat(std::uint16_t h) {
  static const float *const table = halfToFloatTable();
  return table[h];
}
/// A float rounded to the nearest binary16 value (its bits).
std::uint16_t floatToHalf(float f);

} // namespace btv
