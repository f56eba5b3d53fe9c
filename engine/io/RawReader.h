#pragma once
/// @file RawReader.h
/// @brief Headerless ("raw") scalar volumes and the sample decoding shared by the volume readers.
///
/// Usage:
/// @code
///   RawDescription d;
///   d.dims = {64, 64, 93};
///   d.type = SampleType::Int16;
///   d.spacing = {3.2, 3.2, 1.5};
///   Result<ScalarVolume> r = readRaw("head.raw", d, progress);
/// @endcode

#include "core/Progress.h"
#include "core/Result.h"
#include "core/ScalarVolume.h"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace btv {

/// @brief Storage type of one sample in a file.
enum class SampleType { UInt8, Int8, UInt16, Int16, UInt32, Int32, Float32, Float64 };

/// @brief Byte order of multi-byte samples in a file.
enum class Endian { Little, Big };

/// @brief Largest number of samples a reader accepts (2^34, i.e. 64 GiB of float samples).
inline constexpr std::uint64_t kMaxVolumeSamples = std::uint64_t{1} << 34;

/// @brief Parses a canonical sample type name ("uint8", "int8", "uint16", "int16", "uint32",
/// "int32", "float32", "float64"; case-insensitive). Returns nullopt for anything else.
std::optional<SampleType> parseSampleType(std::string_view name);

/// @brief The canonical name of a sample type, as accepted by parseSampleType.
std::string_view toString(SampleType type);

/// @brief Size of one sample of the given type, in bytes.
int sampleBytes(SampleType type);

/// @brief The byte order of the machine this code runs on.
Endian hostEndian();

/// @brief Everything needed to interpret a headerless volume file.
struct RawDescription {
  Eigen::Vector3i dims = Eigen::Vector3i::Zero(); ///< samples per axis, X fastest in the file
  SampleType type = SampleType::UInt8;
  Endian endian = Endian::Little;
  Eigen::Vector3d spacing = Eigen::Vector3d::Ones(); ///< sample distance per axis, millimetres
  std::uint64_t headerSkip = 0;                      ///< bytes to skip at the start of the file
};

/// @brief Reads a headerless volume file described by `d`.
///
/// The file must hold exactly `headerSkip + nx*ny*nz*sampleBytes(type)` bytes; any other size is an
/// error that names both sizes. Reports progress and returns "cancelled" when cancelled. The
/// result's `source` is `path` and its placement carries `d.spacing` (identity direction, zero
/// origin).
Result<ScalarVolume> readRaw(const std::string &path, const RawDescription &d,
                             const ProgressSink &progress = {});

/// @brief Converts `count` samples of `type`, stored with byte order `endian` at `bytes`, to float
/// into `out` (which must have room for `count` values). `bytes` needs no particular alignment.
Status decodeSamples(const unsigned char *bytes, std::size_t count, SampleType type, Endian endian,
                     float *out);

/// @brief Checks that all dims are positive and that their product is at most kMaxVolumeSamples.
/// Returns the sample count, or an error whose message has no operation prefix (callers add it).
Result<std::uint64_t> checkedSampleCount(const Eigen::Vector3i &dims);

} // namespace btv
