#include "core/Convolve.h"

#include "TestUtil.h"
#include "filters/FilterLibrary.h"
#include "io/NrrdReader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace btv;

namespace {

ScalarVolume randomScan(const IVec3 &dims, unsigned seed) {
  ScalarVolume s;
  s.dims = dims;
  s.data.resize(s.sampleCount());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-50.0f, 200.0f);
  for (float &x : s.data)
    x = u(rng);
  s.source = "random";
  return s;
}

// The padded scan Ã at any lattice point, written out here for each mode rather than taken from
// the library (paddedSample), so that the brute force checks the convolution's padding too.
double paddedReference(const ScalarVolume &scan, const IVec3 &i, const Padding &pad) {
  IVec3 c = i;
  bool inside = true;
  for (int k = 0; k < 3; ++k) {
    if (c[k] < 0 || c[k] >= scan.dims[k])
      inside = false;
    c[k] = std::clamp(c[k], 0, scan.dims[k] - 1);
  }
  if (!inside && pad.mode == PadMode::Zero)
    return 0.0;
  if (!inside && pad.mode == PadMode::Constant)
    return pad.value;
  return scan.data[(static_cast<std::size_t>(c[2]) * scan.dims[1] + c[1]) * scan.dims[0] + c[0]];
}

// Brute force: Σ_i Ã(i) F(P - i), with F evaluated as a BT volume. Returns the sum and Σ|Ã F|.
std::pair<double, double> bruteForce(const ScalarVolume &scan, const BTVolume &f,
                                     const Padding &pad, const Eigen::Vector3d &p) {
  double sum = 0.0, mag = 0.0;
  const IVec3 lo = (p.array() - 3.0).floor().cast<int>();
  for (int z = lo[2]; z <= lo[2] + 7; ++z)
    for (int y = lo[1]; y <= lo[1] + 7; ++y)
      for (int x = lo[0]; x <= lo[0] + 7; ++x) {
        const Eigen::Vector3d d = p - Eigen::Vector3d(x, y, z);
        if ((d.array().abs() > 3.0).any())
          continue;
        const double fv = f.value(d);
        const double a = paddedReference(scan, {x, y, z}, pad);
        sum += a * fv;
        mag += std::abs(a * fv);
      }
  return {sum, mag};
}

double worstRelative(const ScalarVolume &scan, const BTVolume &filter, const BTVolume &r,
                     const Padding &pad, int samples, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(0, scan.dims[0] - 1), uy(0, scan.dims[1] - 1),
      uz(0, scan.dims[2] - 1);
  double worst = 0.0;
  for (int n = 0; n < samples; ++n) {
    Eigen::Vector3d p(ux(rng), uy(rng), uz(rng));
    if (n % 10 == 0)
      p = p.array().round(); // lattice points and voxel faces too
    const auto [ref, mag] = bruteForce(scan, filter, pad, p);
    const double got = r.value(p);
    worst = std::max(worst, std::abs(got - ref) / std::max(mag, 1e-30));
  }
  return worst;
}

} // namespace

class ConvolveP : public ::testing::TestWithParam<std::tuple<PartitionKind, Continuity>> {};

// The library's padding agrees with the reference on and around the scan, in every mode.
TEST(Convolve, PaddedSamplesFollowTheirMode) {
  const ScalarVolume scan = randomScan({5, 4, 3}, 9);
  for (const Padding pad :
       {Padding{PadMode::Edge, 0}, Padding{PadMode::Zero, 0}, Padding{PadMode::Constant, -7.5f}})
    for (int z = -4; z < 7; ++z)
      for (int y = -4; y < 8; ++y)
        for (int x = -4; x < 9; ++x)
          ASSERT_EQ(paddedSample(scan, {x, y, z}, pad), paddedReference(scan, {x, y, z}, pad))
              << x << " " << y << " " << z << " mode " << static_cast<int>(pad.mode);
  // Spot values that do not depend on the reference: a corner beyond the scan.
  EXPECT_EQ(paddedSample(scan, {-2, -1, -3}, {PadMode::Edge, 0}), scan.at(0, 0, 0));
  EXPECT_EQ(paddedSample(scan, {7, 9, 5}, {PadMode::Edge, 0}), scan.at(4, 3, 2));
  EXPECT_EQ(paddedSample(scan, {7, 1, 1}, {PadMode::Zero, 0}), 0.0f);
  EXPECT_EQ(paddedSample(scan, {1, 1, -1}, {PadMode::Constant, -7.5f}), -7.5f);
}

// Thesis eq. 4.1: the convolved BT volume equals Σ_i A(i) F(P - i) at every point. The error is
// measured relative to Σ_i |A(i) F(P - i)|, the scale of the terms being summed in float.
TEST_P(ConvolveP, EqualsBruteForceSumOnRandomInput) {
  const auto [pk, ck] = GetParam();
  const FilterKind fk = ck == Continuity::C1 ? FilterKind::Gauss06 : FilterKind::CatmullRom;
  // Exact c1 is only usable on face-centred; on the others the zero fit still convolves exactly.
  auto f = FilterLibrary::getAny(fk, pk, ck);
  ASSERT_TRUE(f) << f.error().message;
  const ScalarVolume scan = randomScan({9, 7, 6}, 3);
  for (const Padding pad :
       {Padding{PadMode::Edge, 0}, Padding{PadMode::Zero, 0}, Padding{PadMode::Constant, -7.5f}}) {
    ConvolveOptions o;
    o.padding = pad;
    auto r = convolve(scan, *f.value(), o);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->dims(), IVec3(8, 6, 5));
    EXPECT_EQ(r->partitionKind(), pk);
    EXPECT_LT(worstRelative(scan, *f.value(), r.value(), pad, 150, 4), 1e-5);
  }
}

// The blocked kernel sums the same products in the same order as the reference rows: the same
// weights bit for bit, on rows longer and shorter than its 32-point blocks, with and without
// bricks.
TEST_P(ConvolveP, BlockedKernelEqualsTheReferenceRows) {
  const auto [pk, ck] = GetParam();
  auto f = FilterLibrary::getAny(FilterKind::CatmullRom, pk, ck);
  ASSERT_TRUE(f) << f.error().message;
  for (const IVec3 &dims : {IVec3(75, 5, 4), IVec3(9, 6, 5)}) {
    const ScalarVolume scan = randomScan(dims, 11);
    ConvolveOptions blocked, rows;
    rows.kernel = ConvolveKernel::Rows;
    auto a = convolve(scan, *f.value(), blocked);
    auto b = convolve(scan, *f.value(), rows);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->weights32(), b->weights32()) << dims.transpose();
    // Every other brick of 2³.
    const IVec3 grid = brickGrid(dims - IVec3::Ones(), 2);
    std::vector<std::uint8_t> some(static_cast<std::size_t>(grid.prod()));
    for (std::size_t i = 0; i < some.size(); i += 2)
      some[i] = 1;
    blocked.bricks = rows.bricks = &some;
    blocked.brickSize = rows.brickSize = 2;
    a = convolve(scan, *f.value(), blocked);
    b = convolve(scan, *f.value(), rows);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->weights32(), b->weights32()) << dims.transpose() << " (bricks)";
  }
}

// The taps left out are the fits' floating-point zeros: the weights move by no more than the
// float sums' own rounding, under 1e-7 of the samples' scale (the terms summed reach it).
TEST_P(ConvolveP, NegligibleTapsChangeNothingVisible) {
  const auto [pk, ck] = GetParam();
  for (FilterKind fk : {FilterKind::BSpline, FilterKind::CatmullRom, FilterKind::Gauss05}) {
    auto f = FilterLibrary::getAny(fk, pk, ck);
    ASSERT_TRUE(f) << f.error().message;
    ScalarVolume scan = randomScan({10, 8, 7}, 5);
    for (float &v : scan.data)
      v = v * 16.0f - 1024.0f; // a CT's range
    ConvolveOptions all, dropped;
    all.dropNegligibleTaps = false;
    auto a = convolve(scan, *f.value(), all);
    auto b = convolve(scan, *f.value(), dropped);
    ASSERT_TRUE(a && b);
    float worst = 0.0f;
    for (std::size_t i = 0; i < a->weightCount(); ++i)
      worst = std::max(worst, std::abs(a->weights32()[i] - b->weights32()[i]));
    EXPECT_LE(worst, 1e-7f * 4096.0f) << toString(fk);
  }
}

TEST_P(ConvolveP, Fp16ResultIsTheRoundedFp32Result) {
  const auto [pk, ck] = GetParam();
  auto f = FilterLibrary::getAny(FilterKind::BSpline, pk, ck);
  ASSERT_TRUE(f);
  const ScalarVolume scan = randomScan({6, 6, 6}, 8);
  ConvolveOptions o;
  auto a = convolve(scan, *f.value(), o);
  o.precision = Precision::Float16;
  auto b = convolve(scan, *f.value(), o);
  ASSERT_TRUE(a && b);
  ASSERT_EQ(b->precision(), Precision::Float16);
  for (std::size_t s = 0; s < a->weightCount(); ++s)
    ASSERT_EQ(b->weights16()[s], floatToHalf(a->weights32()[s]));
}

INSTANTIATE_TEST_SUITE_P(All, ConvolveP,
                         ::testing::Combine(::testing::ValuesIn(kAllPartitions),
                                            ::testing::ValuesIn(kAllContinuities)),
                         test::PartitionContinuityName());

TEST(Convolve, EqualsBruteForceSumOnRealCt) {
  const std::string path = std::string(BTV_SOURCE_DIR) + "/tests/data/vtk-headsq/quarter.nhdr";
  auto full = readNrrd(path);
  ASSERT_TRUE(full) << full.error().message;
  // A 12×10×8 block through the skull, to keep the brute force quick.
  ScalarVolume scan;
  scan.dims = {12, 10, 8};
  scan.data.resize(scan.sampleCount());
  for (int z = 0; z < 8; ++z)
    for (int y = 0; y < 10; ++y)
      for (int x = 0; x < 12; ++x)
        scan.data[scan.index(x, y, z)] = full->at(x + 4, y + 26, z + 40);
  for (PartitionKind pk : kAllPartitions)
    for (Continuity ck : kAllContinuities) {
      // getAny: the zero exact-c1 fits of Freudenthal and face-divided must convolve exactly too.
      auto f = FilterLibrary::getAny(FilterKind::BSpline, pk, ck);
      ASSERT_TRUE(f);
      auto r = convolve(scan, *f.value(), {});
      ASSERT_TRUE(r);
      EXPECT_LT(worstRelative(scan, *f.value(), r.value(), {}, 60, 5), 1e-5)
          << toString(pk) << " " << toString(ck);
    }
}

// CT air at -1000 HU with edge padding stays at -1000 beyond the border: no false surface at the
// skin threshold (-500). Zero padding would create one.
TEST(Convolve, EdgePaddingCreatesNoFalseBorderSurface) {
  ScalarVolume scan;
  scan.dims = {10, 10, 10};
  scan.data.assign(scan.sampleCount(), -1000.0f);
  auto f = FilterLibrary::get(FilterKind::BSpline, PartitionKind::Freudenthal, Continuity::C0);
  ASSERT_TRUE(f);
  auto edge = convolve(scan, *f.value(), {});
  ASSERT_TRUE(edge);
  ConvolveOptions zero;
  zero.padding = {PadMode::Zero, 0};
  auto z = convolve(scan, *f.value(), zero);
  ASSERT_TRUE(z);
  for (const Eigen::Vector3d p : {Eigen::Vector3d(0, 4.5, 4.5), Eigen::Vector3d(9, 3, 2)})
    EXPECT_LT(edge->value(p), -990.0) << p.transpose();
  // At a corner, zero padding keeps only (5/6)³ of the B-spline's mass: about -580 HU.
  for (const Eigen::Vector3d p :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(9, 9, 9), Eigen::Vector3d(0, 9, 0)}) {
    EXPECT_LT(edge->value(p), -990.0) << p.transpose();
    EXPECT_GT(z->value(p), -650.0) << p.transpose();
  }
}

TEST(Convolve, RefusesWhenTheEstimateDoesNotFit) {
  const ScalarVolume scan = randomScan({20, 20, 20}, 1);
  auto f = FilterLibrary::get(FilterKind::BSpline, PartitionKind::FaceCentered, Continuity::C0);
  ASSERT_TRUE(f);
  ConvolveOptions o;
  o.memoryLimit = 1 << 20;
  auto r = convolve(scan, *f.value(), o);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("MiB"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("random"), std::string::npos);
  EXPECT_GT(estimateConvolutionBytes(scan.dims, *f.value(), Precision::Float32),
            estimateConvolutionBytes(scan.dims, *f.value(), Precision::Float16));
}

TEST(Convolve, ReportsProgressAndCancels) {
  const ScalarVolume scan = randomScan({16, 16, 16}, 2);
  auto f = FilterLibrary::get(FilterKind::Gauss05, PartitionKind::FaceDivided, Continuity::C0);
  ASSERT_TRUE(f);
  double last = 0.0;
  ProgressSink p;
  p.onProgress = [&](double x) {
    EXPECT_GE(x, last);
    last = x;
  };
  ASSERT_TRUE(convolve(scan, *f.value(), {}, p));
  EXPECT_DOUBLE_EQ(last, 1.0);

  CancelToken token;
  ProgressSink c;
  c.cancel = &token;
  c.onProgress = [&](double x) {
    if (x > 0.2)
      token.cancel();
  };
  auto r = convolve(scan, *f.value(), {}, c);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("cancelled"), std::string::npos);
}

TEST(Convolve, RejectsDegenerateScans) {
  ScalarVolume scan;
  scan.dims = {5, 5, 1};
  scan.data.assign(25, 1.0f);
  scan.source = "slice.raw";
  auto f = FilterLibrary::get(FilterKind::BSpline, PartitionKind::Freudenthal, Continuity::C0);
  ASSERT_TRUE(f);
  auto r = convolve(scan, *f.value(), {});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("slice.raw"), std::string::npos);
}

namespace btv {
namespace {

// On demand: the selected bricks' tetrahedra hold exactly the dense conversion's weights (the
// same sums, bit for bit), whatever the selection, on every partition; the rest stays zero.
TEST(Convolve, SelectedBricksEqualTheDenseConversion) {
  for (PartitionKind pk : kAllPartitions)
    for (int B : {2, 4}) {
      SCOPED_TRACE(testing::Message() << toString(pk) << " bricks of " << B);
      const ScalarVolume scan = randomScan({14, 11, 10}, 7u + static_cast<unsigned>(pk));
      auto f = FilterLibrary::get(FilterKind::CatmullRom, pk, Continuity::C0);
      ASSERT_TRUE(f) << f.error().message;
      ConvolveOptions dense;
      auto all = convolve(scan, *f.value(), dense);
      ASSERT_TRUE(all) << all.error().message;
      const BrickRanges layout = brickRanges(all.value(), B);
      std::mt19937 rng(3u * static_cast<unsigned>(B));
      std::vector<std::uint8_t> pick(layout.count());
      for (auto &p : pick)
        p = rng() % 3 == 0 ? 1 : 0;
      ConvolveOptions some;
      some.bricks = &pick;
      some.brickSize = B;
      auto part = convolve(scan, *f.value(), some);
      ASSERT_TRUE(part) << part.error().message;
      // Every weight, slot by slot: a storage voxel is written when a voxel of a selected brick
      // reads it (the voxel's own corner or one of its +1 neighbours, decided here from the
      // selection alone); it then holds the dense weight bit for bit, and every other slot,
      // on every storage voxel, is still zero.
      const IVec3 d = all->dims();
      const int types = all->partition().pointTypeCount();
      ASSERT_EQ(part->weightCount(), all->weightCount());
      std::size_t written = 0, untouched = 0;
      for (int z = 0; z <= d[2]; ++z)
        for (int y = 0; y <= d[1]; ++y)
          for (int x = 0; x <= d[0]; ++x) {
            bool read = false;
            for (int e = 0; e < 8 && !read; ++e) {
              const IVec3 v(x - (e & 1), y - ((e >> 1) & 1), z - ((e >> 2) & 1));
              read = (v.array() >= 0).all() && (v.array() < d.array()).all() &&
                     pick[layout.index({v[0] / B, v[1] / B, v[2] / B})] != 0;
            }
            for (int t = 0; t < types; ++t) {
              const std::size_t s = part->slot({x, y, z}, t);
              if (read) {
                ASSERT_EQ(part->weight(s), all->weight(s))
                    << x << " " << y << " " << z << " type " << t;
                ++written;
              } else {
                ASSERT_EQ(part->weight(s), 0.0f) << x << " " << y << " " << z << " type " << t;
                ++untouched;
              }
            }
          }
      EXPECT_GT(written, 0u);
      EXPECT_GT(untouched, 0u); // the others were not converted
      // A selection of the wrong size is refused.
      std::vector<std::uint8_t> wrong(pick.size() + 1, 1);
      some.bricks = &wrong;
      EXPECT_FALSE(convolve(scan, *f.value(), some));
    }
}

} // namespace
} // namespace btv
