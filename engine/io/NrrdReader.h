#pragma once
/// @file NrrdReader.h
/// @brief Reader for NRRD volumes (.nrrd with attached data, .nhdr with detached data files).
///
/// Supported: magic NRRD0001..NRRD0005; 3-D data, 2-D data (one slice, z = 1) and 4-D data whose
/// first (or last) axis has size 1; all scalar types except 64-bit integers and "block"; encodings
/// raw, gzip, text and hex; "spacings", "space directions", "space origin" and the spaces LPS, RAS
/// and LAS (converted to LPS) as well as scanner-xyz / 3D-right-handed / 3D-left-handed (taken
/// as is); "line skip" and "byte skip"; detached data as one file, a printf-style pattern
/// ("data file: slice.%03d 1 93 1 [SUBDIM]") or a list ("data file: LIST [SUBDIM]" followed by one
/// file name per line). Detached file names are relative to the header's folder.
///
/// Usage:
/// @code
///   Result<ScalarVolume> r = readNrrd("head.nhdr", progress);
///   if (!r) { std::cerr << r.error().message << "\n"; return 1; }
/// @endcode

#include "core/Progress.h"
#include "core/Result.h"
#include "core/ScalarVolume.h"
#include "io/RawReader.h"

#include <optional>
#include <string>
#include <string_view>

namespace btv {

/// @brief Parses a NRRD "type:" value ("short", "unsigned char", "uchar", "float", "double",
/// "int16_t", ...; case-insensitive, any run of spaces counts as one). Returns nullopt for unknown
/// names and for the types this reader does not support (64-bit integers, "block").
std::optional<SampleType> parseNrrdType(std::string_view name);

/// @brief Reads a NRRD file into a scalar volume in LPS patient space.
///
/// The placement takes spacing and direction from "space directions" (column norms and normalised
/// columns) or, failing that, from "spacings"; the origin comes from "space origin". Every error
/// message starts with "NRRD <path>: " and names the problem (and the data file, where one is
/// involved). Reports progress and returns "cancelled" when cancelled.
Result<ScalarVolume> readNrrd(const std::string &path, const ProgressSink &progress = {});

} // namespace btv
