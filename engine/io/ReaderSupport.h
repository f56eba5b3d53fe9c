#pragma once
/// @file ReaderSupport.h
/// @brief Internal to the MetaImage, NIfTI and SLC readers: block-wise sample decoding with
/// progress, and small text helpers. The byte sources are in ByteSource.h.
///
/// Messages in the errors returned here carry no "<format> <path>: " prefix; the readers add it.

#include "core/Placement.h"
#include "core/Progress.h"
#include "core/Result.h"
#include "core/ScalarVolume.h"
#include "io/ByteSource.h"
#include "io/RawReader.h"

#include <zlib.h>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <fstream>
#include <functional>
#include <new>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace btv::detail {

/// @brief Progress over a whole read, advanced in samples.
class ProgressCounter {
public:
  ProgressCounter(const ProgressSink &sink, std::uint64_t total) : m_sink(sink), m_total(total) {}
  void start() const { m_sink.report(0.0); }
  void advance(std::uint64_t samples);
  [[nodiscard]] bool cancelled() const { return m_sink.cancelled(); }

private:
  const ProgressSink &m_sink;
  std::uint64_t m_total;
  std::uint64_t m_done = 0;
};

/// @brief Builds the message for data that end early: `have` bytes read, `need` expected.
using ShortReadMessage = std::function<std::string(std::uint64_t have, std::uint64_t need)>;

/// @brief Reads `count` samples of `type` (byte order `endian`) from `src` in blocks, decoding
/// them to float into `out`. Returns "cancelled" when cancelled and `shortRead(have, need)` when
/// the source ends early.
Status decodeFrom(ByteSource &src, std::uint64_t count, SampleType type, Endian endian, float *out,
                  ProgressCounter &progress, const ShortReadMessage &shortRead);

/// @brief Resizes `data` to `count` samples; returns an error instead of throwing.
Status allocateSamples(std::vector<float> &data, std::uint64_t count);

/// @brief Size of a regular file, or an error ("file not found", "not a regular file", ...).
Result<std::uint64_t> regularFileSize(const std::string &path);

/// @brief Reads up to `n` bytes of a file starting at `offset`.
Result<std::string> readFileBytes(const std::string &path, std::uint64_t offset, std::size_t n);

/// @brief Removes leading and trailing white space.
std::string_view trim(std::string_view s);

/// @brief Splits at runs of white space.
std::vector<std::string_view> splitWords(std::string_view s);

/// @brief An excerpt of input that is safe to put into a message: printable ASCII in single quotes,
/// at most 60 characters.
std::string quote(std::string_view s);

/// @brief Parses a floating-point number that is the whole of `s` (surrounding spaces and a
/// leading '+' allowed). Returns nullopt for anything else, including out-of-range values.
std::optional<double> parseDouble(std::string_view s);

/// @brief Parses a whole decimal integer; a leading '+' or '-' is allowed.
std::optional<std::int64_t> parseInt(std::string_view s);

/// @brief Case-insensitive comparison of ASCII text.
bool equalsIgnoreCase(std::string_view a, std::string_view b);

/// @brief Normalises the columns of `direction` in place. Fails for non-finite values, zero
/// columns and (nearly) degenerate matrices; adds a warning to `warnings` when the columns are not
/// orthogonal to within 1e-4.
Status normaliseDirection(Eigen::Matrix3d &direction, std::vector<std::string> &warnings);

/// @brief Normalises the columns of `m` into `placement` (spacing = column norms, direction =
/// unit columns). Fails for non-finite values, zero columns and (nearly) degenerate matrices; adds
/// a warning to `warnings` when the columns are not orthogonal to within 1e-4.
Status setPlacementFromColumns(const Eigen::Matrix3d &m, const Eigen::Vector3d &origin,
                               Placement &placement, std::vector<std::string> &warnings);

/// Runs a reader body, turning an allocation failure or any other exception into an error that
/// starts with `op` (e.g. "NIfTI head.nii: "). Readers never let exceptions escape.
template <typename F> Result<ScalarVolume> guarded(const std::string &op, F &&body) {
  try {
    return body();
  } catch (const std::bad_alloc &) {
    return makeError(op + "not enough memory");
  } catch (const std::exception &e) {
    return makeError(op + "unexpected failure (" + std::string(e.what()) + ")");
  }
}

} // namespace btv::detail
