// A screenshot as a DICOM Secondary Capture: the patient and study of its source, a new series
// and instance, RGB pixels as given, and a file that DCMTK's dcmdump and dicom3tools' dciodvfy
// take without errors.
#include "TestUtil.h"

#include "io/SecondaryCapture.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>

namespace btv {

namespace {

/// Runs `command`, returning its exit status and what it printed (stdout and stderr).
int run(const std::string &command, std::string &output) {
  output.clear();
  FILE *p = ::popen((command + " 2>&1").c_str(), "r");
  if (p == nullptr)
    return -1;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), p) != nullptr)
    output += buffer.data();
  return ::pclose(p);
}

std::string get(DcmDataset *d, const DcmTagKey &tag) {
  OFString s;
  d->findAndGetOFStringArray(tag, s);
  return s.c_str();
}

} // namespace

TEST(SecondaryCapture, CarriesItsSourcesPatientAndStudyAndPassesTheValidators) {
  SecondaryCapture sc;
  sc.width = 37;
  sc.height = 21;
  sc.rgb.resize(static_cast<std::size_t>(sc.width) * sc.height * 3);
  for (std::size_t i = 0; i < sc.rgb.size(); ++i)
    sc.rgb[i] = static_cast<std::uint8_t>(i * 7 % 251);
  sc.source = {{"dicom.PatientName", "DOE^JANE"},
               {"dicom.PatientID", "P-0314"},
               {"dicom.PatientBirthDate", "19500101"},
               {"dicom.PatientSex", "F"},
               {"dicom.StudyInstanceUID", "1.2.3.4.5.6"},
               {"dicom.StudyDate", "20200102"},
               {"dicom.StudyTime", "101500"},
               {"dicom.StudyID", "77"},
               {"dicom.AccessionNumber", "ACC-9"},
               {"dicom.ReferringPhysicianName", "WHO^DR"},
               {"series.uid", "1.2.3.4.5.6.7"}};
  sc.seriesDescription = "BTView skin -500 HU over bone 300 HU, B-spline";
  sc.imageComments = "skin at -500 HU (30 %), bone at 300 HU; filter: cubic B-spline, face-centred";
  test::TempDir dir;
  const std::string path = (dir.path() / "shot.dcm").string();
  auto written = writeSecondaryCapture(sc, path);
  ASSERT_TRUE(written) << written.error().message;

  DcmFileFormat file;
  ASSERT_TRUE(file.loadFile(path.c_str()).good());
  DcmDataset *d = file.getDataset();
  EXPECT_EQ(get(d, DCM_SOPClassUID), UID_SecondaryCaptureImageStorage);
  EXPECT_EQ(get(d, DCM_SOPInstanceUID), written.value());
  EXPECT_EQ(get(d, DCM_Modality), "OT");
  EXPECT_EQ(get(d, DCM_ConversionType), "WSD");
  EXPECT_EQ(get(d, DCM_ImageType), "DERIVED\\SECONDARY");
  EXPECT_EQ(get(d, DCM_PhotometricInterpretation), "RGB");
  EXPECT_EQ(get(d, DCM_PatientName), "DOE^JANE");
  EXPECT_EQ(get(d, DCM_PatientID), "P-0314");
  EXPECT_EQ(get(d, DCM_StudyInstanceUID), "1.2.3.4.5.6");
  EXPECT_EQ(get(d, DCM_AccessionNumber), "ACC-9");
  EXPECT_EQ(get(d, DCM_SeriesDescription), sc.seriesDescription);
  EXPECT_EQ(get(d, DCM_ImageComments), sc.imageComments);
  const std::string series = get(d, DCM_SeriesInstanceUID);
  EXPECT_FALSE(series.empty());
  EXPECT_NE(series, "1.2.3.4.5.6.7"); // a new series, not the source's
  const Uint8 *pixels = nullptr;
  unsigned long count = 0;
  ASSERT_TRUE(d->findAndGetUint8Array(DCM_PixelData, pixels, &count).good());
  ASSERT_EQ(count, (sc.rgb.size() + 1) / 2 * 2); // padded to an even length
  EXPECT_TRUE(std::equal(sc.rgb.begin(), sc.rgb.end(), pixels));
  // A second one is another instance of its own series.
  auto other = writeSecondaryCapture(sc, (dir.path() / "other.dcm").string());
  ASSERT_TRUE(other);
  EXPECT_NE(other.value(), written.value());

  std::string out;
  EXPECT_EQ(run("dcmdump " + path, out), 0) << out;
  EXPECT_NE(out.find("Secondary"), std::string::npos) << out;
  ASSERT_EQ(run("command -v dciodvfy", out), 0)
      << "dciodvfy is not installed (Debian package dicom3tools; scripts/deps.sh installs it)";
  run("dciodvfy " + path, out);
  EXPECT_NE(out.find("SCImage"), std::string::npos) << out; // it recognised the IOD
  EXPECT_EQ(out.find("Error"), std::string::npos) << out;
}

TEST(SecondaryCapture, RefusesAnImageThatIsNotOne) {
  SecondaryCapture sc;
  sc.width = 4;
  sc.height = 4;
  sc.rgb.resize(10);
  auto r = writeSecondaryCapture(sc, "/tmp/never.dcm");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("/tmp/never.dcm"), std::string::npos);
  sc.rgb.resize(48);
  auto unwritable = writeSecondaryCapture(sc, "/nonexistent-folder/x.dcm");
  ASSERT_FALSE(unwritable);
  EXPECT_NE(unwritable.error().message.find("/nonexistent-folder/x.dcm"), std::string::npos);
}

} // namespace btv
