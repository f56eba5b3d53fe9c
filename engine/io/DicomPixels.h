#pragma once
/// @file DicomPixels.h
/// @brief One frame of a DICOM image decoded to the scan's values (rescaled, MONOCHROME1
/// inverted), every header field it relies on checked first: bits, photometric interpretation,
/// the frame's size, the RLE segments DCMTK would trust. Internal to the DICOM import.

#include "core/Result.h"
#include "io/Dicom.h"

#include <string>
#include <vector>

class DcmDataset;

namespace btv {

/// Frame `s.frame` of `ds` (the file `file`, named in every error) as `s.rows` × `s.columns`
/// values, rows from the top.
Result<std::vector<float>> decodeDicomFrame(DcmDataset *ds, const DicomSlice &s,
                                            const std::string &file);

} // namespace btv
