#include "io/NrrdReader.h"

#include <Eigen/Dense>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <new>
#include <system_error>
#include <utility>
#include <vector>

namespace btv {

namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxHeaderBytes = std::size_t{16} << 20;
constexpr std::size_t kBlockBytes = std::size_t{4} << 20;
constexpr int kMaxDimension = 16;

// ---------------------------------------------------------------------------------------------
// Small string helpers

std::string_view trim(std::string_view s) {
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b])))
    ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1])))
    --e;
  return s.substr(b, e - b);
}

/// Lower-cases and collapses runs of whitespace to one space.
std::string normalizeWords(std::string_view s) {
  std::string out;
  bool pendingSpace = false;
  for (char c : trim(s)) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      pendingSpace = true;
      continue;
    }
    if (pendingSpace)
      out.push_back(' ');
    pendingSpace = false;
    out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  }
  return out;
}

std::vector<std::string_view> splitWords(std::string_view s) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i])))
      ++i;
    const std::size_t b = i;
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i])))
      ++i;
    if (i > b)
      words.push_back(s.substr(b, i - b));
  }
  return words;
}

/// A header excerpt that is safe to put into a message: printable ASCII, at most 60 characters.
std::string quote(std::string_view s) {
  std::string out = "'";
  const std::size_t n = std::min<std::size_t>(s.size(), 60);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    out.push_back(c >= 32 && c < 127 ? static_cast<char>(c) : '?');
  }
  if (s.size() > n)
    out += "...";
  out += "'";
  return out;
}

std::optional<std::int64_t> parseInt(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+')
    s.remove_prefix(1);
  std::int64_t v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || s.empty())
    return std::nullopt;
  return v;
}

std::optional<double> parseDouble(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+')
    s.remove_prefix(1);
  if (s.empty())
    return std::nullopt;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec == std::errc::result_out_of_range)
    return std::nullopt;
  if (ec != std::errc() || ptr != s.data() + s.size())
    return std::nullopt;
  return v;
}

// ---------------------------------------------------------------------------------------------
// Header model

enum class Encoding { Raw, Gzip, Text, Hex };
enum class Space { None, LPS, RAS, LAS, Other };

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

std::string canonicalFieldName(std::string name) {
  static const std::map<std::string, std::string> kAliases = {
      {"datafile", "data file"},   {"lineskip", "line skip"},
      {"byteskip", "byte skip"},   {"centerings", "centers"},
      {"oldmin", "old min"},       {"oldmax", "old max"},
      {"blocksize", "block size"}, {"axismins", "axis mins"},
      {"axismaxs", "axis maxs"},   {"spacedimension", "space dimension"}};
  const auto it = kAliases.find(name);
  return it == kAliases.end() ? name : it->second;
}

/// Splits the header text (magic already checked) into fields. `text` is the start of the file.
Result<RawHeader> splitHeader(const std::string &text, bool truncatedRead) {
  RawHeader h;
  std::size_t pos = text.find('\n');
  pos = pos == std::string::npos ? text.size() : pos + 1; // skip the magic line
  int lineNo = 1;
  bool ended = false;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    const bool lastLine = eol == std::string::npos;
    if (lastLine && truncatedRead)
      return makeError("the header is longer than " + std::to_string(kMaxHeaderBytes >> 20) +
                       " MiB (no blank line ends it)");
    if (lastLine)
      eol = text.size();
    std::string_view line(text.data() + pos, eol - pos);
    pos = lastLine ? text.size() : eol + 1;
    ++lineNo;
    if (!line.empty() && line.back() == '\r')
      line.remove_suffix(1);

    if (line.empty()) {
      h.hasBlankLine = true;
      h.dataOffset = pos;
      ended = true;
      break;
    }
    if (h.listMode) {
      const std::string_view name = trim(line);
      if (!name.empty())
        h.listFiles.emplace_back(name);
      continue;
    }
    if (line.front() == '#')
      continue;
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos)
      return makeError("header line " + std::to_string(lineNo) +
                       " is not 'field: value': " + quote(line));
    if (colon + 1 < line.size() && line[colon + 1] == '=')
      continue; // key/value pair: not needed for reading the samples
    std::string name = canonicalFieldName(normalizeWords(line.substr(0, colon)));
    if (name.empty())
      return makeError("header line " + std::to_string(lineNo) + " has an empty field name");
    std::string value(trim(line.substr(colon + 1)));
    if (h.fields.count(name) != 0)
      return makeError("field '" + name + "' is given twice (lines " +
                       std::to_string(h.fields[name].line) + " and " + std::to_string(lineNo) +
                       ")");
    if (name == "data file") {
      const std::vector<std::string_view> words = splitWords(value);
      if (!words.empty() && words[0] == "LIST")
        h.listMode = true;
    }
    h.fields.emplace(std::move(name), Field{std::move(value), lineNo});
  }
  if (!ended && truncatedRead)
    return makeError("the header is longer than " + std::to_string(kMaxHeaderBytes >> 20) +
                     " MiB (no blank line ends it)");
  return h;
}

struct TypeName {
  const char *name;
  std::optional<SampleType> type; ///< nullopt: a valid NRRD type this reader does not support
};

constexpr std::array<TypeName, 40> kTypeNames = {{
    {"signed char", SampleType::Int8},
    {"int8", SampleType::Int8},
    {"int8_t", SampleType::Int8},
    {"uchar", SampleType::UInt8},
    {"unsigned char", SampleType::UInt8},
    {"uint8", SampleType::UInt8},
    {"uint8_t", SampleType::UInt8},
    {"short", SampleType::Int16},
    {"short int", SampleType::Int16},
    {"signed short", SampleType::Int16},
    {"signed short int", SampleType::Int16},
    {"int16", SampleType::Int16},
    {"int16_t", SampleType::Int16},
    {"ushort", SampleType::UInt16},
    {"unsigned short", SampleType::UInt16},
    {"unsigned short int", SampleType::UInt16},
    {"uint16", SampleType::UInt16},
    {"uint16_t", SampleType::UInt16},
    {"int", SampleType::Int32},
    {"signed int", SampleType::Int32},
    {"int32", SampleType::Int32},
    {"int32_t", SampleType::Int32},
    {"uint", SampleType::UInt32},
    {"unsigned int", SampleType::UInt32},
    {"uint32", SampleType::UInt32},
    {"uint32_t", SampleType::UInt32},
    {"float", SampleType::Float32},
    {"double", SampleType::Float64},
    {"longlong", std::nullopt},
    {"long long", std::nullopt},
    {"long long int", std::nullopt},
    {"signed long long", std::nullopt},
    {"signed long long int", std::nullopt},
    {"int64", std::nullopt},
    {"int64_t", std::nullopt},
    {"ulonglong", std::nullopt},
    {"unsigned long long", std::nullopt},
    {"unsigned long long int", std::nullopt},
    {"uint64", std::nullopt},
    {"uint64_t", std::nullopt},
}};

/// Looks a type up: outer nullopt for an unknown name, inner nullopt for an unsupported type.
std::optional<std::optional<SampleType>> lookupType(std::string_view name) {
  const std::string n = normalizeWords(name);
  for (const TypeName &t : kTypeNames) {
    if (n == t.name)
      return t.type;
  }
  if (n == "block")
    return std::optional<SampleType>{};
  return std::nullopt;
}

/// Parses "(x,y,z)" at `s[pos]`, advancing `pos`. Components may be surrounded by spaces.
Result<std::vector<double>> parseVector(std::string_view s, std::size_t &pos) {
  if (pos >= s.size() || s[pos] != '(')
    return makeError("expected '(' in " + quote(s));
  const std::size_t close = s.find(')', pos);
  if (close == std::string_view::npos)
    return makeError("missing ')' in " + quote(s));
  std::string_view inner = s.substr(pos + 1, close - pos - 1);
  pos = close + 1;
  std::vector<double> out;
  while (true) {
    const std::size_t comma = inner.find(',');
    const std::string_view part = inner.substr(0, comma);
    const std::optional<double> v = parseDouble(part);
    if (!v || !std::isfinite(*v))
      return makeError("bad number " + quote(trim(part)) + " in " + quote(s));
    out.push_back(*v);
    if (out.size() > 16)
      return makeError("too many components in " + quote(s));
    if (comma == std::string_view::npos)
      break;
    inner.remove_prefix(comma + 1);
  }
  return out;
}

/// Parses a list of vectors and "none" entries, e.g. "(1,0,0) none (0,0,2)".
Result<std::vector<std::optional<std::vector<double>>>> parseVectorList(std::string_view s) {
  std::vector<std::optional<std::vector<double>>> out;
  std::size_t pos = 0;
  while (true) {
    while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos])))
      ++pos;
    if (pos >= s.size())
      break;
    if (out.size() >= static_cast<std::size_t>(kMaxDimension))
      return makeError("too many entries in " + quote(s));
    if (s.compare(pos, 4, "none") == 0) {
      out.emplace_back(std::nullopt);
      pos += 4;
      continue;
    }
    Result<std::vector<double>> v = parseVector(s, pos);
    if (!v)
      return v.error();
    out.emplace_back(std::move(v).value());
  }
  return out;
}

/// A validated "data file" pattern with exactly one integer conversion.
struct FilePattern {
  std::string prefix, suffix;
  int width = 0;
  bool zeroPad = false;
  bool leftAlign = false;
  bool plusSign = false;

  [[nodiscard]] std::string format(std::int64_t v) const {
    std::string digits = std::to_string(v < 0 ? -(v + 1) + std::uint64_t{1} : std::uint64_t(v));
    std::string sign = v < 0 ? "-" : (plusSign ? "+" : "");
    std::string body;
    const std::size_t len = sign.size() + digits.size();
    const std::size_t w = static_cast<std::size_t>(width);
    if (len >= w)
      body = sign + digits;
    else if (leftAlign)
      body = sign + digits + std::string(w - len, ' ');
    else if (zeroPad)
      body = sign + std::string(w - len, '0') + digits;
    else
      body = std::string(w - len, ' ') + sign + digits;
    return prefix + body + suffix;
  }
};

/// Replaces "%%" by "%" in a pattern piece.
std::string unescapePercent(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    out.push_back(s[i]);
    if (s[i] == '%' && i + 1 < s.size() && s[i + 1] == '%')
      ++i;
  }
  return out;
}

Result<FilePattern> parsePattern(std::string_view p) {
  FilePattern fp;
  std::optional<std::size_t> start, end;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] != '%')
      continue;
    if (i + 1 < p.size() && p[i + 1] == '%') {
      ++i;
      continue;
    }
    if (start)
      return makeError("data file pattern " + quote(p) + " has more than one '%' conversion");
    start = i;
    std::size_t j = i + 1;
    while (j < p.size() && (p[j] == '0' || p[j] == '-' || p[j] == '+')) {
      fp.zeroPad |= p[j] == '0';
      fp.leftAlign |= p[j] == '-';
      fp.plusSign |= p[j] == '+';
      ++j;
    }
    while (j < p.size() && std::isdigit(static_cast<unsigned char>(p[j]))) {
      fp.width = fp.width * 10 + (p[j] - '0');
      if (fp.width > 64)
        return makeError("data file pattern " + quote(p) + " has a field width over 64");
      ++j;
    }
    while (j < p.size() && (p[j] == 'l' || p[j] == 'h'))
      ++j;
    if (j >= p.size() || (p[j] != 'd' && p[j] != 'i' && p[j] != 'u'))
      return makeError("data file pattern " + quote(p) +
                       " must use an integer conversion such as %d or %03d");
    end = j + 1;
    i = j;
  }
  if (!start)
    return makeError("data file pattern " + quote(p) + " has no '%d' conversion");
  fp.prefix = unescapePercent(p.substr(0, *start));
  fp.suffix = unescapePercent(p.substr(*end));
  return fp;
}

Result<Space> parseSpace(std::string_view value) {
  const std::string v = normalizeWords(value);
  if (v == "left-posterior-superior" || v == "lps")
    return Space::LPS;
  if (v == "right-anterior-superior" || v == "ras")
    return Space::RAS;
  if (v == "left-anterior-superior" || v == "las")
    return Space::LAS;
  if (v == "scanner-xyz" || v == "3d-right-handed" || v == "3d-left-handed")
    return Space::Other;
  if (v == "right-anterior-superior-time" || v == "rast" || v == "left-anterior-superior-time" ||
      v == "last" || v == "left-posterior-superior-time" || v == "lpst" ||
      v == "scanner-xyz-time" || v == "3d-right-handed-time" || v == "3d-left-handed-time")
    return makeError("space " + quote(value) + " (with a time axis) is not supported");
  return makeError("unknown space " + quote(value));
}

std::uint64_t fileSizeOr(const std::string &path, std::uint64_t fallback) {
  std::error_code ec;
  const std::uintmax_t s = fs::file_size(path, ec);
  return ec ? fallback : static_cast<std::uint64_t>(s);
}

/// Looks header fields up by their canonical name.
class Fields {
public:
  explicit Fields(const RawHeader &raw) : m_raw(raw) {}
  [[nodiscard]] const std::string *get(const std::string &name) const {
    const auto it = m_raw.fields.find(name);
    return it == m_raw.fields.end() ? nullptr : &it->second.value;
  }

private:
  const RawHeader &m_raw;
};

Error missingField(const std::string &name) { return makeError("missing field '" + name + "'"); }

/// "dimension" and "sizes": the lattice size and which NRRD axes are spatial.
Status parseShape(const Fields &f, Header &h) {
  const std::string *dimText = f.get("dimension");
  if (dimText == nullptr)
    return missingField("dimension");
  const std::optional<std::int64_t> dim = parseInt(*dimText);
  if (!dim || *dim < 1 || *dim > kMaxDimension)
    return makeError("bad dimension " + quote(*dimText));
  h.dimension = static_cast<int>(*dim);
  const std::string *sizesText = f.get("sizes");
  if (sizesText == nullptr)
    return missingField("sizes");
  const std::vector<std::string_view> sizeWords = splitWords(*sizesText);
  if (sizeWords.size() != static_cast<std::size_t>(h.dimension))
    return makeError("sizes " + quote(*sizesText) + " has " + std::to_string(sizeWords.size()) +
                     " entries, dimension is " + std::to_string(h.dimension));
  for (std::string_view w : sizeWords) {
    const std::optional<std::int64_t> s = parseInt(w);
    if (!s || *s < 1)
      return makeError("bad sizes " + quote(*sizesText) + ": each size must be a positive integer");
    if (*s > INT_MAX)
      return makeError("bad sizes " + quote(*sizesText) + ": size " + std::string(w) +
                       " is too large");
    h.sizes.push_back(*s);
  }

  // which axes are spatial
  std::vector<int> &spatial = h.spatialAxes;
  if (h.dimension == 3) {
    spatial = {0, 1, 2};
  } else if (h.dimension == 2) {
    spatial = {0, 1};
  } else if (h.dimension == 4 && (h.sizes[0] == 1 || h.sizes[3] == 1)) {
    spatial = h.sizes[0] == 1 ? std::vector<int>{1, 2, 3} : std::vector<int>{0, 1, 2};
  } else {
    return makeError("dimension " + std::to_string(h.dimension) +
                     " is not supported (2, 3, or 4 with a first axis of size 1)");
  }
  for (std::size_t i = 0; i < spatial.size(); ++i)
    h.dims[static_cast<int>(i)] = static_cast<int>(h.sizes[static_cast<std::size_t>(spatial[i])]);
  if (spatial.size() == 2)
    h.dims[2] = 1;
  Result<std::uint64_t> count = checkedSampleCount(h.dims);
  if (!count)
    return count.error();
  h.sampleCount = count.value();
  return Ok{};

}

/// "type", "encoding", "endian", "line skip" and "byte skip".
Status parseFormat(const Fields &f, Header &h) {
  const std::string *typeText = f.get("type");
  if (typeText == nullptr)
    return missingField("type");
  const std::optional<std::optional<SampleType>> type = lookupType(*typeText);
  if (!type)
    return makeError("unknown type " + quote(*typeText));
  if (!*type)
    return makeError("type " + quote(*typeText) + " is not supported");
  h.type = **type;

  const std::string *encText = f.get("encoding");
  if (encText == nullptr)
    return missingField("encoding");
  const std::string enc = normalizeWords(*encText);
  if (enc == "raw")
    h.encoding = Encoding::Raw;
  else if (enc == "gzip" || enc == "gz")
    h.encoding = Encoding::Gzip;
  else if (enc == "text" || enc == "txt" || enc == "ascii")
    h.encoding = Encoding::Text;
  else if (enc == "hex")
    h.encoding = Encoding::Hex;
  else if (enc == "bzip2" || enc == "bz2")
    return makeError("encoding " + quote(*encText) +
                     " is not supported (use raw, gzip, text or hex)");
  else
    return makeError("unknown encoding " + quote(*encText));

  if (const std::string *e = f.get("endian")) {
    const std::string v = normalizeWords(*e);
    if (v == "little")
      h.endian = Endian::Little;
    else if (v == "big")
      h.endian = Endian::Big;
    else
      return makeError("bad endian " + quote(*e) + " (expected little or big)");
  }
  if (!h.endian && sampleBytes(h.type) > 1 && h.encoding != Encoding::Text)
    return makeError("missing field 'endian' (needed for " + std::to_string(sampleBytes(h.type)) +
                     "-byte samples)");

  // skips
  if (const std::string *s = f.get("line skip")) {
    const std::optional<std::int64_t> v = parseInt(*s);
    if (!v || *v < 0)
      return makeError("bad line skip " + quote(*s));
    h.lineSkip = *v;
  }
  if (const std::string *s = f.get("byte skip")) {
    const std::optional<std::int64_t> v = parseInt(*s);
    if (!v || *v < -1)
      return makeError("bad byte skip " + quote(*s));
    h.byteSkip = *v;
    if (*v == -1 && h.encoding != Encoding::Raw)
      return makeError("byte skip -1 is only supported with raw encoding");
  }

  return Ok{};
}

/// "space", "space dimension", "space directions", "spacings" and "space origin", in LPS.
Status parsePlacement(const Fields &f, Header &h) {
  Space space = Space::None;
  int spaceDim = 0;
  if (const std::string *s = f.get("space")) {
    Result<Space> sp = parseSpace(*s);
    if (!sp)
      return sp.error();
    space = sp.value();
    spaceDim = 3;
  }
  if (const std::string *s = f.get("space dimension")) {
    const std::optional<std::int64_t> v = parseInt(*s);
    if (!v || *v < 1 || *v > kMaxDimension)
      return makeError("bad space dimension " + quote(*s));
    if (spaceDim != 0 && *v != spaceDim)
      return makeError("space dimension " + quote(*s) + " does not match the space");
    spaceDim = static_cast<int>(*v);
  }
  if (spaceDim != 0 && spaceDim != 2 && spaceDim != 3)
    return makeError("space dimension " + std::to_string(spaceDim) + " is not supported");
  Eigen::Matrix3d toLps = Eigen::Matrix3d::Identity();
  if (space == Space::RAS)
    toLps.diagonal() << -1.0, -1.0, 1.0;
  else if (space == Space::LAS)
    toLps.diagonal() << -1.0, 1.0, 1.0;

  // Converts a space vector to a 3-vector in LPS.
  const auto toVector = [&](const std::vector<double> &v, const std::string &what,
                            int &dimUsed) -> Result<Eigen::Vector3d> {
    if (dimUsed == 0 && (v.size() == 2 || v.size() == 3))
      dimUsed = static_cast<int>(v.size());
    if (dimUsed == 0)
      return makeError(what + " has " + std::to_string(v.size()) +
                       " components; only 2-D and 3-D spaces are supported");
    if (v.size() != static_cast<std::size_t>(dimUsed))
      return makeError(what + " has " + std::to_string(v.size()) + " components, the space has " +
                       std::to_string(dimUsed));
    Eigen::Vector3d out = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < v.size(); ++i)
      out[static_cast<int>(i)] = v[i];
    return Eigen::Vector3d(toLps * out);
  };

  Placement &pl = h.placement;
  if (const std::string *s = f.get("space directions")) {
    Result<std::vector<std::optional<std::vector<double>>>> list = parseVectorList(*s);
    if (!list)
      return makeError("bad space directions: " + list.error().message);
    if (list->size() != static_cast<std::size_t>(h.dimension))
      return makeError("space directions has " + std::to_string(list->size()) +
                       " entries, dimension is " + std::to_string(h.dimension));
    for (std::size_t i = 0; i < h.spatialAxes.size(); ++i) {
      const auto &entry = list.value()[static_cast<std::size_t>(h.spatialAxes[i])];
      if (!entry)
        return makeError("space directions: spatial axis " + std::to_string(h.spatialAxes[i]) +
                         " is 'none'");
      Result<Eigen::Vector3d> v =
          toVector(*entry, "space direction of axis " + std::to_string(h.spatialAxes[i]), spaceDim);
      if (!v)
        return v.error();
      const double n = v->norm();
      if (!(n > 0.0) || !std::isfinite(n))
        return makeError("space direction of axis " + std::to_string(h.spatialAxes[i]) + " is zero");
      pl.spacing[static_cast<int>(i)] = n;
      pl.direction.col(static_cast<int>(i)) = v.value() / n;
    }
    if (h.spatialAxes.size() == 2) {
      const Eigen::Vector3d z = pl.direction.col(0).cross(pl.direction.col(1));
      if (z.norm() < 1e-9)
        return makeError("space directions of the two axes are parallel");
      pl.direction.col(2) = z.normalized();
      pl.spacing[2] = 1.0;
    }
    if (std::abs(pl.direction.determinant()) < 1e-6)
      return makeError("space directions are degenerate (the axes are parallel)");
  } else if (const std::string *spacingsText = f.get("spacings")) {
    const std::vector<std::string_view> words = splitWords(*spacingsText);
    if (words.size() != static_cast<std::size_t>(h.dimension))
      return makeError("spacings " + quote(*spacingsText) + " has " + std::to_string(words.size()) +
                       " entries, dimension is " + std::to_string(h.dimension));
    for (std::size_t i = 0; i < h.spatialAxes.size(); ++i) {
      const std::string_view w = words[static_cast<std::size_t>(h.spatialAxes[i])];
      const std::optional<double> v = parseDouble(w);
      if (!v)
        return makeError("bad spacing " + quote(w) + " in spacings " + quote(*spacingsText));
      if (std::isnan(*v))
        continue; // unknown: keep 1
      if (!std::isfinite(*v) || *v == 0.0)
        return makeError("bad spacing " + quote(w) + " in spacings " + quote(*spacingsText));
      pl.spacing[static_cast<int>(i)] = std::abs(*v);
      if (*v < 0.0)
        pl.direction.col(static_cast<int>(i)) *= -1.0;
    }
  }
  if (const std::string *s = f.get("space origin")) {
    std::size_t pos = 0;
    const std::string_view v = trim(*s);
    Result<std::vector<double>> o = parseVector(v, pos);
    if (!o)
      return makeError("bad space origin: " + o.error().message);
    if (!trim(v.substr(pos)).empty())
      return makeError("bad space origin " + quote(*s));
    Result<Eigen::Vector3d> ov = toVector(o.value(), "space origin", spaceDim);
    if (!ov)
      return ov.error();
    pl.origin = ov.value();
  }

  return Ok{};
}

/// "data file" (single, pattern or LIST) or the attached data section.
Status parseDataSources(const Fields &f, const RawHeader &raw, const std::string &headerPath,
                        Header &h) {
  const fs::path folder = fs::path(headerPath).parent_path();
  const auto resolve = [&](const std::string &name) {
    const fs::path p(name);
    return (p.is_absolute() ? p : folder / p).string();
  };
  std::vector<std::string> names;
  std::optional<std::int64_t> subdim;
  bool multiFile = false;
  const std::string *dataFile = f.get("data file");
  if (dataFile != nullptr) {
    const std::vector<std::string_view> words = splitWords(*dataFile);
    if (words.empty())
      return makeError("field 'data file' is empty");
    const auto parseSubdim = [&](std::string_view w) -> Status {
      subdim = parseInt(w);
      if (!subdim || *subdim < 1 || *subdim > h.dimension)
        return makeError("bad sub-dimension " + quote(w) + " in data file " + quote(*dataFile));
      return Ok{};
    };
    if (raw.listMode) {
      if (words.size() > 2)
        return makeError("bad data file " + quote(*dataFile) + " (expected LIST [SUBDIM])");
      if (words.size() == 2) {
        if (Status st = parseSubdim(words[1]); !st)
          return st.error();
      }
      names = raw.listFiles;
      multiFile = true;
      if (names.empty())
        return makeError("data file LIST names no files");
    } else if ((words.size() == 4 || words.size() == 5) &&
               words[0].find('%') != std::string_view::npos && parseInt(words[1]) &&
               parseInt(words[2]) && parseInt(words[3])) {
      Result<FilePattern> pattern = parsePattern(words[0]);
      if (!pattern)
        return pattern.error();
      multiFile = true;
      const std::int64_t first = *parseInt(words[1]);
      const std::int64_t last = *parseInt(words[2]);
      const std::int64_t step = *parseInt(words[3]);
      if (words.size() == 5) {
        if (Status st = parseSubdim(words[4]); !st)
          return st.error();
      }
      if (step == 0)
        return makeError("data file pattern step is 0 in " + quote(*dataFile));
      if ((step > 0 && last < first) || (step < 0 && last > first))
        return makeError("data file pattern range " + quote(*dataFile) + " names no files");
      // |range| < 2^64 and the count is checked against the sizes before names are made.
      const std::uint64_t span =
          step > 0 ? static_cast<std::uint64_t>(last) - static_cast<std::uint64_t>(first)
                   : static_cast<std::uint64_t>(first) - static_cast<std::uint64_t>(last);
      const std::uint64_t absStep = step > 0 ? static_cast<std::uint64_t>(step)
                                             : std::uint64_t{0} - static_cast<std::uint64_t>(step);
      const std::uint64_t files = span / absStep + 1;
      if (files > h.sampleCount)
        return makeError("data file pattern " + quote(*dataFile) + " names " +
                         std::to_string(files) + " files, more than the " +
                         std::to_string(h.sampleCount) + " samples");
      names.reserve(static_cast<std::size_t>(files));
      // Unsigned arithmetic: every index lies between first and last, so the wrap-around sum is
      // the exact value.
      for (std::uint64_t i = 0; i < files; ++i)
        names.push_back(pattern->format(static_cast<std::int64_t>(
            static_cast<std::uint64_t>(first) + i * static_cast<std::uint64_t>(step))));
    } else {
      names.push_back(std::string(trim(*dataFile)));
    }
  }

  if (names.empty()) {
    if (!raw.hasBlankLine)
      return makeError("no data: the header has no 'data file' field and no blank line before "
                       "attached data");
    h.sources.push_back(DataSource{"attached data", headerPath, raw.dataOffset});
    h.samplesPerSource = h.sampleCount;
    return Ok{};
  }

  // How many samples each file holds: the first SUBDIM axes (default: all but the slowest axis
  // for a pattern or a list, everything for a single file).
  const int sub = subdim ? static_cast<int>(*subdim) : (multiFile ? h.dimension - 1 : h.dimension);
  std::uint64_t perFile = 1;
  std::uint64_t filesNeeded = 1;
  for (int a = 0; a < h.dimension; ++a)
    (a < sub ? perFile : filesNeeded) *=
        static_cast<std::uint64_t>(h.sizes[static_cast<std::size_t>(a)]);
  if (names.size() != filesNeeded)
    return makeError("data file " + quote(*dataFile) + " gives " + std::to_string(names.size()) +
                     " files, sizes " + quote(*f.get("sizes")) + " need " + std::to_string(filesNeeded) +
                     " (one per " + std::to_string(sub) + "-D block of " + std::to_string(perFile) +
                     " samples)");
  for (const std::string &name : names)
    h.sources.push_back(DataSource{"data file " + name, resolve(name), 0});
  h.samplesPerSource = perFile;
  return Ok{};
}


/// Interprets the header fields. `headerPath` is the header file.
Result<Header> interpretHeader(const RawHeader &raw, const std::string &headerPath) {
  const Fields f(raw);
  Header h;
  if (Status s = parseShape(f, h); !s)
    return s.error();
  if (Status s = parseFormat(f, h); !s)
    return s.error();
  if (Status s = parsePlacement(f, h); !s)
    return s.error();
  if (Status s = parseDataSources(f, raw, headerPath, h); !s)
    return s.error();
  return h;
}

// ---------------------------------------------------------------------------------------------
// Byte sources

class ByteSource {
public:
  virtual ~ByteSource() = default;
  /// Reads up to n bytes; fewer only at the end of the data.
  virtual Result<std::size_t> read(unsigned char *dst, std::size_t n) = 0;
};

class FileSource : public ByteSource {
public:
  explicit FileSource(std::ifstream &in) : m_in(in) {}
  Result<std::size_t> read(unsigned char *dst, std::size_t n) override {
    m_in.read(reinterpret_cast<char *>(dst), static_cast<std::streamsize>(n));
    return static_cast<std::size_t>(m_in.gcount());
  }

private:
  std::ifstream &m_in;
};

class GzipSource : public ByteSource {
public:
  GzipSource(std::ifstream &in, std::string label)
      : m_in(in), m_label(std::move(label)), m_buffer(256 * 1024) {
    m_ready = inflateInit2(&m_z, 15 + 32) == Z_OK; // gzip or zlib header, detected
  }
  ~GzipSource() override {
    if (m_ready)
      inflateEnd(&m_z);
  }
  GzipSource(const GzipSource &) = delete;
  GzipSource &operator=(const GzipSource &) = delete;

  Result<std::size_t> read(unsigned char *dst, std::size_t n) override {
    if (!m_ready)
      return makeError("cannot start gzip decompression");
    std::size_t produced = 0;
    while (produced < n) {
      if (m_z.avail_in == 0 && !m_inputEnded) {
        m_in.read(reinterpret_cast<char *>(m_buffer.data()),
                  static_cast<std::streamsize>(m_buffer.size()));
        const auto got = static_cast<std::size_t>(m_in.gcount());
        if (got < m_buffer.size())
          m_inputEnded = true;
        m_z.next_in = m_buffer.data();
        m_z.avail_in = static_cast<uInt>(got);
      }
      if (m_z.avail_in == 0 && m_inputEnded) {
        m_truncated = !m_memberEnded;
        break;
      }
      if (m_memberEnded) {
        // Another gzip member follows (concatenated streams).
        if (inflateReset(&m_z) != Z_OK)
          return makeError("gzip data in " + m_label + " cannot be restarted");
        m_memberEnded = false;
      }
      const std::size_t want = std::min<std::size_t>(n - produced, std::size_t{1} << 30);
      m_z.next_out = dst + produced;
      m_z.avail_out = static_cast<uInt>(want);
      const int r = inflate(&m_z, Z_NO_FLUSH);
      produced += want - m_z.avail_out;
      if (r == Z_STREAM_END) {
        m_memberEnded = true;
      } else if (r == Z_BUF_ERROR) {
        if (m_z.avail_in != 0)
          return makeError("gzip data in " + m_label + " is corrupt");
      } else if (r != Z_OK) {
        return makeError("gzip data in " + m_label + " is corrupt (" +
                         (m_z.msg != nullptr ? std::string(m_z.msg) : std::to_string(r)) + ")");
      }
    }
    return produced;
  }
  [[nodiscard]] bool truncated() const { return m_truncated; }

private:
  std::ifstream &m_in;
  std::string m_label;
  z_stream m_z{};
  bool m_ready = false;
  bool m_inputEnded = false;
  bool m_memberEnded = false;
  bool m_truncated = false;
  std::vector<unsigned char> m_buffer;
};

int hexValue(char c) {
  if (c >= '0' && c <= '9')
    return c - '0';
  if (c >= 'a' && c <= 'f')
    return c - 'a' + 10;
  if (c >= 'A' && c <= 'F')
    return c - 'A' + 10;
  return -1;
}

class HexSource : public ByteSource {
public:
  HexSource(std::ifstream &in, std::string label) : m_in(in), m_label(std::move(label)) {}
  Result<std::size_t> read(unsigned char *dst, std::size_t n) override {
    std::size_t produced = 0;
    while (produced < n) {
      const int c = m_in.get();
      if (c == std::char_traits<char>::eof())
        break;
      if (std::isspace(c))
        continue;
      const int v = hexValue(static_cast<char>(c));
      if (v < 0)
        return makeError(m_label + " has a non-hex character " +
                         quote(std::string(1, static_cast<char>(c))));
      if (m_high < 0) {
        m_high = v;
      } else {
        dst[produced++] = static_cast<unsigned char>(m_high * 16 + v);
        m_high = -1;
      }
    }
    return produced;
  }

private:
  std::ifstream &m_in;
  std::string m_label;
  int m_high = -1;
};

// ---------------------------------------------------------------------------------------------
// Reading the samples

class Reader {
public:
  Reader(const Header &h, const std::string &op, const ProgressSink &progress, ScalarVolume &v)
      : m_h(h), m_op(op), m_progress(progress), m_volume(v),
        m_total(static_cast<std::uint64_t>(v.data.size())) {}

  Status readAll() {
    m_progress.report(0.0);
    for (std::size_t i = 0; i < m_h.sources.size(); ++i) {
      Status s = readSource(m_h.sources[i], i * m_h.samplesPerSource);
      if (!s)
        return s;
    }
    return Ok{};
  }

private:
  Error fail(const std::string &msg) const { return makeError(m_op + msg); }

  Status readSource(const DataSource &src, std::uint64_t firstSample) {
    std::error_code ec;
    const fs::file_status st = fs::status(src.fullPath, ec);
    if (ec || !fs::exists(st))
      return fail(src.label + " not found (" + src.fullPath + ")");
    if (!fs::is_regular_file(st))
      return fail(src.label + " is not a regular file (" + src.fullPath + ")");
    const std::uint64_t fileSize = fileSizeOr(src.fullPath, 0);
    std::ifstream in(src.fullPath, std::ios::binary);
    if (!in)
      return fail("cannot open " + src.label + " (" + src.fullPath + ")");
    in.seekg(static_cast<std::streamoff>(src.offset));
    if (!in)
      return fail("cannot seek to the data in " + src.label);

    for (std::int64_t line = 0; line < m_h.lineSkip; ++line) {
      in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
      if (!in)
        return fail(src.label + " ends during the " + std::to_string(m_h.lineSkip) + "-line skip");
    }
    const std::uint64_t bps = static_cast<std::uint64_t>(sampleBytes(m_h.type));
    const std::uint64_t need = m_h.samplesPerSource * bps;
    const auto pos = static_cast<std::uint64_t>(static_cast<std::streamoff>(in.tellg()));
    const std::string &what = src.label;

    if (m_h.encoding == Encoding::Raw) {
      std::uint64_t start = 0;
      if (m_h.byteSkip == -1) {
        if (fileSize < pos + need)
          return fail(what + " has " + std::to_string(fileSize - std::min(fileSize, src.offset)) +
                      " bytes, " + std::to_string(need) + " expected");
        start = fileSize - need;
      } else {
        const auto skip = static_cast<std::uint64_t>(m_h.byteSkip);
        if (skip > UINT64_MAX - pos - need || fileSize < pos + skip + need)
          return fail(what + " has " + std::to_string(fileSize - std::min(fileSize, src.offset)) +
                      " bytes, " + std::to_string(pos - src.offset + skip + need) + " expected");
        start = pos + skip;
      }
      in.seekg(static_cast<std::streamoff>(start));
      if (!in)
        return fail("cannot seek in " + src.label);
      FileSource fsrc(in);
      return decodeFrom(fsrc, src, firstSample, nullptr);
    }
    if (m_h.encoding == Encoding::Text) {
      if (m_h.byteSkip > 0)
        in.seekg(static_cast<std::streamoff>(m_h.byteSkip), std::ios::cur);
      return readText(in, src, firstSample);
    }
    if (m_h.encoding == Encoding::Hex) {
      if (m_h.byteSkip > 0)
        in.seekg(static_cast<std::streamoff>(m_h.byteSkip), std::ios::cur);
      HexSource hsrc(in, src.label);
      return decodeFrom(hsrc, src, firstSample, nullptr);
    }
    GzipSource gsrc(in, src.label);
    if (m_h.byteSkip > 0) {
      std::vector<unsigned char> scratch(64 * 1024);
      auto left = static_cast<std::uint64_t>(m_h.byteSkip);
      while (left > 0) {
        const std::size_t n =
            static_cast<std::size_t>(std::min<std::uint64_t>(left, scratch.size()));
        Result<std::size_t> got = gsrc.read(scratch.data(), n);
        if (!got)
          return fail(got.error().message);
        if (got.value() < n)
          return fail("gzip data in " + src.label + " ends during the " +
                      std::to_string(m_h.byteSkip) + "-byte skip");
        left -= n;
      }
    }
    return decodeFrom(gsrc, src, firstSample, &gsrc);
  }

  Status decodeFrom(ByteSource &bytes, const DataSource &src, std::uint64_t firstSample,
                    const GzipSource *gzip) {
    const std::uint64_t bps = static_cast<std::uint64_t>(sampleBytes(m_h.type));
    const std::uint64_t blockSamples = std::max<std::uint64_t>(1, kBlockBytes / bps);
    if (m_buffer.size() < blockSamples * bps)
      m_buffer.resize(static_cast<std::size_t>(blockSamples * bps));
    const Endian endian = m_h.endian.value_or(hostEndian());
    for (std::uint64_t done = 0; done < m_h.samplesPerSource;) {
      if (m_progress.cancelled())
        return fail("cancelled");
      const std::uint64_t n = std::min(blockSamples, m_h.samplesPerSource - done);
      const std::size_t nBytes = static_cast<std::size_t>(n * bps);
      Result<std::size_t> got = bytes.read(m_buffer.data(), nBytes);
      if (!got)
        return fail(got.error().message);
      if (got.value() < nBytes) {
        const std::uint64_t have = done * bps + got.value();
        const std::uint64_t need = m_h.samplesPerSource * bps;
        if (gzip != nullptr)
          return fail("gzip data in " + src.label + " ends after " + std::to_string(have) +
                      " bytes, " + std::to_string(need) + " expected" +
                      (gzip->truncated() ? " (the compressed stream is truncated)" : ""));
        return fail(src.label + " has " + std::to_string(have) + " bytes, " + std::to_string(need) +
                    " expected");
      }
      Status s = decodeSamples(m_buffer.data(), static_cast<std::size_t>(n), m_h.type, endian,
                               m_volume.data.data() + firstSample + done);
      if (!s)
        return fail(s.error().message);
      done += n;
      advance(n);
    }
    return Ok{};
  }

  Status readText(std::ifstream &in, const DataSource &src, std::uint64_t firstSample) {
    std::string token;
    std::uint64_t done = 0;
    float *out = m_volume.data.data() + firstSample;
    std::uint64_t sinceReport = 0;
    while (done < m_h.samplesPerSource) {
      token.clear();
      int c = in.get();
      while (c != std::char_traits<char>::eof() && (std::isspace(c) || c == ','))
        c = in.get();
      while (c != std::char_traits<char>::eof() && !std::isspace(c) && c != ',') {
        if (token.size() > 64)
          return fail(src.label + " has a malformed value " + quote(token));
        token.push_back(static_cast<char>(c));
        c = in.get();
      }
      if (token.empty())
        return fail(src.label + " has " + std::to_string(done) + " values, " +
                    std::to_string(m_h.samplesPerSource) + " expected");
      const std::optional<double> v = parseDouble(token);
      if (!v)
        return fail(src.label + " has a malformed value " + quote(token) + " (value " +
                    std::to_string(done + 1) + ")");
      out[done++] = static_cast<float>(*v);
      if (++sinceReport == 1 << 20) {
        if (m_progress.cancelled())
          return fail("cancelled");
        advance(sinceReport);
        sinceReport = 0;
      }
    }
    advance(sinceReport);
    return Ok{};
  }

  void advance(std::uint64_t samples) {
    m_done += samples;
    m_progress.report(m_total == 0 ? 1.0
                                   : static_cast<double>(m_done) / static_cast<double>(m_total));
  }

  const Header &m_h;
  const std::string &m_op;
  const ProgressSink &m_progress;
  ScalarVolume &m_volume;
  std::uint64_t m_total = 0;
  std::uint64_t m_done = 0;
  std::vector<unsigned char> m_buffer;
};

std::uint64_t saturatingAdd(std::uint64_t a, std::uint64_t b) {
  return a > UINT64_MAX - b ? UINT64_MAX : a + b;
}

/// Checks, before the samples are allocated, that every data file exists and is large enough to
/// possibly hold its samples (a lower bound for the compressed and text encodings), so that a
/// malformed header cannot trigger a huge allocation.
Status checkSources(const Header &h, const std::string &op) {
  const std::uint64_t bps = static_cast<std::uint64_t>(sampleBytes(h.type));
  const std::uint64_t need = h.samplesPerSource * bps;
  const auto lineSkip = static_cast<std::uint64_t>(h.lineSkip);
  const std::uint64_t byteSkip = h.byteSkip > 0 ? static_cast<std::uint64_t>(h.byteSkip) : 0;
  for (const DataSource &src : h.sources) {
    std::error_code ec;
    const fs::file_status st = fs::status(src.fullPath, ec);
    if (ec || !fs::exists(st))
      return makeError(op + src.label + " not found (" + src.fullPath + ")");
    if (!fs::is_regular_file(st))
      return makeError(op + src.label + " is not a regular file (" + src.fullPath + ")");
    const std::uint64_t size = fileSizeOr(src.fullPath, 0);
    const std::uint64_t avail = size - std::min(size, src.offset);
    switch (h.encoding) {
    case Encoding::Raw: {
      const std::uint64_t minimum = saturatingAdd(saturatingAdd(lineSkip, byteSkip), need);
      if (avail < minimum)
        return makeError(op + src.label + " has " + std::to_string(avail) + " bytes, " +
                         (lineSkip > 0 ? "at least " : "") + std::to_string(minimum) + " expected");
      break;
    }
    case Encoding::Gzip: {
      // Deflate expands at most about 1032:1.
      const std::uint64_t most = avail > UINT64_MAX / 1100 ? UINT64_MAX : avail * 1100;
      if (most < saturatingAdd(byteSkip, need))
        return makeError(op + "gzip data in " + src.label +
                         " is too short: " + std::to_string(avail) +
                         " compressed bytes cannot hold " + std::to_string(need) + " bytes");
      break;
    }
    case Encoding::Text:
      if (avail < 2 * h.samplesPerSource - 1)
        return makeError(op + src.label + " has " + std::to_string(avail) + " bytes, too few for " +
                         std::to_string(h.samplesPerSource) + " text values");
      break;
    case Encoding::Hex:
      if (avail / 2 < need)
        return makeError(op + src.label + " has " + std::to_string(avail) + " bytes, too few for " +
                         std::to_string(need) + " hex-encoded bytes");
      break;
    }
  }
  return Ok{};
}

Result<ScalarVolume> readNrrdImpl(const std::string &path, const std::string &op,
                                  const ProgressSink &progress) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st))
    return makeError(op + "file not found");
  if (!fs::is_regular_file(st))
    return makeError(op + "not a regular file");
  const std::uint64_t fileSize = fileSizeOr(path, 0);
  if (fileSize == 0)
    return makeError(op + "the file is empty");

  std::ifstream in(path, std::ios::binary);
  if (!in)
    return makeError(op + "cannot open the file");
  const std::size_t headBytes =
      static_cast<std::size_t>(std::min<std::uint64_t>(fileSize, kMaxHeaderBytes));
  std::string text(headBytes, '\0');
  in.read(text.data(), static_cast<std::streamsize>(headBytes));
  text.resize(static_cast<std::size_t>(in.gcount()));
  in.close();

  const std::size_t eol = text.find('\n');
  const std::string_view magic =
      trim(std::string_view(text).substr(0, std::min<std::size_t>(eol, 64)));
  if (magic.size() != 8 || magic.substr(0, 7) != "NRRD000" || magic[7] < '1' || magic[7] > '9') {
    if (magic.substr(0, 4) == "NRRD")
      return makeError(op + "unsupported NRRD magic " + quote(magic));
    return makeError(op + "not a NRRD file (it does not start with NRRD000x)");
  }
  if (magic[7] > '5')
    return makeError(op + "unsupported NRRD version " + quote(magic));

  Result<RawHeader> raw = splitHeader(text, fileSize > text.size());
  if (!raw)
    return makeError(op + raw.error().message);
  Result<Header> header = interpretHeader(raw.value(), path);
  if (!header)
    return makeError(op + header.error().message);
  const Header &h = header.value();
  if (Status s = checkSources(h, op); !s)
    return s.error();

  ScalarVolume volume;
  const std::uint64_t count = h.samplesPerSource * h.sources.size();
  try {
    volume.data.resize(static_cast<std::size_t>(count));
  } catch (const std::bad_alloc &) {
    return makeError(op + "not enough memory for " + std::to_string(count) + " samples");
  } catch (const std::length_error &) {
    return makeError(op + "not enough memory for " + std::to_string(count) + " samples");
  }
  volume.dims = h.dims;
  volume.placement = h.placement;
  volume.source = path;

  Reader reader(h, op, progress, volume);
  if (Status s = reader.readAll(); !s)
    return s.error();
  return volume;
}

} // namespace

std::optional<SampleType> parseNrrdType(std::string_view name) {
  const std::optional<std::optional<SampleType>> t = lookupType(name);
  if (!t)
    return std::nullopt;
  return *t;
}

Result<ScalarVolume> readNrrd(const std::string &path, const ProgressSink &progress) {
  const std::string op = "NRRD " + path + ": ";
  try {
    return readNrrdImpl(path, op, progress);
  } catch (const std::bad_alloc &) {
    return makeError(op + "not enough memory");
  } catch (const std::exception &e) {
    return makeError(op + "unexpected failure (" + std::string(e.what()) + ")");
  }
}

} // namespace btv
