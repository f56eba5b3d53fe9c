// The one byte source of engine/io (ByteSource.h).
#include "io/ByteSource.h"

#include <algorithm>
#include <cstring>
#include <string>

namespace btv::detail {

namespace {
constexpr std::size_t kInflateInput = std::size_t{256} << 10;
} // namespace

Result<std::size_t> MemorySource::read(unsigned char *dst, std::size_t n) {
  const std::size_t k = std::min(n, m_bytes.size() - m_pos);
  if (k > 0)
    std::memcpy(dst, m_bytes.data() + m_pos, k);
  m_pos += k;
  return k;
}

Result<std::uint64_t> MemorySource::skip(std::uint64_t n) {
  const auto k = static_cast<std::size_t>(std::min<std::uint64_t>(n, m_bytes.size() - m_pos));
  m_pos += k;
  return static_cast<std::uint64_t>(k);
}

Result<std::uint64_t> FileSource::skip(std::uint64_t n) {
  // A seek past the end succeeds: without a limit known to lie within the file, read instead,
  // so that a short file shows as a short skip.
  if (m_left == UINT64_MAX)
    return ByteSource::skip(n);
  const std::uint64_t k = std::min(n, m_left);
  if (k == 0 || !m_in)
    return std::uint64_t{0};
  m_in.seekg(static_cast<std::streamoff>(k), std::ios::cur);
  if (!m_in)
    return makeError("cannot seek in the file");
  m_left -= k;
  return k;
}

Result<std::size_t> FileSource::read(unsigned char *dst, std::size_t n) {
  const auto k = static_cast<std::size_t>(std::min<std::uint64_t>(n, m_left));
  if (k == 0 || !m_in)
    return std::size_t{0};
  m_in.read(reinterpret_cast<char *>(dst), static_cast<std::streamsize>(k));
  const auto got = static_cast<std::size_t>(m_in.gcount());
  m_left -= got;
  return got;
}

InflateSource::InflateSource(ByteSource &in) : m_in(in), m_buffer(kInflateInput) {
  m_ready = inflateInit2(&m_z, 15 + 32) == Z_OK; // zlib or gzip header, detected
}

InflateSource::~InflateSource() {
  if (m_ready)
    inflateEnd(&m_z);
}

Result<std::size_t> InflateSource::read(unsigned char *dst, std::size_t n) {
  if (!m_ready)
    return makeError("cannot start zlib decompression");
  std::size_t produced = 0;
  while (produced < n && !m_streamEnded) {
    if (m_z.avail_in == 0 && !m_inputEnded)
      if (Status s = refill(); !s)
        return s.error();
    const std::size_t want = std::min<std::size_t>(n - produced, std::size_t{1} << 30);
    m_z.next_out = dst + produced;
    m_z.avail_out = static_cast<uInt>(want);
    const int r = inflate(&m_z, Z_NO_FLUSH);
    produced += want - m_z.avail_out;
    if (r == Z_STREAM_END) {
      // Another gzip member may follow; anything else after the stream is not ours.
      Result<bool> next = memberFollows();
      if (!next)
        return next.error();
      if (!next.value())
        m_streamEnded = true;
      else if (inflateReset(&m_z) != Z_OK)
        return makeError("the compressed data cannot be restarted at the next gzip member");
    } else if (r == Z_BUF_ERROR) {
      // No progress was possible: more input is needed.
      if (m_z.avail_in != 0)
        return makeError("the compressed data are corrupt");
      if (m_inputEnded) {
        m_truncated = true;
        break;
      }
    } else if (r != Z_OK) {
      return makeError("the compressed data are corrupt (" +
                       (m_z.msg != nullptr ? std::string(m_z.msg) : std::to_string(r)) + ")");
    }
  }
  return produced;
}

Status InflateSource::refill() {
  // Unread input moves to the front; the rest of the buffer is filled from the source.
  const std::size_t kept = m_z.avail_in;
  if (kept > 0 && m_z.next_in != m_buffer.data())
    std::memmove(m_buffer.data(), m_z.next_in, kept);
  Result<std::size_t> got = m_in.read(m_buffer.data() + kept, m_buffer.size() - kept);
  if (!got)
    return got.error();
  if (got.value() == 0)
    m_inputEnded = true;
  m_z.next_in = m_buffer.data();
  m_z.avail_in = static_cast<uInt>(kept + got.value());
  return Ok{};
}

Result<bool> InflateSource::memberFollows() {
  if (m_z.avail_in < 2 && !m_inputEnded)
    if (Status s = refill(); !s)
      return s.error();
  return m_z.avail_in >= 2 && m_z.next_in[0] == 0x1f && m_z.next_in[1] == 0x8b;
}

std::uint64_t inflateBound(std::uint64_t compressed) {
  return compressed > UINT64_MAX / 1100 ? UINT64_MAX : compressed * 1100 + 64;
}

Result<std::size_t> readFully(ByteSource &src, unsigned char *dst, std::size_t n) {
  std::size_t done = 0;
  while (done < n) {
    Result<std::size_t> got = src.read(dst + done, n - done);
    if (!got)
      return got.error();
    if (got.value() == 0)
      break;
    done += got.value();
  }
  return done;
}

bool readExact(ByteSource &src, void *dst, std::size_t n) {
  if (n == 0)
    return true; // dst may be null for an empty chunk
  Result<std::size_t> got = readFully(src, static_cast<unsigned char *>(dst), n);
  return got && got.value() == n;
}

Result<std::uint64_t> ByteSource::skip(std::uint64_t n) {
  ByteSource &src = *this;
  std::vector<unsigned char> scratch(static_cast<std::size_t>(std::min<std::uint64_t>(n, 1 << 16)));
  std::uint64_t done = 0;
  while (done < n) {
    const auto k = static_cast<std::size_t>(std::min<std::uint64_t>(n - done, scratch.size()));
    Result<std::size_t> got = readFully(src, scratch.data(), k);
    if (!got)
      return got.error();
    done += got.value();
    if (got.value() < k)
      break;
  }
  return done;
}

Result<std::uint64_t> drain(ByteSource &src) {
  std::vector<unsigned char> scratch(std::size_t{1} << 16);
  std::uint64_t total = 0;
  while (true) {
    Result<std::size_t> got = src.read(scratch.data(), scratch.size());
    if (!got)
      return got.error();
    if (got.value() == 0)
      return total;
    total += got.value();
  }
}

} // namespace btv::detail
