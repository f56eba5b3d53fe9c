#pragma once
/// @file LoadScan.h
/// @brief Opens a scan from any supported input: a DICOM folder, file or DICOMDIR; NRRD; MetaImage;
/// NIfTI; VolVis SLC; raw with a description; or a synthetic signal such as "ml:41".
///
/// Usage:
/// @code
///   LoadOptions o;
///   o.series = "2";                       // DICOM folders holding several series
///   Result<ScalarVolume> r = loadScan("/data/ct", o, progress);
/// @endcode

#include "core/Progress.h"
#include "core/Region.h"
#include "core/Result.h"
#include "core/ScalarVolume.h"
#include "io/RawReader.h"

#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace btv {

/// @brief The kinds of input loadScan understands.
enum class ScanFormat { Dicom, Nrrd, MetaImage, Nifti, Slc, Raw, Synthetic, Unknown };

/// @brief A short human name of a format ("DICOM", "NRRD", ...).
std::string_view toString(ScanFormat format);

/// @brief Options for loadScan.
struct LoadOptions {
  /// Forces raw reading with this description (dims, type, endianness, spacing, header skip).
  std::optional<RawDescription> raw;
  /// DICOM only: the series to load, by 1-based index or SeriesInstanceUID. May stay empty when
  /// the input holds a single series.
  std::string series;
  /// DICOM only: the volume of a series split into several (echoes, magnitude and phase, time
  /// points; DicomSeries::volume), 1-based; 0: not given.
  int volume = 0;
  /// Keeps only these samples (cropScan): less memory and work for every later step.
  std::optional<Region> crop;
  /// For a file that gives no orientation (Placement::assumed): the patient directions its
  /// lattice x, y and z run towards, three letters of L/R, P/A, S/I ("LPI": x to the left, y to
  /// the back, z down), which flip or permute the assumed axes. Empty: L, P, S. A file that
  /// gives its orientation keeps it (a warning says the setting was not used).
  std::string orientation;
};

/// @brief The direction matrix of an orientation such as "LPI" (LoadOptions::orientation):
/// column a is the unit LPS direction of lattice axis a. An error names what is wrong.
Result<Eigen::Matrix3d> orientationMatrix(const std::string &letters);

/// @brief `scan` with `letters` applied to an assumed orientation (unchanged without letters,
/// or for an error).
Result<ScalarVolume> applyOrientation(Result<ScalarVolume> scan, const std::string &letters);

/// @brief Works out the format of `input` from the synthetic-signal syntax, the file system
/// (folders and DICOMDIRs are DICOM), the extension, and finally the file's first bytes.
ScanFormat detectFormat(const std::string &input);

/// @brief Loads `input` as a volume in LPS patient space, cropped to `options.crop`. Every error
/// names the input and the problem. Reports progress and returns "cancelled" when cancelled.
Result<ScalarVolume> loadScan(const std::string &input, const LoadOptions &options = {},
                              const ProgressSink &progress = {});

/// @brief `scan` cropped to `crop` (unchanged without one, or for an error).
Result<ScalarVolume> applyCrop(Result<ScalarVolume> scan, const std::optional<Region> &crop);

/// @brief Smallest and largest finite sample (both NaN for an empty volume).
std::pair<float, float> valueRange(const ScalarVolume &volume);

} // namespace btv
