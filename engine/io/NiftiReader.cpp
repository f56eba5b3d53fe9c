#include "io/NiftiReader.h"

#include "io/RawReader.h"
#include "io/ReaderSupport.h"

#include <zlib.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace btv {

namespace {

namespace fs = std::filesystem;

using detail::ByteSource;

constexpr std::size_t kNifti1HeaderBytes = 348;
constexpr std::size_t kNifti2HeaderBytes = 540;

// ---------------------------------------------------------------------------------------------
// Header

enum class Kind { Analyze, Nifti1, Nifti2 };

struct RawHeader {
  Kind kind = Kind::Nifti1;
  bool swapped = false;
  bool singleFile = false; ///< magic "n+1" / "n+2": the data follow the header in the same file
  std::size_t headerBytes = kNifti1HeaderBytes;
  std::array<std::int64_t, 8> dim{};
  int datatype = 0;
  std::array<double, 8> pixdim{};
  double voxOffset = 0.0; ///< NIfTI-1 and Analyze: a float in the file
  std::int64_t voxOffset2 = 0;
  double sclSlope = 0.0;
  double sclInter = 0.0;
  int xyztUnits = 0;
  int qformCode = 0;
  int sformCode = 0;
  double quatern[3] = {};
  double qoffset[3] = {};
  double srow[3][4] = {};
  std::string descrip;
};

/// Reads fields of a header held in `b`, swapping bytes where needed.
class FieldReader {
public:
  FieldReader(const unsigned char *b, bool swap) : m_b(b), m_swap(swap) {}

  template <typename T> T get(std::size_t offset) const {
    unsigned char tmp[sizeof(T)];
    std::memcpy(tmp, m_b + offset, sizeof(T));
    if (m_swap)
      std::reverse(tmp, tmp + sizeof(T));
    T v;
    std::memcpy(&v, tmp, sizeof(T));
    return v;
  }
  [[nodiscard]] std::string text(std::size_t offset, std::size_t n) const {
    std::string s;
    for (std::size_t i = 0; i < n && m_b[offset + i] != 0; ++i) {
      const unsigned char c = m_b[offset + i];
      s.push_back(c >= 0x20 && c < 0x7f ? static_cast<char>(c) : '?');
    }
    return std::string(detail::trim(s));
  }
  [[nodiscard]] bool magicIs(std::size_t offset, const char *m) const {
    return std::memcmp(m_b + offset, m, 3) == 0;
  }

private:
  const unsigned char *m_b;
  bool m_swap;
};

std::uint32_t swap32(std::uint32_t v) {
  return __builtin_bswap32(v);
}

/// Reads the header from the start of `src` (exactly the header's bytes).
Result<RawHeader> readHeader(ByteSource &src) {
  std::array<unsigned char, kNifti2HeaderBytes> b{};
  Result<std::size_t> got = detail::readFully(src, b.data(), 4);
  if (!got)
    return got.error();
  if (got.value() < 4)
    return makeError("the file has " + std::to_string(got.value()) +
                     " bytes, too short for a NIfTI header");
  std::uint32_t sizeofHdr = 0;
  std::memcpy(&sizeofHdr, b.data(), 4);
  RawHeader h;
  if (sizeofHdr == kNifti1HeaderBytes || swap32(sizeofHdr) == kNifti1HeaderBytes) {
    h.kind = Kind::Nifti1;
    h.swapped = sizeofHdr != kNifti1HeaderBytes;
    h.headerBytes = kNifti1HeaderBytes;
  } else if (sizeofHdr == kNifti2HeaderBytes || swap32(sizeofHdr) == kNifti2HeaderBytes) {
    h.kind = Kind::Nifti2;
    h.swapped = sizeofHdr != kNifti2HeaderBytes;
    h.headerBytes = kNifti2HeaderBytes;
  } else {
    std::int32_t v = 0;
    std::memcpy(&v, b.data(), 4);
    return makeError("not a NIfTI file (sizeof_hdr is " + std::to_string(v) +
                     ", 348 or 540 expected)");
  }
  got = detail::readFully(src, b.data() + 4, h.headerBytes - 4);
  if (!got)
    return got.error();
  if (got.value() < h.headerBytes - 4)
    return makeError("the header is truncated: " + std::to_string(4 + got.value()) + " of " +
                     std::to_string(h.headerBytes) + " bytes");

  const FieldReader f(b.data(), h.swapped);
  if (h.kind == Kind::Nifti1) {
    if (f.magicIs(344, "n+1")) {
      h.singleFile = true;
    } else if (!f.magicIs(344, "ni1")) {
      h.kind = Kind::Analyze;
    }
    for (int i = 0; i < 8; ++i)
      h.dim[i] = f.get<std::int16_t>(40 + 2 * static_cast<std::size_t>(i));
    h.datatype = f.get<std::int16_t>(70);
    for (int i = 0; i < 8; ++i)
      h.pixdim[i] = f.get<float>(76 + 4 * static_cast<std::size_t>(i));
    h.voxOffset = f.get<float>(108);
    h.sclSlope = f.get<float>(112);
    h.sclInter = f.get<float>(116);
    h.xyztUnits = f.get<std::uint8_t>(123);
    h.descrip = f.text(148, 80);
    if (h.kind == Kind::Nifti1) {
      h.qformCode = f.get<std::int16_t>(252);
      h.sformCode = f.get<std::int16_t>(254);
      for (int i = 0; i < 3; ++i) {
        h.quatern[i] = f.get<float>(256 + 4 * static_cast<std::size_t>(i));
        h.qoffset[i] = f.get<float>(268 + 4 * static_cast<std::size_t>(i));
        for (int j = 0; j < 4; ++j)
          h.srow[i][j] = f.get<float>(280 + 16 * static_cast<std::size_t>(i) +
                                      4 * static_cast<std::size_t>(j));
      }
    }
  } else {
    if (f.magicIs(4, "n+2"))
      h.singleFile = true;
    else if (!f.magicIs(4, "ni2"))
      return makeError(
          "the NIfTI-2 header has a bad magic " +
          detail::quote(std::string_view(reinterpret_cast<const char *>(b.data() + 4), 3)) +
          " ('n+2' or 'ni2' expected)");
    h.datatype = f.get<std::int16_t>(12);
    for (int i = 0; i < 8; ++i) {
      h.dim[i] = f.get<std::int64_t>(16 + 8 * static_cast<std::size_t>(i));
      h.pixdim[i] = f.get<double>(104 + 8 * static_cast<std::size_t>(i));
    }
    h.voxOffset2 = f.get<std::int64_t>(168);
    h.sclSlope = f.get<double>(176);
    h.sclInter = f.get<double>(184);
    h.descrip = f.text(240, 80);
    h.qformCode = f.get<std::int32_t>(344);
    h.sformCode = f.get<std::int32_t>(348);
    for (int i = 0; i < 3; ++i) {
      h.quatern[i] = f.get<double>(352 + 8 * static_cast<std::size_t>(i));
      h.qoffset[i] = f.get<double>(376 + 8 * static_cast<std::size_t>(i));
      for (int j = 0; j < 4; ++j)
        h.srow[i][j] =
            f.get<double>(400 + 32 * static_cast<std::size_t>(i) + 8 * static_cast<std::size_t>(j));
    }
    h.xyztUnits = f.get<std::int32_t>(500);
  }
  return h;
}

// ---------------------------------------------------------------------------------------------
// Interpretation

struct Plan {
  Eigen::Vector3i dims = Eigen::Vector3i::Ones();
  std::uint64_t count = 0;
  std::uint64_t volumes = 1;
  std::uint64_t dataBytes = 0;
  SampleType type = SampleType::UInt8;
  Endian endian = Endian::Little;
  std::uint64_t voxOffset = 0;
  bool scale = false;
  double slope = 1.0;
  double inter = 0.0;
  Placement placement;
  std::vector<std::string> warnings;
  std::map<std::string, std::string> metadata;
};

std::optional<SampleType> sampleTypeOf(int datatype) {
  switch (datatype) {
  case 2:
    return SampleType::UInt8;
  case 4:
    return SampleType::Int16;
  case 8:
    return SampleType::Int32;
  case 16:
    return SampleType::Float32;
  case 64:
    return SampleType::Float64;
  case 256:
    return SampleType::Int8;
  case 512:
    return SampleType::UInt16;
  case 768:
    return SampleType::UInt32;
  default:
    return std::nullopt;
  }
}

std::string datatypeName(int datatype) {
  switch (datatype) {
  case 0:
    return "unknown";
  case 1:
    return "binary";
  case 32:
    return "complex64";
  case 128:
    return "RGB24";
  case 1024:
    return "int64";
  case 1280:
    return "uint64";
  case 1536:
    return "float128";
  case 1792:
    return "complex128";
  case 2048:
    return "complex256";
  case 2304:
    return "RGBA32";
  default:
    return "not a NIfTI datatype";
  }
}

/// The spacing of axis `a` from pixdim: pixdim[a+1] when positive, else 1 (with a warning unless
/// the axis has a single sample, as the third axis of a 2-D image).
double pixdimSpacing(const RawHeader &h, const Eigen::Vector3i &dims, int a,
                     std::vector<std::string> &warnings) {
  const double d = h.pixdim[static_cast<std::size_t>(a) + 1];
  if (std::isfinite(d) && d > 0.0)
    return d;
  if (dims[a] > 1)
    warnings.push_back("pixdim[" + std::to_string(a + 1) + "] is " + std::to_string(d) +
                       "; a spacing of 1 is used.");
  return 1.0;
}

Status interpretOrientation(const RawHeader &h, const Eigen::Vector3i &dims, Plan &p) {
  // Spatial units: metre and micron are converted to millimetres.
  const int units = h.xyztUnits & 0x07;
  const double toMm = units == 1 ? 1000.0 : units == 3 ? 0.001 : 1.0;

  Eigen::Matrix3d m;
  Eigen::Vector3d offset;
  if (h.kind != Kind::Analyze && h.sformCode > 0) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c)
        m(r, c) = h.srow[r][c];
      offset[r] = h.srow[r][3];
    }
    if (!m.allFinite() || !offset.allFinite())
      return makeError("the sform (srow_x, srow_y, srow_z) has non-finite values");
    // A single slice may have a zero third column; any unit normal will do.
    if (dims[2] == 1 && m.col(2).norm() == 0.0 && m.col(0).cross(m.col(1)).norm() > 0.0)
      m.col(2) = m.col(0).cross(m.col(1)).normalized();
  } else if (h.kind != Kind::Analyze && h.qformCode > 0) {
    double b = h.quatern[0];
    double c = h.quatern[1];
    double d = h.quatern[2];
    for (double v : {b, c, d, h.qoffset[0], h.qoffset[1], h.qoffset[2]}) {
      if (!std::isfinite(v))
        return makeError("the qform (quatern_b/c/d, qoffset_x/y/z) has non-finite values");
    }
    // As nifti1_io: a = sqrt(1 - b^2 - c^2 - d^2), or a 180-degree rotation when that is ~0.
    double a = 1.0 - (b * b + c * c + d * d);
    if (a < 1e-7) {
      const double s = 1.0 / std::sqrt(b * b + c * c + d * d);
      b *= s;
      c *= s;
      d *= s;
      a = 0.0;
    } else {
      a = std::sqrt(a);
    }
    Eigen::Matrix3d rot;
    rot << a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c),
        2 * (b * c + a * d), a * a + c * c - b * b - d * d, 2 * (c * d - a * b),
        2 * (b * d - a * c), 2 * (c * d + a * b), a * a + d * d - c * c - b * b;
    // qfac is the sign of pixdim[0] (-1: a left-handed frame); 0 counts as 1, as in nifti1_io.
    const double qfac = h.pixdim[0] < 0.0 ? -1.0 : 1.0;
    const Eigen::Vector3d spacing(pixdimSpacing(h, dims, 0, p.warnings),
                                  pixdimSpacing(h, dims, 1, p.warnings),
                                  qfac * pixdimSpacing(h, dims, 2, p.warnings));
    m = rot * spacing.asDiagonal();
    offset = Eigen::Vector3d(h.qoffset[0], h.qoffset[1], h.qoffset[2]);
  } else {
    for (int a = 0; a < 3; ++a)
      p.placement.spacing[a] = pixdimSpacing(h, dims, a, p.warnings) * toMm;
    p.placement.direction.setIdentity();
    p.placement.origin.setZero();
    p.placement.assumed = true;
    p.warnings.push_back(
        std::string(h.kind == Kind::Analyze ? "The Analyze 7.5 header" : "The file") +
        " has no orientation (qform_code and sform_code are 0); the lattice axes are taken as "
        "the patient axes, with the spacing from pixdim and the origin at 0.");
    return Ok{};
  }
  // RAS to LPS: negate the first two rows.
  m.row(0) = -m.row(0);
  m.row(1) = -m.row(1);
  offset[0] = -offset[0];
  offset[1] = -offset[1];
  m *= toMm;
  offset *= toMm;
  if (Status s = detail::setPlacementFromColumns(m, offset, p.placement, p.warnings); !s)
    return makeError(std::string(h.sformCode > 0 ? "sform" : "qform") + ": " + s.error().message);
  return Ok{};
}

Result<Plan> interpret(const RawHeader &h) {
  Plan p;
  const std::int64_t nd = h.dim[0];
  if (nd < 2 || nd > 7)
    return makeError("dim[0] is " + std::to_string(nd) + "; 2 to 7 expected");
  for (int i = 1; i <= nd; ++i) {
    if (h.dim[static_cast<std::size_t>(i)] < 1)
      return makeError("dim[" + std::to_string(i) + "] is " +
                       std::to_string(h.dim[static_cast<std::size_t>(i)]) +
                       "; dimensions must be positive");
  }
  for (int a = 0; a < 3; ++a) {
    const std::int64_t d = a < nd ? h.dim[static_cast<std::size_t>(a) + 1] : 1;
    if (d > std::numeric_limits<int>::max())
      return makeError("dim[" + std::to_string(a + 1) + "] is " + std::to_string(d) +
                       ", too large");
    p.dims[a] = static_cast<int>(d);
  }
  Result<std::uint64_t> count = checkedSampleCount(p.dims);
  if (!count)
    return makeError(count.error().message);
  p.count = count.value();
  std::uint64_t volumes = 1;
  for (int i = 4; i <= nd; ++i) {
    const auto d = static_cast<std::uint64_t>(h.dim[static_cast<std::size_t>(i)]);
    if (volumes > (std::uint64_t{1} << 62) / d)
      return makeError("dim[4.." + std::to_string(nd) + "] give too many volumes");
    volumes *= d;
  }
  p.volumes = volumes;
  if (volumes > 1)
    p.warnings.push_back("The file holds " + std::to_string(volumes) +
                         " volumes; only the first is loaded.");

  const std::optional<SampleType> type = sampleTypeOf(h.datatype);
  if (!type)
    return makeError("datatype " + std::to_string(h.datatype) + " (" + datatypeName(h.datatype) +
                     ") is not supported (supported: uint8, int8, int16, uint16, int32, uint32, "
                     "float32, float64)");
  p.type = *type;
  p.dataBytes = p.count * static_cast<std::uint64_t>(sampleBytes(p.type));
  p.endian =
      h.swapped ? (hostEndian() == Endian::Little ? Endian::Big : Endian::Little) : hostEndian();

  if (h.kind == Kind::Nifti2) {
    if (h.voxOffset2 < 0)
      return makeError("vox_offset is " + std::to_string(h.voxOffset2) +
                       "; it must not be negative");
    p.voxOffset = static_cast<std::uint64_t>(h.voxOffset2);
  } else {
    const double v = h.voxOffset;
    if (!std::isfinite(v) || v < 0.0 || v > 9.0e15 || v != std::floor(v))
      return makeError("bad vox_offset " + std::to_string(v) +
                       " (a whole, non-negative byte offset expected)");
    p.voxOffset = static_cast<std::uint64_t>(v);
  }
  if (h.singleFile && p.voxOffset < h.headerBytes)
    return makeError("vox_offset " + std::to_string(p.voxOffset) + " lies inside the " +
                     std::to_string(h.headerBytes) + "-byte header");

  if (std::isfinite(h.sclSlope) && h.sclSlope != 0.0) {
    p.slope = h.sclSlope;
    p.inter = std::isfinite(h.sclInter) ? h.sclInter : 0.0;
    p.scale = p.slope != 1.0 || p.inter != 0.0;
  }
  if (Status s = interpretOrientation(h, p.dims, p); !s)
    return s.error();
  if (!h.descrip.empty())
    p.metadata["nifti.descrip"] = h.descrip;
  return p;
}

// ---------------------------------------------------------------------------------------------
// Data

/// An opened file with its size, read through gzip when it is compressed.
struct OpenedFile {
  std::uint64_t size = 0;
  bool compressed = false;
  std::ifstream stream;
  std::unique_ptr<detail::FileSource> file;
  std::unique_ptr<detail::InflateSource> gz; ///< over `file` when compressed

  ByteSource &source() {
    if (gz)
      return *gz;
    return *file;
  }
};

Status openFile(const std::string &path, OpenedFile &f) {
  Result<std::uint64_t> size = detail::regularFileSize(path);
  if (!size)
    return size.error();
  f.size = size.value();
  if (f.size == 0)
    return makeError("the file is empty");
  Result<std::string> magic = detail::readFileBytes(path, 0, 2);
  if (!magic)
    return magic.error();
  const std::string &m = magic.value();
  f.compressed = m.size() == 2 && static_cast<unsigned char>(m[0]) == 0x1f &&
                 static_cast<unsigned char>(m[1]) == 0x8b;
  f.stream.open(path, std::ios::binary);
  if (!f.stream)
    return makeError("cannot open the file");
  f.file = std::make_unique<detail::FileSource>(f.stream);
  if (f.compressed)
    f.gz = std::make_unique<detail::InflateSource>(*f.file);
  return Ok{};
}

/// Checks, before the samples are allocated, that a source of `size` bytes (compressed or not)
/// can hold the image data at vox_offset. `what` names the source for messages.
Status checkSize(const Plan &p, std::uint64_t size, bool compressed, const std::string &what) {
  if (compressed) {
    if (detail::inflateBound(size) < p.voxOffset + p.dataBytes)
      return makeError("the image data are truncated: " + what + " (" + std::to_string(size) +
                       " compressed bytes) cannot hold " + std::to_string(p.dataBytes) +
                       " bytes of image data after vox_offset " + std::to_string(p.voxOffset));
    return Ok{};
  }
  const std::uint64_t avail = size - std::min(size, p.voxOffset);
  if (avail < p.dataBytes)
    return makeError("the image data are truncated: " + what + " has " + std::to_string(avail) +
                     " bytes after vox_offset " + std::to_string(p.voxOffset) + ", " +
                     std::to_string(p.dataBytes) + " expected");
  return Ok{};
}

/// Reads the samples from `src`, of which `consumed` bytes have been read already.
Result<ScalarVolume> readSamples(Plan &p, ByteSource &src, std::uint64_t consumed,
                                 const std::string &what, const std::string &source,
                                 const ProgressSink &progress, bool compressed,
                                 const std::function<bool()> &streamTruncated) {
  const auto truncatedNote = [&]() {
    return streamTruncated && streamTruncated()
               ? std::string(" (the compressed stream is truncated)")
               : std::string();
  };
  if (p.voxOffset > consumed) {
    Result<std::uint64_t> skipped = src.skip(p.voxOffset - consumed);
    if (!skipped)
      return skipped.error();
    if (skipped.value() < p.voxOffset - consumed)
      return makeError("the image data are truncated: " + what + " ends after " +
                       std::to_string(consumed + skipped.value()) + " bytes, before vox_offset " +
                       std::to_string(p.voxOffset) + truncatedNote());
  }
  ScalarVolume v;
  if (Status s = detail::allocateSamples(v.data, p.count); !s)
    return s.error();
  v.dims = p.dims;
  v.placement = p.placement;
  v.source = source;
  detail::ProgressCounter counter(progress, p.count);
  counter.start();
  Status s = detail::decodeFrom(src, p.count, p.type, p.endian, v.data.data(), counter,
                                [&](std::uint64_t have, std::uint64_t need) {
                                  return "the image data are truncated: " + what + " holds " +
                                         std::to_string(have) + " bytes after vox_offset " +
                                         std::to_string(p.voxOffset) + ", " + std::to_string(need) +
                                         " expected" + truncatedNote();
                                });
  if (!s)
    return s.error();
  if (compressed && p.volumes == 1) {
    // Read to the end of the stream, where zlib verifies the checksum and the length.
    Result<std::uint64_t> rest = detail::drain(src);
    if (!rest)
      return rest.error();
    if (streamTruncated && streamTruncated())
      return makeError("the compressed data in " + what +
                       " are truncated (the compressed stream does not end)");
  }
  if (p.scale) {
    for (float &x : v.data)
      x = static_cast<float>(p.slope * static_cast<double>(x) + p.inter);
  }
  v.warnings = std::move(p.warnings);
  v.metadata = std::move(p.metadata);
  return v;
}

bool endsWithIgnoreCase(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() &&
         detail::equalsIgnoreCase(s.substr(s.size() - suffix.size()), suffix);
}

/// `path` with the extension `from` (matched ignoring case) replaced by `to`, keeping the case of
/// the original where it was upper case.
std::string replaceExtension(const std::string &path, std::string_view from, std::string_view to) {
  const std::string stem = path.substr(0, path.size() - from.size());
  const std::string_view old = std::string_view(path).substr(path.size() - from.size());
  const bool upper = old.size() > 1 && std::isupper(static_cast<unsigned char>(old[1]));
  std::string ext(to);
  if (upper) {
    for (char &c : ext)
      c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return stem + ext;
}

bool isFile(const std::string &path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

/// The header file to read for `path` (a .hdr for a given .img).
std::string headerPathFor(const std::string &path) {
  for (const auto &[img, hdr] : {std::pair{".img", ".hdr"}, std::pair{".img.gz", ".hdr.gz"}}) {
    if (endsWithIgnoreCase(path, img)) {
      const std::string h = replaceExtension(path, img, hdr);
      if (isFile(h))
        return h;
      if (std::string_view(img) == ".img.gz") {
        const std::string plain = replaceExtension(path, img, ".hdr");
        if (isFile(plain))
          return plain;
      }
      return h;
    }
  }
  return path;
}

/// The data file of a .hdr/.img pair: `path` itself when it is the .img, else the .img (or
/// .img.gz) beside the header.
std::string dataPathFor(const std::string &path, const std::string &header) {
  if (endsWithIgnoreCase(path, ".img") || endsWithIgnoreCase(path, ".img.gz"))
    return path;
  std::string stem = header;
  for (std::string_view ext : {".hdr.gz", ".hdr", ".nii.gz", ".nii"}) {
    if (endsWithIgnoreCase(header, ext)) {
      const std::string img = replaceExtension(header, ext, ".img");
      if (isFile(img) || !isFile(img + ".gz"))
        return img;
      return img + ".gz";
    }
  }
  return header + ".img";
}

Result<ScalarVolume> readFileImpl(const std::string &path, const std::string &op,
                                  const ProgressSink &progress) {
  const std::string headerPath = headerPathFor(path);
  const std::string headerLabel =
      headerPath == path ? std::string("the file") : "header file " + headerPath;
  OpenedFile header;
  if (Status s = openFile(headerPath, header); !s)
    return makeError(op + (headerPath == path ? "" : headerLabel + ": ") + s.error().message);
  Result<RawHeader> raw = readHeader(header.source());
  if (!raw)
    return makeError(op + (headerPath == path ? "" : headerLabel + ": ") + raw.error().message);
  Result<Plan> plan = interpret(raw.value());
  if (!plan)
    return makeError(op + plan.error().message);
  Plan &p = plan.value();

  if (raw->singleFile) {
    if (Status s = checkSize(p, header.size, header.compressed, headerLabel); !s)
      return makeError(op + s.error().message);
    const detail::InflateSource *gz = header.gz.get();
    Result<ScalarVolume> v =
        readSamples(p, header.source(), raw->headerBytes, headerLabel, path, progress,
                    header.compressed, [gz]() { return gz != nullptr && gz->truncated(); });
    if (!v)
      return makeError(op + v.error().message);
    return v;
  }

  const std::string dataPath = dataPathFor(path, headerPath);
  const std::string dataLabel = "data file " + fs::path(dataPath).filename().string();
  OpenedFile data;
  if (Status s = openFile(dataPath, data); !s)
    return makeError(op + dataLabel + ": " + s.error().message + " (" + dataPath +
                     "; the header says the image data are in a separate file)");
  if (Status s = checkSize(p, data.size, data.compressed, dataLabel); !s)
    return makeError(op + s.error().message);
  const detail::InflateSource *gz = data.gz.get();
  Result<ScalarVolume> v =
      readSamples(p, data.source(), 0, dataLabel, path, progress, data.compressed,
                  [gz]() { return gz != nullptr && gz->truncated(); });
  if (!v)
    return makeError(op + v.error().message);
  return v;
}

Result<ScalarVolume> readMemoryImpl(std::string_view bytes, const std::string &name,
                                    const std::string &op, const ProgressSink &progress) {
  if (bytes.empty())
    return makeError(op + "the file is empty");
  const bool compressed = bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
                          static_cast<unsigned char>(bytes[1]) == 0x8b;
  detail::MemorySource memory(bytes);
  std::optional<detail::InflateSource> inflated;
  if (compressed)
    inflated.emplace(memory);
  ByteSource &src = compressed ? static_cast<ByteSource &>(*inflated) : memory;
  Result<RawHeader> raw = readHeader(src);
  if (!raw)
    return makeError(op + raw.error().message);
  Result<Plan> plan = interpret(raw.value());
  if (!plan)
    return makeError(op + plan.error().message);
  if (!raw->singleFile)
    return makeError(op + "only single-file NIfTI images (magic 'n+1' or 'n+2') can be read from "
                          "memory; this header expects a separate .img file");
  if (Status s = checkSize(plan.value(), bytes.size(), compressed, "the file"); !s)
    return makeError(op + s.error().message);
  detail::InflateSource *inf = compressed ? &*inflated : nullptr;
  Result<ScalarVolume> v =
      readSamples(plan.value(), src, raw->headerBytes, "the file", name, progress, compressed,
                  [inf]() { return inf != nullptr && inf->truncated(); });
  if (!v)
    return makeError(op + v.error().message);
  return v;
}

} // namespace

Result<ScalarVolume> readNifti(const std::string &path, const ProgressSink &progress) {
  const std::string op = "NIfTI " + path + ": ";
  return detail::guarded(op, [&] { return readFileImpl(path, op, progress); });
}

Result<ScalarVolume> readNiftiMemory(std::string_view bytes, const std::string &nameForMessages,
                                     const ProgressSink &progress) {
  const std::string op = "NIfTI " + nameForMessages + ": ";
  return detail::guarded(op, [&] { return readMemoryImpl(bytes, nameForMessages, op, progress); });
}

} // namespace btv
