// Brick ranges bound every tetrahedron's weights; pruning follows the background band.
#include "core/Bricks.h"

#include <gtest/gtest.h>

#include <random>

namespace btv {
namespace {

TEST(Bricks, RangesBoundEveryTetrahedronOfTheBrick) {
  for (PartitionKind pk : kAllPartitions)
    for (Precision prec : {Precision::Float32, Precision::Float16})
      for (int b : {1, 2, 4, 8}) {
        SCOPED_TRACE(testing::Message() << toString(pk) << " brick " << b);
        BTVolume v(pk, {7, 5, 9}, {0, 0, 0}, Continuity::C0, Precision::Float32);
        std::mt19937 rng(static_cast<unsigned>(b) * 7u + static_cast<unsigned>(pk));
        std::uniform_real_distribution<float> u(-10.0f, 10.0f);
        for (std::size_t s = 0; s < v.weightCount(); ++s)
          if (v.slotInDomain(s))
            v.setWeight(s, u(rng));
        v.setPrecision(prec);
        const BrickRanges r = brickRanges(v, b);
        ASSERT_EQ(r.brickDims, IVec3((7 + b - 1) / b, (5 + b - 1) / b, (9 + b - 1) / b));
        std::vector<float> lo(r.count(), 1e30f), hi(r.count(), -1e30f);
        for (int z = 0; z < 9; ++z)
          for (int y = 0; y < 5; ++y)
            for (int x = 0; x < 7; ++x)
              for (int h = 0; h < v.partition().tetCount(); ++h) {
                const std::size_t i = r.index({x / b, y / b, z / b});
                for (float w : v.gather({x, y, z}, h)) {
                  lo[i] = std::min(lo[i], w);
                  hi[i] = std::max(hi[i], w);
                }
              }
        for (std::size_t i = 0; i < r.count(); ++i) {
          EXPECT_LE(r.lo[i], lo[i]) << "brick " << i;
          EXPECT_GE(r.hi[i], hi[i]) << "brick " << i;
        }
        // With one-voxel bricks the bound is the voxel's storage neighbourhood: never looser than
        // the in-domain weights of that neighbourhood, so some brick must be tight.
        if (b == 1) {
          bool someTight = false;
          for (std::size_t i = 0; i < r.count(); ++i)
            someTight = someTight || (r.lo[i] == lo[i] && r.hi[i] == hi[i]);
          EXPECT_TRUE(someTight);
        }
      }
}

TEST(Bricks, PruningKeepsBricksAboveTheBand) {
  BTVolume v(PartitionKind::Freudenthal, {8, 4, 4}, {0, 0, 0});
  // Background −1000 everywhere except one weight in the second brick along x.
  for (std::size_t s = 0; s < v.weightCount(); ++s)
    if (v.slotInDomain(s))
      v.setWeight(s, -1000.0f + 0.5f * static_cast<float>(s % 3));
  v.setWeight(v.slot({6, 1, 1}, 0), 200.0f);
  const BrickRanges r = brickRanges(v, 4);
  ASSERT_EQ(r.count(), 2u);
  v.metadata["modality"] = "CT";
  EXPECT_EQ(defaultBackground(v, r), -1000.0f);
  const auto p = pruneBackground(r, -1000.0f, 2.0f);
  EXPECT_EQ(p.keep, (std::vector<std::uint8_t>{0, 1}));
  // The band is (−inf, background + epsilon]: weights far below the background are pruned too.
  v.setWeight(v.slot({1, 1, 1}, 0), -3024.0f);
  EXPECT_EQ(pruneBackground(brickRanges(v, 4), -1000.0f, 2.0f).keep[0], 0);
  BTVolume mr(PartitionKind::Freudenthal, {4, 4, 4}, {0, 0, 0});
  EXPECT_EQ(defaultBackground(mr, brickRanges(mr, 4)), 0.0f);
}

} // namespace
} // namespace btv
