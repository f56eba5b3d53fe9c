// Slices in patient orientation (scene/Slice.h): the planes and their letters for scans of any
// orientation, the samples at known patient positions, the window ramp, and the contours of an
// isosurface, whose every point must lie on the BT volume's exact surface.
#include "TestUtil.h"

#include "io/LoadScan.h"
#include "io/Synthetic.h"
#include "scene/Pipeline.h"
#include "scene/Slice.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

namespace btv {
namespace {

/// A scan whose samples are an affine function of their patient position, which trilinear
/// interpolation reproduces exactly: so every pixel of a slice must hold f(its patient point).
double affine(const Eigen::Vector3d &p) {
  return 3.0 + 0.5 * p.x() - 2.0 * p.y() + 7.0 * p.z();
}
ScalarVolume affineScan(const Eigen::Vector3i &dims, const Placement &placement) {
  ScalarVolume v;
  v.dims = dims;
  v.placement = placement;
  v.data.resize(v.sampleCount());
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
        v.data[v.index(i, j, k)] =
            static_cast<float>(affine(placement.toPatient(Eigen::Vector3d(i, j, k))));
  return v;
}

/// Every slice of every axis: the letters, the plane, and f at the pixels inside the scan.
void checkEverySlice(const ScalarVolume &scan) {
  const std::array<std::array<char, 4>, 3> letters{
      {{'R', 'L', 'A', 'P'}, {'R', 'L', 'S', 'I'}, {'A', 'P', 'S', 'I'}}};
  int axisIndex = 0;
  for (SliceAxis axis : {SliceAxis::Axial, SliceAxis::Coronal, SliceAxis::Sagittal}) {
    SCOPED_TRACE(sliceAxisName(axis));
    const SliceGeometry first = SliceGeometry::of(scan.dims, scan.placement, axis, 0);
    EXPECT_EQ(first.letters, letters[static_cast<std::size_t>(axisIndex)]);
    // The screen's directions in patient space (LPS): right towards the right-edge letter.
    const Eigen::Vector3d toRight = first.right.normalized(), toBottom = first.down.normalized();
    const auto dirOf = [](char c) -> Eigen::Vector3d {
      switch (c) {
      case 'L':
        return Eigen::Vector3d::UnitX();
      case 'R':
        return -Eigen::Vector3d::UnitX();
      case 'P':
        return Eigen::Vector3d::UnitY();
      case 'A':
        return -Eigen::Vector3d::UnitY();
      case 'S':
        return Eigen::Vector3d::UnitZ();
      default:
        return -Eigen::Vector3d::UnitZ();
      }
    };
    EXPECT_NEAR((toRight - dirOf(first.letters[1])).norm(), 0.0, 1e-12);
    EXPECT_NEAR((toBottom - dirOf(first.letters[3])).norm(), 0.0, 1e-12);
    int inside = 0;
    for (int index : {0, first.count / 3, first.count - 1}) {
      const SliceGeometry g = SliceGeometry::of(scan.dims, scan.placement, axis, index);
      EXPECT_NEAR(g.position(), first.position() + index * first.spacingMm, 1e-9);
      const std::vector<float> v = sliceSamples(scan, g);
      for (int r = 0; r < g.height; ++r)
        for (int c = 0; c < g.width; ++c) {
          const float x = v[static_cast<std::size_t>(r) * g.width + c];
          if (std::isnan(x))
            continue;
          ++inside;
          const double expected = affine(g.patient(c, r));
          ASSERT_NEAR(x, expected, 1e-4 * (1.0 + std::abs(expected)))
              << "slice " << index << " pixel " << c << "," << r;
        }
      // The pixel a patient point maps to is where it lies.
      const Eigen::Vector3d p = g.patient(2.25, 1.5);
      EXPECT_NEAR((g.pixel(p) - Eigen::Vector2d(2.25, 1.5)).norm(), 0.0, 1e-9);
    }
    EXPECT_GT(inside, 0);
    ++axisIndex;
  }
}

TEST(Slice, AxialCoronalSagittalOfAnAxialScan) {
  // Non-cubic, anisotropic: the walnut-like synthetic shape.
  Placement p;
  p.spacing = {0.7, 0.9, 2.5};
  p.origin = {-20.0, 10.0, 5.0};
  const ScalarVolume scan = affineScan({23, 17, 9}, p);
  checkEverySlice(scan);
  const SliceGeometry axial = SliceGeometry::of(scan.dims, scan.placement, SliceAxis::Axial, 4);
  EXPECT_EQ(axial.count, 9);
  EXPECT_DOUBLE_EQ(axial.pixelMm, 0.7);
  EXPECT_EQ(axial.width, 23);
  EXPECT_EQ(axial.height, 21); // 16 × 0.9 mm = 14.4 mm at 0.7 mm a pixel: rows 0 … 14 mm
  // Pixel (0, 0): the patient's right (lowest x) and anterior (lowest y) corner.
  EXPECT_NEAR((axial.patient(0, 0) - Eigen::Vector3d(-20.0, 10.0, 15.0)).norm(), 0.0, 1e-12);
  // Coronal pixel (0, 0): right and superior.
  const SliceGeometry coronal = SliceGeometry::of(scan.dims, scan.placement, SliceAxis::Coronal, 0);
  EXPECT_NEAR((coronal.patient(0, 0) - Eigen::Vector3d(-20.0, 10.0, 25.0)).norm(), 0.0, 1e-12);
  EXPECT_FALSE(axial.assumed);
}

TEST(Slice, ProneSagittalAndTiltedScans) {
  // Prone (x: L→R, y: P→A), a sagittal acquisition (x: A→P, y: S→I, z: L→R, as the dcmqa MR
  // series), and a gantry tilt (slices sheared along y, as the GE head CT).
  Placement prone;
  prone.direction = Eigen::Vector3d(-1.0, -1.0, 1.0).asDiagonal();
  prone.spacing = {0.8, 0.8, 3.0};
  prone.origin = {40.0, 30.0, -12.0};
  checkEverySlice(affineScan({19, 15, 8}, prone));

  Placement sagittal;
  sagittal.direction.col(0) = Eigen::Vector3d::UnitY();
  sagittal.direction.col(1) = -Eigen::Vector3d::UnitZ();
  sagittal.direction.col(2) = -Eigen::Vector3d::UnitX();
  sagittal.spacing = {1.0, 1.0, 4.8};
  checkEverySlice(affineScan({16, 14, 6}, sagittal));
  const SliceGeometry s = SliceGeometry::of({16, 14, 6}, sagittal, SliceAxis::Sagittal, 0);
  EXPECT_EQ(s.count, 6); // one slice per acquired slice
  EXPECT_EQ(s.width, 16);
  EXPECT_EQ(s.height, 14);

  Placement tilted;
  const double tilt = 15.0 * M_PI / 180.0;
  tilted.direction.col(2) = Eigen::Vector3d(0.0, std::sin(tilt), std::cos(tilt));
  tilted.spacing = {0.5, 0.5, 4.0};
  checkEverySlice(affineScan({21, 18, 7}, tilted));
  // Axial planes are the patient's, not the sheared lattice's.
  const SliceGeometry a = SliceGeometry::of({21, 18, 7}, tilted, SliceAxis::Axial, 0);
  EXPECT_NEAR((a.normal - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(a.spacingMm, 4.0 * std::cos(tilt), 1e-12);
}

TEST(Slice, ThroughAPointAndTheWindow) {
  Placement p;
  p.spacing = {1.0, 1.0, 2.0};
  const SliceGeometry g =
      SliceGeometry::through({10, 10, 10}, p, SliceAxis::Axial, Eigen::Vector3d(3.0, 4.0, 7.1));
  EXPECT_EQ(g.index, 4); // z = 8 mm is the nearest slice to 7.1 mm (6 and 8 mm)
  EXPECT_DOUBLE_EQ(g.position(), 8.0);
  EXPECT_EQ(SliceGeometry::of({10, 10, 10}, p, SliceAxis::Axial, 99).index, 9);
  const std::vector<std::uint8_t> grey =
      windowed({-200.0f, 40.0f, 240.0f, 1000.0f, std::nanf("")}, Window{400.0, 40.0});
  EXPECT_EQ(grey, (std::vector<std::uint8_t>{0, 128, 255, 255, 0}));
}

TEST(Slice, ContoursLieOnTheExactSurface) {
  // A sphere of radius 7 voxels, anisotropically spaced, in each partition: every end point of
  // every contour segment is on the BT volume's isosurface, |value − iso| / |gradient| under
  // 0.05 voxel (the root finder gives far less), and the contours close around the centre at
  // about the radius.
  Result<ScalarVolume> sphere = makeSynthetic("sphere:20");
  ASSERT_TRUE(sphere) << sphere.error().message;
  sphere->placement.spacing = {0.8, 1.0, 1.5};
  constexpr float kIso = 7.0f;
  for (PartitionKind kind :
       {PartitionKind::Freudenthal, PartitionKind::FaceDivided, PartitionKind::FaceCentered}) {
    SCOPED_TRACE(static_cast<int>(kind));
    FilterSpec spec;
    spec.partition = kind;
    Result<BTVolume> vol = Pipeline::convert(sphere.value(), spec, {});
    ASSERT_TRUE(vol) << vol.error().message;
    for (SliceAxis axis : {SliceAxis::Axial, SliceAxis::Coronal, SliceAxis::Sagittal}) {
      SCOPED_TRACE(sliceAxisName(axis));
      const Eigen::Vector3d centre = sphere->placement.toPatient(Eigen::Vector3d::Constant(9.5));
      const SliceGeometry g = SliceGeometry::through(sphere->dims, sphere->placement, axis, centre);
      const std::vector<ContourSegment> segments = contours(vol.value(), g, kIso);
      ASSERT_GT(segments.size(), 20u);
      double worst = 0.0, rMin = 1e9, rMax = 0.0;
      for (const ContourSegment &s : segments)
        for (const Eigen::Vector3d &p : {s.patientA, s.patientB}) {
          EXPECT_NEAR(g.normal.dot(p), g.position(), 1e-9); // in the plane
          const BTVolume::Sample at = vol->sample(patientToVoxel(vol.value(), p));
          ASSERT_FALSE(std::isnan(at.value));
          worst = std::max(worst, std::abs(at.value - kIso) / at.gradient.norm());
          const Eigen::Vector3d l = patientToLattice(sphere->placement, p);
          const double r = (l - Eigen::Vector3d::Constant(9.5)).norm();
          rMin = std::min(rMin, r), rMax = std::max(rMax, r);
        }
      EXPECT_LT(worst, 0.05);
      EXPECT_LT(worst, 1e-4) << "the roots are exact";
      // The smoothed distance field's isosurface: near the radius (the slice is within half a
      // slice spacing of the centre).
      EXPECT_GT(rMin, kIso - 1.0);
      EXPECT_LT(rMax, kIso + 1.0);
    }
  }
}

TEST(Slice, ContoursFollowOnlyConvertedBricks) {
  // On demand for the isovalue 3, only the bricks about that sphere are converted; the others'
  // weights are zero, not the function. A contour at another isovalue is drawn only where the
  // bricks are converted: each of its segments is one of the whole volume's. Without the
  // coverage, the zero weights would draw false contours at the converted bricks' boundary.
  Result<ScalarVolume> sphere = makeSynthetic("sphere:24");
  ASSERT_TRUE(sphere);
  Result<BTVolume> onDemand = Pipeline::convertFor(sphere.value(), FilterSpec{}, {3.0f}, {});
  ASSERT_TRUE(onDemand) << onDemand.error().message;
  ASSERT_TRUE(onDemand->coverage);
  Result<BTVolume> whole = Pipeline::convert(sphere.value(), FilterSpec{}, {});
  ASSERT_TRUE(whole);
  const SliceGeometry g = SliceGeometry::through(sphere->dims, sphere->placement, SliceAxis::Axial,
                                                 Eigen::Vector3d::Constant(11.5));
  const auto key = [](const ContourSegment &s) {
    return std::make_pair(std::lround(s.a.x() * 1e6), std::lround(s.a.y() * 1e6));
  };
  const auto subsetOfWhole = [&](const std::vector<ContourSegment> &part, float iso) {
    std::set<std::pair<long, long>> all;
    for (const ContourSegment &s : contours(whole.value(), g, iso))
      all.insert(key(s));
    return std::all_of(part.begin(), part.end(),
                       [&](const ContourSegment &s) { return all.count(key(s)) != 0; });
  };
  EXPECT_EQ(contours(onDemand.value(), g, 3.0f).size(), contours(whole.value(), g, 3.0f).size());
  for (float iso : {1.5f, 6.0f, 9.0f}) {
    SCOPED_TRACE(iso);
    EXPECT_TRUE(subsetOfWhole(contours(onDemand.value(), g, iso), iso));
    BTVolume unmasked = onDemand.value();
    unmasked.coverage.reset();
    EXPECT_FALSE(subsetOfWhole(contours(unmasked, g, iso), iso));
  }
  // The reconstruction on the plane: the whole volume's value in the converted bricks, NaN in
  // the others (their weights are not read).
  const std::vector<float> part = sliceReconstruction(onDemand.value(), g);
  const std::vector<float> all = sliceReconstruction(whole.value(), g);
  ASSERT_EQ(part.size(), all.size());
  std::size_t known = 0, unknown = 0;
  for (std::size_t i = 0; i < part.size(); ++i) {
    if (std::isnan(part[i])) {
      ++unknown;
      continue;
    }
    ++known;
    EXPECT_NEAR(part[i], all[i], 1e-3f) << i;
  }
  EXPECT_GT(known, part.size() / 20);
  EXPECT_GT(unknown, part.size() / 20);
}

// The real series of ../shared/data: the sagittal MR, supine and prone, whose sagittal slices
// are its acquired ones; and the tilted GE head CT, whose axial slices are resampled.
void checkNativeSagittal(const std::string &folder) {
  const std::string path = test::sharedDataDir() + "/" + folder;
  if (test::sharedDataDir().empty() || !std::filesystem::exists(path))
    GTEST_SKIP() << "../shared/data/" << folder << " is not available; skipping";
  Result<ScalarVolume> scan = loadScan(path);
  ASSERT_TRUE(scan) << scan.error().message;
  const SliceGeometry mid =
      SliceGeometry::of(scan->dims, scan->placement, SliceAxis::Sagittal, scan->dims[2] / 2);
  EXPECT_EQ(mid.letters, (std::array<char, 4>{'A', 'P', 'S', 'I'}));
  EXPECT_FALSE(mid.assumed);
  EXPECT_EQ(mid.count, scan->dims[2]);
  EXPECT_EQ(mid.width, scan->dims[0]);
  EXPECT_EQ(mid.height, scan->dims[1]);
  // The acquired slice k = the sagittal slice through its samples: the sample (i, j, k) is at
  // pixel (i, j), where its value is.
  const int k = static_cast<int>(std::lround(
      (scan->placement.toPatient(Eigen::Vector3d(0, 0, scan->dims[2] / 2)).x() -
       SliceGeometry::of(scan->dims, scan->placement, SliceAxis::Sagittal, 0).position()) /
      mid.spacingMm));
  const SliceGeometry g = SliceGeometry::of(scan->dims, scan->placement, SliceAxis::Sagittal, k);
  const std::vector<float> v = sliceSamples(scan.value(), g);
  const int slice = scan->dims[2] / 2;
  int compared = 0;
  for (int j = 0; j < scan->dims[1]; j += 7)
    for (int i = 0; i < scan->dims[0]; i += 5) {
      const Eigen::Vector3d p = scan->placement.toPatient(Eigen::Vector3d(i, j, slice));
      const Eigen::Vector2d px = g.pixel(p);
      ASSERT_NEAR(px.x(), std::round(px.x()), 1e-3);
      ASSERT_NEAR(px.y(), std::round(px.y()), 1e-3);
      const float x = v[static_cast<std::size_t>(std::lround(px.y())) * g.width +
                        static_cast<std::size_t>(std::lround(px.x()))];
      ASSERT_NEAR(x, scan->at(i, j, slice), 1e-3 * (1.0 + std::abs(scan->at(i, j, slice))));
      ++compared;
    }
  EXPECT_GT(compared, 1000);
}

TEST(SliceSharedData, SagittalMrSupine) {
  checkNativeSagittal("mr-head-t1-sag-HFS-dcmqa");
}
TEST(SliceSharedData, SagittalMrProne) {
  checkNativeSagittal("mr-head-t1-sag-HFP-dcmqa");
}

TEST(SliceSharedData, TiltedGeHeadCt) {
  const std::string path = test::sharedDataDir() + "/ct-head-ge-tilt-dcmqa";
  if (test::sharedDataDir().empty() || !std::filesystem::exists(path))
    GTEST_SKIP() << "../shared/data/ct-head-ge-tilt-dcmqa is not available; skipping";
  Result<ScalarVolume> scan = loadScan(path);
  ASSERT_TRUE(scan) << scan.error().message;
  const SliceGeometry g = SliceGeometry::of(scan->dims, scan->placement, SliceAxis::Axial, 1 << 20);
  const SliceGeometry mid =
      SliceGeometry::of(scan->dims, scan->placement, SliceAxis::Axial, g.count / 2);
  EXPECT_EQ(mid.letters, (std::array<char, 4>{'R', 'L', 'A', 'P'}));
  EXPECT_NEAR((mid.normal - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  // Each pixel inside holds the scan at its lattice point, computed here independently by
  // solving the placement, sampled trilinearly.
  const std::vector<float> v = sliceSamples(scan.value(), mid);
  const Eigen::Matrix3d m = scan->placement.direction * scan->placement.spacing.asDiagonal();
  int inside = 0;
  for (int r = 0; r < mid.height; r += 13)
    for (int c = 0; c < mid.width; c += 11) {
      const Eigen::Vector3d l =
          m.colPivHouseholderQr().solve(mid.patient(c, r) - scan->placement.origin);
      const float x = v[static_cast<std::size_t>(r) * mid.width + c];
      const bool in =
          (l.array() >= 0.0).all() &&
          (l.array() <= (scan->dims - Eigen::Vector3i::Ones()).cast<double>().array()).all();
      if (!in)
        continue; // (the edges' rounding is not checked)
      ASSERT_FALSE(std::isnan(x));
      const Eigen::Vector3i i0 =
          l.array().floor().cast<int>().min((scan->dims - Eigen::Vector3i::Constant(2)).array());
      const Eigen::Vector3d f = l - i0.cast<double>();
      double e = 0.0;
      for (int k = 0; k < 8; ++k) {
        const Eigen::Vector3i o(k & 1, (k >> 1) & 1, (k >> 2) & 1);
        double w = 1.0;
        for (int a = 0; a < 3; ++a)
          w *= o[a] ? f[a] : 1.0 - f[a];
        const Eigen::Vector3i s = i0 + o;
        e += w * scan->at(s[0], s[1], s[2]);
      }
      ASSERT_NEAR(x, e, 1e-3 * (1.0 + std::abs(e)));
      ++inside;
    }
  EXPECT_GT(inside, 100);
}

} // namespace
} // namespace btv
