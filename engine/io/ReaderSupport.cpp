#include "io/ReaderSupport.h"

#include "core/Convolve.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <new>
#include <stdexcept>
#include <system_error>

namespace btv::detail {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kBlockBytes = std::size_t{4} << 20;

} // namespace

// ---------------------------------------------------------------------------------------------
// Samples

void ProgressCounter::advance(std::uint64_t samples) {
  m_done += samples;
  m_sink.report(m_total == 0
                    ? 1.0
                    : std::min(1.0, static_cast<double>(m_done) / static_cast<double>(m_total)));
}

Status decodeFrom(ByteSource &src, std::uint64_t count, SampleType type, Endian endian, float *out,
                  ProgressCounter &progress, const ShortReadMessage &shortRead) {
  const auto bps = static_cast<std::uint64_t>(sampleBytes(type));
  const std::uint64_t blockSamples = std::max<std::uint64_t>(1, kBlockBytes / bps);
  std::vector<unsigned char> buffer(
      static_cast<std::size_t>(std::min(blockSamples, std::max<std::uint64_t>(count, 1)) * bps));
  for (std::uint64_t done = 0; done < count;) {
    if (progress.cancelled())
      return makeError("cancelled");
    const std::uint64_t n = std::min(blockSamples, count - done);
    const auto nBytes = static_cast<std::size_t>(n * bps);
    Result<std::size_t> got = readFully(src, buffer.data(), nBytes);
    if (!got)
      return got.error();
    if (got.value() < nBytes)
      return makeError(shortRead(done * bps + got.value(), count * bps));
    Status s = decodeSamples(buffer.data(), static_cast<std::size_t>(n), type, endian, out + done);
    if (!s)
      return s;
    done += n;
    progress.advance(n);
  }
  return Ok{};
}

Status allocateSamples(std::vector<float> &data, std::uint64_t count) {
  // Refuse up front what the machine cannot hold: on Linux a too-large allocation often succeeds
  // and the process is killed later, when the pages are touched.
  const std::uint64_t need = count * sizeof(float);
  if (const std::uint64_t avail = availableMemoryBytes(); avail > 0 && need > avail)
    return makeError("the volume needs " + std::to_string(need >> 20) + " MiB but only " +
                     std::to_string(avail >> 20) + " MiB of memory are available");
  try {
    data.resize(static_cast<std::size_t>(count));
  } catch (const std::bad_alloc &) {
    return makeError("not enough memory for " + std::to_string(count) + " samples");
  } catch (const std::length_error &) {
    return makeError("not enough memory for " + std::to_string(count) + " samples");
  }
  return Ok{};
}

// ---------------------------------------------------------------------------------------------
// Files

Result<std::uint64_t> regularFileSize(const std::string &path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st))
    return makeError("file not found");
  if (!fs::is_regular_file(st))
    return makeError("not a regular file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec)
    return makeError("cannot determine the file size (" + ec.message() + ")");
  return static_cast<std::uint64_t>(size);
}

Result<std::string> readFileBytes(const std::string &path, std::uint64_t offset, std::size_t n) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return makeError("cannot open the file");
  in.seekg(static_cast<std::streamoff>(offset));
  if (!in)
    return makeError("cannot seek to byte " + std::to_string(offset));
  std::string out(n, '\0');
  in.read(out.data(), static_cast<std::streamsize>(n));
  out.resize(static_cast<std::size_t>(in.gcount()));
  return out;
}

// ---------------------------------------------------------------------------------------------
// Text

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())))
    s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> splitWords(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i])))
      ++i;
    const std::size_t start = i;
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i])))
      ++i;
    if (i > start)
      out.push_back(s.substr(start, i - start));
  }
  return out;
}

std::string quote(std::string_view s) {
  std::string out = "'";
  for (std::size_t i = 0; i < s.size() && i < 60; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    out.push_back(c >= 0x20 && c < 0x7f ? static_cast<char>(c) : '?');
  }
  if (s.size() > 60)
    out += "...";
  out.push_back('\'');
  return out;
}

std::optional<double> parseDouble(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+')
    s.remove_prefix(1);
  if (s.empty())
    return std::nullopt;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size())
    return std::nullopt;
  return v;
}

std::optional<std::int64_t> parseInt(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+')
    s.remove_prefix(1);
  if (s.empty())
    return std::nullopt;
  std::int64_t v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size())
    return std::nullopt;
  return v;
}

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// Placement

Status normaliseDirection(Eigen::Matrix3d &direction, std::vector<std::string> &warnings) {
  if (!direction.allFinite())
    return makeError("the axis directions have non-finite values");
  for (int a = 0; a < 3; ++a) {
    const double norm = direction.col(a).norm();
    if (!(norm > 0.0) || !std::isfinite(norm))
      return makeError("the direction of axis " + std::to_string(a) + " is zero");
    if (norm != 1.0)
      direction.col(a) /= norm;
  }
  if (std::abs(direction.determinant()) < 1e-6)
    return makeError("the axis directions are degenerate (not independent)");
  double worst = 0.0;
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b)
      worst = std::max(worst, std::abs(direction.col(a).dot(direction.col(b))));
  if (worst > 1e-4)
    warnings.push_back("The axes are not perpendicular (sheared affine, largest cosine between "
                       "axes " +
                       std::to_string(worst) + "); the axis directions are used as given.");
  return Ok{};
}

Status setPlacementFromColumns(const Eigen::Matrix3d &m, const Eigen::Vector3d &origin,
                               Placement &placement, std::vector<std::string> &warnings) {
  if (!m.allFinite() || !origin.allFinite())
    return makeError("the orientation has non-finite values");
  Placement p;
  p.direction = m;
  for (int a = 0; a < 3; ++a)
    p.spacing[a] = m.col(a).norm();
  if (Status s = normaliseDirection(p.direction, warnings); !s)
    return s;
  p.origin = origin;
  placement = p;
  return Ok{};
}

} // namespace btv::detail
