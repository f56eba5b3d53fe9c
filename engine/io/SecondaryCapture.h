#pragma once
/// @file SecondaryCapture.h
/// @brief A screenshot as a DICOM Secondary Capture Image, to go back to the patient's record:
/// RGB, modality OT, ConversionType WSD, ImageType DERIVED\SECONDARY, with the patient and study
/// of the scan it shows, a new series and SOP instance, and what it shows in the series
/// description and the image comments.
///
/// Usage:
/// @code
///   SecondaryCapture sc;
///   sc.width = 512; sc.height = 512; sc.rgb = pixels;   // rows from the top
///   sc.source = scan.metadata;                           // "dicom.PatientName", …
///   sc.seriesDescription = "BTView: skin over bone";
///   auto uid = writeSecondaryCapture(sc, "shot.dcm");
/// @endcode

#include "core/Result.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace btv {

struct SecondaryCapture {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb; ///< width × height × 3 bytes, rows from the top
  /// The shown scan's metadata (ScalarVolume::metadata): its "dicom.<Keyword>" patient and
  /// study attributes are copied; without them (a scan that is not DICOM) the patient and study
  /// are empty and a new study UID is made.
  std::map<std::string, std::string> source;
  std::string seriesDescription; ///< what it shows: the isosurfaces and the filter (64 chars)
  std::string imageComments;     ///< the same at length
  std::string seriesUid;         ///< empty: a new one
  int seriesNumber = 999;
  int instanceNumber = 1;
};

/// Writes `sc` to `path` (explicit VR little endian, with a file meta header); returns its SOP
/// Instance UID. Fails, naming the file, for an empty or inconsistent image or a write error.
Result<std::string> writeSecondaryCapture(const SecondaryCapture &sc, const std::string &path);

} // namespace btv
