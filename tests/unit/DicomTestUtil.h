#pragma once
// Writes synthetic DICOM series with DCMTK for the import tests: known geometry, known pixels, any
// transfer syntax DCMTK can encode.

#include <dcmtk/config/osconfig.h> // must come first

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcrleerg.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmjpeg/djencode.h>
#include <dcmtk/dcmjpeg/djrplol.h>
#include <dcmtk/dcmjpls/djencode.h>
#include <dcmtk/dcmjpls/djrparam.h>

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace btv::test {

inline void registerEncoders() {
  static std::once_flag once;
  std::call_once(once, [] {
    DJEncoderRegistration::registerCodecs();
    DJLSEncoderRegistration::registerCodecs();
    DcmRLEEncoderRegistration::registerCodecs();
  });
}

/// One synthetic series. Slice k sits at origin + positions[k] (or origin + k * step when
/// `positions` is empty); pixel (i, j) of slice k holds stored value `value(i, j, k)`.
struct SeriesSpec {
  int rows = 8, columns = 10, slices = 5;
  Eigen::Vector3d origin{-10.0, -20.0, 30.0};
  Eigen::Vector3d rowDir{1, 0, 0}, columnDir{0, 1, 0};
  Eigen::Vector3d step{0, 0, 2.0};
  std::vector<Eigen::Vector3d> positions;        ///< overrides `step` when not empty
  double rowSpacing = 0.5, columnSpacing = 0.75; ///< PixelSpacing[0] (between rows), [1]
  int bitsAllocated = 16, bitsStored = 16;
  bool isSigned = true;
  double slope = 1.0, intercept = 0.0;
  std::string photometric = "MONOCHROME2";
  std::string modality = "CT";
  std::string patientPosition = "HFS";
  int seriesNumber = 7;
  std::string seriesUid = "1.2.826.0.1.3680043.2.1143.42.1";
  std::string sopClass = UID_CTImageStorage;
  E_TransferSyntax xfer = EXS_LittleEndianExplicit;
  std::function<std::int32_t(int, int, int)> value = [](int i, int j, int k) {
    return i + 10 * j + 100 * k - 50;
  };
  /// Extra stored bits set above BitsStored (which a reader must mask off).
  std::uint16_t junkHighBits = 0;

  [[nodiscard]] Eigen::Vector3d position(int k) const {
    return positions.empty() ? Eigen::Vector3d(origin + k * step)
                             : Eigen::Vector3d(origin + positions[static_cast<std::size_t>(k)]);
  }
};

inline std::string ds3(const Eigen::Vector3d &v) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.6f\\%.6f\\%.6f", v[0], v[1], v[2]);
  return buf;
}

/// Fills the common image attributes of one slice.
inline void fillImage(DcmDataset *ds, const SeriesSpec &s, int k) {
  char uid[100];
  ds->putAndInsertString(DCM_SOPClassUID, s.sopClass.c_str());
  ds->putAndInsertString(DCM_SOPInstanceUID,
                         dcmGenerateUniqueIdentifier(uid, SITE_INSTANCE_UID_ROOT));
  ds->putAndInsertString(DCM_StudyInstanceUID, "1.2.826.0.1.3680043.2.1143.42");
  ds->putAndInsertString(DCM_SeriesInstanceUID, s.seriesUid.c_str());
  ds->putAndInsertString(DCM_Modality, s.modality.c_str());
  ds->putAndInsertString(DCM_SeriesDescription, "synthetic test series");
  ds->putAndInsertString(DCM_SeriesNumber, std::to_string(s.seriesNumber).c_str());
  ds->putAndInsertString(DCM_PatientPosition, s.patientPosition.c_str());
  ds->putAndInsertString(DCM_PatientID, "BTV-0001");
  ds->putAndInsertString(DCM_SeriesDate, "20261216");
  ds->putAndInsertString(DCM_SeriesTime, "140312");
  ds->putAndInsertString(DCM_InstanceNumber, std::to_string(k + 1).c_str());
  ds->putAndInsertString(DCM_ImagePositionPatient, ds3(s.position(k)).c_str());
  ds->putAndInsertString(DCM_ImageOrientationPatient,
                         (ds3(s.rowDir) + "\\" + ds3(s.columnDir)).c_str());
  char ps[64];
  std::snprintf(ps, sizeof ps, "%.6f\\%.6f", s.rowSpacing, s.columnSpacing);
  ds->putAndInsertString(DCM_PixelSpacing, ps);
  ds->putAndInsertString(DCM_SliceThickness, "99"); // deliberately wrong: spacing comes from IPP
  ds->putAndInsertUint16(DCM_SamplesPerPixel, 1);
  ds->putAndInsertString(DCM_PhotometricInterpretation, s.photometric.c_str());
  ds->putAndInsertUint16(DCM_Rows, static_cast<Uint16>(s.rows));
  ds->putAndInsertUint16(DCM_Columns, static_cast<Uint16>(s.columns));
  ds->putAndInsertUint16(DCM_BitsAllocated, static_cast<Uint16>(s.bitsAllocated));
  ds->putAndInsertUint16(DCM_BitsStored, static_cast<Uint16>(s.bitsStored));
  ds->putAndInsertUint16(DCM_HighBit, static_cast<Uint16>(s.bitsStored - 1));
  ds->putAndInsertUint16(DCM_PixelRepresentation, s.isSigned ? 1 : 0);
  char rs[64];
  std::snprintf(rs, sizeof rs, "%.8g", s.slope);
  ds->putAndInsertString(DCM_RescaleSlope, rs);
  std::snprintf(rs, sizeof rs, "%.8g", s.intercept);
  ds->putAndInsertString(DCM_RescaleIntercept, rs);
}

/// Stored pixel words of slice k (two's complement, masked to BitsStored, plus junk bits).
inline std::vector<Uint16> storedWords(const SeriesSpec &s, int k) {
  std::vector<Uint16> px(static_cast<std::size_t>(s.rows) * s.columns);
  const std::uint32_t mask = (1u << s.bitsStored) - 1u;
  for (int j = 0; j < s.rows; ++j)
    for (int i = 0; i < s.columns; ++i)
      px[static_cast<std::size_t>(j) * s.columns + i] = static_cast<Uint16>(
          (static_cast<std::uint32_t>(s.value(i, j, k)) & mask) | s.junkHighBits);
  return px;
}

/// Writes the pixel data (16- or 8-bit) of slice k.
inline void putPixels(DcmDataset *ds, const SeriesSpec &s, int k) {
  const std::vector<Uint16> px = storedWords(s, k);
  if (s.bitsAllocated == 8) {
    std::vector<Uint8> b(px.begin(), px.end());
    ds->putAndInsertUint8Array(DCM_PixelData, b.data(), static_cast<unsigned long>(b.size()));
  } else {
    ds->putAndInsertUint16Array(DCM_PixelData, px.data(), static_cast<unsigned long>(px.size()));
  }
}

/// Saves a dataset in transfer syntax `xfer`, compressing with DCMTK's encoders when needed.
/// Returns false when DCMTK cannot produce that syntax.
inline bool saveAs(DcmFileFormat &ff, const std::string &path, E_TransferSyntax xfer) {
  registerEncoders();
  DcmDataset *ds = ff.getDataset();
  if (DcmXfer(xfer).isEncapsulated()) {
    DJ_RPLossless jpegParams;
    DJLSRepresentationParameter lsParams(2, OFTrue);
    const DcmRepresentationParameter *params = nullptr;
    if (xfer == EXS_JPEGProcess14SV1 || xfer == EXS_JPEGProcess14)
      params = &jpegParams;
    else if (xfer == EXS_JPEGLSLossless)
      params = &lsParams;
    if (ds->chooseRepresentation(xfer, params).bad() || !ds->canWriteXfer(xfer))
      return false;
  }
  return ff.saveFile(path.c_str(), xfer).good();
}

/// Writes one file per slice into `dir`, named so that name order differs from slice order.
/// Returns the file names in slice order.
inline std::vector<std::string> writeSeries(const std::string &dir, const SeriesSpec &s) {
  std::vector<std::string> names;
  for (int k = 0; k < s.slices; ++k) {
    DcmFileFormat ff;
    DcmDataset *ds = ff.getDataset();
    fillImage(ds, s, k);
    putPixels(ds, s, k);
    // Reverse-interleaved names: slice 0 is "im_0z4", ...
    const std::string name =
        dir + "/im_" + std::to_string((k * 7919) % 1000) + "_" + std::to_string(s.slices - k);
    if (!saveAs(ff, name, s.xfer))
      return {};
    names.push_back(name);
  }
  return names;
}

} // namespace btv::test
