#pragma once
/// @file SlcReader.h
/// @brief Reader for VolVis SLC volumes (.slc), as read by VTK's vtkSLCReader.
///
/// The file is an ASCII header: the magic number 11111, then "xsize ysize zsize bits" (bits must
/// be 8), three spacings, then "unit_type data_origin data_modification compression" (0 = none,
/// 1 = run-length encoded), then an RGB icon ("width height X" and 3*width*height bytes). The
/// slices follow, each either xsize*ysize raw bytes or "<nbytes> X" and nbytes of run-length data
/// (byte c: count = c & 0x7f, 0 ends the slice; c & 0x80 copies `count` literal bytes, otherwise
/// the next byte is repeated `count` times).
///
/// Usage:
/// @code
///   Result<ScalarVolume> r = readSlc("neghip.slc", progress);
///   if (!r) { std::cerr << r.error().message << "\n"; return 1; }
/// @endcode

#include "core/Progress.h"
#include "core/Result.h"
#include "core/ScalarVolume.h"

#include <string>
#include <string_view>

namespace btv {

/// @brief Reads an SLC file into a scalar volume (identity direction, zero origin, the spacing
/// from the header).
///
/// Every error message starts with "SLC <path>: " and names the problem (a slice that does not
/// decode to exactly xsize*ysize bytes is named by its number, counted from 0). Reports progress
/// and returns "cancelled" when cancelled.
Result<ScalarVolume> readSlc(const std::string &path, const ProgressSink &progress = {});

/// @brief Reads an SLC image held in memory (the whole content of a .slc file).
///
/// Messages start with "SLC <nameForMessages>: ", and `nameForMessages` becomes the volume's
/// `source`. Never touches the file system.
Result<ScalarVolume> readSlcMemory(std::string_view bytes, const std::string &nameForMessages,
                                   const ProgressSink &progress = {});

} // namespace btv
