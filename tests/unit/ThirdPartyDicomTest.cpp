// The DICOM test files of Debian's python3-pydicom package: real files from many vendors, broken
// ones included. Every one must load or fail with a clear error that names it (label
// "thirdparty"; tests/thirdparty/fetch-pydicom.sh fetches the files, and the tests skip when they
// are absent).
#include "TestUtil.h"

#include "io/Dicom.h"
#include "io/LoadScan.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>

namespace btv {
namespace {

namespace fs = std::filesystem;

std::string pydicomDir() {
  if (const char *env = std::getenv("BTV_PYDICOM_DIR"))
    return env;
  return BTV_BINARY_DIR "/thirdparty/pydicom/usr/lib/python3/dist-packages/pydicom/data/test_files";
}

#define REQUIRE_PYDICOM()                                                                          \
  if (!fs::is_directory(pydicomDir()))                                                             \
  GTEST_SKIP() << "pydicom test files not found in " << pydicomDir()                               \
               << " (tests/thirdparty/fetch-pydicom.sh fetches them); skipping"

std::string file(const std::string &name) {
  return pydicomDir() + "/" + name;
}

TEST(ThirdPartyDicom, EveryFileLoadsOrFailsClearly) {
  REQUIRE_PYDICOM();
  int files = 0, volumes = 0, frames = 0;
  std::map<std::string, int> reasons;
  for (const auto &entry : fs::recursive_directory_iterator(pydicomDir())) {
    if (!entry.is_regular_file())
      continue;
    const std::string path = entry.path().string();
    SCOPED_TRACE(path);
    ++files;
    auto vol = loadScan(path);
    if (vol) {
      ++volumes;
      EXPECT_GT(vol->sampleCount(), 0u);
    } else {
      const std::string &m = vol.error().message;
      EXPECT_NE(m.find(path), std::string::npos) << "error does not name the file: " << m;
      EXPECT_GT(m.size(), path.size() + 10) << "error gives no reason: " << m;
    }
    if (!looksLikeDicom(path))
      continue;
    auto px = readDicomFrame(path);
    if (px) {
      ++frames;
    } else {
      const std::string &m = px.error().message;
      EXPECT_NE(m.find(path), std::string::npos) << "error does not name the file: " << m;
      const std::string reason = m.substr(m.find(": ") + 2);
      ++reasons[reason.substr(0, reason.find(" ("))];
    }
  }
  EXPECT_GT(files, 100);
  EXPECT_GT(frames, 30);
  std::printf("pydicom test files: %d files, %d load as volumes, %d decode as images\n", files,
              volumes, frames);
  for (const auto &[r, n] : reasons)
    std::printf("  %3d x %s\n", n, r.c_str());
}

TEST(ThirdPartyDicom, SameImageInEveryDecodableSyntax) {
  REQUIRE_PYDICOM();
  auto ref = readDicomFrame(file("MR_small.dcm"));
  ASSERT_TRUE(ref) << ref.error().message;
  ASSERT_EQ(ref->size(), 64u * 64u);
  for (const char *name :
       {"MR_small_implicit.dcm", "MR_small_bigendian.dcm", "MR_small_expb.dcm", "MR_small_RLE.dcm",
        "MR_small_jpeg_ls_lossless.dcm", "MR_small_padded.dcm"}) {
    SCOPED_TRACE(name);
    auto px = readDicomFrame(file(name));
    ASSERT_TRUE(px) << px.error().message;
    EXPECT_EQ(px.value(), ref.value());
  }
  auto j2k = readDicomFrame(file("MR_small_jp2klossless.dcm"));
  ASSERT_FALSE(j2k);
  EXPECT_NE(j2k.error().message.find("JPEG 2000"), std::string::npos) << j2k.error().message;
}

TEST(ThirdPartyDicom, BrokenAndNonImageFilesNameTheProblem) {
  REQUIRE_PYDICOM();
  const std::pair<const char *, const char *> cases[] = {
      {"MR_truncated.dcm", "unreadable"},    {"rtplan_truncated.dcm", "unreadable"},
      {"rtstruct.dcm", "no pixel data"},     {"test-SR.dcm", "no pixel data"},
      {"waveform_ecg.dcm", "no pixel data"}, {"SC_rgb_rle.dcm", "colour image"},
      {"JPEG2000.dcm", "JPEG 2000"},         {"CT_small.dcm", "only one slice"},
  };
  for (const auto &[name, reason] : cases) {
    SCOPED_TRACE(name);
    auto vol = loadScan(file(name));
    ASSERT_FALSE(vol);
    EXPECT_NE(vol.error().message.find(file(name)), std::string::npos) << vol.error().message;
    auto px = readDicomFrame(file(name));
    const std::string m = vol.error().message + (px ? "" : " | " + px.error().message);
    EXPECT_NE(m.find(reason), std::string::npos) << m;
  }
}

TEST(ThirdPartyDicom, MultiFrameDoseGridAndDicomdir) {
  REQUIRE_PYDICOM();
  // RT dose: 15 frames of 10x10 placed by GridFrameOffsetVector, scaled by DoseGridScaling.
  auto dose = loadScan(file("rtdose.dcm"));
  ASSERT_TRUE(dose) << dose.error().message;
  EXPECT_EQ(dose->dims, Eigen::Vector3i(10, 10, 15));
  // The same grid RLE-compressed, with its attributes stored as VR "UN".
  auto doseRle = loadScan(file("rtdose_rle.dcm"));
  ASSERT_TRUE(doseRle) << doseRle.error().message;
  EXPECT_EQ(doseRle->data, dose->data);
  EXPECT_TRUE(doseRle->placement.origin.isApprox(dose->placement.origin));
  auto scan = scanDicom(file("dicomdirtests/DICOMDIR"));
  ASSERT_TRUE(scan) << scan.error().message;
  EXPECT_GE(scan->series.size(), 2u);
}

} // namespace
} // namespace btv
