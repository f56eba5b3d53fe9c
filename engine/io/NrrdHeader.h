#pragma once
/// @file NrrdHeader.h
/// @brief Internal to the NRRD reader (see io/NrrdReader.h): parses the NRRD header text into a
/// Header (fields, sample type, sizes, spacing and space directions, encoding, data files).
///
/// Messages in the errors returned here do not carry the "NRRD <path>: " prefix; the reader adds
/// it.

#include "core/Placement.h"
#include "core/Result.h"
#include "io/RawReader.h"

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace btv::nrrd {

enum class Encoding { Raw, Gzip, Text, Hex };

/// One header field as written: its value and the header line it came from.
struct Field {
  std::string value;
  int line = 0;
};

/// The parsed header lines, before interpretation.
struct RawHeader {
  std::map<std::string, Field> fields;
  std::vector<std::string> listFiles; ///< file names after "data file: LIST"
  bool listMode = false;
  bool incomplete = false;      ///< the text read so far ends inside the header
  bool hasBlankLine = false;    ///< the header ended with a blank line (attached data follows)
  std::uint64_t dataOffset = 0; ///< byte offset just after the blank line
};

/// One place that holds samples: a detached data file or the attached data section.
struct DataSource {
  std::string label;    ///< for messages: "data file NAME" or "attached data"
  std::string fullPath; ///< file to open
  std::uint64_t offset = 0;
};

/// The interpreted header.
struct Header {
  int dimension = 0;
  std::vector<std::int64_t> sizes;
  std::vector<int> spatialAxes; ///< the NRRD axes that become lattice x, y (and z)
  std::uint64_t sampleCount = 0;
  SampleType type = SampleType::UInt8;
  std::optional<Endian> endian;
  Encoding encoding = Encoding::Raw;
  std::int64_t lineSkip = 0;
  std::int64_t byteSkip = 0;
  std::vector<DataSource> sources;
  std::uint64_t samplesPerSource = 0;
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();
  Placement placement;
};

/// A header excerpt that is safe to put into a message: printable ASCII, at most 60 characters.
std::string quote(std::string_view s);

/// Parses a number; surrounding spaces and a leading '+' are allowed. Returns nullopt for
/// malformed and out-of-range text.
std::optional<double> parseDouble(std::string_view s);

/// Checks the magic line at the start of the file text: NRRD0001 to NRRD0005.
Status checkMagic(const std::string &text);

/// Splits the header text (magic already checked) into fields. `text` is the start of the file;
/// `truncatedRead` says that the file goes on after it, so that a header without an end in `text`
/// is marked incomplete.
Result<RawHeader> splitHeader(const std::string &text, bool truncatedRead);

/// Interprets the header fields. `headerPath` is the header file; detached data file names are
/// resolved relative to its folder.
Result<Header> interpretHeader(const RawHeader &raw, const std::string &headerPath);

} // namespace btv::nrrd
