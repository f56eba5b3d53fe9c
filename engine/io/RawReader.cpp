#include "io/RawReader.h"

#include "io/ReaderSupport.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <new>
#include <system_error>
#include <vector>

namespace btv {

namespace {

using detail::equalsIgnoreCase;

/// Unsigned integer of the same width as T, used to swap bytes.
template <std::size_t N> struct UIntOfSize;
template <> struct UIntOfSize<1> { using Type = std::uint8_t; };
template <> struct UIntOfSize<2> { using Type = std::uint16_t; };
template <> struct UIntOfSize<4> { using Type = std::uint32_t; };
template <> struct UIntOfSize<8> { using Type = std::uint64_t; };

template <typename U> U byteSwap(U v) {
  if constexpr (sizeof(U) == 1)
    return v;
  else if constexpr (sizeof(U) == 2)
    return static_cast<U>(__builtin_bswap16(v));
  else if constexpr (sizeof(U) == 4)
    return static_cast<U>(__builtin_bswap32(v));
  else
    return static_cast<U>(__builtin_bswap64(v));
}

template <typename T>
void decodeAs(const unsigned char *bytes, std::size_t count, bool swap, float *out) {
  using U = typename UIntOfSize<sizeof(T)>::Type;
  for (std::size_t i = 0; i < count; ++i) {
    U raw;
    std::memcpy(&raw, bytes + i * sizeof(T), sizeof(T));
    if (swap)
      raw = byteSwap(raw);
    T value;
    std::memcpy(&value, &raw, sizeof(T));
    out[i] = static_cast<float>(value);
  }
}

std::string dimsText(const Eigen::Vector3i &dims) {
  return std::to_string(dims[0]) + "\u00d7" + std::to_string(dims[1]) + "\u00d7" +
         std::to_string(dims[2]);
}

} // namespace

std::optional<SampleType> parseSampleType(std::string_view name) {
  static constexpr std::array<SampleType, 8> kAll = {
      SampleType::UInt8,  SampleType::Int8,  SampleType::UInt16,  SampleType::Int16,
      SampleType::UInt32, SampleType::Int32, SampleType::Float32, SampleType::Float64};
  for (SampleType t : kAll) {
    if (equalsIgnoreCase(name, toString(t)))
      return t;
  }
  return std::nullopt;
}

std::string_view toString(SampleType type) {
  switch (type) {
  case SampleType::UInt8:
    return "uint8";
  case SampleType::Int8:
    return "int8";
  case SampleType::UInt16:
    return "uint16";
  case SampleType::Int16:
    return "int16";
  case SampleType::UInt32:
    return "uint32";
  case SampleType::Int32:
    return "int32";
  case SampleType::Float32:
    return "float32";
  case SampleType::Float64:
    return "float64";
  }
  return "unknown";
}

int sampleBytes(SampleType type) {
  switch (type) {
  case SampleType::UInt8:
  case SampleType::Int8:
    return 1;
  case SampleType::UInt16:
  case SampleType::Int16:
    return 2;
  case SampleType::UInt32:
  case SampleType::Int32:
  case SampleType::Float32:
    return 4;
  case SampleType::Float64:
    return 8;
  }
  return 1;
}

Endian hostEndian() {
  return std::endian::native == std::endian::big ? Endian::Big : Endian::Little;
}

Status decodeSamples(const unsigned char *bytes, std::size_t count, SampleType type, Endian endian,
                     float *out) {
  if (count == 0)
    return Ok{};
  if (bytes == nullptr || out == nullptr)
    return makeError("decode samples: null buffer");
  const bool swap = endian != hostEndian();
  switch (type) {
  case SampleType::UInt8:
    decodeAs<std::uint8_t>(bytes, count, false, out);
    break;
  case SampleType::Int8:
    decodeAs<std::int8_t>(bytes, count, false, out);
    break;
  case SampleType::UInt16:
    decodeAs<std::uint16_t>(bytes, count, swap, out);
    break;
  case SampleType::Int16:
    decodeAs<std::int16_t>(bytes, count, swap, out);
    break;
  case SampleType::UInt32:
    decodeAs<std::uint32_t>(bytes, count, swap, out);
    break;
  case SampleType::Int32:
    decodeAs<std::int32_t>(bytes, count, swap, out);
    break;
  case SampleType::Float32:
    static_assert(sizeof(float) == 4);
    decodeAs<float>(bytes, count, swap, out);
    break;
  case SampleType::Float64:
    static_assert(sizeof(double) == 8);
    decodeAs<double>(bytes, count, swap, out);
    break;
  default:
    return makeError("decode samples: unknown sample type");
  }
  return Ok{};
}

Result<std::uint64_t> checkedSampleCount(const Eigen::Vector3i &dims) {
  if (dims[0] <= 0 || dims[1] <= 0 || dims[2] <= 0)
    return makeError("dimensions must be positive, got " + dimsText(dims));
  std::uint64_t count = 1;
  for (int a = 0; a < 3; ++a) {
    // Each factor is below 2^31 and the running product stays at most 2^34, so no overflow.
    count *= static_cast<std::uint64_t>(dims[a]);
    if (count > kMaxVolumeSamples)
      return makeError("volume of " + dimsText(dims) + " samples is too large (more than 2^34 = " +
                       std::to_string(kMaxVolumeSamples) + " samples)");
  }
  return count;
}

Result<ScalarVolume> readRaw(const std::string &path, const RawDescription &d,
                             const ProgressSink &progress) {
  const std::string op = "raw volume " + path + ": ";
  Result<std::uint64_t> countResult = checkedSampleCount(d.dims);
  if (!countResult)
    return makeError(op + countResult.error().message);
  const std::uint64_t count = countResult.value();
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(d.spacing[a]) || d.spacing[a] <= 0.0)
      return makeError(op + "spacing must be positive, got " + std::to_string(d.spacing[a]) +
                       " on axis " + std::to_string(a));
  }

  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st))
    return makeError(op + "file not found");
  if (!std::filesystem::is_regular_file(st))
    return makeError(op + "not a regular file");
  const std::uint64_t fileSize = std::filesystem::file_size(path, ec);
  if (ec)
    return makeError(op + "cannot determine the file size (" + ec.message() + ")");

  const auto bytesPerSample = static_cast<std::uint64_t>(sampleBytes(d.type));
  const std::uint64_t payload = count * bytesPerSample; // at most 2^37
  const std::string layout = dimsText(d.dims) + " " + std::string(toString(d.type)) + " after a " +
                             std::to_string(d.headerSkip) + "-byte header";
  if (d.headerSkip > UINT64_MAX - payload)
    return makeError(op + "header skip of " + std::to_string(d.headerSkip) + " bytes is too large");
  const std::uint64_t expected = d.headerSkip + payload;
  if (fileSize != expected)
    return makeError(op + "expected " + std::to_string(expected) + " bytes (" + layout +
                     "), the file has " + std::to_string(fileSize));

  std::ifstream in(path, std::ios::binary);
  if (!in)
    return makeError(op + "cannot open the file");
  if (d.headerSkip > 0) {
    in.seekg(static_cast<std::streamoff>(d.headerSkip), std::ios::beg);
    if (!in)
      return makeError(op + "cannot seek past the " + std::to_string(d.headerSkip) +
                       "-byte header");
  }

  ScalarVolume volume;
  if (Status a = detail::allocateSamples(volume.data, count); !a)
    return makeError(op + a.error().message);
  volume.dims = d.dims;
  volume.source = path;
  volume.placement.spacing = d.spacing;
  volume.placement.assumed = true; // a raw file carries no orientation

  constexpr std::uint64_t kBlockBytes = std::uint64_t{4} << 20;
  const std::uint64_t blockSamples = std::max<std::uint64_t>(1, kBlockBytes / bytesPerSample);
  std::vector<unsigned char> buffer(static_cast<std::size_t>(blockSamples * bytesPerSample));
  progress.report(0.0);
  for (std::uint64_t done = 0; done < count;) {
    if (progress.cancelled())
      return makeError(op + "cancelled");
    const std::uint64_t n = std::min(blockSamples, count - done);
    const std::uint64_t nBytes = n * bytesPerSample;
    in.read(reinterpret_cast<char *>(buffer.data()), static_cast<std::streamsize>(nBytes));
    if (static_cast<std::uint64_t>(in.gcount()) != nBytes)
      return makeError(op + "read failed after " +
                       std::to_string(d.headerSkip + done * bytesPerSample +
                                      static_cast<std::uint64_t>(in.gcount())) +
                       " of " + std::to_string(expected) + " bytes");
    Status s = decodeSamples(buffer.data(), static_cast<std::size_t>(n), d.type, d.endian,
                             volume.data.data() + done);
    if (!s)
      return makeError(op + s.error().message);
    done += n;
    progress.report(static_cast<double>(done) / static_cast<double>(count));
  }
  return volume;
}

} // namespace btv
