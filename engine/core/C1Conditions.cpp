#include "core/C1Conditions.h"

#include "core/BTVolume.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cassert>
#include <tuple>

namespace btv {

namespace {

bool sameVertexSet(std::array<IVec3, 3> a, std::array<IVec3, 3> b) {
  auto less = [](const IVec3 &x, const IVec3 &y) {
    return std::tie(x[0], x[1], x[2]) < std::tie(y[0], y[1], y[2]);
  };
  std::sort(a.begin(), a.end(), less);
  std::sort(b.begin(), b.end(), less);
  return a == b;
}

std::array<IVec3, 3> faceOf(const std::array<IVec3, 4> &t, int apex, const IVec3 &shift) {
  std::array<IVec3, 3> f;
  int n = 0;
  for (int m = 0; m < 4; ++m)
    if (m != apex)
      f[n++] = t[m] + shift;
  return f;
}

std::vector<FaceAdjacency> buildAdjacencies(PartitionKind kind) {
  const Partition &p = Partition::get(kind);
  std::vector<FaceAdjacency> out;
  for (int h = 0; h < p.tetCount(); ++h)
    for (int apex = 0; apex < 4; ++apex) {
      const auto face = faceOf(p.tet(h), apex, IVec3::Zero());
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            for (int h2 = 0; h2 < p.tetCount(); ++h2) {
              const IVec3 dv(dx, dy, dz);
              if (dv.isZero() && h2 == h)
                continue;
              for (int apex2 = 0; apex2 < 4; ++apex2) {
                if (!sameVertexSet(face, faceOf(p.tet(h2), apex2, 6 * dv)))
                  continue;
                // List each pair once: the neighbour must come "after" (voxel 0, h).
                if (std::make_tuple(dz, dy, dx, h2) > std::make_tuple(0, 0, 0, h))
                  out.push_back({h, apex, dv, h2, apex2});
              }
            }
    }
  return out;
}

} // namespace

const std::vector<FaceAdjacency> &faceAdjacencies(PartitionKind kind) {
  static const std::array<std::vector<FaceAdjacency>, 3> table = {
      buildAdjacencies(PartitionKind::Freudenthal), buildAdjacencies(PartitionKind::FaceDivided),
      buildAdjacencies(PartitionKind::FaceCentered)};
  return table[static_cast<int>(kind)];
}

std::vector<PointCondition> c1Conditions(PartitionKind kind, const FaceAdjacency &adj) {
  const Partition &p = Partition::get(kind);
  const auto &t = p.tet(adj.tet);
  // Order t as (a, b, c, d) with d the apex.
  std::array<IVec3, 4> v;
  int n = 0;
  for (int m = 0; m < 4; ++m)
    if (m != adj.apex)
      v[n++] = t[m];
  v[3] = t[adj.apex];
  const IVec3 dPrime = p.tet(adj.neighbourTet)[adj.neighbourApex] + 6 * adj.neighbourVoxel;

  Eigen::Matrix3d m;
  for (int c = 0; c < 3; ++c)
    m.col(c) = (v[c] - v[3]).cast<double>();
  const Eigen::Vector3d abc = m.fullPivLu().solve((dPrime - v[3]).cast<double>());
  const std::array<double, 4> beta{abc[0], abc[1], abc[2], 1.0 - abc.sum()};

  auto point = [&](int i, int j, int k, int l, const IVec3 &d) -> IVec3 {
    const IVec3 s = i * v[0] + j * v[1] + k * v[2] + l * d;
    assert(s[0] % 3 == 0 && s[1] % 3 == 0 && s[2] % 3 == 0);
    return s / 3;
  };

  std::vector<PointCondition> out;
  for (int i = 2; i >= 0; --i)
    for (int j = 2 - i; j >= 0; --j) {
      const int k = 2 - i - j;
      PointCondition c;
      c.terms.emplace_back(point(i, j, k, 1, dPrime), 1.0);
      c.terms.emplace_back(point(i + 1, j, k, 0, v[3]), -beta[0]);
      c.terms.emplace_back(point(i, j + 1, k, 0, v[3]), -beta[1]);
      c.terms.emplace_back(point(i, j, k + 1, 0, v[3]), -beta[2]);
      c.terms.emplace_back(point(i, j, k, 1, v[3]), -beta[3]);
      out.push_back(std::move(c));
    }
  return out;
}

Eigen::SparseMatrix<double, Eigen::RowMajor> c1ConditionMatrix(const BTVolume &volume) {
  const PartitionKind kind = volume.partitionKind();
  std::vector<std::vector<PointCondition>> perAdj;
  const auto &adjs = faceAdjacencies(kind);
  for (const auto &a : adjs)
    perAdj.push_back(c1Conditions(kind, a));

  std::vector<Eigen::Triplet<double>> trip;
  int row = 0;
  const IVec3 &n = volume.dims();
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0]; ++x) {
        const IVec3 v(x, y, z);
        for (std::size_t a = 0; a < adjs.size(); ++a) {
          const IVec3 w = v + adjs[a].neighbourVoxel;
          if ((w.array() < 0).any() || (w.array() >= n.array()).any())
            continue;
          for (const PointCondition &c : perAdj[a]) {
            for (const auto &[pt, coeff] : c.terms) {
              const std::int64_t s = volume.slotOfPoint(6 * v + pt);
              assert(s >= 0);
              if (coeff != 0.0)
                trip.emplace_back(row, static_cast<int>(s), coeff);
            }
            ++row;
          }
        }
      }
  Eigen::SparseMatrix<double, Eigen::RowMajor> c(row,
                                                 static_cast<Eigen::Index>(volume.weightCount()));
  c.setFromTriplets(trip.begin(), trip.end());
  return c;
}

} // namespace btv
