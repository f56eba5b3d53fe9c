#pragma once
/// @file ByteSource.h
/// @brief The one byte source of engine/io: forward-only streams of bytes from memory, from a
/// file, or inflated from a zlib or gzip stream read from either. Every scan reader reads its
/// samples through them (NRRD, MetaImage, NIfTI, SLC).
///
/// Errors carry no "<format> <path>: " prefix; the readers add it.
///
/// Usage:
/// @code
///   std::ifstream in(path, std::ios::binary);
///   detail::FileSource file(in);
///   detail::InflateSource gz(file);
///   auto got = detail::readFully(gz, buffer.data(), buffer.size());
///   if (got && got.value() < buffer.size() && gz.truncated()) { /* the file ends early */ }
/// @endcode

#include "core/Result.h"

#include <zlib.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <optional>
#include <string_view>
#include <vector>

namespace btv::detail {

/// @brief A forward-only stream of bytes.
class ByteSource {
public:
  virtual ~ByteSource() = default;
  /// @brief Reads up to `n` bytes into `dst`; fewer only at the end of the data.
  virtual Result<std::size_t> read(unsigned char *dst, std::size_t n) = 0;
  /// @brief Passes over `n` bytes; returns how many there were. Reads and discards them unless
  /// the source can seek.
  virtual Result<std::uint64_t> skip(std::uint64_t n);
  /// @brief The bytes left, where the source knows them (memory, a file region).
  [[nodiscard]] virtual std::optional<std::uint64_t> remaining() const { return std::nullopt; }
};

/// @brief Bytes held in memory (not copied: `bytes` must outlive the source).
class MemorySource : public ByteSource {
public:
  explicit MemorySource(std::string_view bytes) : m_bytes(bytes) {}
  Result<std::size_t> read(unsigned char *dst, std::size_t n) override;
  Result<std::uint64_t> skip(std::uint64_t n) override;
  [[nodiscard]] std::optional<std::uint64_t> remaining() const override {
    return m_bytes.size() - m_pos;
  }

private:
  std::string_view m_bytes;
  std::size_t m_pos = 0;
};

/// @brief Bytes read from an open file stream, from its current position, at most `limit` of them.
class FileSource : public ByteSource {
public:
  explicit FileSource(std::ifstream &in, std::uint64_t limit = UINT64_MAX)
      : m_in(in), m_left(limit) {}
  Result<std::size_t> read(unsigned char *dst, std::size_t n) override;
  /// Seeks within a limit (which the caller has checked against the file's size); without one,
  /// reads and discards.
  Result<std::uint64_t> skip(std::uint64_t n) override;
  [[nodiscard]] std::optional<std::uint64_t> remaining() const override {
    if (m_left == UINT64_MAX)
      return std::nullopt;
    return m_left;
  }

private:
  std::ifstream &m_in;
  std::uint64_t m_left;
};

/// @brief Inflates a zlib or gzip stream (the header is detected) read from another source.
/// gzip members that follow one another (as `gzip` writes appended data, and as NRRD writers
/// split large data) are one stream; the data end where no further member follows.
class InflateSource : public ByteSource {
public:
  explicit InflateSource(ByteSource &in);
  ~InflateSource() override;
  InflateSource(const InflateSource &) = delete;
  InflateSource &operator=(const InflateSource &) = delete;

  Result<std::size_t> read(unsigned char *dst, std::size_t n) override;
  /// @brief True once the compressed input ran out before the end of the compressed stream.
  [[nodiscard]] bool truncated() const { return m_truncated; }

private:
  Status refill();
  Result<bool> memberFollows();

  ByteSource &m_in;
  z_stream m_z{};
  bool m_ready = false;
  bool m_inputEnded = false;
  bool m_streamEnded = false;
  bool m_truncated = false;
  std::vector<unsigned char> m_buffer;
};

/// @brief Deflate expands data at most about 1032:1; a compressed region of `compressed` bytes
/// cannot hold more than this many bytes.
std::uint64_t inflateBound(std::uint64_t compressed);

/// @brief Reads exactly `n` bytes; returns how many were available (less than `n` at the end).
Result<std::size_t> readFully(ByteSource &src, unsigned char *dst, std::size_t n);

/// @brief True when exactly `n` bytes were read into `dst`.
bool readExact(ByteSource &src, void *dst, std::size_t n);

/// @brief Reads `src` to its end, discarding the bytes; returns how many there were. Used to reach
/// the end of a compressed stream, where its checksum is verified.
Result<std::uint64_t> drain(ByteSource &src);

} // namespace btv::detail
