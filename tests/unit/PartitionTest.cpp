#include "core/Partition.h"

#include "TestUtil.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

using namespace btv;

class PartitionP : public ::testing::TestWithParam<PartitionKind> {};

TEST_P(PartitionP, CountsOfTetrahedraAndSharedPoints) {
  const Partition &p = Partition::get(GetParam());
  const int expectTets[] = {6, 12, 24};
  const int expectTypes[] = {27, 54, 111};
  const int k = static_cast<int>(GetParam());
  EXPECT_EQ(p.tetCount(), expectTets[k]);
  EXPECT_EQ(p.pointTypeCount(), expectTypes[k]);
  // Independent storage would keep 20 weights per tetrahedron: 120, 240, 480.
  EXPECT_EQ(p.tetCount() * kCubicCount, 20 * expectTets[k]);
}

TEST_P(PartitionP, PositiveVolumesSumToOne) {
  const Partition &p = Partition::get(GetParam());
  double sum = 0.0;
  for (int h = 0; h < p.tetCount(); ++h) {
    EXPECT_GT(p.volume(h), 0.0) << "tet " << h;
    sum += p.volume(h);
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
}

TEST_P(PartitionP, TetrahedraDoNotOverlap) {
  const Partition &p = Partition::get(GetParam());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 20000; ++n) {
    const Eigen::Vector3d q(u(rng), u(rng), u(rng));
    int inside = 0;
    for (int h = 0; h < p.tetCount(); ++h)
      if (p.barycentric(h, q).minCoeff() > 1e-9)
        ++inside;
    ASSERT_LE(inside, 1) << "point " << q.transpose() << " lies inside two tetrahedra";
    // Coverage: the point is inside (or on the boundary of) some tetrahedron.
    ASSERT_GE(p.locate(q).bary.minCoeff(), -1e-12);
  }
}

TEST_P(PartitionP, BoundaryTrianglesMatchTranslatedNeighbour) {
  const Partition &p = Partition::get(GetParam());
  auto key = [](std::array<IVec3, 3> f) {
    std::set<std::array<int, 3>> s;
    for (auto &v : f)
      s.insert({v[0], v[1], v[2]});
    return s;
  };
  std::set<std::set<std::array<int, 3>>> faces;
  for (int h = 0; h < p.tetCount(); ++h)
    for (int apex = 0; apex < 4; ++apex) {
      std::array<IVec3, 3> f;
      int n = 0;
      for (int m = 0; m < 4; ++m)
        if (m != apex)
          f[n++] = p.tet(h)[m];
      faces.insert(key(f));
    }
  int boundary = 0;
  for (int h = 0; h < p.tetCount(); ++h)
    for (int apex = 0; apex < 4; ++apex) {
      std::array<IVec3, 3> f;
      int n = 0;
      for (int m = 0; m < 4; ++m)
        if (m != apex)
          f[n++] = p.tet(h)[m];
      for (int axis = 0; axis < 3; ++axis)
        for (int side : {0, 6}) {
          if (f[0][axis] != side || f[1][axis] != side || f[2][axis] != side)
            continue;
          ++boundary;
          // The neighbouring voxel's copy of this partition, translated by ∓6 along the axis,
          // must contain the same triangle.
          std::array<IVec3, 3> g = f;
          for (auto &v : g)
            v[axis] += side == 0 ? 6 : -6;
          EXPECT_TRUE(faces.count(key(g))) << "boundary triangle of tet " << h << " has no partner";
        }
    }
  const int expectBoundary[] = {12, 12, 24};
  EXPECT_EQ(boundary, expectBoundary[static_cast<int>(GetParam())]);
}

TEST_P(PartitionP, LocateIsRobustOnFacesEdgesAndCorners) {
  const Partition &p = Partition::get(GetParam());
  // Every domain point lies on vertices, edges or faces for most of them.
  for (int h = 0; h < p.tetCount(); ++h)
    for (int a = 0; a < kCubicCount; ++a) {
      const Eigen::Vector3d q = p.domainPoint(h, a).cast<double>() / 6.0;
      const Location loc = p.locate(q);
      EXPECT_GE(loc.bary.minCoeff(), -1e-12);
      EXPECT_NEAR(loc.bary.sum(), 1.0, 1e-12);
      Eigen::Vector3d back = Eigen::Vector3d::Zero();
      for (int m = 0; m < 4; ++m)
        back += loc.bary[m] * p.tet(loc.tet)[m].cast<double>() / 6.0;
      EXPECT_LT((back - q).norm(), 1e-12);
    }
}

TEST_P(PartitionP, DomainPointsClassify) {
  const Partition &p = Partition::get(GetParam());
  for (int t = 0; t < p.pointTypeCount(); ++t) {
    auto r = p.classify(p.pointType(t) + IVec3(6, -12, 18));
    ASSERT_TRUE(r);
    EXPECT_EQ(r->type, t);
    EXPECT_EQ(r->voxelOffset, IVec3(1, -2, 3));
  }
}

INSTANTIATE_TEST_SUITE_P(All, PartitionP, ::testing::ValuesIn(kAllPartitions),
                         test::PartitionName());

TEST(Partition, FaceDividedRefinesFreudenthal) {
  // Each face-divided tetrahedron lies inside one Freudenthal tetrahedron (the orientation that
  // splits each Freudenthal tetrahedron at the centre of the main diagonal).
  const Partition &fd = Partition::get(PartitionKind::FaceDivided);
  const Partition &fr = Partition::get(PartitionKind::Freudenthal);
  for (int h = 0; h < fd.tetCount(); ++h) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int m = 0; m < 4; ++m)
      c += fd.tet(h)[m].cast<double>() / 24.0;
    const int parent = fr.locate(c).tet;
    for (int m = 0; m < 4; ++m)
      EXPECT_GE(fr.barycentric(parent, fd.tet(h)[m].cast<double>() / 6.0).minCoeff(), -1e-12);
  }
}

TEST(Partition, NamesRoundTrip) {
  for (PartitionKind k : kAllPartitions)
    EXPECT_EQ(parsePartition(toString(k)), k);
  for (Continuity c : kAllContinuities)
    EXPECT_EQ(parseContinuity(toString(c)), c);
  EXPECT_FALSE(parsePartition("tetrahedral"));
  EXPECT_EQ(cubicIndex(3, 0, 0, 0), 0);
  EXPECT_EQ(cubicIndex(0, 0, 0, 3), 19);
  EXPECT_EQ(cubicIndex(1, 1, 1, 1), -1);
}
