#pragma once
/// @file MetaImageReader.h
/// @brief Reader for MetaImage volumes (ITK / VTK MetaIO): .mhd headers with detached data and .mha
/// files with the data attached.
///
/// Supported header keys (case-sensitive, as MetaIO writes them; spaces around '=' are allowed):
/// ObjectType (Image), NDims (2 or 3; a 2-D image is one slice), DimSize, ElementSpacing (or
/// ElementSize), ElementType (MET_UCHAR, MET_CHAR, MET_USHORT, MET_SHORT, MET_UINT, MET_INT,
/// MET_FLOAT, MET_DOUBLE), ElementByteOrderMSB / BinaryDataByteOrderMSB, ElementNumberOfChannels
/// (1), HeaderSize (-1: the data are the last bytes of the data file), CompressedData (a zlib
/// stream) with an optional CompressedDataSize, TransformMatrix (or Orientation, Rotation), Offset
/// (or Position, Origin), AnatomicalOrientation and Modality (recorded in the metadata), and
/// ElementDataFile: LOCAL (data follow the header), one file name, "LIST" followed by one file name
/// per line, or a printf-style pattern ("slice%03d.raw 1 93 1"). Detached file names are relative
/// to the header's folder.
///
/// MetaImage space is LPS (the ITK convention), so the placement is taken as written: the
/// consecutive triples of TransformMatrix are the patient-space directions of the lattice x, y and
/// z axes, and Offset is the patient position of sample (0,0,0).
///
/// Usage:
/// @code
///   Result<ScalarVolume> r = readMetaImage("head.mhd", progress);
///   if (!r) { std::cerr << r.error().message << "\n"; return 1; }
/// @endcode

#include "core/Progress.h"
#include "core/Result.h"
#include "core/ScalarVolume.h"

#include <string>
#include <string_view>

namespace btv {

/// @brief Reads a MetaImage file (.mhd or .mha) into a scalar volume in LPS patient space.
///
/// Every error message starts with "MetaImage <path>: " and names the problem (and the data file,
/// where one is involved). Metadata: "modality" (from Modality, e.g. "CT" for MET_MOD_CT),
/// "metaimage.Modality" and "metaimage.AnatomicalOrientation" as written. Reports progress and
/// returns "cancelled" when cancelled.
Result<ScalarVolume> readMetaImage(const std::string &path, const ProgressSink &progress = {});

/// @brief Reads a MetaImage held in memory (the whole content of a .mha file).
///
/// Only attached data (ElementDataFile = LOCAL) can be read this way; a header that names data
/// files is an error. Messages start with "MetaImage <nameForMessages>: ", and `nameForMessages`
/// becomes the volume's `source`. Never touches the file system.
Result<ScalarVolume> readMetaImageMemory(std::string_view bytes, const std::string &nameForMessages,
                                         const ProgressSink &progress = {});

} // namespace btv
