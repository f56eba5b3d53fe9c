#pragma once
/// @file DicomVolumes.h
/// @brief The volumes of a DICOM series whose images repeat positions (echoes, magnitude and
/// phase, time points, trigger times, enhanced multi-frame dimensions), as scanDicom lists
/// them. Internal to the DICOM import.

#include "io/Dicom.h"

#include <vector>

namespace btv {

/// `s` split into its volumes when its images repeat positions and differ by echo, image type,
/// temporal position or trigger time (dcm2niix's and Slicer's split); else `s` whole. The
/// volumes are ordered by echo, image type, temporal position and trigger time.
std::vector<DicomSeries> splitVolumes(DicomSeries s);

} // namespace btv
