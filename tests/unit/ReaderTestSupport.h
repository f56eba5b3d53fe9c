#pragma once
/// @file ReaderTestSupport.h
/// @brief What the readers' tests share: files written and read back, values as bytes in
/// either order, gzip and zlib, mutated and random bytes for the robustness checks.

#include "io/MetaImageReader.h"
#include "io/NiftiReader.h"
#include "io/SlcReader.h"
#include "io/Synthetic.h"

#include "TestUtil.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace btv::test {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Helpers

inline void writeFile(const std::string &path, const std::string &bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::string readFile(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The bytes of `v` in the given byte order.
template <typename T> std::string bytesOf(T v, bool bigEndian) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (bigEndian)
    std::reverse(b, b + sizeof(T));
  return {reinterpret_cast<const char *>(b), sizeof(T)};
}

template <typename T> std::string bytesOf(const std::vector<T> &values, bool bigEndian) {
  std::string out;
  for (T v : values)
    out += bytesOf(v, bigEndian);
  return out;
}

template <typename T> std::vector<float> toFloats(const std::vector<T> &v) {
  return {v.begin(), v.end()};
}

inline std::vector<float> rampFloats(std::size_t n, float start, float step) {
  std::vector<float> v(n);
  for (std::size_t i = 0; i < n; ++i)
    v[i] = start + static_cast<float>(i) * step;
  return v;
}

/// A zlib stream (as MetaImage CompressedData holds).
inline std::string zlibCompress(const std::string &bytes) {
  uLongf size = compressBound(static_cast<uLong>(bytes.size()));
  std::string out(size, '\0');
  EXPECT_EQ(compress2(reinterpret_cast<Bytef *>(out.data()), &size,
                      reinterpret_cast<const Bytef *>(bytes.data()),
                      static_cast<uLong>(bytes.size()), 6),
            Z_OK);
  out.resize(size);
  return out;
}

/// Writes `bytes` as a gzip file.
inline void writeGzip(const std::string &path, const std::string &bytes) {
  gzFile f = gzopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  if (!bytes.empty()) {
    ASSERT_EQ(gzwrite(f, bytes.data(), static_cast<unsigned>(bytes.size())),
              static_cast<int>(bytes.size()));
  }
  ASSERT_EQ(gzclose(f), Z_OK);
}

/// Expects `r` to be an error whose message starts with `prefix` and contains `fragment`.
inline void expectError(const Result<ScalarVolume> &r, const std::string &prefix,
                        const std::string &fragment) {
  ASSERT_FALSE(r) << "expected an error containing '" << fragment << "'";
  const std::string &m = r.error().message;
  EXPECT_EQ(m.rfind(prefix, 0), 0u) << m;
  EXPECT_NE(m.find(fragment), std::string::npos) << m;
}

/// Expects `r` to be an error naming `prefix`, or a consistent volume (for hostile input).
inline void expectErrorOrConsistent(const Result<ScalarVolume> &r, const std::string &prefix) {
  if (r) {
    EXPECT_EQ(r->data.size(), r->sampleCount());
  } else {
    EXPECT_EQ(r.error().message.rfind(prefix, 0), 0u) << r.error().message;
  }
}

/// Random edits of `seed`: replaced, inserted and deleted bytes and inserted large numbers.
inline std::string mutate(std::string s, std::mt19937 &rng) {
  static const std::string alphabet = "0123456789 -+.=%\nXLOCALISTMET_\x01\x80\xff";
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = rng() % (s.size() + 1);
    switch (rng() % 5) {
    case 0:
      if (at < s.size())
        s[at] = alphabet[rng() % alphabet.size()];
      break;
    case 1:
      s.insert(at, 1, alphabet[rng() % alphabet.size()]);
      break;
    case 2:
      s.erase(std::min(at, s.size()), rng() % 6);
      break;
    case 3:
      if (at < s.size())
        s[at] = static_cast<char>(rng() & 0xff);
      break;
    default:
      s.insert(at, "99999999999");
      break;
    }
  }
  return s;
}

inline std::string randomBytes(std::size_t n, std::mt19937 &rng) {
  std::string s(n, '\0');
  for (char &c : s)
    c = static_cast<char>(rng() & 0xff);
  return s;
}

// ---------------------------------------------------------------------------------------------
// MetaImage

} // namespace btv::test
