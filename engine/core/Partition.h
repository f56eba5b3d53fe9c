#pragma once
/// @file Partition.h
/// @brief κ-partitions of the unit voxel into tetrahedra (thesis §4.1.2) and the shared
/// domain-point layout of cubic Bézier tetrahedra on them.
///
/// All geometry is kept exact in "sixths": integer coordinates in units of 1/6 voxel. Every
/// tetrahedron vertex (cube corners, face centres, the cube centre) and every cubic domain point of
/// the three partitions has integer coordinates in that unit.
///
/// Usage:
/// @code
///   const Partition &p = Partition::get(PartitionKind::FaceCentered);
///   auto loc = p.locate({0.2, 0.7, 0.1}); // tetrahedron index and barycentric coordinates
///   int types = p.pointTypeCount();       // 111 weights stored per voxel under C0
/// @endcode

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace btv {

using IVec3 = Eigen::Vector3i;

enum class PartitionKind : int { Freudenthal = 0, FaceDivided = 1, FaceCentered = 2 };

/// Continuity imposed between neighbouring tetrahedra of a BT volume.
enum class Continuity : int { C0 = 0, C1 = 1, C1Soft = 2 };

std::string_view toString(PartitionKind kind);
std::string_view toString(Continuity c);
std::optional<PartitionKind> parsePartition(std::string_view name);
std::optional<Continuity> parseContinuity(std::string_view name);
inline constexpr std::array<PartitionKind, 3> kAllPartitions{
    PartitionKind::Freudenthal, PartitionKind::FaceDivided, PartitionKind::FaceCentered};
inline constexpr std::array<Continuity, 3> kAllContinuities{Continuity::C0, Continuity::C1,
                                                            Continuity::C1Soft};

/// Number of the 20 cubic multi-indices (i,j,k,l), i+j+k+l = 3.
inline constexpr int kCubicCount = 20;

/// @brief The 20 multi-indices of a cubic Bézier tetrahedron, in a fixed order
/// (lexicographically descending: 3000, 2100, 2010, 2001, 1200, ...).
const std::array<std::array<int, 4>, kCubicCount> &cubicMultiIndices();
/// Index of multi-index (i,j,k,l) in cubicMultiIndices(); -1 if the entries do not sum to 3.
int cubicIndex(int i, int j, int k, int l);

/// @brief Where a stored weight lives: a point type of the canonical voxel plus the voxel offset
/// (each component 0 or 1) from the voxel that owns the tetrahedron.
struct PointRef {
  int type = 0;
  IVec3 voxelOffset = IVec3::Zero();
};

/// Result of point location inside the unit voxel.
struct Location {
  int tet = 0;
  Eigen::Vector4d bary = Eigen::Vector4d::Zero();
};

/// @brief One κ-partition: its tetrahedra and the C0-shared domain-point types.
class Partition {
public:
  static const Partition &get(PartitionKind kind);

  [[nodiscard]] PartitionKind kind() const { return m_kind; }
  [[nodiscard]] int tetCount() const { return static_cast<int>(m_tets.size()); }
  /// Vertices of tetrahedron h in sixths, positively oriented.
  [[nodiscard]] const std::array<IVec3, 4> &tet(int h) const { return m_tets[h]; }

  /// Number of distinct domain-point classes per voxel under translation (27, 54 or 111).
  [[nodiscard]] int pointTypeCount() const { return static_cast<int>(m_types.size()); }
  /// Position of point type t within the voxel, in sixths, each component in [0,6).
  [[nodiscard]] const IVec3 &pointType(int t) const { return m_types[t]; }
  /// Domain point of tetrahedron h with multi-index index a, in sixths relative to its voxel.
  [[nodiscard]] IVec3 domainPoint(int h, int a) const;
  /// Stored weight referenced by tetrahedron h's multi-index a.
  [[nodiscard]] const PointRef &pointRef(int h, int a) const { return m_refs[h][a]; }
  /// Type index and voxel offset of an arbitrary point given in sixths; nullopt if it is no domain
  /// point of this partition.
  [[nodiscard]] std::optional<PointRef> classify(const IVec3 &sixths) const;

  /// Smallest positive distance, in sixths, between a domain point and a voxel face plane.
  [[nodiscard]] int layerSpacing() const { return m_layerSpacing; }

  /// Tetrahedron containing the local point q ∈ [0,1]³ and its barycentric coordinates.
  /// Points on shared faces and edges resolve to one of the touching tetrahedra, deterministically;
  /// barycentric coordinates may be negative by rounding only.
  [[nodiscard]] Location locate(const Eigen::Vector3d &q) const;
  /// Barycentric coordinates of local point q (voxel units) with respect to tetrahedron h.
  [[nodiscard]] Eigen::Vector4d barycentric(int h, const Eigen::Vector3d &q) const;
  /// Gradients of the four barycentric coordinates of tetrahedron h (rows), per voxel unit.
  [[nodiscard]] const Eigen::Matrix<double, 4, 3> &baryGradient(int h) const {
    return m_baryGrad[h];
  }
  /// Volume of tetrahedron h in voxel units.
  [[nodiscard]] double volume(int h) const;

private:
  explicit Partition(PartitionKind kind);

  PartitionKind m_kind;
  std::vector<std::array<IVec3, 4>> m_tets;
  std::vector<IVec3> m_types;
  std::vector<std::array<PointRef, kCubicCount>> m_refs;
  std::vector<Eigen::Matrix<double, 4, 3>> m_baryGrad;
  int m_layerSpacing = 1;
};

} // namespace btv
