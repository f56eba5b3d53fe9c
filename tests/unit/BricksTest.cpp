// Brick ranges bound every tetrahedron's weights; pruning follows the background band.
#include "core/Bricks.h"
#include "core/Convolve.h"
#include "filters/FilterLibrary.h"
#include "io/LoadScan.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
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
        // An on-demand volume's table: the converted bricks' ranges are read as before, the
        // others (zeros) are [0, 0] without reading them.
        std::vector<std::uint8_t> present(r.count(), 0);
        for (std::size_t i = 0; i < r.count(); i += 3)
          present[i] = 1;
        const BrickRanges some = brickRanges(v, b, &present);
        for (std::size_t i = 0; i < r.count(); ++i) {
          EXPECT_EQ(some.lo[i], present[i] != 0 ? r.lo[i] : 0.0f) << "brick " << i;
          EXPECT_EQ(some.hi[i], present[i] != 0 ? r.hi[i] : 0.0f) << "brick " << i;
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

namespace btv {
namespace {

/// The scans the bound is checked on: the bundled head CT, synthetic signals, and the small
/// shared scans when ../shared/data is there.
std::vector<std::pair<std::string, ScalarVolume>> boundScans() {
  std::vector<std::pair<std::string, ScalarVolume>> out;
  for (const std::string input :
       {std::string(BTV_SOURCE_DIR) + "/tests/data/vtk-headsq/quarter.nhdr", std::string("ml:41"),
        std::string("sphere:20")}) {
    auto s = loadScan(input);
    EXPECT_TRUE(s) << s.error().message;
    if (s)
      out.emplace_back(input, std::move(s).value());
  }
  const std::string shared = std::string(BTV_SOURCE_DIR) + "/../shared/data/";
  for (const char *name : {"vtk-neghip-slc/neghip.slc", "vtk-HeadMRVolume/HeadMRVolume.mhd"}) {
    if (!std::filesystem::exists(shared + name)) {
      std::printf("../shared/data/%s is absent: bound checked on the bundled scans only\n", name);
      continue;
    }
    auto s = loadScan(shared + name);
    EXPECT_TRUE(s) << s.error().message;
    if (s)
      out.emplace_back(name, std::move(s).value());
  }
  return out;
}

TEST(Bricks, BoxMinMaxIsTheMinAndMaxOfEachBox) {
  // The separable passes against the boxes summed one by one: random values, windows that
  // overlap, touch the edges and are one sample wide, over more z-slabs than one (more than 8
  // output slices).
  const IVec3 dims(13, 9, 37);
  std::vector<float> values(static_cast<std::size_t>(dims.prod()));
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-100.0f, 100.0f);
  for (float &v : values)
    v = u(rng);
  std::array<AxisWindows, 3> windows;
  for (int c = 0; c < 3; ++c) {
    std::uniform_int_distribution<int> at(0, dims[c] - 1), width(0, 6);
    const int count = c == 2 ? 19 : 5;
    for (int i = 0; i < count; ++i) {
      const int a = at(rng);
      windows[static_cast<std::size_t>(c)].emplace_back(a, std::min(dims[c] - 1, a + width(rng)));
    }
    windows[static_cast<std::size_t>(c)].emplace_back(0, dims[c] - 1);
  }
  std::vector<float> lo, hi, hiOnly;
  boxMinMax(values.data(), dims, windows, &lo, hi);
  boxMinMax(values.data(), dims, windows, nullptr, hiOnly);
  const std::size_t nx = windows[0].size(), ny = windows[1].size(), nz = windows[2].size();
  ASSERT_EQ(lo.size(), nx * ny * nz);
  EXPECT_EQ(hiOnly, hi);
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        float l = 1e30f, h = -1e30f;
        for (int z = windows[2][k].first; z <= windows[2][k].second; ++z)
          for (int y = windows[1][j].first; y <= windows[1][j].second; ++y)
            for (int x = windows[0][i].first; x <= windows[0][i].second; ++x) {
              const float v = values[(static_cast<std::size_t>(z) * dims[1] + y) * dims[0] + x];
              l = std::min(l, v);
              h = std::max(h, v);
            }
        const std::size_t at = (k * ny + j) * nx + i;
        ASSERT_EQ(lo[at], l) << i << " " << j << " " << k;
        ASSERT_EQ(hi[at], h) << i << " " << j << " " << k;
      }
}

TEST(Bricks, TouchedBytesAreThePagesTheBricksWeightsLieIn) {
  // Against the pages counted storage voxel by storage voxel: each selected brick's voxels and
  // its +1 layer, every weight's bytes. Rows of several pages and of less than one, bricks that
  // share pages, and the last partial bricks.
  struct Case {
    IVec3 storage;
    int B, types, bytes;
  };
  for (const Case &c : {Case{{97, 20, 11}, 2, 27, 2}, Case{{33, 9, 17}, 4, 7, 4},
                        Case{{200, 6, 5}, 2, 111, 4}, Case{{5, 5, 5}, 1, 3, 2}}) {
    const IVec3 brickDims = brickGrid(c.storage - IVec3::Ones(), c.B);
    std::vector<std::uint8_t> bricks(static_cast<std::size_t>(brickDims.prod()), 0);
    std::mt19937 rng(static_cast<unsigned>(c.types));
    for (auto &b : bricks)
      b = rng() % 5 == 0 ? 1 : 0;
    const std::uint64_t voxelBytes = static_cast<std::uint64_t>(c.types) * c.bytes;
    const std::uint64_t total = static_cast<std::uint64_t>(c.storage.prod()) * voxelBytes;
    std::vector<std::uint8_t> page(static_cast<std::size_t>(total / pageBytes() + 1), 0);
    for (int bz = 0; bz < brickDims[2]; ++bz)
      for (int by = 0; by < brickDims[1]; ++by)
        for (int bx = 0; bx < brickDims[0]; ++bx) {
          if (bricks[(static_cast<std::size_t>(bz) * brickDims[1] + by) * brickDims[0] + bx] == 0)
            continue;
          for (int z = bz * c.B; z <= std::min(bz * c.B + c.B, c.storage[2] - 1); ++z)
            for (int y = by * c.B; y <= std::min(by * c.B + c.B, c.storage[1] - 1); ++y)
              for (int x = bx * c.B; x <= std::min(bx * c.B + c.B, c.storage[0] - 1); ++x) {
                const std::uint64_t at =
                    ((static_cast<std::uint64_t>(z) * c.storage[1] + y) * c.storage[0] + x) *
                    voxelBytes;
                for (std::uint64_t p = at / pageBytes(); p <= (at + voxelBytes - 1) / pageBytes();
                     ++p)
                  page[p] = 1;
              }
        }
    const auto pages = static_cast<std::uint64_t>(std::count(page.begin(), page.end(), 1));
    EXPECT_EQ(touchedWeightBytes(bricks, brickDims, c.B, c.storage, c.types, c.bytes),
              pages * pageBytes())
        << c.storage.transpose() << " brick " << c.B;
  }
}

TEST(Bricks, BoundFromTheScanContainsEveryConvertedBrick) {
  // No brick whose true weight range (from the dense conversion) meets an isovalue may be left
  // out by the bound: checked brick by brick, for every partition, with the B-spline and with
  // Catmull-Rom's negative lobes, in fp32 and fp16.
  for (const auto &[name, scan] : boundScans())
    for (FilterKind fk : {FilterKind::BSpline, FilterKind::CatmullRom})
      for (PartitionKind pk : kAllPartitions)
        for (Precision prec : {Precision::Float32, Precision::Float16}) {
          SCOPED_TRACE(testing::Message() << name << " " << toString(fk) << " " << toString(pk)
                                          << (prec == Precision::Float16 ? " fp16" : " fp32"));
          auto f = FilterLibrary::get(fk, pk, Continuity::C0);
          ASSERT_TRUE(f) << f.error().message;
          ConvolveOptions o;
          o.precision = prec;
          auto v = convolve(scan, *f.value(), o);
          ASSERT_TRUE(v) << v.error().message;
          for (int b : {4, 8}) {
            const BrickRanges truth = brickRanges(v.value(), b);
            const BrickRanges bound = convolutionBounds(scan, *f.value(), b);
            ASSERT_EQ(bound.brickDims, truth.brickDims);
            // Not trivially wide: at an isovalue a third of the way up the range, the bound
            // keeps few more bricks than the surface really meets.
            const float iso = truth.volumeLo + (truth.volumeHi - truth.volumeLo) / 3.0f;
            std::size_t meets = 0, kept = 0;
            for (std::size_t k = 0; k < truth.count(); ++k) {
              ASSERT_LE(bound.lo[k], truth.lo[k]) << "brick " << k;
              ASSERT_GE(bound.hi[k], truth.hi[k]) << "brick " << k;
              meets += truth.lo[k] <= iso && truth.hi[k] >= iso;
              kept += bound.lo[k] <= iso && bound.hi[k] >= iso;
            }
            std::printf("%s %s %s brick %d: %zu bricks meet %g, the bound keeps %zu of %zu\n",
                        name.c_str(), std::string(toString(fk)).c_str(),
                        std::string(toString(pk)).c_str(), b, meets, static_cast<double>(iso), kept,
                        truth.count());
            // The B-spline's weights are all positive: its bound stays within a small factor of
            // the truth. Catmull-Rom's negative lobes widen every bound by their weight times
            // the local contrast, so on smooth ramps (the sphere) it keeps most bricks.
            if (fk == FilterKind::BSpline)
              EXPECT_LE(kept, meets * 5 / 2 + 4);
          }
        }
}

TEST(Bricks, BoundLeavesOutBricksAwayFromTheSurface) {
  // On the head CT, the skin isovalue meets a minority of the bricks: those are all that an
  // on-demand conversion needs.
  auto scan = loadScan(std::string(BTV_SOURCE_DIR) + "/tests/data/vtk-headsq/quarter.nhdr");
  ASSERT_TRUE(scan);
  auto f = FilterLibrary::get(FilterKind::BSpline, PartitionKind::Freudenthal, Continuity::C0);
  ASSERT_TRUE(f);
  const BrickRanges bound = convolutionBounds(scan.value(), *f.value(), 8);
  std::size_t needed = 0;
  for (std::size_t k = 0; k < bound.count(); ++k)
    needed += bound.lo[k] <= 500.0f && bound.hi[k] >= 500.0f;
  EXPECT_GT(needed, 0u);
  EXPECT_LT(needed, bound.count() * 3 / 4);
  std::printf("skin (500) meets %zu of %zu bricks of 8^3\n", needed, bound.count());
}

} // namespace
} // namespace btv
