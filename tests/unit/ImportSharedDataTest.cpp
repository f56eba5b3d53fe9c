// Every real data set in ../shared/data loads with the dims, spacing, orientation and value range
// its MANIFEST.md gives (label "data"; skipped when the folder is absent).
#include "TestUtil.h"

#include "core/Orientation.h"
#include "io/Dicom.h"
#include "io/LoadScan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace btv {
namespace {

namespace fs = std::filesystem;

std::string dataPath(const std::string &rel) {
  return test::sharedDataDir() + "/" + rel;
}

#define REQUIRE_SHARED_DATA(rel)                                                                   \
  if (test::sharedDataDir().empty() || !fs::exists(dataPath(rel)))                                 \
  GTEST_SKIP() << "../shared/data/" << (rel) << " is not available; skipping"

struct Expect {
  const char *name;    ///< test name suffix
  const char *path;    ///< relative to ../shared/data
  RawDescription *raw; ///< for headerless files
  int slices;          ///< DICOM files in the series (0: not DICOM)
  Eigen::Vector3i dims;
  Eigen::Vector3d spacing;
  const char *orientation; ///< empty: not checked
  double lo, hi;           ///< value range
  double rangeTolerance;   ///< relative, of (hi - lo)
};

RawDescription buckyRaw() {
  RawDescription d;
  d.dims = {32, 32, 32};
  d.type = SampleType::UInt8;
  return d;
}
RawDescription bucky = buckyRaw();

const char *const kAxial = "x: R\u2192L  y: A\u2192P  z: I\u2192S";
const char *const kSagittal = "x: A\u2192P  y: S\u2192I  z: L\u2192R";

const Expect kSets[] = {
    {"HeadsqNrrd",
     "vtk-headsq/quarter.nhdr",
     nullptr,
     0,
     {64, 64, 93},
     {3.2, 3.2, 1.5},
     kAxial,
     0,
     3926,
     0},
    {"HeadMRMetaImage",
     "vtk-HeadMRVolume/HeadMRVolume.mhd",
     nullptr,
     0,
     {48, 62, 42},
     {4, 4, 4},
     kAxial,
     0,
     255,
     1.0},
    {"NeghipSlc",
     "vtk-neghip-slc/neghip.slc",
     nullptr,
     0,
     {66, 66, 66},
     {1, 1, 1},
     "",
     0,
     255,
     1.0},
    {"BuckyRaw", "cuda-bucky/Bucky.raw", &bucky, 0, {32, 32, 32}, {1, 1, 1}, "", 0, 255, 1.0},
    {"NucleonNrrd",
     "voreen-nucleon/nucleon.nrrd",
     nullptr,
     0,
     {41, 41, 41},
     {1, 1, 1},
     "",
     0,
     255,
     1.0},
    {"CTheadNrrd",
     "stanford-CThead/CThead.nhdr",
     nullptr,
     0,
     {256, 256, 113},
     {1, 1, 2},
     "",
     0,
     3272,
     0},
    {"AvfNrrdGzip",
     "fnndsc-mr-avf-nrrd/avf_float_32.nrrd",
     nullptr,
     0,
     {74, 93, 20},
     {0.722656, 0.722656, 1.0},
     "x: L\u2192R  y: P\u2192A  z: I\u2192S",
     0,
     2509.89,
     1e-5},
    {"PhilipsPhantomDicom",
     "ct-head-phantom-philips-dcmqa",
     nullptr,
     28,
     {512, 512, 28},
     {0.451171875, 0.451171875, 5.0},
     kAxial,
     -1024,
     782,
     0},
    {"LidcChestDicom",
     "lidc-0314-chest-ct-every5th",
     nullptr,
     55,
     {512, 512, 55},
     {0.78125, 0.78125, 5.0},
     kAxial,
     -1000,
     1927,
     0},
    {"MemprageDicom",
     "fnndsc-mr-head-memprage",
     nullptr,
     175,
     {192, 192, 176},
     {1.1458333730698, 1.1458333730698, 1.0},
     kSagittal,
     0,
     1426,
     0.01},
    // MANIFEST gives "0..~1950" for both MR series; the exact maxima (1948 and 1839) were
    // cross-checked with an independent reader of the raw PixelData.
    {"SagittalHfsDicom",
     "mr-head-t1-sag-HFS-dcmqa",
     nullptr,
     35,
     {256, 256, 35},
     {1.015625, 1.015625, 4.8},
     kSagittal,
     0,
     1948,
     0},
    {"SagittalHfpDicom",
     "mr-head-t1-sag-HFP-dcmqa",
     nullptr,
     35,
     {256, 256, 35},
     {1.015625, 1.015625, 4.8},
     kSagittal,
     0,
     1839,
     0},
    {"PetWholeBodyDicom",
     "fnndsc-pet-wb",
     nullptr,
     299,
     {128, 128, 299},
     {3.5378182, 3.5378182, 3.375},
     kAxial,
     0,
     66260,
     0.001},
};

class SharedDataImport : public ::testing::TestWithParam<Expect> {};

TEST_P(SharedDataImport, SharedDataMatchesManifest) {
  const Expect &e = GetParam();
  REQUIRE_SHARED_DATA(e.path);
  LoadOptions o;
  if (e.raw != nullptr)
    o.raw = *e.raw;
  if (e.slices > 0) {
    auto scan = scanDicom(dataPath(e.path));
    ASSERT_TRUE(scan) << scan.error().message;
    ASSERT_EQ(scan->series.size(), 1u);
    EXPECT_EQ(scan->series[0].slices.size(), static_cast<std::size_t>(e.slices));
  }
  auto vol = loadScan(dataPath(e.path), o);
  ASSERT_TRUE(vol) << vol.error().message;
  const ScalarVolume &v = vol.value();
  EXPECT_EQ(v.dims, e.dims);
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(v.placement.spacing[a], e.spacing[a], 1e-3 * e.spacing[a]) << "axis " << a;
  if (*e.orientation != '\0')
    EXPECT_EQ(orientationSummary(v.placement), e.orientation);
  const auto [lo, hi] = valueRange(v);
  const double tol = e.rangeTolerance * (e.hi - e.lo) + 1e-3;
  EXPECT_NEAR(lo, e.lo, tol);
  EXPECT_NEAR(hi, e.hi, tol);
}

INSTANTIATE_TEST_SUITE_P(Manifest, SharedDataImport, ::testing::ValuesIn(kSets),
                         [](const auto &info) { return std::string(info.param.name); });

TEST(DicomSharedData, MissingSliceIsReportedAndResampled) {
  REQUIRE_SHARED_DATA("fnndsc-mr-head-memprage");
  auto vol = loadScan(dataPath("fnndsc-mr-head-memprage"));
  ASSERT_TRUE(vol) << vol.error().message;
  ASSERT_FALSE(vol->warnings.empty());
  EXPECT_NE(vol->warnings[0].find("1 missing between"), std::string::npos) << vol->warnings[0];
  EXPECT_NE(vol->warnings[0].find("instance 114"), std::string::npos) << vol->warnings[0];
  EXPECT_NE(vol->warnings[0].find("instance 116"), std::string::npos) << vol->warnings[0];
}

TEST(DicomSharedData, SupineAndProneGiveTheSameOrientation) {
  REQUIRE_SHARED_DATA("mr-head-t1-sag-HFS-dcmqa");
  REQUIRE_SHARED_DATA("mr-head-t1-sag-HFP-dcmqa");
  auto hfs = loadScan(dataPath("mr-head-t1-sag-HFS-dcmqa"));
  auto hfp = loadScan(dataPath("mr-head-t1-sag-HFP-dcmqa"));
  ASSERT_TRUE(hfs) << hfs.error().message;
  ASSERT_TRUE(hfp) << hfp.error().message;
  EXPECT_EQ(hfs->metadata.at("patient.position"), "HFS");
  EXPECT_EQ(hfp->metadata.at("patient.position"), "HFP");
  EXPECT_EQ(orientationSummary(hfs->placement), orientationSummary(hfp->placement));
  EXPECT_TRUE(hfs->placement.direction.isApprox(hfp->placement.direction, 1e-9));
  EXPECT_TRUE(hfs->placement.origin.isApprox(hfp->placement.origin, 1e-6));
  EXPECT_TRUE(hfs->placement.spacing.isApprox(hfp->placement.spacing, 1e-9));
  // IOP 0\1\0\0\0\-1: rows run along +y (A→P), columns along -z (S→I), and slices are ordered
  // along the normal row×column = -x (L→R); the first slice is the one at x = +81.6.
  EXPECT_TRUE(hfs->placement.direction.col(0).isApprox(Eigen::Vector3d(0, 1, 0), 1e-6));
  EXPECT_TRUE(hfs->placement.direction.col(1).isApprox(Eigen::Vector3d(0, 0, -1), 1e-6));
  EXPECT_TRUE(hfs->placement.direction.col(2).isApprox(Eigen::Vector3d(-1, 0, 0), 1e-6));
  EXPECT_NEAR(hfs->placement.origin.x(), 81.6, 1e-3);
}

TEST(DicomSharedData, TransferSyntaxesDecodeIdentically) {
  REQUIRE_SHARED_DATA("mr-transfer-syntaxes-dcmqa");
  const std::string dir = dataPath("mr-transfer-syntaxes-dcmqa");
  auto reference = readDicomFrame(dir + "/1.dcm");
  ASSERT_TRUE(reference) << reference.error().message;
  ASSERT_EQ(reference->size(), 384u * 384u);
  const auto [mn, mx] = std::minmax_element(reference->begin(), reference->end());
  EXPECT_EQ(*mn, 0.0f);
  EXPECT_EQ(*mx, 2362.0f);
  for (int i = 2; i <= 8; ++i) {
    SCOPED_TRACE(i);
    auto px = readDicomFrame(dir + "/" + std::to_string(i) + ".dcm");
    ASSERT_TRUE(px) << px.error().message;
    EXPECT_EQ(px.value(), reference.value());
  }
  auto j2k = readDicomFrame(dir + "/9.dcm");
  ASSERT_FALSE(j2k);
  EXPECT_NE(j2k.error().message.find("9.dcm"), std::string::npos) << j2k.error().message;
  EXPECT_NE(j2k.error().message.find("JPEG 2000"), std::string::npos) << j2k.error().message;
  EXPECT_NE(j2k.error().message.find("1.2.840.10008.1.2.4.90"), std::string::npos);
}

TEST(DicomSharedData, TiltedSeriesLiesOnAnOrthogonalGridAndKeepsItsPixels) {
  REQUIRE_SHARED_DATA("ct-head-ge-tilt-dcmqa");
  auto scan = scanDicom(dataPath("ct-head-ge-tilt-dcmqa"));
  ASSERT_TRUE(scan) << scan.error().message;
  ASSERT_EQ(scan->series.size(), 1u);
  const DicomSeries &s = scan->series[0];
  ASSERT_EQ(s.slices.size(), 28u);
  ASSERT_TRUE(s.geometry) << s.geometry.error().message;
  EXPECT_TRUE(s.geometry->resampled);
  EXPECT_NEAR(s.geometry->tiltDegrees, 18.5, 0.05);
  auto vol = loadDicomSeries(s);
  ASSERT_TRUE(vol) << vol.error().message;
  const ScalarVolume &v = vol.value();
  const Eigen::Matrix3d d = v.placement.direction;
  EXPECT_TRUE((d.transpose() * d).isApprox(Eigen::Matrix3d::Identity(), 1e-9));
  bool tiltWarned = false, unevenWarned = false;
  for (const std::string &w : v.warnings) {
    tiltWarned |= w.find("gantry tilt of 18.5") != std::string::npos;
    unevenWarned |= w.find("uneven slice spacing") != std::string::npos;
  }
  EXPECT_TRUE(tiltWarned);
  EXPECT_TRUE(unevenWarned);
  const auto [lo, hi] = valueRange(v);
  EXPECT_EQ(lo, -1500.0f);
  EXPECT_LE(hi, 2121.0f);
  EXPECT_GT(hi, 1500.0f);

  // Sample the corrected grid at the patient position of original pixels, computed from their
  // own IPP and IOP, and compare with the pixel values. The residual is interpolation error: it is
  // compared with what sampling the same grid gives when the tilt is ignored (each slice placed
  // straight above the first, as a loader that stacks tilted slices would).
  const Placement &p = v.placement;
  const Eigen::Vector3d n = p.direction.col(2);
  std::vector<double> corrected, ignored;
  for (std::size_t k = 0; k < s.slices.size(); k += 3) {
    const DicomSlice &sl = s.slices[k];
    auto px = readDicomFrame(sl.file, sl.frame);
    ASSERT_TRUE(px) << px.error().message;
    const Eigen::Vector3d straight =
        s.slices[0].position + (sl.position - s.slices[0].position).dot(n) * n;
    for (int j = 40; j < sl.rows - 40; j += 5)
      for (int i = 40; i < sl.columns - 40; i += 5) {
        const double value = px.value()[static_cast<std::size_t>(j) * sl.columns + i];
        if (value <= -1000)
          continue; // air and the area outside the reconstruction circle
        const Eigen::Vector3d inPlane =
            i * sl.pixelSpacing[0] * sl.rowDir + j * sl.pixelSpacing[1] * sl.columnDir;
        const double a = test::trilinear(v, test::toLattice(p, sl.position + inPlane));
        const double b = test::trilinear(v, test::toLattice(p, straight + inPlane));
        ASSERT_FALSE(std::isnan(a)) << "original pixel outside the corrected grid";
        corrected.push_back(std::abs(a - value));
        if (!std::isnan(b))
          ignored.push_back(std::abs(b - value));
      }
  }
  ASSERT_GT(corrected.size(), 5000u);
  auto median = [](std::vector<double> e) {
    std::nth_element(e.begin(), e.begin() + static_cast<std::ptrdiff_t>(e.size() / 2), e.end());
    return e[e.size() / 2];
  };
  const double mc = median(corrected), mi = median(ignored);
  RecordProperty("median_error_corrected_HU", std::to_string(mc));
  RecordProperty("median_error_tilt_ignored_HU", std::to_string(mi));
  EXPECT_LT(mc, 10.0) << "median |sample - pixel| in HU";
  EXPECT_LT(mc, 0.25 * mi) << "tilt-ignored median error " << mi;
}

} // namespace
} // namespace btv
