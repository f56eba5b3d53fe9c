#include "io/NrrdReader.h"

#include "io/ReaderSupport.h"

#include "io/NrrdHeader.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace btv {

namespace {

namespace fs = std::filesystem;

using nrrd::checkMagic;
using nrrd::DataSource;
using nrrd::Encoding;
using nrrd::Header;
using nrrd::interpretHeader;
using nrrd::parseDouble;
using nrrd::quote;
using nrrd::RawHeader;
using nrrd::splitHeader;

constexpr std::size_t kFirstHeaderRead = std::size_t{64} << 10;
constexpr std::size_t kMaxHeaderBytes = std::size_t{16} << 20;
constexpr std::size_t kBlockBytes = std::size_t{4} << 20;

std::uint64_t fileSizeOr(const std::string &path, std::uint64_t fallback) {
  std::error_code ec;
  const std::uintmax_t s = fs::file_size(path, ec);
  return ec ? fallback : static_cast<std::uint64_t>(s);
}

// ---------------------------------------------------------------------------------------------
// Byte sources

using detail::ByteSource;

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
      detail::FileSource fsrc(in);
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
    detail::FileSource compressed(in);
    detail::InflateSource gsrc(compressed);
    if (m_h.byteSkip > 0) {
      std::vector<unsigned char> scratch(64 * 1024);
      auto left = static_cast<std::uint64_t>(m_h.byteSkip);
      while (left > 0) {
        const std::size_t n =
            static_cast<std::size_t>(std::min<std::uint64_t>(left, scratch.size()));
        Result<std::size_t> got = gsrc.read(scratch.data(), n);
        if (!got)
          return fail("gzip data in " + src.label + ": " + got.error().message);
        if (got.value() < n)
          return fail("gzip data in " + src.label + " ends during the " +
                      std::to_string(m_h.byteSkip) + "-byte skip");
        left -= n;
      }
    }
    return decodeFrom(gsrc, src, firstSample, &gsrc);
  }

  Status decodeFrom(ByteSource &bytes, const DataSource &src, std::uint64_t firstSample,
                    const detail::InflateSource *gzip) {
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
        return fail(gzip != nullptr ? "gzip data in " + src.label + ": " + got.error().message
                                    : got.error().message);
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
  // Read the start of the file; more of it (up to kMaxHeaderBytes) only for a long header.
  std::string text;
  const auto readHead = [&](std::uint64_t want) {
    const auto n = static_cast<std::size_t>(std::min(fileSize, want));
    text.assign(n, '\0');
    in.clear();
    in.seekg(0);
    in.read(text.data(), static_cast<std::streamsize>(n));
    text.resize(static_cast<std::size_t>(in.gcount()));
  };
  readHead(kFirstHeaderRead);

  if (Status s = checkMagic(text); !s)
    return makeError(op + s.error().message);

  Result<RawHeader> raw = splitHeader(text, fileSize > text.size());
  while (raw && raw->incomplete && text.size() < kMaxHeaderBytes) {
    readHead(std::min<std::uint64_t>(std::uint64_t{text.size()} * 8, kMaxHeaderBytes));
    raw = splitHeader(text, fileSize > text.size());
  }
  in.close();
  if (!raw)
    return makeError(op + raw.error().message);
  if (raw->incomplete)
    return makeError(op + "the header is longer than " + std::to_string(kMaxHeaderBytes >> 20) +
                     " MiB (no blank line ends it)");
  Result<Header> header = interpretHeader(raw.value(), path);
  if (!header)
    return makeError(op + header.error().message);
  const Header &h = header.value();
  if (Status s = checkSources(h, op); !s)
    return s.error();

  ScalarVolume volume;
  const std::uint64_t count = h.samplesPerSource * h.sources.size();
  if (Status a = detail::allocateSamples(volume.data, count); !a)
    return makeError(op + a.error().message);
  volume.dims = h.dims;
  volume.placement = h.placement;
  volume.source = path;
  if (h.placement.assumed)
    volume.warnings.push_back(
        fs::path(path).filename().string() +
        " gives no patient orientation (its \"space\" field is absent or not anatomical): its "
        "axes are taken as the patient's left, posterior and superior, and the orientation "
        "letters are a guess");

  Reader reader(h, op, progress, volume);
  if (Status s = reader.readAll(); !s)
    return s.error();
  return volume;
}

} // namespace

Result<ScalarVolume> readNrrd(const std::string &path, const ProgressSink &progress) {
  const std::string op = "NRRD " + path + ": ";
  return detail::guarded(op, [&] { return readNrrdImpl(path, op, progress); });
}

} // namespace btv
