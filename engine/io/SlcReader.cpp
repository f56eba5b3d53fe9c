#include "io/SlcReader.h"

#include "io/RawReader.h"
#include "io/ReaderSupport.h"

#include <Eigen/Core>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <new>
#include <optional>
#include <string>

namespace btv {

namespace {

constexpr std::int64_t kSlcMagic = 11111;

/// Reads the ASCII tokens and binary blocks of an SLC file, as fscanf and fread would.
class Cursor {
public:
  explicit Cursor(std::string_view bytes) : m_b(bytes) {}

  void skipSpace() {
    while (m_pos < m_b.size() && std::isspace(static_cast<unsigned char>(m_b[m_pos])))
      ++m_pos;
  }
  /// An integer ("%d"): optional sign and at most 18 digits.
  std::optional<std::int64_t> integer() {
    skipSpace();
    std::size_t p = m_pos;
    bool negative = false;
    if (p < m_b.size() && (m_b[p] == '-' || m_b[p] == '+'))
      negative = m_b[p++] == '-';
    std::int64_t v = 0;
    const std::size_t digitsStart = p;
    while (p < m_b.size() && m_b[p] >= '0' && m_b[p] <= '9') {
      if (p - digitsStart >= 18)
        return std::nullopt;
      v = v * 10 + (m_b[p] - '0');
      ++p;
    }
    if (p == digitsStart)
      return std::nullopt;
    m_pos = p;
    return negative ? -v : v;
  }
  /// A number ("%f"): the characters up to the next white space.
  std::optional<double> number() {
    skipSpace();
    std::size_t p = m_pos;
    while (p < m_b.size() && p - m_pos < 64 && !std::isspace(static_cast<unsigned char>(m_b[p])))
      ++p;
    const std::optional<double> v = detail::parseDouble(m_b.substr(m_pos, p - m_pos));
    if (v)
      m_pos = p;
    return v;
  }
  /// The literal 'X' after optional white space (" X" in a scanf format).
  bool letterX() {
    skipSpace();
    if (m_pos < m_b.size() && m_b[m_pos] == 'X') {
      ++m_pos;
      return true;
    }
    return false;
  }
  [[nodiscard]] std::size_t left() const { return m_b.size() - m_pos; }
  [[nodiscard]] const unsigned char *here() const {
    return reinterpret_cast<const unsigned char *>(m_b.data()) + m_pos;
  }
  void advance(std::size_t n) { m_pos += n; }

private:
  std::string_view m_b;
  std::size_t m_pos = 0;
};

/// Decodes one run-length slice of `n` bytes into `out` (room for `expected` samples). Returns the
/// number of samples written, or an error without the slice prefix.
Result<std::size_t> decodeRle(const unsigned char *in, std::size_t n, float *out,
                              std::size_t expected) {
  std::size_t o = 0;
  std::size_t i = 0;
  while (i < n) {
    const unsigned c = in[i++];
    const std::size_t count = c & 0x7fu;
    if (count == 0)
      break;
    if (count > expected - o)
      return makeError("decodes to more than " + std::to_string(expected) + " bytes");
    if ((c & 0x80u) != 0) {
      if (count > n - i)
        return makeError("run-length data end inside a literal run");
      for (std::size_t k = 0; k < count; ++k)
        out[o + k] = static_cast<float>(in[i + k]);
      i += count;
    } else {
      if (i >= n)
        return makeError("run-length data end inside a run");
      const auto v = static_cast<float>(in[i++]);
      std::fill(out + o, out + o + count, v);
    }
    o += count;
  }
  return o;
}

Result<ScalarVolume> readSlcImpl(std::string_view bytes, const std::string &source,
                                 const std::string &op, const ProgressSink &progress) {
  const auto fail = [&](const std::string &m) { return makeError(op + m); };
  if (bytes.empty())
    return fail("the file is empty");
  Cursor cur(bytes);
  const std::optional<std::int64_t> magic = cur.integer();
  if (!magic || *magic != kSlcMagic)
    return fail("not an SLC file (it does not start with the magic number 11111)");

  std::optional<std::int64_t> size[4];
  for (auto &s : size)
    s = cur.integer();
  if (!size[0] || !size[1] || !size[2] || !size[3])
    return fail("bad header: 'xsize ysize zsize bits' expected after the magic number");
  Eigen::Vector3i dims;
  for (int a = 0; a < 3; ++a) {
    if (*size[a] < 1 || *size[a] > std::numeric_limits<int>::max())
      return fail("bad size " + std::to_string(*size[a]) + " on axis " + std::to_string(a));
    dims[a] = static_cast<int>(*size[a]);
  }
  Result<std::uint64_t> count = checkedSampleCount(dims);
  if (!count)
    return fail(count.error().message);
  if (*size[3] != 8)
    return fail("bits per voxel is " + std::to_string(*size[3]) + "; only 8 is supported");

  Eigen::Vector3d spacing;
  for (int a = 0; a < 3; ++a) {
    const std::optional<double> s = cur.number();
    if (!s)
      return fail("bad header: three spacings expected after the sizes");
    if (!std::isfinite(*s) || *s <= 0.0)
      return fail("spacing " + std::to_string(*s) + " on axis " + std::to_string(a) +
                  " is not positive");
    spacing[a] = *s;
  }
  std::optional<std::int64_t> info[4];
  for (auto &v : info)
    v = cur.integer();
  if (!info[0] || !info[1] || !info[2] || !info[3])
    return fail("bad header: 'unit_type data_origin data_modification compression' expected");
  const std::int64_t compression = *info[3];
  if (compression != 0 && compression != 1)
    return fail("compression is " + std::to_string(compression) +
                "; 0 (none) or 1 (run-length) expected");

  const std::optional<std::int64_t> iconW = cur.integer();
  const std::optional<std::int64_t> iconH = cur.integer();
  if (!iconW || !iconH || !cur.letterX())
    return fail("bad icon header: 'width height X' expected");
  if (*iconW < 0 || *iconH < 0)
    return fail("bad icon size " + std::to_string(*iconW) + "x" + std::to_string(*iconH));
  const auto w = static_cast<std::uint64_t>(*iconW);
  const auto h = static_cast<std::uint64_t>(*iconH);
  if (w > 0 && h > cur.left() / w / 3)
    return fail("the " + std::to_string(w) + "x" + std::to_string(h) + " icon needs " +
                (h > UINT64_MAX / w / 3 ? std::string("more") : std::to_string(3 * w * h)) +
                " bytes, the file has " + std::to_string(cur.left()) + " left");
  cur.advance(static_cast<std::size_t>(3 * w * h));

  // Check, before allocating, that the rest of the file can hold the slices at all.
  const auto sliceSamples =
      static_cast<std::uint64_t>(dims[0]) * static_cast<std::uint64_t>(dims[1]);
  const auto slices = static_cast<std::uint64_t>(dims[2]);
  const std::uint64_t minimumPerSlice =
      compression == 0 ? sliceSamples : 2 + 2 * ((sliceSamples + 126) / 127);
  if (cur.left() / slices < minimumPerSlice)
    return fail("the file has " + std::to_string(cur.left()) +
                " bytes after the icon, too few for " + std::to_string(slices) +
                (compression == 0 ? " raw" : " run-length") + " slices of " +
                std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + " bytes");

  ScalarVolume v;
  if (Status s = detail::allocateSamples(v.data, count.value()); !s)
    return fail(s.error().message);
  v.dims = dims;
  v.placement.spacing = spacing;
  v.placement.assumed = true; // SLC carries no orientation
  v.source = source;

  detail::ProgressCounter counter(progress, count.value());
  counter.start();
  const auto xy = static_cast<std::size_t>(sliceSamples);
  for (std::uint64_t k = 0; k < slices; ++k) {
    if (counter.cancelled())
      return fail("cancelled");
    float *out = v.data.data() + k * sliceSamples;
    const std::string slice = "slice " + std::to_string(k) + ": ";
    if (compression == 0) {
      if (cur.left() < xy)
        return fail(slice + "the file ends after " + std::to_string(cur.left()) + " of its " +
                    std::to_string(xy) + " bytes");
      const unsigned char *in = cur.here();
      for (std::size_t i = 0; i < xy; ++i)
        out[i] = static_cast<float>(in[i]);
      cur.advance(xy);
    } else {
      const std::optional<std::int64_t> n = cur.integer();
      if (!n || !cur.letterX())
        return fail(slice + "bad slice header ('<nbytes> X' expected)");
      if (*n < 0 || static_cast<std::uint64_t>(*n) > cur.left())
        return fail(slice + "the header gives " + std::to_string(*n) +
                    " bytes of run-length data, the file has " + std::to_string(cur.left()) +
                    " left");
      const auto nBytes = static_cast<std::size_t>(*n);
      Result<std::size_t> got = decodeRle(cur.here(), nBytes, out, xy);
      if (!got)
        return fail(slice + got.error().message);
      if (got.value() != xy)
        return fail(slice + "decodes to " + std::to_string(got.value()) + " bytes, " +
                    std::to_string(xy) + " expected");
      cur.advance(nBytes);
    }
    counter.advance(sliceSamples);
  }
  return v;
}

} // namespace

Result<ScalarVolume> readSlc(const std::string &path, const ProgressSink &progress) {
  const std::string op = "SLC " + path + ": ";
  try {
    Result<std::uint64_t> size = detail::regularFileSize(path);
    if (!size)
      return makeError(op + size.error().message);
    if (size.value() > std::numeric_limits<std::size_t>::max() / 2)
      return makeError(op + "the file is too large");
    Result<std::string> bytes =
        detail::readFileBytes(path, 0, static_cast<std::size_t>(size.value()));
    if (!bytes)
      return makeError(op + bytes.error().message);
    if (bytes->size() != size.value())
      return makeError(op + "read " + std::to_string(bytes->size()) + " of " +
                       std::to_string(size.value()) + " bytes");
    return readSlcImpl(bytes.value(), path, op, progress);
  } catch (const std::bad_alloc &) {
    return makeError(op + "not enough memory");
  } catch (const std::exception &e) {
    return makeError(op + "unexpected failure (" + std::string(e.what()) + ")");
  }
}

Result<ScalarVolume> readSlcMemory(std::string_view bytes, const std::string &nameForMessages,
                                   const ProgressSink &progress) {
  const std::string op = "SLC " + nameForMessages + ": ";
  return detail::guarded(op, [&] { return readSlcImpl(bytes, nameForMessages, op, progress); });
}

} // namespace btv
