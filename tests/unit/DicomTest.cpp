// DICOM import on synthetic series written with DCMTK: geometry from IPP/IOP, resampling of uneven,
// gapped and tilted series, pixel decoding (rescale, BitsStored, sign, MONOCHROME1, transfer
// syntaxes, multi-frame) and every kind of bad input.
#include "DicomTestUtil.h"
#include "TestUtil.h"

#include "core/Orientation.h"
#include "io/Dicom.h"
#include "io/LoadScan.h"
#include "io/ReaderSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace btv {
namespace {

namespace fs = std::filesystem;
using test::SeriesSpec;

double expected(const SeriesSpec &s, int i, int j, int k) {
  return s.slope * s.value(i, j, k) + s.intercept;
}

Result<ScalarVolume> loadDir(const std::string &dir, const std::string &series = {}) {
  LoadOptions o;
  o.series = series;
  return loadScan(dir, o);
}

TEST(Dicom, RegularSeriesUsesPositionsNotNamesOrThickness) {
  test::TempDir dir;
  SeriesSpec s;
  s.slope = 2.0;
  s.intercept = -1024.0;
  ASSERT_EQ(test::writeSeries(dir.str(), s).size(), 5u);
  auto scan = scanDicom(dir.str());
  ASSERT_TRUE(scan) << scan.error().message;
  ASSERT_EQ(scan->series.size(), 1u);
  const DicomSeries &ser = scan->series[0];
  EXPECT_EQ(ser.modality, "CT");
  EXPECT_EQ(ser.slices.size(), 5u);
  ASSERT_TRUE(ser.geometry) << ser.geometry.error().message;
  EXPECT_FALSE(ser.geometry->resampled);
  auto vol = loadDicomSeries(ser);
  ASSERT_TRUE(vol) << vol.error().message;
  const ScalarVolume &v = vol.value();
  EXPECT_EQ(v.dims, Eigen::Vector3i(10, 8, 5));
  EXPECT_NEAR(v.placement.spacing[0], 0.75, 1e-9); // between columns = PixelSpacing[1]
  EXPECT_NEAR(v.placement.spacing[1], 0.5, 1e-9);
  EXPECT_NEAR(v.placement.spacing[2], 2.0, 1e-9); // from IPP, not SliceThickness (99)
  EXPECT_TRUE(v.placement.direction.isApprox(Eigen::Matrix3d::Identity(), 1e-9));
  EXPECT_TRUE(v.placement.origin.isApprox(s.origin, 1e-9));
  EXPECT_EQ(orientationSummary(v.placement), "x: R\u2192L  y: A\u2192P  z: I\u2192S");
  EXPECT_EQ(v.metadata.at("units"), "HU");
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 10; ++i)
        ASSERT_EQ(v.at(i, j, k), expected(s, i, j, k)) << i << "," << j << "," << k;
  EXPECT_TRUE(v.warnings.empty());
}

TEST(Dicom, ReversedStackIsSortedAlongTheNormal) {
  test::TempDir dir;
  SeriesSpec s;
  s.step = {0, 0, -2.5};
  ASSERT_FALSE(test::writeSeries(dir.str(), s).empty());
  auto vol = loadDir(dir.str());
  ASSERT_TRUE(vol) << vol.error().message;
  EXPECT_NEAR(vol->placement.spacing[2], 2.5, 1e-9);
  EXPECT_TRUE(vol->placement.origin.isApprox(s.position(4), 1e-9));
  EXPECT_EQ(vol->at(3, 2, 0), expected(s, 3, 2, 4));
  EXPECT_EQ(vol->at(3, 2, 4), expected(s, 3, 2, 0));
}

TEST(Dicom, SagittalAxesFollowTheOrientation) {
  test::TempDir dir;
  SeriesSpec s;
  s.rowDir = {0, 1, 0};
  s.columnDir = {0, 0, -1};
  s.step = {1.5, 0, 0};
  ASSERT_FALSE(test::writeSeries(dir.str(), s).empty());
  auto vol = loadDir(dir.str());
  ASSERT_TRUE(vol) << vol.error().message;
  // Rows run A→P, columns S→I, and the normal row×column points to the right, so slices are
  // ordered L→R (position x decreasing).
  EXPECT_EQ(orientationSummary(vol->placement), "x: A\u2192P  y: S\u2192I  z: L\u2192R");
  EXPECT_TRUE(vol->placement.origin.isApprox(s.position(4), 1e-9));
  EXPECT_EQ(vol->at(1, 1, 0), expected(s, 1, 1, 4));
}

TEST(Dicom, UnevenSpacingAndMissingSlicesAreResampledWithWarnings) {
  test::TempDir dir;
  SeriesSpec s;
  s.slices = 7;
  s.step = {0, 0, 0};
  const std::vector<double> z = {0, 2, 4, 8, 10, 11, 13}; // one gap (4→8), one short step (10→11)
  for (double zk : z)
    s.positions.emplace_back(0, 0, zk);
  // Linear in z, so linear interpolation reproduces it exactly.
  s.value = [&](int i, int j, int k) {
    return static_cast<std::int32_t>(i + 10 * j + 50 * z[static_cast<std::size_t>(k)]);
  };
  ASSERT_FALSE(test::writeSeries(dir.str(), s).empty());
  auto vol = loadDir(dir.str());
  ASSERT_TRUE(vol) << vol.error().message;
  const ScalarVolume &v = vol.value();
  EXPECT_EQ(v.dims[2], 8); // 13 mm at about the median step of 2 mm: 7 steps
  EXPECT_NEAR(v.placement.spacing[2], 13.0 / 7.0, 1e-9);
  ASSERT_EQ(v.warnings.size(), 2u);
  EXPECT_NE(v.warnings[0].find("missing"), std::string::npos) << v.warnings[0];
  EXPECT_NE(v.warnings[0].find("slice 3 (instance 3) and slice 4 (instance 4)"), std::string::npos)
      << v.warnings[0];
  EXPECT_NE(v.warnings[1].find("uneven"), std::string::npos) << v.warnings[1];
  EXPECT_NE(v.warnings[1].find("slice 5 (instance 5) and slice 6 (instance 6)"), std::string::npos)
      << v.warnings[1];
  for (int k = 0; k < v.dims[2]; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 10; ++i)
        ASSERT_NEAR(v.at(i, j, k), i + 10 * j + 50 * (k * v.placement.spacing[2]), 1e-3)
            << i << "," << j << "," << k;
}

/// A tilted CT: slices stacked along z while their planes are tilted about x by `degrees`.
SeriesSpec tiltedSeries(double degrees) {
  SeriesSpec s;
  const double t = degrees * std::numbers::pi / 180.0;
  s.rows = 24;
  s.columns = 16;
  s.slices = 9;
  s.rowSpacing = s.columnSpacing = 1.0;
  s.rowDir = {1, 0, 0};
  s.columnDir = {0, std::cos(t), -std::sin(t)};
  s.step = {0, 0, 3.0};
  s.slope = 0.01;
  // Stored values sample a linear field of patient position, in hundredths.
  s.value = [s](int i, int j, int k) {
    const Eigen::Vector3d p =
        s.position(k) + i * s.columnSpacing * s.rowDir + j * s.rowSpacing * s.columnDir;
    return static_cast<std::int32_t>(std::lround(100.0 * (2 * p.x() + 3 * p.y() + 5 * p.z())));
  };
  return s;
}

TEST(Dicom, GantryTiltIsCorrectedOntoAnOrthogonalGrid) {
  test::TempDir dir;
  const SeriesSpec s = tiltedSeries(18.5);
  ASSERT_FALSE(test::writeSeries(dir.str(), s).empty());
  auto vol = loadDir(dir.str());
  ASSERT_TRUE(vol) << vol.error().message;
  const ScalarVolume &v = vol.value();
  const Eigen::Matrix3d d = v.placement.direction;
  EXPECT_TRUE((d.transpose() * d).isApprox(Eigen::Matrix3d::Identity(), 1e-9));
  ASSERT_FALSE(v.warnings.empty());
  EXPECT_NE(v.warnings[0].find("gantry tilt of 18.5"), std::string::npos) << v.warnings[0];
  EXPECT_GT(v.dims[1], s.rows); // the grid grows to hold the sheared footprint
  // Every original pixel, placed by its own IPP and IOP, is reproduced by the corrected grid.
  double worst = 0;
  int checked = 0;
  for (int k = 0; k < s.slices; ++k)
    for (int j = 0; j < s.rows; ++j)
      for (int i = 0; i < s.columns; ++i) {
        const Eigen::Vector3d p =
            s.position(k) + i * s.columnSpacing * s.rowDir + j * s.rowSpacing * s.columnDir;
        const double got = test::trilinear(v, test::toLattice(v.placement, p));
        ASSERT_FALSE(std::isnan(got))
            << "pixel outside the corrected grid: " << i << "," << j << "," << k << " at "
            << test::toLattice(v.placement, p).transpose() << " dims " << v.dims.transpose();
        // Trilinear samples between grid points mix in background at the sheared edges; the
        // interior is exact for a linear field.
        if (j < 2 || j > s.rows - 3)
          continue;
        worst = std::max(worst, std::abs(got - expected(s, i, j, k)));
        ++checked;
      }
  EXPECT_GT(checked, 1000);
  EXPECT_LT(worst, 0.02);
}

TEST(Dicom, StoredBitsAreMaskedAndSignExtended) {
  {
    test::TempDir dir;
    SeriesSpec s;
    s.isSigned = false;
    s.bitsStored = 12;
    s.junkHighBits = 0xF000; // overlay bits above BitsStored
    s.value = [](int i, int j, int k) { return 4000 + i + j + k; };
    ASSERT_FALSE(test::writeSeries(dir.str(), s).empty());
    auto vol = loadDir(dir.str());
    ASSERT_TRUE(vol) << vol.error().message;
    EXPECT_EQ(vol->at(2, 3, 1), 4006.0f);
  }
  {
    test::TempDir dir;
    SeriesSpec s;
    s.isSigned = true;
    s.bitsStored = 12;
    s.value = [](int i, int, int k) { return -2048 + i + k; };
    ASSERT_FALSE(test::writeSeries(dir.str(), s).empty());
    auto vol = loadDir(dir.str());
    ASSERT_TRUE(vol) << vol.error().message;
    EXPECT_EQ(vol->at(0, 0, 0), -2048.0f);
    EXPECT_EQ(vol->at(5, 0, 2), -2041.0f);
  }
  {
    test::TempDir dir;
    SeriesSpec s;
    s.bitsAllocated = 8;
    s.bitsStored = 8;
    s.isSigned = false;
    s.value = [](int i, int j, int) { return 200 + i + j; };
    ASSERT_FALSE(test::writeSeries(dir.str(), s).empty());
    auto vol = loadDir(dir.str());
    ASSERT_TRUE(vol) << vol.error().message;
    EXPECT_EQ(vol->at(9, 7, 0), 216.0f);
  }
}

TEST(Dicom, Monochrome1IsInverted) {
  test::TempDir dir;
  SeriesSpec s;
  s.photometric = "MONOCHROME1";
  s.isSigned = false;
  s.bitsStored = 12;
  s.value = [](int i, int, int) { return 100 * i; };
  ASSERT_FALSE(test::writeSeries(dir.str(), s).empty());
  auto vol = loadDir(dir.str());
  ASSERT_TRUE(vol) << vol.error().message;
  EXPECT_EQ(vol->at(0, 0, 0), 4095.0f);
  EXPECT_EQ(vol->at(3, 0, 0), 3795.0f);
}

TEST(Dicom, EveryEncodableTransferSyntaxGivesIdenticalPixels) {
  const E_TransferSyntax syntaxes[] = {EXS_LittleEndianExplicit, EXS_LittleEndianImplicit,
                                       EXS_BigEndianExplicit,    EXS_DeflatedLittleEndianExplicit,
                                       EXS_RLELossless,          EXS_JPEGProcess14SV1,
                                       EXS_JPEGLSLossless};
  SeriesSpec s;
  s.isSigned = false;
  s.bitsStored = 12;
  s.value = [](int i, int j, int k) { return (i * 397 + j * 131 + k * 17) % 4096; };
  std::vector<float> reference;
  for (E_TransferSyntax xs : syntaxes) {
    SCOPED_TRACE(DcmXfer(xs).getXferName());
    test::TempDir dir;
    s.xfer = xs;
    const auto files = test::writeSeries(dir.str(), s);
    ASSERT_FALSE(files.empty()) << "DCMTK could not write this syntax";
    auto px = readDicomFrame(files[2]);
    ASSERT_TRUE(px) << px.error().message;
    if (reference.empty())
      reference = px.value();
    EXPECT_EQ(px.value(), reference);
    EXPECT_EQ(px.value()[11], static_cast<float>(s.value(1, 1, 2)));
    auto vol = loadDir(dir.str());
    ASSERT_TRUE(vol) << vol.error().message;
    EXPECT_EQ(vol->metadata.at("transfer.syntax").find(DcmXfer(xs).getXferID()) !=
                  std::string::npos,
              true);
  }
}

TEST(Dicom, EnhancedMultiFrameUsesPerFrameGroups) {
  test::TempDir dir;
  SeriesSpec s;
  s.slices = 4;
  DcmFileFormat ff;
  DcmDataset *ds = ff.getDataset();
  test::fillImage(ds, s, 0);
  ds->findAndDeleteElement(DCM_ImagePositionPatient);
  ds->findAndDeleteElement(DCM_ImageOrientationPatient);
  ds->findAndDeleteElement(DCM_PixelSpacing);
  ds->findAndDeleteElement(DCM_RescaleSlope);
  ds->findAndDeleteElement(DCM_RescaleIntercept);
  ds->putAndInsertString(DCM_SOPClassUID, UID_EnhancedCTImageStorage);
  ds->putAndInsertString(DCM_NumberOfFrames, "4");
  DcmItem *shared = nullptr;
  ASSERT_TRUE(ds->findOrCreateSequenceItem(DCM_SharedFunctionalGroupsSequence, shared, 0).good());
  DcmItem *m = nullptr;
  shared->findOrCreateSequenceItem(DCM_PixelMeasuresSequence, m, 0);
  m->putAndInsertString(DCM_PixelSpacing, "0.5\\0.75");
  shared->findOrCreateSequenceItem(DCM_PlaneOrientationSequence, m, 0);
  m->putAndInsertString(DCM_ImageOrientationPatient, "1\\0\\0\\0\\1\\0");
  std::vector<Uint16> all;
  for (int f = 0; f < 4; ++f) {
    DcmItem *pf = nullptr;
    ASSERT_TRUE(ds->findOrCreateSequenceItem(DCM_PerFrameFunctionalGroupsSequence, pf, f).good());
    // Frames stored out of order along z.
    const int k = (f * 3) % 4;
    pf->findOrCreateSequenceItem(DCM_PlanePositionSequence, m, 0);
    m->putAndInsertString(DCM_ImagePositionPatient, test::ds3(s.position(k)).c_str());
    pf->findOrCreateSequenceItem(DCM_PixelValueTransformationSequence, m, 0);
    m->putAndInsertString(DCM_RescaleSlope, "1");
    m->putAndInsertString(DCM_RescaleIntercept, std::to_string(-1000 * (f + 1)).c_str());
    const auto words = test::storedWords(s, k);
    all.insert(all.end(), words.begin(), words.end());
  }
  ds->putAndInsertUint16Array(DCM_PixelData, all.data(), static_cast<unsigned long>(all.size()));
  const std::string file = dir.str() + "/enhanced.dcm";
  ASSERT_TRUE(ff.saveFile(file.c_str(), EXS_LittleEndianExplicit).good());
  auto vol = loadScan(file);
  ASSERT_TRUE(vol) << vol.error().message;
  EXPECT_EQ(vol->dims, Eigen::Vector3i(10, 8, 4));
  EXPECT_NEAR(vol->placement.spacing[2], 2.0, 1e-9);
  for (int k = 0; k < 4; ++k) {
    const int f = (k * 3) % 4; // frame holding slice k (3 is its own inverse mod 4)
    EXPECT_EQ(vol->at(4, 5, k), s.value(4, 5, k) - 1000.0f * (f + 1)) << k;
  }
}

// --- Series with several volumes ---------------------------------------------------------------

namespace {

/// A multi-echo series: `echoes` images at each of `s`'s positions, echo e's pixels shifted by
/// 1000 e, with EchoNumbers and EchoTime (10 e ms), and (with `phase`) a phase image beside each
/// magnitude one. File names interleave the volumes.
void writeEchoes(const std::string &dir, const SeriesSpec &s, int echoes, bool phase) {
  int n = 0;
  for (int e = 1; e <= echoes; ++e)
    for (int kind = 0; kind < (phase ? 2 : 1); ++kind)
      for (int k = 0; k < s.slices; ++k) {
        SeriesSpec v = s;
        v.modality = "MR";
        v.sopClass = UID_MRImageStorage;
        v.value = [&s, e, kind](int i, int j, int kk) {
          return s.value(i, j, kk) + 1000 * e + 500 * kind;
        };
        DcmFileFormat ff;
        DcmDataset *ds = ff.getDataset();
        test::fillImage(ds, v, k);
        test::putPixels(ds, v, k);
        ds->putAndInsertString(DCM_InstanceNumber, std::to_string(++n).c_str());
        ds->putAndInsertString(DCM_EchoNumbers, std::to_string(e).c_str());
        ds->putAndInsertString(DCM_EchoTime, std::to_string(10 * e).c_str());
        ds->putAndInsertString(DCM_ImageType,
                               kind == 0 ? "ORIGINAL\\PRIMARY\\M\\ND" : "ORIGINAL\\PRIMARY\\P\\ND");
        const std::string name =
            dir + "/im" + std::to_string((n * 37) % 101) + "_" + std::to_string(n) + ".dcm";
        ASSERT_TRUE(ff.saveFile(name.c_str(), EXS_LittleEndianExplicit).good());
      }
}

} // namespace

TEST(Dicom, AMultiEchoSeriesSplitsIntoItsVolumes) {
  test::TempDir dir;
  SeriesSpec s;
  s.slices = 4;
  s.rowDir = Eigen::Vector3d(1, 0, 0);
  s.columnDir = Eigen::Vector3d(0, std::cos(0.3), std::sin(0.3)); // oblique
  s.step = s.rowDir.cross(s.columnDir) * 2.5;
  writeEchoes(dir.str(), s, 3, true);
  auto scan = scanDicom(dir.str());
  ASSERT_TRUE(scan) << scan.error().message;
  // Three echoes of magnitude and phase: six volumes of one series, in echo then type order.
  ASSERT_EQ(scan->series.size(), 6u);
  const std::vector<std::string> labels = {
      "echo 1, TE 10 ms, magnitude", "echo 1, TE 10 ms, phase",     "echo 2, TE 20 ms, magnitude",
      "echo 2, TE 20 ms, phase",     "echo 3, TE 30 ms, magnitude", "echo 3, TE 30 ms, phase"};
  for (std::size_t i = 0; i < 6; ++i) {
    const DicomSeries &v = scan->series[i];
    EXPECT_EQ(v.seriesUid, s.seriesUid);
    EXPECT_EQ(v.volume, static_cast<int>(i) + 1);
    EXPECT_EQ(v.volumes, 6);
    EXPECT_EQ(v.volumeLabel, labels[i]);
    EXPECT_EQ(v.slices.size(), 4u);
    ASSERT_TRUE(v.geometry) << v.geometry.error().message;
  }
  // Each loads on its own: --volume with the UID or with no series, or the entry's index.
  for (int volume : {1, 4, 6}) {
    LoadOptions o;
    o.volume = volume;
    auto vol = loadScan(dir.str(), o);
    ASSERT_TRUE(vol) << vol.error().message;
    const int e = (volume + 1) / 2, kind = (volume + 1) % 2;
    EXPECT_EQ(vol->at(3, 2, 1), s.value(3, 2, 1) + 1000 * e + 500 * kind) << volume;
    EXPECT_EQ(vol->metadata.at("series.volume"), std::to_string(volume) + "/6");
    o.series = s.seriesUid;
    auto byUid = loadScan(dir.str(), o);
    ASSERT_TRUE(byUid);
    EXPECT_EQ(byUid->data, vol->data);
    LoadOptions byIndex;
    byIndex.series = std::to_string(volume);
    auto indexed = loadScan(dir.str(), byIndex);
    ASSERT_TRUE(indexed);
    EXPECT_EQ(indexed->data, vol->data);
  }
  // Without one, the error lists the volumes and what tells them apart.
  auto which = loadScan(dir.str());
  ASSERT_FALSE(which);
  EXPECT_NE(which.error().message.find("--volume"), std::string::npos) << which.error().message;
  EXPECT_NE(which.error().message.find("echo 2, TE 20 ms, phase"), std::string::npos);
  LoadOptions seven;
  seven.volume = 7;
  auto none = loadScan(dir.str(), seven);
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().message.find("not a volume 7"), std::string::npos) << none.error().message;
}

/// The header of an Enhanced MR object of `frames` frames of `s`'s images (no positions yet).
void enhancedMrHeader(DcmDataset *ds, const SeriesSpec &s, int frames) {
  test::fillImage(ds, s, 0);
  ds->findAndDeleteElement(DCM_ImagePositionPatient);
  ds->putAndInsertString(DCM_SOPClassUID, UID_EnhancedMRImageStorage);
  ds->putAndInsertString(DCM_NumberOfFrames, std::to_string(frames).c_str());
}

/// Puts `frames` as the pixel data, saves `ff` to `file` and scans it.
Result<DicomScan> saveAndScan(DcmFileFormat &ff, const std::vector<Uint16> &frames,
                              const std::string &file) {
  ff.getDataset()->putAndInsertUint16Array(DCM_PixelData, frames.data(),
                                           static_cast<unsigned long>(frames.size()));
  if (ff.saveFile(file.c_str(), EXS_LittleEndianExplicit).bad())
    return makeError("cannot write " + file);
  return scanDicom(file);
}

TEST(Dicom, AnEnhancedMultiEchoObjectSplitsByItsPerFrameEchoTimes) {
  // One Enhanced MR file: 2 echoes at each of 3 positions, the echo in each frame's MR Echo
  // macro (EffectiveEchoTime), frames interleaved.
  test::TempDir dir;
  SeriesSpec s;
  s.slices = 3;
  s.modality = "MR";
  DcmFileFormat ff;
  DcmDataset *ds = ff.getDataset();
  enhancedMrHeader(ds, s, 6);
  DcmItem *m = nullptr;
  std::vector<Uint16> all;
  for (int f = 0; f < 6; ++f) {
    const int k = f / 2, echo = f % 2;
    DcmItem *pf = nullptr;
    ASSERT_TRUE(ds->findOrCreateSequenceItem(DCM_PerFrameFunctionalGroupsSequence, pf, f).good());
    pf->findOrCreateSequenceItem(DCM_PlanePositionSequence, m, 0);
    m->putAndInsertString(DCM_ImagePositionPatient, test::ds3(s.position(k)).c_str());
    pf->findOrCreateSequenceItem(DCM_MREchoSequence, m, 0);
    m->putAndInsertString(DCM_EffectiveEchoTime, echo == 0 ? "12.5" : "40");
    SeriesSpec v = s;
    v.value = [&s, echo](int i, int j, int kk) { return s.value(i, j, kk) + 1000 * echo; };
    const auto words = test::storedWords(v, k);
    all.insert(all.end(), words.begin(), words.end());
  }
  const std::string file = dir.str() + "/enhanced-me.dcm";
  auto scan = saveAndScan(ff, all, file);
  ASSERT_TRUE(scan) << scan.error().message;
  ASSERT_EQ(scan->series.size(), 2u);
  EXPECT_EQ(scan->series[0].volumeLabel, "echo TE 12.5 ms");
  EXPECT_EQ(scan->series[1].volumeLabel, "echo TE 40 ms");
  for (int e = 1; e <= 2; ++e) {
    LoadOptions o;
    o.volume = e;
    auto vol = loadScan(file, o);
    ASSERT_TRUE(vol) << vol.error().message;
    EXPECT_EQ(vol->dims, Eigen::Vector3i(10, 8, 3));
    EXPECT_EQ(vol->at(4, 5, 2), s.value(4, 5, 2) + 1000 * (e - 1));
  }
}

TEST(Dicom, AnEnhancedObjectSplitsByItsDimensionIndexWhenNothingElseDiffers) {
  // Two volumes at each of 3 positions told apart only by the dimension index (in-stack
  // position, then a volume index, as a diffusion series may be), frames interleaved.
  test::TempDir dir;
  SeriesSpec s;
  s.slices = 3;
  s.modality = "MR";
  DcmFileFormat ff;
  DcmDataset *ds = ff.getDataset();
  enhancedMrHeader(ds, s, 6);
  DcmItem *m = nullptr;
  std::vector<Uint16> all;
  for (int f = 0; f < 6; ++f) {
    const int k = f % 3, volume = f / 3;
    DcmItem *pf = nullptr;
    ASSERT_TRUE(ds->findOrCreateSequenceItem(DCM_PerFrameFunctionalGroupsSequence, pf, f).good());
    pf->findOrCreateSequenceItem(DCM_PlanePositionSequence, m, 0);
    m->putAndInsertString(DCM_ImagePositionPatient, test::ds3(s.position(2 - k)).c_str());
    pf->findOrCreateSequenceItem(DCM_FrameContentSequence, m, 0);
    const Uint32 index[2] = {static_cast<Uint32>(3 - k), static_cast<Uint32>(volume + 1)};
    m->putAndInsertUint32Array(DCM_DimensionIndexValues, index, 2);
    SeriesSpec v = s;
    v.value = [&s, volume](int i, int j, int kk) { return s.value(i, j, kk) + 700 * volume; };
    const auto words = test::storedWords(v, 2 - k);
    all.insert(all.end(), words.begin(), words.end());
  }
  const std::string file = dir.str() + "/enhanced-dim.dcm";
  auto scan = saveAndScan(ff, all, file);
  ASSERT_TRUE(scan) << scan.error().message;
  ASSERT_EQ(scan->series.size(), 2u);
  EXPECT_EQ(scan->series[0].volumeLabel, "dimension index 1");
  EXPECT_EQ(scan->series[1].volumeLabel, "dimension index 2");
  for (int volume = 1; volume <= 2; ++volume) {
    LoadOptions o;
    o.volume = volume;
    auto vol = loadScan(file, o);
    ASSERT_TRUE(vol) << vol.error().message;
    EXPECT_EQ(vol->dims[2], 3);
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(vol->at(4, 5, k), s.value(4, 5, k) + 700 * (volume - 1)) << k;
  }
}

TEST(Dicom, EachVolumesGeometryIsDcm2niixs) {
  // dcm2niix (Debian's) converts the same files; each echo's NIfTI, read back, puts every voxel
  // where ours does and holds its value.
  std::string out;
  if (std::system("command -v dcm2niix > /dev/null 2>&1") != 0)
    FAIL() << "dcm2niix is not installed (Debian package dcm2niix; scripts/deps.sh installs it)";
  test::TempDir dir, nifti;
  SeriesSpec s;
  s.slices = 5;
  s.columnDir = Eigen::Vector3d(0, std::cos(0.2), std::sin(0.2));
  s.step = s.rowDir.cross(s.columnDir) * 3.0;
  writeEchoes(dir.str(), s, 2, false);
  const std::string cmd =
      "dcm2niix -z n -b n -f e%e -o " + nifti.str() + " " + dir.str() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (int e = 1; e <= 2; ++e) {
    SCOPED_TRACE(e);
    LoadOptions o;
    o.volume = e;
    auto ours = loadScan(dir.str(), o);
    ASSERT_TRUE(ours) << ours.error().message;
    const std::string file = nifti.str() + "/e" + std::to_string(e) + ".nii";
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    auto theirs = loadScan(file);
    ASSERT_TRUE(theirs) << theirs.error().message;
    ASSERT_EQ(ours->sampleCount(), theirs->sampleCount());
    // Every voxel of theirs lies on one of ours, with the same value.
    const Eigen::Matrix3d toOurs =
        (ours->placement.direction * ours->placement.spacing.asDiagonal()).inverse();
    for (int k = 0; k < theirs->dims[2]; ++k)
      for (int j = 0; j < theirs->dims[1]; ++j)
        for (int i = 0; i < theirs->dims[0]; ++i) {
          const Eigen::Vector3d p = theirs->placement.toPatient(Eigen::Vector3d(i, j, k));
          const Eigen::Vector3d l = toOurs * (p - ours->placement.origin);
          const Eigen::Vector3i n = l.array().round().cast<int>();
          ASSERT_LT((l - n.cast<double>()).norm(), 1e-3) << "voxel " << i << " " << j << " " << k;
          ASSERT_TRUE((n.array() >= 0).all() && (n.array() < ours->dims.array()).all());
          ASSERT_EQ(theirs->at(i, j, k), ours->at(n[0], n[1], n[2]));
        }
  }
}

// --- Bad input -------------------------------------------------------------------------------

std::string readAll(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
void writeAll(const std::string &path, const std::string &bytes) {
  std::ofstream(path, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

TEST(Dicom, HiddenFilesArePassedOver) {
  // A retrieve's marker and a file system's own files are not reported as foreign files.
  test::TempDir dir;
  SeriesSpec s;
  ASSERT_EQ(test::writeSeries(dir.str(), s).size(), 5u);
  writeAll(dir.str() + "/.btview-complete", "series 1.2.3\nimages 5\n");
  writeAll(dir.str() + "/._im_0", "AppleDouble");
  writeAll(dir.str() + "/notes.txt", "not DICOM");
  auto scan = scanDicom(dir.str());
  ASSERT_TRUE(scan) << scan.error().message;
  ASSERT_EQ(scan->skipped.size(), 1u);
  EXPECT_NE(scan->skipped.front().find("notes.txt"), std::string::npos);
  EXPECT_EQ(scan->series.size(), 1u);
}

TEST(Dicom, TruncatedFilesFailWithTheirName) {
  test::TempDir dir;
  SeriesSpec s;
  s.slices = 2;
  const auto files = test::writeSeries(dir.str(), s);
  ASSERT_EQ(files.size(), 2u);
  const std::string bytes = readAll(files[0]);
  for (std::size_t len :
       {std::size_t{1}, std::size_t{64}, std::size_t{131}, std::size_t{140}, std::size_t{400},
        bytes.size() / 2, bytes.size() - 40, bytes.size() - 1}) {
    SCOPED_TRACE(len);
    const std::string cut = dir.str() + "/cut.dcm";
    writeAll(cut, bytes.substr(0, len));
    auto vol = loadScan(cut);
    ASSERT_FALSE(vol);
    EXPECT_NE(vol.error().message.find(cut), std::string::npos) << vol.error().message;
    fs::remove(cut);
  }
  // A truncated member of a series: the series still lists, the bad file is named.
  writeAll(files[1], bytes.substr(0, bytes.size() - 40));
  auto scan = scanDicom(dir.str());
  if (scan) {
    ASSERT_EQ(scan->series.size(), 1u);
    auto vol = loadDicomSeries(scan->series[0]);
    if (vol) {
      FAIL() << "a truncated slice loaded";
    } else {
      EXPECT_NE(vol.error().message.find(dir.str()), std::string::npos);
    }
  } else {
    EXPECT_NE(scan.error().message.find(files[1]), std::string::npos) << scan.error().message;
  }
}

TEST(Dicom, ZeroLengthUnreadableAndForeignFiles) {
  test::TempDir dir;
  writeAll(dir.str() + "/empty.dcm", "");
  auto one = loadScan(dir.str() + "/empty.dcm");
  ASSERT_FALSE(one);
  EXPECT_NE(one.error().message.find("empty.dcm"), std::string::npos);
  EXPECT_NE(one.error().message.find("empty file"), std::string::npos) << one.error().message;

  writeAll(dir.str() + "/README.txt", "not an image\n");
  fs::create_symlink(dir.str() + "/nowhere", dir.str() + "/dangling.dcm");
  auto none = loadScan(dir.str());
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().message.find("no image series"), std::string::npos)
      << none.error().message;
  EXPECT_NE(none.error().message.find("README.txt: not a DICOM file"), std::string::npos)
      << none.error().message;

  // With a real series beside them, the series loads and the others are listed as skipped.
  SeriesSpec s;
  ASSERT_FALSE(test::writeSeries(dir.str(), s).empty());
  auto scan = scanDicom(dir.str());
  ASSERT_TRUE(scan) << scan.error().message;
  EXPECT_EQ(scan->series.size(), 1u);
  EXPECT_EQ(scan->skipped.size(), 3u);
  EXPECT_TRUE(loadDicomSeries(scan->series[0]));

  auto missing = loadScan(dir.str() + "/absent");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("absent"), std::string::npos);
}

TEST(Dicom, NonImageObjectsAreRejectedByName) {
  test::TempDir dir;
  for (const char *sop : {UID_BasicTextSRStorage, UID_RTStructureSetStorage}) {
    DcmFileFormat ff;
    DcmDataset *ds = ff.getDataset();
    ds->putAndInsertString(DCM_SOPClassUID, sop);
    ds->putAndInsertString(DCM_SOPInstanceUID, "1.2.3.4");
    ds->putAndInsertString(DCM_SeriesInstanceUID, "1.2.3");
    ds->putAndInsertString(DCM_Modality, "SR");
    const std::string file = dir.str() + "/" + sop + ".dcm";
    ASSERT_TRUE(ff.saveFile(file.c_str(), EXS_LittleEndianExplicit).good());
    auto vol = loadScan(file);
    ASSERT_FALSE(vol);
    EXPECT_NE(vol.error().message.find(file), std::string::npos) << vol.error().message;
    EXPECT_NE(vol.error().message.find("no pixel data"), std::string::npos) << vol.error().message;
  }
  auto vol = loadScan(dir.str());
  ASSERT_FALSE(vol);
  EXPECT_NE(vol.error().message.find("BasicTextSRStorage"), std::string::npos)
      << vol.error().message;
  EXPECT_NE(vol.error().message.find("RTStructureSetStorage"), std::string::npos)
      << vol.error().message;
}

TEST(Dicom, InconsistentSlicesAreRefusedWithBothFiles) {
  test::TempDir dir;
  SeriesSpec s;
  const auto files = test::writeSeries(dir.str(), s);
  SeriesSpec odd = s;
  odd.rows = 6;
  odd.positions = {s.position(7) - s.origin};
  odd.slices = 1;
  fs::create_directories(dir.str() + "/sub");
  ASSERT_EQ(test::writeSeries(dir.str() + "/sub", odd).size(), 1u);
  auto vol = loadScan(dir.str());
  ASSERT_FALSE(vol);
  EXPECT_NE(vol.error().message.find("differ in size"), std::string::npos) << vol.error().message;
  EXPECT_NE(vol.error().message.find("10x6"), std::string::npos) << vol.error().message;

  test::TempDir dup;
  SeriesSpec twice = s;
  twice.positions = {{0, 0, 0}, {0, 0, 2}, {0, 0, 2}};
  twice.slices = 3;
  ASSERT_FALSE(test::writeSeries(dup.str(), twice).empty());
  auto d = loadScan(dup.str());
  ASSERT_FALSE(d);
  EXPECT_NE(d.error().message.find("same position"), std::string::npos) << d.error().message;
}

TEST(Dicom, SeveralSeriesAskWhichOne) {
  test::TempDir dir;
  SeriesSpec a, b;
  b.seriesUid = "1.2.826.0.1.3680043.2.1143.42.2";
  b.rows = 4;
  fs::create_directories(dir.str() + "/a");
  fs::create_directories(dir.str() + "/b");
  ASSERT_FALSE(test::writeSeries(dir.str() + "/a", a).empty());
  ASSERT_FALSE(test::writeSeries(dir.str() + "/b", b).empty());
  auto vol = loadDir(dir.str());
  ASSERT_FALSE(vol);
  EXPECT_NE(vol.error().message.find("holds 2 series"), std::string::npos) << vol.error().message;
  EXPECT_NE(vol.error().message.find(b.seriesUid), std::string::npos);
  auto byUid = loadDir(dir.str(), b.seriesUid);
  ASSERT_TRUE(byUid) << byUid.error().message;
  EXPECT_EQ(byUid->dims[1], 4);
  auto scan = scanDicom(dir.str());
  ASSERT_TRUE(scan);
  const std::string indexOfA = scan->series[0].seriesUid == a.seriesUid ? "1" : "2";
  auto byIndex = loadDir(dir.str(), indexOfA);
  ASSERT_TRUE(byIndex) << byIndex.error().message;
  EXPECT_EQ(byIndex->dims[1], 8);
  auto bad = loadDir(dir.str(), "3");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("no series '3'"), std::string::npos);
}

TEST(Dicom, SingleSliceIsNotAVolume) {
  test::TempDir dir;
  SeriesSpec s;
  s.slices = 1;
  const auto files = test::writeSeries(dir.str(), s);
  ASSERT_EQ(files.size(), 1u);
  auto vol = loadScan(files[0]);
  ASSERT_FALSE(vol);
  EXPECT_NE(vol.error().message.find("only one slice"), std::string::npos) << vol.error().message;
  EXPECT_NE(vol.error().message.find(files[0]), std::string::npos);
  // The slice itself still decodes (for thumbnails and checks).
  auto px = readDicomFrame(files[0]);
  ASSERT_TRUE(px) << px.error().message;
  EXPECT_EQ(px->size(), 80u);
}

TEST(Dicom, CancelStopsLoading) {
  test::TempDir dir;
  SeriesSpec s;
  ASSERT_FALSE(test::writeSeries(dir.str(), s).empty());
  CancelToken token;
  token.cancel();
  ProgressSink sink{nullptr, &token};
  auto vol = loadScan(dir.str(), {}, sink);
  ASSERT_FALSE(vol);
  EXPECT_EQ(vol.error().message, "cancelled");
  double last = 0;
  int calls = 0;
  ProgressSink count{[&](double f) {
                       EXPECT_GE(f, last);
                       last = f;
                       ++calls;
                     },
                     nullptr};
  ASSERT_TRUE(loadScan(dir.str(), {}, count));
  EXPECT_GE(calls, 5);
  EXPECT_DOUBLE_EQ(last, 1.0);
}

TEST(Dicom, FuzzFindingsFailCleanly) {
  // Inputs the fuzzers found (tests/data/fuzz-*); each once made a reader misbehave.
  int checked = 0;
  for (const char *sub : {"fuzz-dicom", "fuzz-headers"}) {
    const fs::path dir = fs::path(BTV_SOURCE_DIR) / "tests" / "data" / sub;
    if (!fs::is_directory(dir))
      continue;
    for (const auto &entry : fs::directory_iterator(dir)) {
      const std::string path = entry.path().string();
      SCOPED_TRACE(path);
      auto vol = loadScan(path);
      if (!vol) {
        EXPECT_NE(vol.error().message.find(path), std::string::npos) << vol.error().message;
      }
      auto px = readDicomFrame(path);
      if (!px) {
        EXPECT_NE(px.error().message.find(path), std::string::npos) << px.error().message;
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 1);
}

TEST(Import, VolumeTooLargeForMemoryIsRefusedBeforeAllocating) {
  std::vector<float> data;
  const Status s = detail::allocateSamples(data, std::uint64_t{1} << 36); // 256 GiB
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("MiB of memory are available"), std::string::npos)
      << s.error().message;
  EXPECT_TRUE(data.empty());
}

} // namespace
} // namespace btv
