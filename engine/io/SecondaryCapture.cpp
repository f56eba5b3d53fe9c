#include "io/SecondaryCapture.h"

#include <dcmtk/config/osconfig.h> // first: DCMTK's configuration

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>

#include <ctime>

namespace btv {

namespace {

std::string uid(const char *root) {
  char buffer[100];
  dcmGenerateUniqueIdentifier(buffer, root);
  return buffer;
}

/// A value cut to `n` characters (a VR's maximum) and free of backslashes (the value separator).
std::string fit(std::string s, std::size_t n) {
  for (char &c : s)
    if (c == '\\' || c == '\n' || c == '\r')
      c = ' ';
  if (s.size() > n)
    s.resize(n);
  return s;
}

} // namespace

Result<std::string> writeSecondaryCapture(const SecondaryCapture &sc, const std::string &path) {
  const std::string where = "secondary capture " + path + ": ";
  if (sc.width < 1 || sc.height < 1 || sc.width > 65535 || sc.height > 65535)
    return makeError(where + "the image is " + std::to_string(sc.width) + "x" +
                     std::to_string(sc.height) + ", outside 1..65535 a side");
  if (sc.rgb.size() != static_cast<std::size_t>(sc.width) * sc.height * 3)
    return makeError(where + "the pixels are not width × height RGB triples");
  DcmFileFormat file;
  DcmDataset &d = *file.getDataset();
  const auto put = [&](const DcmTagKey &tag, const std::string &v) {
    d.putAndInsertOFStringArray(tag, v.c_str());
  };
  const auto from = [&](const char *keyword) -> std::string {
    const auto it = sc.source.find(std::string("dicom.") + keyword);
    return it == sc.source.end() ? std::string{} : it->second;
  };
  char date[16], time[16];
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  std::strftime(date, sizeof date, "%Y%m%d", &local);
  std::strftime(time, sizeof time, "%H%M%S", &local);
  const std::string sop = uid(SITE_INSTANCE_UID_ROOT);

  // SOP common; the source's character set, so that its names keep their meaning.
  put(DCM_SOPClassUID, UID_SecondaryCaptureImageStorage);
  put(DCM_SOPInstanceUID, sop);
  if (const std::string cs = from("SpecificCharacterSet"); !cs.empty())
    put(DCM_SpecificCharacterSet, cs);
  put(DCM_InstanceCreationDate, date);
  put(DCM_InstanceCreationTime, time);
  // Patient and study: the source's (type 2: present, empty when unknown).
  for (const auto &[tag, keyword] : {std::pair{DCM_PatientName, "PatientName"},
                                     {DCM_PatientID, "PatientID"},
                                     {DCM_IssuerOfPatientID, "IssuerOfPatientID"},
                                     {DCM_PatientBirthDate, "PatientBirthDate"},
                                     {DCM_PatientSex, "PatientSex"},
                                     {DCM_StudyDate, "StudyDate"},
                                     {DCM_StudyTime, "StudyTime"},
                                     {DCM_StudyID, "StudyID"},
                                     {DCM_AccessionNumber, "AccessionNumber"},
                                     {DCM_ReferringPhysicianName, "ReferringPhysicianName"},
                                     {DCM_StudyDescription, "StudyDescription"}}) {
    const std::string v = from(keyword);
    if (!v.empty() || tag != DCM_IssuerOfPatientID)
      put(tag, v);
  }
  const std::string study = from("StudyInstanceUID");
  put(DCM_StudyInstanceUID, study.empty() ? uid(SITE_STUDY_UID_ROOT) : study);
  // A new series of its own.
  put(DCM_Modality, "OT");
  put(DCM_SeriesInstanceUID, sc.seriesUid.empty() ? uid(SITE_SERIES_UID_ROOT) : sc.seriesUid);
  put(DCM_SeriesNumber, std::to_string(sc.seriesNumber));
  put(DCM_SeriesDate, date);
  put(DCM_SeriesTime, time);
  put(DCM_SeriesDescription, fit(sc.seriesDescription, 64));
  // Type 2C, needed for a paired body part: a screenshot names none, so it is present and empty
  // (dciodvfy counts it missing otherwise).
  put(DCM_Laterality, "");
  // Equipment: a workstation (WSD) made it.
  put(DCM_Manufacturer, "BTView");
  put(DCM_ConversionType, "WSD");
  put(DCM_SecondaryCaptureDeviceManufacturer, "BTView");
  put(DCM_SecondaryCaptureDeviceManufacturerModelName, "BTView");
  put(DCM_DateOfSecondaryCapture, date);
  put(DCM_TimeOfSecondaryCapture, time);
  // The image.
  put(DCM_ImageType, "DERIVED\\SECONDARY");
  put(DCM_InstanceNumber, std::to_string(sc.instanceNumber));
  put(DCM_PatientOrientation, "");
  put(DCM_ContentDate, date);
  put(DCM_ContentTime, time);
  put(DCM_ImageComments, fit(sc.imageComments, 10240));
  put(DCM_DerivationDescription,
      fit("Isosurfaces rendered by BTView: " + sc.seriesDescription, 1024));
  put(DCM_BurnedInAnnotation, "YES");
  d.putAndInsertUint16(DCM_SamplesPerPixel, 3);
  put(DCM_PhotometricInterpretation, "RGB");
  d.putAndInsertUint16(DCM_PlanarConfiguration, 0);
  d.putAndInsertUint16(DCM_Rows, static_cast<Uint16>(sc.height));
  d.putAndInsertUint16(DCM_Columns, static_cast<Uint16>(sc.width));
  d.putAndInsertUint16(DCM_BitsAllocated, 8);
  d.putAndInsertUint16(DCM_BitsStored, 8);
  d.putAndInsertUint16(DCM_HighBit, 7);
  d.putAndInsertUint16(DCM_PixelRepresentation, 0);
  if (OFCondition c = d.putAndInsertUint8Array(DCM_PixelData, sc.rgb.data(),
                                               static_cast<unsigned long>(sc.rgb.size()));
      c.bad())
    return makeError(where + c.text());
  if (OFCondition c = file.saveFile(path.c_str(), EXS_LittleEndianExplicit); c.bad())
    return makeError(where + "cannot write it: " + c.text());
  return sop;
}

} // namespace btv
