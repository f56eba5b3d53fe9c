#include "io/MetaImageReader.h"

#include "io/RawReader.h"
#include "io/ReaderSupport.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <new>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace btv {

namespace {

namespace fs = std::filesystem;

using detail::ByteSource;
using detail::equalsIgnoreCase;
using detail::quote;
using detail::trim;

constexpr std::size_t kFirstHeaderRead = std::size_t{64} << 10;
constexpr std::size_t kMaxHeaderBytes = std::size_t{16} << 20;
constexpr std::size_t kMaxLineBytes = std::size_t{64} << 10;
constexpr std::uint64_t kMaxDataFiles = 1'000'000;

// ---------------------------------------------------------------------------------------------
// Header text

struct Field {
  std::string value;
  int line = 0;
};

/// The header lines up to and including ElementDataFile, and the file list after "LIST".
struct RawHeader {
  std::map<std::string, Field> fields;
  bool incomplete = false; ///< the text read so far ends before the header does
  bool foundDataFile = false;
  std::uint64_t dataOffset = 0; ///< byte offset just after the ElementDataFile line
  std::vector<std::string> listFiles;
};

bool isListValue(std::string_view value) {
  const std::vector<std::string_view> words = detail::splitWords(value);
  return !words.empty() && equalsIgnoreCase(words[0], "LIST");
}

/// Splits the header text into fields. `moreFollows` says that the file goes on after `text`.
Result<RawHeader> splitHeader(std::string_view text, bool moreFollows) {
  RawHeader raw;
  std::size_t pos = 0;
  int lineNo = 0;
  while (true) {
    if (pos >= text.size()) {
      raw.incomplete = moreFollows;
      return raw;
    }
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) {
      if (moreFollows) {
        if (text.size() - pos >= kMaxLineBytes)
          return makeError("line " + std::to_string(lineNo + 1) + " is longer than " +
                           std::to_string(kMaxLineBytes >> 10) + " KiB");
        raw.incomplete = true;
        return raw;
      }
      eol = text.size();
    }
    const std::string_view line = trim(text.substr(pos, eol - pos));
    const std::size_t next = std::min(text.size(), eol + 1);
    pos = next;
    ++lineNo;
    if (line.empty())
      continue;
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos || trim(line.substr(0, eq)).empty())
      return makeError(std::string(lineNo == 1 ? "not a MetaImage header: " : "") + "line " +
                       std::to_string(lineNo) + " is not 'Key = Value' (" + quote(line) + ")");
    const std::string key(trim(line.substr(0, eq)));
    const std::string value(trim(line.substr(eq + 1)));
    if (const auto it = raw.fields.find(key); it != raw.fields.end())
      return makeError("key '" + key + "' is given twice (lines " +
                       std::to_string(it->second.line) + " and " + std::to_string(lineNo) + ")");
    raw.fields[key] = Field{value, lineNo};
    if (key != "ElementDataFile")
      continue;
    raw.foundDataFile = true;
    raw.dataOffset = next;
    if (isListValue(value)) {
      if (moreFollows) {
        raw.incomplete = true; // the list runs to the end of the file
        return raw;
      }
      std::size_t p = next;
      while (p < text.size()) {
        std::size_t e = text.find('\n', p);
        if (e == std::string_view::npos)
          e = text.size();
        const std::string_view name = trim(text.substr(p, e - p));
        if (!name.empty())
          raw.listFiles.emplace_back(name);
        p = e + 1;
      }
    }
    return raw;
  }
}

// ---------------------------------------------------------------------------------------------
// Header interpretation

enum class DataKind { Local, Files };

struct Header {
  int ndims = 0;
  Eigen::Vector3i dims = Eigen::Vector3i::Ones();
  std::uint64_t count = 0;
  SampleType type = SampleType::UInt8;
  Endian endian = Endian::Little;
  Placement placement;
  bool compressed = false;
  std::optional<std::uint64_t> compressedSize;
  std::int64_t headerSize = 0;
  DataKind kind = DataKind::Local;
  std::string dataFileValue;
  std::vector<std::string> files; ///< detached data file names, as written
  std::uint64_t dataOffset = 0;   ///< LOCAL: where the attached data start
  std::vector<std::string> warnings;
  std::map<std::string, std::string> metadata;
};

const char *firstPresent(const RawHeader &raw, std::initializer_list<const char *> names) {
  for (const char *n : names) {
    if (raw.fields.count(n) != 0)
      return n;
  }
  return nullptr;
}

Result<bool> parseBool(const std::string &key, const std::string &value) {
  if (equalsIgnoreCase(value, "true") || value == "1" || equalsIgnoreCase(value, "yes"))
    return true;
  if (equalsIgnoreCase(value, "false") || value == "0" || equalsIgnoreCase(value, "no"))
    return false;
  return makeError("bad " + key + " " + quote(value) + " (True or False expected)");
}

Result<std::vector<double>> parseNumbers(const std::string &key, const std::string &value,
                                         std::size_t expected) {
  const std::vector<std::string_view> words = detail::splitWords(value);
  if (words.size() != expected)
    return makeError(key + " has " + std::to_string(words.size()) + " values, " +
                     std::to_string(expected) + " expected (" + quote(value) + ")");
  std::vector<double> out;
  for (std::string_view w : words) {
    const std::optional<double> v = detail::parseDouble(w);
    if (!v || !std::isfinite(*v))
      return makeError("bad number " + quote(w) + " in " + key);
    out.push_back(*v);
  }
  return out;
}

std::optional<SampleType> parseElementType(std::string_view name) {
  static const std::pair<const char *, SampleType> kTypes[] = {
      {"MET_UCHAR", SampleType::UInt8},   {"MET_CHAR", SampleType::Int8},
      {"MET_USHORT", SampleType::UInt16}, {"MET_SHORT", SampleType::Int16},
      {"MET_UINT", SampleType::UInt32},   {"MET_INT", SampleType::Int32},
      {"MET_FLOAT", SampleType::Float32}, {"MET_DOUBLE", SampleType::Float64}};
  for (const auto &[n, t] : kTypes) {
    if (name == n)
      return t;
  }
  return std::nullopt;
}

/// A printf-style file name pattern with one integer conversion, e.g. "slice%03d.raw".
struct NamePattern {
  std::string prefix;
  std::string suffix;
  bool zeroPad = false;
  int width = 0;

  [[nodiscard]] std::string format(std::int64_t n) const {
    std::string digits = std::to_string(n < 0 ? -n : n);
    const std::size_t sign = n < 0 ? 1 : 0;
    if (static_cast<std::size_t>(width) > digits.size() + sign)
      digits.insert(0, static_cast<std::size_t>(width) - digits.size() - sign, zeroPad ? '0' : ' ');
    if (n < 0)
      digits.insert(zeroPad ? 0 : digits.find_first_not_of(' '), 1, '-');
    return prefix + digits + suffix;
  }
};

Result<NamePattern> parsePattern(std::string_view s) {
  NamePattern p;
  bool found = false;
  std::string literal;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '%') {
      literal.push_back(s[i]);
      continue;
    }
    if (i + 1 < s.size() && s[i + 1] == '%') {
      literal.push_back('%');
      ++i;
      continue;
    }
    if (found)
      return makeError("the file name pattern " + quote(s) + " has more than one conversion");
    std::size_t j = i + 1;
    if (j < s.size() && s[j] == '0') {
      p.zeroPad = true;
      ++j;
    }
    while (j < s.size() && s[j] >= '0' && s[j] <= '9') {
      p.width = p.width * 10 + (s[j] - '0');
      if (p.width > 32)
        return makeError("the file name pattern " + quote(s) + " has too wide a field");
      ++j;
    }
    if (j >= s.size() || (s[j] != 'd' && s[j] != 'i' && s[j] != 'u'))
      return makeError("the file name pattern " + quote(s) +
                       " needs one integer conversion such as %d or %03d");
    found = true;
    p.prefix = literal;
    literal.clear();
    i = j;
  }
  if (!found)
    return makeError("the file name pattern " + quote(s) + " has no integer conversion");
  p.suffix = literal;
  return p;
}

/// Interprets ElementDataFile into `h.kind` and `h.files`.
Status interpretDataFile(const RawHeader &raw, Header &h) {
  const std::string &value = raw.fields.at("ElementDataFile").value;
  h.dataFileValue = value;
  h.dataOffset = raw.dataOffset;
  if (value.empty())
    return makeError("ElementDataFile is empty");
  if (equalsIgnoreCase(value, "LOCAL")) {
    h.kind = DataKind::Local;
    return Ok{};
  }
  h.kind = DataKind::Files;
  const std::vector<std::string_view> words = detail::splitWords(value);
  if (equalsIgnoreCase(words[0], "LIST")) {
    if (raw.listFiles.empty())
      return makeError("ElementDataFile = LIST names no files");
    if (raw.listFiles.size() > kMaxDataFiles)
      return makeError("ElementDataFile = LIST names more than " + std::to_string(kMaxDataFiles) +
                       " files");
    h.files = raw.listFiles;
    return Ok{};
  }
  if (words.size() >= 4 && words[0].find('%') != std::string_view::npos) {
    if (words.size() > 5)
      return makeError("bad ElementDataFile pattern " + quote(value) +
                       " ('name%d first last step' expected)");
    Result<NamePattern> pattern = parsePattern(words[0]);
    if (!pattern)
      return pattern.error();
    std::int64_t v[3] = {};
    for (int i = 0; i < 3; ++i) {
      const std::optional<std::int64_t> n =
          detail::parseInt(words[static_cast<std::size_t>(i) + 1]);
      if (!n || *n < -1'000'000'000 || *n > 1'000'000'000)
        return makeError("bad number " + quote(words[static_cast<std::size_t>(i) + 1]) +
                         " in the ElementDataFile pattern");
      v[i] = *n;
    }
    if (v[2] == 0)
      return makeError("the ElementDataFile pattern step is 0");
    if ((v[2] > 0 && v[1] < v[0]) || (v[2] < 0 && v[1] > v[0]))
      return makeError("the ElementDataFile pattern " + quote(value) + " names no files");
    const std::int64_t n = (v[1] - v[0]) / v[2] + 1;
    if (static_cast<std::uint64_t>(n) > kMaxDataFiles)
      return makeError("the ElementDataFile pattern names more than " +
                       std::to_string(kMaxDataFiles) + " files");
    for (std::int64_t i = 0; i < n; ++i)
      h.files.push_back(pattern->format(v[0] + i * v[2]));
    return Ok{};
  }
  h.files.push_back(value);
  return Ok{};
}

Result<Header> interpretHeader(const RawHeader &raw) {
  Header h;
  const auto get = [&](const char *key) -> const std::string * {
    const auto it = raw.fields.find(key);
    return it == raw.fields.end() ? nullptr : &it->second.value;
  };
  const auto missing = [](const char *key) {
    return makeError("missing key '" + std::string(key) + "'");
  };

  if (const std::string *v = get("ObjectType"); v != nullptr && !equalsIgnoreCase(*v, "Image"))
    return makeError("ObjectType is " + quote(*v) + "; only Image is supported");

  const std::string *ndims = get("NDims");
  if (ndims == nullptr)
    return missing("NDims");
  const std::optional<std::int64_t> nd = detail::parseInt(*ndims);
  if (!nd)
    return makeError("bad NDims " + quote(*ndims));
  if (*nd != 2 && *nd != 3)
    return makeError("NDims is " + std::to_string(*nd) + "; only 2 and 3 are supported");
  h.ndims = static_cast<int>(*nd);
  const auto n = static_cast<std::size_t>(h.ndims);

  const std::string *dimSize = get("DimSize");
  if (dimSize == nullptr)
    return missing("DimSize");
  {
    const std::vector<std::string_view> words = detail::splitWords(*dimSize);
    if (words.size() != n)
      return makeError("DimSize has " + std::to_string(words.size()) + " values, " +
                       std::to_string(n) + " expected (NDims = " + std::to_string(n) + ")");
    for (std::size_t a = 0; a < n; ++a) {
      const std::optional<std::int64_t> d = detail::parseInt(words[a]);
      if (!d || *d < 1 || *d > std::numeric_limits<int>::max())
        return makeError("bad DimSize " + quote(*dimSize) + " (positive integers expected)");
      h.dims[static_cast<Eigen::Index>(a)] = static_cast<int>(*d);
    }
  }
  Result<std::uint64_t> count = checkedSampleCount(h.dims);
  if (!count)
    return makeError("DimSize: " + count.error().message);
  h.count = count.value();

  if (const std::string *v = get("ElementNumberOfChannels")) {
    const std::optional<std::int64_t> c = detail::parseInt(*v);
    if (!c)
      return makeError("bad ElementNumberOfChannels " + quote(*v));
    if (*c != 1)
      return makeError("ElementNumberOfChannels is " + std::to_string(*c) +
                       "; only single-channel images are supported");
  }

  const std::string *elementType = get("ElementType");
  if (elementType == nullptr)
    return missing("ElementType");
  const std::optional<SampleType> type = parseElementType(*elementType);
  if (!type)
    return makeError("ElementType " + quote(*elementType) +
                     " is not supported (supported: MET_UCHAR, MET_CHAR, MET_USHORT, MET_SHORT, "
                     "MET_UINT, MET_INT, MET_FLOAT, MET_DOUBLE)");
  h.type = *type;

  if (const std::string *v = get("BinaryData")) {
    Result<bool> b = parseBool("BinaryData", *v);
    if (!b)
      return b.error();
    if (!b.value())
      return makeError("BinaryData = False (text data) is not supported");
  }

  h.endian = hostEndian();
  if (const char *key = firstPresent(raw, {"ElementByteOrderMSB", "BinaryDataByteOrderMSB"})) {
    Result<bool> msb = parseBool(key, raw.fields.at(key).value);
    if (!msb)
      return msb.error();
    h.endian = msb.value() ? Endian::Big : Endian::Little;
  }

  if (const char *key = firstPresent(raw, {"ElementSpacing", "ElementSize"})) {
    Result<std::vector<double>> s = parseNumbers(key, raw.fields.at(key).value, n);
    if (!s)
      return s.error();
    for (std::size_t a = 0; a < n; ++a) {
      if (!(s.value()[a] > 0.0))
        return makeError(std::string(key) + " must be positive, got " +
                         quote(raw.fields.at(key).value));
      h.placement.spacing[static_cast<Eigen::Index>(a)] = s.value()[a];
    }
  }
  if (const char *key = firstPresent(raw, {"Offset", "Position", "Origin"})) {
    Result<std::vector<double>> o = parseNumbers(key, raw.fields.at(key).value, n);
    if (!o)
      return o.error();
    for (std::size_t a = 0; a < n; ++a)
      h.placement.origin[static_cast<Eigen::Index>(a)] = o.value()[a];
  }
  if (const char *key = firstPresent(raw, {"TransformMatrix", "Orientation", "Rotation"})) {
    Result<std::vector<double>> m = parseNumbers(key, raw.fields.at(key).value, n * n);
    if (!m)
      return m.error();
    Eigen::Matrix3d dir = Eigen::Matrix3d::Identity();
    // Consecutive groups of NDims values are the directions of the lattice axes (ITK).
    for (std::size_t col = 0; col < n; ++col)
      for (std::size_t row = 0; row < n; ++row)
        dir(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(col)) =
            m.value()[col * n + row];
    if (Status s = detail::normaliseDirection(dir, h.warnings); !s)
      return makeError(std::string(key) + ": " + s.error().message);
    h.placement.direction = dir;
  }

  if (const std::string *v = get("CompressedData")) {
    Result<bool> b = parseBool("CompressedData", *v);
    if (!b)
      return b.error();
    h.compressed = b.value();
  }
  if (const std::string *v = get("CompressedDataSize"); v != nullptr && h.compressed) {
    const std::optional<std::int64_t> c = detail::parseInt(*v);
    if (!c || *c < 0)
      return makeError("bad CompressedDataSize " + quote(*v));
    h.compressedSize = static_cast<std::uint64_t>(*c);
  }
  if (const std::string *v = get("HeaderSize")) {
    const std::optional<std::int64_t> c = detail::parseInt(*v);
    if (!c || *c < -1)
      return makeError("bad HeaderSize " + quote(*v) + " (a byte count or -1 expected)");
    h.headerSize = *c;
  }
  if (h.compressed && h.headerSize == -1 && !h.compressedSize)
    return makeError("HeaderSize = -1 with compressed data needs CompressedDataSize");

  if (const std::string *v = get("AnatomicalOrientation"); v != nullptr && !v->empty())
    h.metadata["metaimage.AnatomicalOrientation"] = *v;
  if (const std::string *v = get("Modality"); v != nullptr && !v->empty()) {
    h.metadata["metaimage.Modality"] = *v;
    static const std::pair<const char *, const char *> kModalities[] = {
        {"MET_MOD_CT", "CT"}, {"MET_MOD_MR", "MR"},    {"MET_MOD_NM", "NM"},
        {"MET_MOD_US", "US"}, {"MET_MOD_OTHER", "OT"}, {"MET_MOD_UNKNOWN", ""}};
    std::string modality = *v;
    for (const auto &[k, m] : kModalities) {
      if (*v == k)
        modality = m;
    }
    if (!modality.empty())
      h.metadata["modality"] = modality;
  }

  if (raw.fields.count("ElementDataFile") == 0)
    return missing("ElementDataFile");
  if (Status s = interpretDataFile(raw, h); !s)
    return s.error();
  if (h.kind == DataKind::Files && h.count % h.files.size() != 0)
    return makeError("the " + std::to_string(h.files.size()) + " data files cannot hold the " +
                     std::to_string(h.count) + " samples in equal parts");
  return h;
}

// ---------------------------------------------------------------------------------------------
// Data

/// Where the bytes of one data file (or the attached data) lie.
struct Region {
  std::string label;    ///< for messages: "data file NAME" or "attached data"
  std::string fullPath; ///< file to open (empty for data in memory)
  std::uint64_t start = 0;
  std::uint64_t length = 0;
};

std::string plural(std::uint64_t n, const char *word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

/// Finds the data in a source of `size` bytes, whose data section starts at `base`, and checks
/// that it can hold `need` bytes.
Result<Region> planRegion(const Header &h, std::string label, std::string fullPath,
                          std::uint64_t size, std::uint64_t base, std::uint64_t need,
                          std::vector<std::string> &warnings) {
  Region r{std::move(label), std::move(fullPath), 0, 0};
  const std::uint64_t avail = size - std::min(size, base);
  if (!h.compressed) {
    if (h.headerSize == -1) {
      if (avail < need)
        return makeError(r.label + " has " + std::to_string(avail) + " bytes, " +
                         std::to_string(need) + " expected");
      r.start = size - need;
    } else if (h.headerSize > 0) {
      const auto skip = static_cast<std::uint64_t>(h.headerSize);
      if (size < skip || size - skip < need)
        return makeError(r.label + " has " + std::to_string(size) + " bytes, " +
                         std::to_string(skip) + " (HeaderSize) + " + std::to_string(need) +
                         " expected");
      r.start = skip;
    } else {
      if (avail < need)
        return makeError(r.label + " has " + std::to_string(avail) + " bytes, " +
                         std::to_string(need) + " expected");
      if (avail > need)
        warnings.push_back("The " + r.label + " has " + std::to_string(avail) + " bytes, " +
                           std::to_string(need) + " expected; the last " +
                           plural(avail - need, "byte") + " are ignored.");
      r.start = base;
    }
    r.length = need;
    return r;
  }
  if (h.compressedSize) {
    const std::uint64_t c = *h.compressedSize;
    if (h.headerSize == -1) {
      if (avail < c)
        return makeError(r.label + " has " + std::to_string(avail) +
                         " bytes, fewer than the CompressedDataSize of " + std::to_string(c));
      r.start = size - c;
    } else {
      r.start = h.headerSize > 0 ? static_cast<std::uint64_t>(h.headerSize) : base;
      if (size < r.start || size - r.start < c)
        return makeError(r.label + " has " + std::to_string(size - std::min(size, r.start)) +
                         " bytes of compressed data, " + std::to_string(c) +
                         " expected (CompressedDataSize)");
    }
    r.length = c;
  } else {
    r.start = h.headerSize > 0 ? static_cast<std::uint64_t>(h.headerSize) : base;
    if (r.start > size)
      return makeError(r.label + " has " + std::to_string(size) +
                       " bytes, fewer than the HeaderSize of " + std::to_string(r.start));
    r.length = size - r.start;
  }
  if (detail::inflateBound(r.length) < need)
    return makeError("the compressed data in " + r.label + " (" + plural(r.length, "byte") +
                     ") cannot hold " + std::to_string(need) + " bytes");
  return r;
}

/// Decodes one region's samples from `raw` (positioned at the region's start).
Status decodeRegion(const Header &h, const Region &r, ByteSource &raw, float *out,
                    std::uint64_t samples, detail::ProgressCounter &progress) {
  if (!h.compressed) {
    return detail::decodeFrom(raw, samples, h.type, h.endian, out, progress,
                              [&](std::uint64_t have, std::uint64_t need) {
                                return r.label + " has " + std::to_string(have) + " bytes, " +
                                       std::to_string(need) + " expected";
                              });
  }
  detail::InflateSource inflated(raw);
  Status s = detail::decodeFrom(
      inflated, samples, h.type, h.endian, out, progress,
      [&](std::uint64_t have, std::uint64_t need) {
        return "the compressed data in " + r.label + " hold " + std::to_string(have) + " bytes, " +
               std::to_string(need) + " expected" +
               (inflated.truncated() ? " (the compressed stream is truncated)" : "");
      });
  const auto labelled = [&](const std::string &m) {
    return m.find(r.label) != std::string::npos ? m : m + " (" + r.label + ")";
  };
  if (!s)
    return makeError(s.error().message == "cancelled" ? s.error().message
                                                      : labelled(s.error().message));
  // Read to the end of the stream, where zlib verifies the checksum.
  Result<std::uint64_t> rest = detail::drain(inflated);
  if (!rest)
    return makeError(labelled(rest.error().message));
  if (inflated.truncated())
    return makeError("the compressed data in " + r.label +
                     " are truncated (the compressed stream does not end)");
  return Ok{};
}

ScalarVolume makeVolume(Header &h, const std::string &source) {
  ScalarVolume v;
  v.dims = h.dims;
  v.placement = h.placement;
  v.source = source;
  v.warnings = std::move(h.warnings);
  v.metadata = std::move(h.metadata);
  return v;
}

Result<ScalarVolume> readFileImpl(const std::string &path, const std::string &op,
                                  const ProgressSink &progress) {
  Result<std::uint64_t> size = detail::regularFileSize(path);
  if (!size)
    return makeError(op + size.error().message);
  const std::uint64_t fileSize = size.value();
  if (fileSize == 0)
    return makeError(op + "the file is empty");

  // Read the start of the file; more of it (up to kMaxHeaderBytes) only for a long header.
  std::string text;
  std::uint64_t want = kFirstHeaderRead;
  Result<RawHeader> raw = makeError("");
  while (true) {
    const bool lastTry = want >= kMaxHeaderBytes;
    Result<std::string> head =
        detail::readFileBytes(path, 0, static_cast<std::size_t>(std::min(fileSize, want)));
    if (!head)
      return makeError(op + head.error().message);
    text = std::move(head.value());
    raw = splitHeader(text, fileSize > text.size());
    if (!raw)
      return makeError(op + raw.error().message);
    if (!raw->incomplete || lastTry)
      break;
    want = std::min<std::uint64_t>(want * 8, kMaxHeaderBytes);
  }
  if (raw->incomplete)
    return makeError(op +
                     (raw->foundDataFile ? "the file list after ElementDataFile = LIST"
                                         : std::string("the header")) +
                     " is longer than " + std::to_string(kMaxHeaderBytes >> 20) + " MiB");
  Result<Header> header = interpretHeader(raw.value());
  if (!header)
    return makeError(op + header.error().message);
  Header &h = header.value();

  // Check every data source before the samples are allocated.
  std::vector<Region> regions;
  std::vector<std::string> warnings;
  if (h.kind == DataKind::Local) {
    Result<Region> r =
        planRegion(h, "attached data", path, fileSize, h.dataOffset,
                   h.count * static_cast<std::uint64_t>(sampleBytes(h.type)), warnings);
    if (!r)
      return makeError(op + r.error().message);
    regions.push_back(std::move(r.value()));
  } else {
    const fs::path folder = fs::path(path).parent_path();
    const std::uint64_t need =
        h.count / h.files.size() * static_cast<std::uint64_t>(sampleBytes(h.type));
    for (const std::string &name : h.files) {
      const fs::path p(name);
      const std::string full = (p.is_absolute() ? p : folder / p).string();
      const std::string label = "data file " + name;
      Result<std::uint64_t> s = detail::regularFileSize(full);
      if (!s)
        return makeError(op + label + ": " + s.error().message + " (" + full + ")");
      Result<Region> r = planRegion(h, label, full, s.value(), 0, need, warnings);
      if (!r)
        return makeError(op + r.error().message);
      regions.push_back(std::move(r.value()));
    }
  }
  if (warnings.size() > 3) {
    const std::size_t more = warnings.size() - 3;
    warnings.resize(3);
    warnings.push_back(std::to_string(more) + " more data files have extra bytes.");
  }
  h.warnings.insert(h.warnings.end(), warnings.begin(), warnings.end());

  ScalarVolume volume = makeVolume(h, path);
  if (Status s = detail::allocateSamples(volume.data, h.count); !s)
    return makeError(op + s.error().message);
  detail::ProgressCounter counter(progress, h.count);
  counter.start();
  const std::uint64_t perRegion = h.count / regions.size();
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const Region &r = regions[i];
    std::ifstream in(r.fullPath, std::ios::binary);
    if (!in)
      return makeError(op + "cannot open " + r.label + " (" + r.fullPath + ")");
    in.seekg(static_cast<std::streamoff>(r.start));
    if (!in)
      return makeError(op + "cannot seek in " + r.label);
    detail::FileSource src(in, r.length);
    if (Status s = decodeRegion(h, r, src, volume.data.data() + i * perRegion, perRegion, counter);
        !s)
      return makeError(op + s.error().message);
  }
  return volume;
}

Result<ScalarVolume> readMemoryImpl(std::string_view bytes, const std::string &name,
                                    const std::string &op, const ProgressSink &progress) {
  if (bytes.empty())
    return makeError(op + "the file is empty");
  Result<RawHeader> raw = splitHeader(bytes, false);
  if (!raw)
    return makeError(op + raw.error().message);
  Result<Header> header = interpretHeader(raw.value());
  if (!header)
    return makeError(op + header.error().message);
  Header &h = header.value();
  if (h.kind != DataKind::Local)
    return makeError(op + "ElementDataFile " + quote(h.dataFileValue) +
                     " names separate data files; only LOCAL data can be read from memory");
  Result<Region> r =
      planRegion(h, "attached data", "", bytes.size(), h.dataOffset,
                 h.count * static_cast<std::uint64_t>(sampleBytes(h.type)), h.warnings);
  if (!r)
    return makeError(op + r.error().message);

  ScalarVolume volume = makeVolume(h, name);
  if (Status s = detail::allocateSamples(volume.data, h.count); !s)
    return makeError(op + s.error().message);
  detail::ProgressCounter counter(progress, h.count);
  counter.start();
  detail::MemorySource src(
      bytes.substr(static_cast<std::size_t>(r->start), static_cast<std::size_t>(r->length)));
  if (Status s = decodeRegion(h, r.value(), src, volume.data.data(), h.count, counter); !s)
    return makeError(op + s.error().message);
  return volume;
}

} // namespace

Result<ScalarVolume> readMetaImage(const std::string &path, const ProgressSink &progress) {
  const std::string op = "MetaImage " + path + ": ";
  return detail::guarded(op, [&] { return readFileImpl(path, op, progress); });
}

Result<ScalarVolume> readMetaImageMemory(std::string_view bytes, const std::string &nameForMessages,
                                         const ProgressSink &progress) {
  const std::string op = "MetaImage " + nameForMessages + ": ";
  return detail::guarded(op, [&] { return readMemoryImpl(bytes, nameForMessages, op, progress); });
}

} // namespace btv
