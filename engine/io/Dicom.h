#pragma once
/// @file Dicom.h
/// @brief DICOM import through DCMTK: finding series in folders, files and DICOMDIRs, working out
/// their patient-space geometry from the headers, and loading them as regular volumes.
///
/// Geometry comes from ImageOrientationPatient (IOP) and ImagePositionPatient (IPP) only. Slices
/// are ordered by the projection of IPP onto the slice normal (row × column of IOP); the slice
/// spacing is taken from those projections, never from SliceThickness or file names. Series with
/// uneven spacing, missing slices or gantry tilt are resampled onto a regular orthogonal grid
/// whose axes are the row, column and normal directions, and the volume carries a warning that
/// names the slices involved. PatientPosition (HFS, HFP, ...) is recorded but never applied: IPP
/// and IOP are already in the patient's own coordinate system.
///
/// Pixels: RescaleSlope/RescaleIntercept are applied (CT comes out in HU), signed and unsigned
/// data with any BitsStored are handled, and MONOCHROME1 is inverted so that larger values are
/// brighter. Compressed transfer syntaxes go through DCMTK's registered decoders (JPEG baseline,
/// extended and lossless, JPEG-LS, RLE; deflate is read natively); JPEG 2000 and other syntaxes
/// without a decoder give an error that names the transfer syntax.
///
/// Usage:
/// @code
///   Result<DicomScan> scan = scanDicom("/data/patient1", progress);
///   if (!scan) return fail(scan.error().message);
///   Result<const DicomSeries *> s = selectSeries(scan.value(), "2");  // index or UID
///   Result<ScalarVolume> vol = loadDicomSeries(*s.value(), progress);
/// @endcode

#include "core/Progress.h"
#include "core/Result.h"
#include "core/ScalarVolume.h"

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace btv {

/// @brief One image plane of a series: a single-frame file, or one frame of a multi-frame file.
struct DicomSlice {
  std::string file;
  int frame = 0;                                          ///< 0-based frame in the file
  Eigen::Vector3d position = Eigen::Vector3d::Zero();     ///< IPP, mm (LPS)
  Eigen::Vector3d rowDir = Eigen::Vector3d::UnitX();      ///< IOP first triple
  Eigen::Vector3d columnDir = Eigen::Vector3d::UnitY();   ///< IOP second triple
  Eigen::Vector2d pixelSpacing = Eigen::Vector2d::Ones(); ///< (between columns, between rows)
  int rows = 0, columns = 0;
  double slope = 1.0, intercept = 0.0;
  int instanceNumber = 0;
  bool hasPosition = false, hasOrientation = false;
  /// What tells the volumes of a series with several images per position apart: the echo
  /// (EchoNumbers, or -1) and its time (EchoTime / EffectiveEchoTime, ms, or NaN), the image
  /// type's value 3 (M, P, MAGNITUDE, PHASE, …), the temporal position (TemporalPositionIdentifier
  /// / TemporalPositionIndex, or -1) and the trigger time (ms, or NaN).
  int echo = -1;
  double echoTime = std::numeric_limits<double>::quiet_NaN();
  std::string imageKind;
  int temporal = -1;
  double triggerTime = std::numeric_limits<double>::quiet_NaN();
  /// Enhanced objects: the frame's DimensionIndexValues (empty when absent).
  std::vector<int> dimensionIndex;
};

/// @brief The regular grid a series is loaded onto, worked out from its headers alone.
struct DicomGeometry {
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();
  Placement placement;
  bool resampled = false;   ///< slices are interpolated (uneven spacing, gaps or tilt)
  double tiltDegrees = 0.0; ///< angle between the slice normal and the slice stacking direction
  std::vector<std::string> warnings;
};

/// @brief One series (same SeriesInstanceUID), its slices sorted along the slice normal.
struct DicomSeries {
  std::string seriesUid, studyUid, sopClassUid;
  std::string modality, description, date, time, patientPosition, bodyPart, transferSyntax;
  std::string patientId, patientName;
  /// The patient and study attributes of its first file, by DICOM keyword (PatientName,
  /// StudyInstanceUID, AccessionNumber, …): what an image derived from the series carries.
  std::map<std::string, std::string> patientStudy;
  /// A series with several images per position is split into its volumes (by echo, image type,
  /// temporal position or trigger time): this entry is volume `volume` (1-based) of `volumes`,
  /// `volumeLabel` says what tells it apart ("echo 2, TE 80 ms"). One volume: 1 of 1, no label.
  int volume = 1, volumes = 1;
  std::string volumeLabel;
  int seriesNumber = 0;
  /// The first WindowCenter and WindowWidth of the first file (0 width: none given).
  double windowCenter = 0.0, windowWidth = 0.0;
  std::vector<DicomSlice> slices;
  /// The grid the series would be loaded onto, or an error explaining why it cannot be loaded
  /// as a volume (a single slice, inconsistent sizes, ...).
  Result<DicomGeometry> geometry = makeError("not analysed");
};

/// @brief Everything found under a path.
struct DicomScan {
  std::string path;
  std::vector<DicomSeries> series;  ///< ordered by study, series number and description
  std::vector<std::string> skipped; ///< "file: reason" for files that are not loadable images
  int filesExamined = 0;
};

/// @brief True when `path` is a regular file that starts like a DICOM file (the "DICM" preamble,
/// or a plausible group-0008 element for files without one).
bool looksLikeDicom(const std::string &path);

/// @brief Finds the series under `path`: a folder (searched recursively), a DICOMDIR, or a single
/// DICOM file. Files that are not DICOM, carry no pixel data (SR, RTSTRUCT, ...) or cannot be read
/// are listed in `skipped` with the reason. Fails only when nothing loadable is found, when `path`
/// does not exist, or when cancelled.
Result<DicomScan> scanDicom(const std::string &path, const ProgressSink &progress = {});

/// @brief Picks a series: `selector` is its SeriesInstanceUID or its 1-based index in the scan.
/// An empty selector is accepted only when the scan holds exactly one series (or one series split
/// into volumes, with `volume`); otherwise the error lists the series and asks for one. `volume`
/// (1-based; 0: not given) picks a volume of a series split into several (DicomSeries::volume);
/// a UID of such a series needs it.
Result<const DicomSeries *> selectSeries(const DicomScan &scan, std::string_view selector,
                                         int volume = 0);

/// @brief Works out the regular grid for a set of slices (already sorted or not). Exposed for
/// tests and for listing series without reading their pixels.
Result<DicomGeometry> planGeometry(std::vector<DicomSlice> &slices);

/// @brief Decodes the pixels of one slice to float, with rescale and MONOCHROME1 inversion
/// applied: `columns * rows` values, row by row.
Result<std::vector<float>> readDicomFrame(const std::string &file, int frame = 0);

/// @brief Loads a series as a volume on its planned grid. Holds the output volume plus at most
/// two decoded slices (and one file's data) in memory at any time. Reports progress per slice and
/// returns "cancelled" when cancelled.
Result<ScalarVolume> loadDicomSeries(const DicomSeries &series, const ProgressSink &progress = {});

} // namespace btv
