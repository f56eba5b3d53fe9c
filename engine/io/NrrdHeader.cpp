#include "io/NrrdHeader.h"

#include "io/ReaderSupport.h"

#include "io/NrrdReader.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <system_error>
#include <utility>
#include <vector>

namespace btv::nrrd {

namespace {

namespace fs = std::filesystem;

constexpr int kMaxDimension = 16;

// ---------------------------------------------------------------------------------------------
// Small string helpers (the shared ones live in ReaderSupport)

using detail::parseInt;
using detail::splitWords;
using detail::trim;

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

} // namespace

/// A header excerpt that is safe to put into a message: printable ASCII, at most 60 characters.
std::string quote(std::string_view s) {
  return detail::quote(s);
}

std::optional<double> parseDouble(std::string_view s) {
  return detail::parseDouble(s);
}

namespace {

// ---------------------------------------------------------------------------------------------
// Header interpretation

enum class Space { None, LPS, RAS, LAS, Other };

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

/// The NRRD spellings of each type; nullopt marks valid NRRD types this reader does not support.
struct TypeNames {
  std::optional<SampleType> type;
  std::array<const char *, 6> names;
};

const std::array<TypeNames, 10> kTypeNames = {{
    {SampleType::Int8, {"signed char", "int8", "int8_t"}},
    {SampleType::UInt8, {"uchar", "unsigned char", "uint8", "uint8_t"}},
    {SampleType::Int16,
     {"short", "short int", "signed short", "signed short int", "int16", "int16_t"}},
    {SampleType::UInt16, {"ushort", "unsigned short", "unsigned short int", "uint16", "uint16_t"}},
    {SampleType::Int32, {"int", "signed int", "int32", "int32_t"}},
    {SampleType::UInt32, {"uint", "unsigned int", "uint32", "uint32_t"}},
    {SampleType::Float32, {"float"}},
    {SampleType::Float64, {"double"}},
    {std::nullopt,
     {"longlong", "long long", "long long int", "signed long long", "signed long long int",
      "int64"}},
    {std::nullopt,
     {"ulonglong", "unsigned long long", "unsigned long long int", "uint64", "int64_t",
      "uint64_t"}},
}};

/// Looks a type up: outer nullopt for an unknown name, inner nullopt for an unsupported type.
std::optional<std::optional<SampleType>> lookupType(std::string_view name) {
  const std::string n = normalizeWords(name);
  if (n == "block")
    return std::optional<SampleType>{};
  for (const TypeNames &t : kTypeNames) {
    for (const char *candidate : t.names) {
      if (candidate != nullptr && n == candidate)
        return t.type;
    }
  }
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

Error missingField(const std::string &name) {
  return makeError("missing field '" + name + "'");
}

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
        return makeError("space direction of axis " + std::to_string(h.spatialAxes[i]) +
                         " is zero");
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
  // Without an anatomical space (none, or "3D-right-handed" and the like), the axes are not
  // tied to the patient's.
  pl.assumed = space == Space::None || space == Space::Other;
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
  // How many samples each file holds: the first SUBDIM axes (default: all but the slowest axis
  // for a pattern or a list, everything for a single file); and so how many files are needed.
  struct Layout {
    int sub = 0;
    std::uint64_t perFile = 1, files = 1;
  };
  const auto layout = [&] {
    Layout l;
    l.sub = subdim ? static_cast<int>(*subdim) : (multiFile ? h.dimension - 1 : h.dimension);
    for (int a = 0; a < h.dimension; ++a)
      (a < l.sub ? l.perFile : l.files) *=
          static_cast<std::uint64_t>(h.sizes[static_cast<std::size_t>(a)]);
    return l;
  };
  const auto wrongCount = [&](std::uint64_t given, const Layout &l) {
    return makeError("data file " + quote(*dataFile) + " gives " + std::to_string(given) +
                     " files, sizes " + quote(*f.get("sizes")) + " need " +
                     std::to_string(l.files) + " (one per " + std::to_string(l.sub) +
                     "-D block of " + std::to_string(l.perFile) + " samples)");
  };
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
      // The count is checked before any name is made: a range can name millions of files.
      if (const Layout l = layout(); files != l.files)
        return wrongCount(files, l);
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

  const Layout l = layout();
  if (names.size() != l.files)
    return wrongCount(names.size(), l);
  for (const std::string &name : names)
    h.sources.push_back(DataSource{"data file " + name, resolve(name), 0});
  h.samplesPerSource = l.perFile;
  return Ok{};
}
} // namespace

// ---------------------------------------------------------------------------------------------
// Public entry points of the header parser

Status checkMagic(const std::string &text) {
  const std::size_t eol = text.find('\n');
  const std::string_view magic =
      trim(std::string_view(text).substr(0, std::min<std::size_t>(eol, 64)));
  if (magic.size() != 8 || magic.substr(0, 7) != "NRRD000" || magic[7] < '1' || magic[7] > '9') {
    if (magic.substr(0, 4) == "NRRD")
      return makeError("unsupported NRRD magic " + quote(magic));
    return makeError("not a NRRD file (it does not start with NRRD000x)");
  }
  if (magic[7] > '5')
    return makeError("unsupported NRRD version " + quote(magic));
  return Ok{};
}

Result<RawHeader> splitHeader(const std::string &text, bool truncatedRead) {
  RawHeader h;
  std::size_t pos = text.find('\n');
  pos = pos == std::string::npos ? text.size() : pos + 1; // skip the magic line
  int lineNo = 1;
  bool ended = false;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    const bool lastLine = eol == std::string::npos;
    if (lastLine && truncatedRead) {
      h.incomplete = true;
      return h;
    }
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
  h.incomplete = !ended && truncatedRead;
  return h;
}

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

} // namespace btv::nrrd

namespace btv {

std::optional<SampleType> parseNrrdType(std::string_view name) {
  const std::optional<std::optional<SampleType>> t = nrrd::lookupType(name);
  if (!t)
    return std::nullopt;
  return *t;
}

} // namespace btv
