#pragma once
/// @file NiftiReader.h
/// @brief Reader for NIfTI-1 and NIfTI-2 volumes (.nii, .nii.gz, .hdr/.img pairs) and Analyze 7.5
/// .hdr/.img pairs.
///
/// Supported: either byte order (detected from sizeof_hdr); dim[0] from 2 to 7, of which only the
/// first 3-D volume is loaded (with a warning when there are more); datatypes uint8, int8, int16,
/// uint16, int32, uint32, float32 and float64; scl_slope / scl_inter; spatial units metre,
/// millimetre and micron (converted to millimetres). The placement comes from the sform when
/// sform_code > 0, else from the quaternion when qform_code > 0, else from pixdim alone (identity
/// direction, zero origin and a warning). NIfTI world space is RAS; it is converted to LPS by
/// negating the first two rows of the affine.
///
/// Usage:
/// @code
///   Result<ScalarVolume> r = readNifti("brain.nii.gz", progress);
///   if (!r) { std::cerr << r.error().message << "\n"; return 1; }
/// @endcode

#include "core/Progress.h"
#include "core/Result.h"
#include "core/ScalarVolume.h"

#include <string>
#include <string_view>

namespace btv {

/// @brief Reads a NIfTI or Analyze file into a scalar volume in LPS patient space.
///
/// `path` is a .nii or .nii.gz file, or either file of a .hdr/.img pair (the data file may also be
/// gzip-compressed, .img.gz). Every error message starts with "NIfTI <path>: " and names the
/// problem. Metadata: "nifti.descrip" (when not empty). Reports progress and returns "cancelled"
/// when cancelled.
Result<ScalarVolume> readNifti(const std::string &path, const ProgressSink &progress = {});

/// @brief Reads a single-file NIfTI image (magic "n+1" or "n+2") held in memory: the content of a
/// .nii file, or of a .nii.gz file (gzip data are detected and inflated).
///
/// Messages start with "NIfTI <nameForMessages>: ", and `nameForMessages` becomes the volume's
/// `source`. Never touches the file system.
Result<ScalarVolume> readNiftiMemory(std::string_view bytes, const std::string &nameForMessages,
                                     const ProgressSink &progress = {});

} // namespace btv
