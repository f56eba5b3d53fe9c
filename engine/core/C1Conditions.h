#pragma once
/// @file C1Conditions.h
/// @brief C1 smoothness conditions between neighbouring cubic Bézier tetrahedra (thesis §3.3.2),
/// generated from the partition's geometry.
///
/// For adjacent tetrahedra t = (a,b,c,d) and t' = (a,b,c,d'), with β the barycentric coordinates
/// of d' with respect to t, C1 across the face abc holds iff for every i+j+k = 2
///   w'_{ijk1} = β_a w_{i+1,j,k,0} + β_b w_{i,j+1,k,0} + β_c w_{i,j,k+1,0} + β_d w_{i,j,k,1}.
/// (The formula printed in the thesis uses the barycentric position of the level-1 weight instead;
/// global cubics violate it, so the standard condition above is used.)

#include "core/Partition.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <vector>

namespace btv {

class BTVolume;

/// Two tetrahedra of the infinite shift-invariant partition that share a face.
struct FaceAdjacency {
  int tet = 0;                          ///< tetrahedron of the canonical voxel
  int apex = 0;                         ///< vertex of `tet` opposite the shared face
  IVec3 neighbourVoxel = IVec3::Zero(); ///< voxel offset of the neighbour (components -1..1)
  int neighbourTet = 0;
  int neighbourApex = 0;
};

/// One linear condition Σ coeff · w(point) = 0 on weights addressed by point (sixths, relative to
/// the canonical voxel's origin corner).
struct PointCondition {
  std::vector<std::pair<IVec3, double>> terms;
};

/// Every shared face of the canonical voxel's tetrahedra, each pair listed once.
const std::vector<FaceAdjacency> &faceAdjacencies(PartitionKind kind);
/// The 6 C1 conditions of one face adjacency.
std::vector<PointCondition> c1Conditions(PartitionKind kind, const FaceAdjacency &adj);

/// @brief All C1 conditions of a bounded BT volume, over its interior faces, as sparse rows on
/// the volume's storage slots.
Eigen::SparseMatrix<double, Eigen::RowMajor> c1ConditionMatrix(const BTVolume &volume);

} // namespace btv
