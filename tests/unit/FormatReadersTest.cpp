// Tests of the MetaImage, NIfTI and SLC readers and the synthetic signals.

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

namespace btv {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Helpers

void writeFile(const std::string &path, const std::string &bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string readFile(const std::string &path) {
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

std::vector<float> rampFloats(std::size_t n, float start, float step) {
  std::vector<float> v(n);
  for (std::size_t i = 0; i < n; ++i)
    v[i] = start + static_cast<float>(i) * step;
  return v;
}

/// A zlib stream (as MetaImage CompressedData holds).
std::string zlibCompress(const std::string &bytes) {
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
void writeGzip(const std::string &path, const std::string &bytes) {
  gzFile f = gzopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  if (!bytes.empty()) {
    ASSERT_EQ(gzwrite(f, bytes.data(), static_cast<unsigned>(bytes.size())),
              static_cast<int>(bytes.size()));
  }
  ASSERT_EQ(gzclose(f), Z_OK);
}

/// Expects `r` to be an error whose message starts with `prefix` and contains `fragment`.
void expectError(const Result<ScalarVolume> &r, const std::string &prefix,
                 const std::string &fragment) {
  ASSERT_FALSE(r) << "expected an error containing '" << fragment << "'";
  const std::string &m = r.error().message;
  EXPECT_EQ(m.rfind(prefix, 0), 0u) << m;
  EXPECT_NE(m.find(fragment), std::string::npos) << m;
}

/// Expects `r` to be an error naming `prefix`, or a consistent volume (for hostile input).
void expectErrorOrConsistent(const Result<ScalarVolume> &r, const std::string &prefix) {
  if (r) {
    EXPECT_EQ(r->data.size(), r->sampleCount());
  } else {
    EXPECT_EQ(r.error().message.rfind(prefix, 0), 0u) << r.error().message;
  }
}

/// Random edits of `seed`: replaced, inserted and deleted bytes and inserted large numbers.
std::string mutate(std::string s, std::mt19937 &rng) {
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

std::string randomBytes(std::size_t n, std::mt19937 &rng) {
  std::string s(n, '\0');
  for (char &c : s)
    c = static_cast<char>(rng() & 0xff);
  return s;
}

// ---------------------------------------------------------------------------------------------
// MetaImage

std::string metaPrefix(const std::string &path) {
  return "MetaImage " + path + ": ";
}

TEST(MetaImageReader, DetachedMhdAndRawUInt8) {
  test::TempDir dir;
  std::string data;
  for (int i = 0; i < 12; ++i)
    data.push_back(static_cast<char>(i * 20));
  writeFile(dir.file("small.raw"), data);
  const std::string path = dir.file("small.mhd");
  writeFile(path, "ObjectType = Image\nNDims=3\nDimSize  =  3 2 2\nElementSpacing = 0.5 0.75 2\n"
                  "ElementType = MET_UCHAR\nElementDataFile = small.raw\n");
  Result<ScalarVolume> r = readMetaImage(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(3, 2, 2));
  ASSERT_EQ(r->data.size(), 12u);
  EXPECT_EQ(r->at(0, 0, 0), 0.0f);
  EXPECT_EQ(r->at(2, 0, 0), 40.0f);
  EXPECT_EQ(r->at(0, 1, 0), 60.0f);
  EXPECT_EQ(r->at(2, 1, 1), 220.0f);
  EXPECT_EQ(r->placement.spacing, Eigen::Vector3d(0.5, 0.75, 2.0));
  EXPECT_EQ(r->placement.direction, Eigen::Matrix3d::Identity());
  EXPECT_EQ(r->placement.origin, Eigen::Vector3d::Zero());
  EXPECT_EQ(r->source, path);
  EXPECT_TRUE(r->warnings.empty());
}

TEST(MetaImageReader, AttachedMhaInt16WithOffsetAndCrlf) {
  test::TempDir dir;
  const std::vector<std::int16_t> values = {-1000, -1, 0, 1, 2, 3, 4, 32767, -32768, 7, 8, 9};
  const std::string path = dir.file("attached.mha");
  writeFile(path, "ObjectType = Image\r\nNDims = 3\r\nDimSize = 2 3 2\r\nOffset = -10.5 20 3.25\r\n"
                  "ElementSpacing = 1 1 1\r\nBinaryData = True\r\nElementByteOrderMSB = False\r\n"
                  "ElementType = MET_SHORT\r\nElementDataFile = LOCAL\r\n" +
                      bytesOf(values, false));
  Result<ScalarVolume> r = readMetaImage(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(2, 3, 2));
  EXPECT_EQ(r->data, toFloats(values));
  EXPECT_EQ(r->placement.origin, Eigen::Vector3d(-10.5, 20, 3.25));

  // The same bytes through the memory entry point.
  Result<ScalarVolume> m = readMetaImageMemory(readFile(path), "buffer.mha");
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_EQ(m->data, r->data);
  EXPECT_EQ(m->placement, r->placement);
  EXPECT_EQ(m->source, "buffer.mha");
}

template <typename T>
void checkMetaType(const test::TempDir &dir, const char *typeName, const std::vector<T> &values) {
  for (bool big : {false, true}) {
    SCOPED_TRACE(std::string(typeName) + (big ? " big endian" : " little endian"));
    const std::string path = dir.file(std::string(typeName) + (big ? "_be.mha" : "_le.mha"));
    writeFile(path, std::string("NDims = 3\nDimSize = 2 2 1\nElementType = ") + typeName +
                        "\nBinaryDataByteOrderMSB = " + (big ? "True" : "False") +
                        "\nElementDataFile = LOCAL\n" + bytesOf(values, big));
    Result<ScalarVolume> r = readMetaImage(path);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->data, toFloats(values));
  }
}

TEST(MetaImageReader, AllElementTypesInBothByteOrders) {
  test::TempDir dir;
  checkMetaType<std::uint8_t>(dir, "MET_UCHAR", {0, 1, 128, 255});
  checkMetaType<std::int8_t>(dir, "MET_CHAR", {-128, -1, 0, 127});
  checkMetaType<std::uint16_t>(dir, "MET_USHORT", {0, 1, 258, 65535});
  checkMetaType<std::int16_t>(dir, "MET_SHORT", {-32768, -2, 258, 32767});
  checkMetaType<std::uint32_t>(dir, "MET_UINT", {0, 1, 65536, 16777216});
  checkMetaType<std::int32_t>(dir, "MET_INT", {-16777216, -1, 65536, 1000000});
  checkMetaType<float>(dir, "MET_FLOAT", {-1.5f, 0.25f, 3.0e4f, 1e-3f});
  checkMetaType<double>(dir, "MET_DOUBLE", {-2.5, 0.125, 1e6, -7.0});
}

TEST(MetaImageReader, CompressedAttachedAndDetached) {
  test::TempDir dir;
  const std::vector<float> values = rampFloats(5 * 4 * 3, -3.0f, 0.5f);
  const std::string packed = zlibCompress(bytesOf(values, false));

  const std::string mha = dir.file("packed.mha");
  writeFile(mha,
            "NDims = 3\nDimSize = 5 4 3\nElementType = MET_FLOAT\nElementByteOrderMSB = False\n"
            "CompressedData = True\nCompressedDataSize = " +
                std::to_string(packed.size()) + "\nElementDataFile = LOCAL\n" + packed);
  Result<ScalarVolume> r = readMetaImage(mha);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(5, 4, 3));
  EXPECT_EQ(r->data, values);
  Result<ScalarVolume> m = readMetaImageMemory(readFile(mha), "packed.mha");
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_EQ(m->data, values);

  // Detached, without CompressedDataSize.
  writeFile(dir.file("packed.zraw"), packed);
  const std::string mhd = dir.file("packed.mhd");
  writeFile(mhd,
            "NDims = 3\nDimSize = 5 4 3\nElementType = MET_FLOAT\nElementByteOrderMSB = False\n"
            "CompressedData = True\nElementDataFile = packed.zraw\n");
  r = readMetaImage(mhd);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, values);

  // Too little compressed data, and corrupt compressed data.
  writeFile(dir.file("packed.zraw"), packed.substr(0, packed.size() / 2));
  expectError(readMetaImage(mhd), metaPrefix(mhd), "data file packed.zraw");
  std::string corrupt = packed;
  for (std::size_t i = 2; i < corrupt.size(); i += 3)
    corrupt[i] = static_cast<char>(corrupt[i] ^ 0x5a);
  writeFile(dir.file("packed.zraw"), corrupt);
  expectError(readMetaImage(mhd), metaPrefix(mhd), "packed.zraw");
  writeFile(dir.file("packed.zraw"), zlibCompress(std::string(100, 'x')));
  expectError(readMetaImage(mhd), metaPrefix(mhd),
              "the compressed data in data file packed.zraw hold 100 bytes, 240 expected");
}

TEST(MetaImageReader, TransformMatrixGivesAxisDirections) {
  test::TempDir dir;
  const std::string path = dir.file("rotated.mha");
  // Consecutive triples are the directions of the x, y and z axes; the second is not unit length.
  writeFile(path, "NDims = 3\nDimSize = 1 1 1\nTransformMatrix = 0 1 0 -2 0 0 0 0 1\n"
                  "Offset = 10 20 30\nElementSpacing = 2 3 4\nElementType = MET_UCHAR\n"
                  "ElementDataFile = LOCAL\n\x05");
  Result<ScalarVolume> r = readMetaImage(path);
  ASSERT_TRUE(r) << r.error().message;
  Eigen::Matrix3d expected;
  expected << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  EXPECT_EQ(r->placement.direction, expected);
  EXPECT_EQ(r->placement.spacing, Eigen::Vector3d(2, 3, 4));
  EXPECT_EQ(r->placement.origin, Eigen::Vector3d(10, 20, 30));
  // Sample (1,1,1): 10 + 0*2 - 1*3, 20 + 1*2, 30 + 4.
  EXPECT_EQ(r->placement.toPatient({1, 1, 1}), Eigen::Vector3d(7, 22, 34));
  EXPECT_EQ(r->at(0, 0, 0), 5.0f);

  // Aliases: Orientation for TransformMatrix, Position for Offset, ElementSize for ElementSpacing.
  writeFile(path,
            "NDims = 3\nDimSize = 1 1 1\nOrientation = 0 0 1 1 0 0 0 1 0\n"
            "Position = 1 2 3\nElementSize = 0.5 0.5 1.5\nElementType = MET_UCHAR\n"
            "Modality = MET_MOD_CT\nAnatomicalOrientation = RAI\nElementDataFile = LOCAL\n\x05");
  r = readMetaImage(path);
  ASSERT_TRUE(r) << r.error().message;
  expected << 0, 1, 0, 0, 0, 1, 1, 0, 0;
  EXPECT_EQ(r->placement.direction, expected);
  EXPECT_EQ(r->placement.origin, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(r->placement.spacing, Eigen::Vector3d(0.5, 0.5, 1.5));
  EXPECT_EQ(r->metadata["modality"], "CT");
  EXPECT_EQ(r->metadata["metaimage.Modality"], "MET_MOD_CT");
  EXPECT_EQ(r->metadata["metaimage.AnatomicalOrientation"], "RAI");

  // A sheared matrix is kept, with a warning; a degenerate one is an error.
  writeFile(path, "NDims = 3\nDimSize = 1 1 1\nTransformMatrix = 1 0 0 1 1 0 0 0 1\n"
                  "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n\x05");
  r = readMetaImage(path);
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_NE(r->warnings[0].find("sheared"), std::string::npos);
  writeFile(path, "NDims = 3\nDimSize = 1 1 1\nTransformMatrix = 1 0 0 0 0 0 0 0 1\n"
                  "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n\x05");
  expectError(readMetaImage(path), metaPrefix(path),
              "TransformMatrix: the direction of axis 1 is zero");
  writeFile(path, "NDims = 3\nDimSize = 1 1 1\nTransformMatrix = 1 0 0 2 0 0 0 0 1\n"
                  "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n\x05");
  expectError(readMetaImage(path), metaPrefix(path), "degenerate");
}

TEST(MetaImageReader, TwoDimensionalIsOneSlice) {
  test::TempDir dir;
  const std::string path = dir.file("slice.mha");
  writeFile(path, "NDims = 2\nDimSize = 3 2\nElementSpacing = 0.5 0.25\nOffset = 1 2\n"
                  "TransformMatrix = 0 1 1 0\nElementType = MET_USHORT\n"
                  "ElementByteOrderMSB = True\nElementDataFile = LOCAL\n" +
                      bytesOf(std::vector<std::uint16_t>{1, 2, 3, 4, 5, 60000}, true));
  Result<ScalarVolume> r = readMetaImage(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(3, 2, 1));
  EXPECT_EQ(r->data, (std::vector<float>{1, 2, 3, 4, 5, 60000}));
  EXPECT_EQ(r->placement.spacing, Eigen::Vector3d(0.5, 0.25, 1));
  EXPECT_EQ(r->placement.origin, Eigen::Vector3d(1, 2, 0));
  Eigen::Matrix3d expected;
  expected << 0, 1, 0, 1, 0, 0, 0, 0, 1;
  EXPECT_EQ(r->placement.direction, expected);
}

TEST(MetaImageReader, HeaderSizeSkipsOrTakesTheEnd) {
  test::TempDir dir;
  writeFile(dir.file("skip.raw"), "JUNK!" + std::string("\x0a\x0b\x0c\x0d", 4));
  const std::string path = dir.file("skip.mhd");
  writeFile(path, "NDims = 3\nDimSize = 2 2 1\nElementType = MET_UCHAR\nHeaderSize = -1\n"
                  "ElementDataFile = skip.raw\n");
  Result<ScalarVolume> r = readMetaImage(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, (std::vector<float>{10, 11, 12, 13}));
  EXPECT_TRUE(r->warnings.empty());

  writeFile(dir.file("skip.raw"), "JUNK!" + std::string("\x0a\x0b\x0c\x0d", 4) + "tail");
  writeFile(path, "NDims = 3\nDimSize = 2 2 1\nElementType = MET_UCHAR\nHeaderSize = 5\n"
                  "ElementDataFile = skip.raw\n");
  r = readMetaImage(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, (std::vector<float>{10, 11, 12, 13}));

  // Without HeaderSize, extra bytes at the end are ignored with a warning.
  writeFile(dir.file("extra.raw"), std::string("\x01\x02\x03\x04\x05\x06", 6));
  writeFile(path, "NDims = 3\nDimSize = 2 2 1\nElementType = MET_UCHAR\n"
                  "ElementDataFile = extra.raw\n");
  r = readMetaImage(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, (std::vector<float>{1, 2, 3, 4}));
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_NE(r->warnings[0].find("extra.raw has 6 bytes, 4 expected"), std::string::npos);

  writeFile(path, "NDims = 3\nDimSize = 2 2 4\nElementType = MET_UCHAR\nHeaderSize = -1\n"
                  "ElementDataFile = extra.raw\n");
  expectError(readMetaImage(path), metaPrefix(path),
              "data file extra.raw has 6 bytes, 16 expected");
}

TEST(MetaImageReader, ListAndPatternOfSliceFiles) {
  test::TempDir dir;
  fs::create_directories(dir.file("sub"));
  writeFile(dir.file("sub/a.raw"), bytesOf(std::vector<std::int16_t>{1, 2, 3, 4}, false));
  writeFile(dir.file("b.raw"), bytesOf(std::vector<std::int16_t>{5, 6, 7, 8}, false));
  writeFile(dir.file("sub/c.raw"), bytesOf(std::vector<std::int16_t>{9, 10, 11, 12}, false));
  const std::string path = dir.file("list.mhd");
  writeFile(path,
            "NDims = 3\nDimSize = 2 2 3\nElementType = MET_SHORT\nElementByteOrderMSB = False\n"
            "ElementDataFile = LIST 2D\nsub/a.raw\nb.raw\n\nsub/c.raw\n");
  Result<ScalarVolume> r = readMetaImage(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, (std::vector<float>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}));

  for (int k = 0; k < 3; ++k)
    writeFile(
        dir.file("slice" + std::string(k < 10 ? "00" : "0") + std::to_string(2 * k + 1) + ".raw"),
        std::string(4, static_cast<char>(k + 1)));
  writeFile(path, "NDims = 3\nDimSize = 2 2 3\nElementType = MET_UCHAR\n"
                  "ElementDataFile = slice%03d.raw 1 5 2\n");
  r = readMetaImage(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, (std::vector<float>{1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3}));

  // A missing slice file and a short one are named.
  fs::remove(dir.file("slice003.raw"));
  expectError(readMetaImage(path), metaPrefix(path), "data file slice003.raw: file not found");
  writeFile(dir.file("slice003.raw"), "ab");
  expectError(readMetaImage(path), metaPrefix(path),
              "data file slice003.raw has 2 bytes, 4 expected");
  writeFile(path, "NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\n"
                  "ElementDataFile = slice%03d.raw 1 5 2\n");
  expectError(readMetaImage(path), metaPrefix(path),
              "the 3 data files cannot hold the 8 samples in equal parts");
  writeFile(path, "NDims = 3\nDimSize = 2 2 3\nElementType = MET_UCHAR\nElementDataFile = LIST\n");
  expectError(readMetaImage(path), metaPrefix(path), "names no files");
}

TEST(MetaImageReader, HeaderErrorsNameTheProblem) {
  test::TempDir dir;
  const std::string path = dir.file("bad.mha");
  const std::pair<std::string, std::string> cases[] = {
      {"DimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n",
       "missing key 'NDims'"},
      {"NDims = 3\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n", "missing key 'DimSize'"},
      {"NDims = 3\nDimSize = 2 2 2\nElementDataFile = LOCAL\n", "missing key 'ElementType'"},
      {"NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\n", "missing key 'ElementDataFile'"},
      {"NDims = 3\nDimSize = 2 2 2\nElementType = MET_LONG_LONG\nElementDataFile = LOCAL\n",
       "ElementType 'MET_LONG_LONG' is not supported"},
      {"NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR_ARRAY\nElementDataFile = LOCAL\n",
       "is not supported"},
      {"NDims = 3\nDimSize = 2 2 2\nElementNumberOfChannels = 3\nElementType = MET_UCHAR\n"
       "ElementDataFile = LOCAL\n",
       "ElementNumberOfChannels is 3"},
      {"NDims = 4\nDimSize = 2 2 2 1\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n",
       "NDims is 4"},
      {"NDims = 3\nDimSize = 2 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n",
       "DimSize has 2 values, 3 expected"},
      {"NDims = 3\nDimSize = 2 0 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n",
       "bad DimSize"},
      {"NDims = 3\nDimSize = 100000 100000 100000\nElementType = MET_UCHAR\n"
       "ElementDataFile = LOCAL\n",
       "too large"},
      {"NDims = 3\nDimSize = 2 2 2\nElementSpacing = 1 0 1\nElementType = MET_UCHAR\n"
       "ElementDataFile = LOCAL\n",
       "ElementSpacing must be positive"},
      {"NDims = 3\nDimSize = 2 2 2\nOffset = 1 2 nan\nElementType = MET_UCHAR\n"
       "ElementDataFile = LOCAL\n",
       "bad number 'nan' in Offset"},
      {"NDims = 3\nDimSize = 2 2 2\nTransformMatrix = 1 0 0 0 1 0\nElementType = MET_UCHAR\n"
       "ElementDataFile = LOCAL\n",
       "TransformMatrix has 6 values, 9 expected"},
      {"NDims = 3\nDimSize = 2 2 2\nElementByteOrderMSB = maybe\nElementType = MET_UCHAR\n"
       "ElementDataFile = LOCAL\n",
       "bad ElementByteOrderMSB 'maybe'"},
      {"NDims = 3\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n",
       "key 'NDims' is given twice (lines 1 and 2)"},
      {"ObjectType = Mesh\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\n"
       "ElementDataFile = LOCAL\n",
       "ObjectType is 'Mesh'"},
      {"NDims = 3\nBinaryData = False\nDimSize = 2 2 2\nElementType = MET_UCHAR\n"
       "ElementDataFile = LOCAL\n",
       "text data"},
      {"NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nthis line has no equals sign\n"
       "ElementDataFile = LOCAL\n",
       "line 4 is not 'Key = Value'"},
      {"NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = x%d%d.raw 1 2 1\n",
       "more than one conversion"},
      {"NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = x%s.raw 1 2 1\n",
       "integer conversion"},
      {"NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = x%d.raw 1 2 0\n",
       "step is 0"},
      {"NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = x%d.raw 5 1 1\n",
       "names no files"},
      {"NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = nowhere.raw\n",
       "data file nowhere.raw: file not found"},
      {"NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nCompressedData = True\n"
       "HeaderSize = -1\nElementDataFile = LOCAL\n",
       "needs CompressedDataSize"},
  };
  for (const auto &[header, fragment] : cases) {
    SCOPED_TRACE(header);
    writeFile(path, header);
    expectError(readMetaImage(path), metaPrefix(path), fragment);
  }
}

TEST(MetaImageReader, DataSizeMismatchNamesBothSizesAndTheFile) {
  test::TempDir dir;
  writeFile(dir.file("short.raw"), std::string(10, '\0'));
  const std::string path = dir.file("short.mhd");
  writeFile(path,
            "NDims = 3\nDimSize = 2 3 1\nElementType = MET_SHORT\nElementByteOrderMSB = False\n"
            "ElementDataFile = short.raw\n");
  expectError(readMetaImage(path), metaPrefix(path),
              "data file short.raw has 10 bytes, 12 expected");

  const std::string mha = dir.file("short.mha");
  writeFile(mha,
            "NDims = 3\nDimSize = 2 3 1\nElementType = MET_SHORT\nElementByteOrderMSB = False\n"
            "ElementDataFile = LOCAL\n" +
                std::string(11, '\0'));
  expectError(readMetaImage(mha), metaPrefix(mha), "attached data has 11 bytes, 12 expected");
}

TEST(MetaImageReader, MemoryReadsOnlyAttachedData) {
  expectError(readMetaImageMemory("NDims = 3\nDimSize = 1 1 1\nElementType = MET_UCHAR\n"
                                  "ElementDataFile = head.raw\n",
                                  "mem.mhd"),
              "MetaImage mem.mhd: ", "only LOCAL data can be read from memory");
  expectError(readMetaImageMemory("NDims = 3\nDimSize = 1 1 1\nElementType = MET_UCHAR\n"
                                  "ElementDataFile = LIST\na.raw\n",
                                  "mem.mhd"),
              "MetaImage mem.mhd: ", "only LOCAL data");
  expectError(readMetaImageMemory("", "mem.mha"), "MetaImage mem.mha: ", "empty");
}

TEST(MetaImageReader, ReportsProgressAndHonoursCancel) {
  test::TempDir dir;
  const std::string path = dir.file("big.mha");
  writeFile(path, "NDims = 3\nDimSize = 1024 1024 9\nElementType = MET_UCHAR\n"
                  "ElementDataFile = LOCAL\n" +
                      std::string(std::size_t{9} << 20, '\x05'));
  auto runs = test::runWithProgressThenCancel(
      [&](const ProgressSink &s) { return readMetaImage(path, s); }, 3);
  expectError(runs.cancelled, metaPrefix(path), "cancelled");
}

TEST(MetaImageReader, TruncatedZeroLengthAndGarbageFiles) {
  test::TempDir dir;
  const std::string path = dir.file("cut.mha");
  const std::vector<float> values = rampFloats(3 * 2 * 2, 1.0f, 1.5f);
  const std::string plain = "ObjectType = Image\nNDims = 3\nDimSize = 3 2 2\n"
                            "ElementType = MET_FLOAT\nElementByteOrderMSB = False\n"
                            "ElementDataFile = LOCAL\n" +
                            bytesOf(values, false);
  const std::string packed = zlibCompress(bytesOf(values, false));
  const std::string compressed = "NDims = 3\nDimSize = 3 2 2\nElementType = MET_FLOAT\n"
                                 "ElementByteOrderMSB = False\nCompressedData = True\n"
                                 "ElementDataFile = LOCAL\n" +
                                 packed;
  for (const std::string *whole : {&plain, &compressed}) {
    for (std::size_t n = 0; n < whole->size(); ++n) {
      SCOPED_TRACE(n);
      writeFile(path, whole->substr(0, n));
      Result<ScalarVolume> r = readMetaImage(path);
      expectError(r, metaPrefix(path), "");
      Result<ScalarVolume> m = readMetaImageMemory(whole->substr(0, n), "cut.mha");
      expectError(m, "MetaImage cut.mha: ", "");
    }
  }
  writeFile(path, "");
  expectError(readMetaImage(path), metaPrefix(path), "the file is empty");
  expectError(readMetaImage(dir.file("absent.mha")), metaPrefix(dir.file("absent.mha")),
              "file not found");

  std::mt19937 rng(7);
  for (int i = 0; i < 50; ++i) {
    writeFile(path, randomBytes(1 + rng() % 3000, rng));
    expectError(readMetaImage(path), metaPrefix(path), "");
  }
  // A "header" of more than 64 KiB on one line.
  writeFile(path, std::string(std::size_t{100} << 10, 'a'));
  expectError(readMetaImage(path), metaPrefix(path), "longer than 64 KiB");
}

TEST(MetaImageReader, SurvivesMutatedHeaders) {
  const std::vector<float> values = rampFloats(2 * 2 * 2, 1.0f, 1.0f);
  const std::string seeds[] = {
      "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementSpacing = 1 2 3\nOffset = 1 2 3\n"
      "TransformMatrix = 1 0 0 0 1 0 0 0 1\nElementType = MET_FLOAT\nElementByteOrderMSB = False\n"
      "ElementDataFile = LOCAL\n" +
          bytesOf(values, false),
      "NDims = 3\nDimSize = 2 2 2\nElementType = MET_FLOAT\nCompressedData = True\n"
      "CompressedDataSize = " +
          std::to_string(zlibCompress(bytesOf(values, false)).size()) +
          "\nHeaderSize = -1\nElementDataFile = LOCAL\n" + zlibCompress(bytesOf(values, false)),
      "NDims = 2\nDimSize = 4 2\nElementType = MET_UCHAR\nHeaderSize = 3\n"
      "ElementDataFile = LOCAL\n12345678",
  };
  std::mt19937 rng(12345);
  int ok = 0;
  for (int iter = 0; iter < 4000; ++iter) {
    const std::string s = mutate(seeds[static_cast<std::size_t>(iter) % std::size(seeds)], rng);
    Result<ScalarVolume> r = readMetaImageMemory(s, "fuzz.mha");
    expectErrorOrConsistent(r, "MetaImage fuzz.mha: ");
    ok += r ? 1 : 0;
  }
  EXPECT_GT(ok, 0);
}

TEST(MetaImageReader, SharedDataVtkHeadMRVolume) {
  const std::string path = test::sharedDataDir() + "/vtk-HeadMRVolume/HeadMRVolume.mhd";
  if (!fs::exists(path))
    GTEST_SKIP() << "shared data not found at " << test::sharedDataDir();
  Result<ScalarVolume> r = readMetaImage(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(48, 62, 42));
  EXPECT_EQ(r->placement.spacing, Eigen::Vector3d(4, 4, 4));
  EXPECT_EQ(r->placement.direction, Eigen::Matrix3d::Identity());
  const auto [lo, hi] = std::minmax_element(r->data.begin(), r->data.end());
  EXPECT_EQ(*lo, 0.0f);
  EXPECT_EQ(*hi, 255.0f);
  EXPECT_EQ(std::accumulate(r->data.begin(), r->data.end(), 0.0), 3058332.0);
  EXPECT_EQ(r->at(24, 31, 21), 79.0f);
  EXPECT_TRUE(r->warnings.empty());
}

// ---------------------------------------------------------------------------------------------
// NIfTI

std::string niftiPrefix(const std::string &path) {
  return "NIfTI " + path + ": ";
}

/// The fields of a NIfTI header that the tests set.
struct NiftiSpec {
  int version = 1;
  bool bigEndian = false;
  std::array<std::int64_t, 8> dim = {3, 2, 2, 2, 1, 1, 1, 1};
  int datatype = 2;
  int bitpix = 8;
  std::array<double, 8> pixdim = {1, 1, 1, 1, 1, 1, 1, 1};
  double voxOffset = 352; ///< 544 is used for NIfTI-2 when this is 352
  double sclSlope = 0;
  double sclInter = 0;
  int xyztUnits = 2; // millimetres
  int qformCode = 0;
  int sformCode = 0;
  std::array<double, 3> quatern = {0, 0, 0};
  std::array<double, 3> qoffset = {0, 0, 0};
  std::array<std::array<double, 4>, 3> srow = {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}};
  std::string descrip;
  std::string magic = "n+1"; ///< "" for Analyze 7.5
};

class HeaderWriter {
public:
  HeaderWriter(std::size_t size, bool big) : m_b(size, '\0'), m_big(big) {}
  template <typename T> void put(std::size_t offset, T v) {
    const std::string b = bytesOf(v, m_big);
    std::memcpy(m_b.data() + offset, b.data(), b.size());
  }
  void text(std::size_t offset, const std::string &s) {
    std::memcpy(m_b.data() + offset, s.data(), s.size());
  }
  [[nodiscard]] const std::string &bytes() const { return m_b; }

private:
  std::string m_b;
  bool m_big;
};

/// The header, padded with zeros up to vox_offset when `pad`.
std::string niftiHeader(const NiftiSpec &s, bool pad = true) {
  if (s.version == 2) {
    HeaderWriter w(540, s.bigEndian);
    w.put<std::int32_t>(0, 540);
    w.text(4, std::string(s.magic == "n+1"   ? "n+2"
                          : s.magic == "ni1" ? "ni2"
                                             : s.magic) +
                  std::string("\0\r\n\032\n", 5));
    w.put<std::int16_t>(12, static_cast<std::int16_t>(s.datatype));
    w.put<std::int16_t>(14, static_cast<std::int16_t>(s.bitpix));
    for (std::size_t i = 0; i < 8; ++i) {
      w.put<std::int64_t>(16 + 8 * i, s.dim[i]);
      w.put<double>(104 + 8 * i, s.pixdim[i]);
    }
    const double vox = s.voxOffset == 352 ? 544 : s.voxOffset;
    w.put<std::int64_t>(168, static_cast<std::int64_t>(vox));
    w.put<double>(176, s.sclSlope);
    w.put<double>(184, s.sclInter);
    w.text(240, s.descrip);
    w.put<std::int32_t>(344, s.qformCode);
    w.put<std::int32_t>(348, s.sformCode);
    for (std::size_t i = 0; i < 3; ++i) {
      w.put<double>(352 + 8 * i, s.quatern[i]);
      w.put<double>(376 + 8 * i, s.qoffset[i]);
      for (std::size_t j = 0; j < 4; ++j)
        w.put<double>(400 + 32 * i + 8 * j, s.srow[i][j]);
    }
    w.put<std::int32_t>(500, s.xyztUnits);
    std::string out = w.bytes();
    if (pad && vox > 540)
      out.resize(static_cast<std::size_t>(vox), '\0');
    return out;
  }
  HeaderWriter w(348, s.bigEndian);
  w.put<std::int32_t>(0, 348);
  for (std::size_t i = 0; i < 8; ++i) {
    w.put<std::int16_t>(40 + 2 * i, static_cast<std::int16_t>(s.dim[i]));
    w.put<float>(76 + 4 * i, static_cast<float>(s.pixdim[i]));
  }
  w.put<std::int16_t>(70, static_cast<std::int16_t>(s.datatype));
  w.put<std::int16_t>(72, static_cast<std::int16_t>(s.bitpix));
  w.put<float>(108, static_cast<float>(s.voxOffset));
  w.put<float>(112, static_cast<float>(s.sclSlope));
  w.put<float>(116, static_cast<float>(s.sclInter));
  w.put<std::uint8_t>(123, static_cast<std::uint8_t>(s.xyztUnits));
  w.text(148, s.descrip);
  if (!s.magic.empty()) {
    w.put<std::int16_t>(252, static_cast<std::int16_t>(s.qformCode));
    w.put<std::int16_t>(254, static_cast<std::int16_t>(s.sformCode));
    for (std::size_t i = 0; i < 3; ++i) {
      w.put<float>(256 + 4 * i, static_cast<float>(s.quatern[i]));
      w.put<float>(268 + 4 * i, static_cast<float>(s.qoffset[i]));
      for (std::size_t j = 0; j < 4; ++j)
        w.put<float>(280 + 16 * i + 4 * j, static_cast<float>(s.srow[i][j]));
    }
    w.text(344, s.magic);
  }
  std::string out = w.bytes();
  if (pad && s.voxOffset > 348)
    out.resize(static_cast<std::size_t>(s.voxOffset), '\0');
  return out;
}

TEST(NiftiReader, SformRasIsConvertedToLps) {
  // Worked example: the MNI 2 mm template affine. RAS world = srow * (i, j, k, 1):
  //   x = -2 i + 90, y = 2 j - 126, z = 2 k - 72.
  // LPS negates x and y: L = 2 i - 90, P = -2 j + 126, S = 2 k - 72. So in LPS the x axis points
  // along +L (direction (1,0,0)), the y axis along -P (direction (0,-1,0)), the z axis along +S;
  // the spacing is 2 on every axis and the origin (sample 0,0,0) is (-90, 126, -72). The voxel
  // (45, 63, 36) is at world (0, 0, 0) in both spaces.
  test::TempDir dir;
  NiftiSpec s;
  s.dim = {3, 2, 3, 4, 1, 1, 1, 1};
  s.sformCode = 4;
  s.srow = {{{-2, 0, 0, 90}, {0, 2, 0, -126}, {0, 0, 2, -72}}};
  s.descrip = "MNI-like affine";
  std::string data;
  for (int i = 0; i < 24; ++i)
    data.push_back(static_cast<char>(i));
  const std::string path = dir.file("mni.nii");
  writeFile(path, niftiHeader(s) + data);
  Result<ScalarVolume> r = readNifti(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(2, 3, 4));
  EXPECT_EQ(r->at(1, 2, 3), 23.0f);
  EXPECT_EQ(r->placement.spacing, Eigen::Vector3d(2, 2, 2));
  EXPECT_EQ(r->placement.direction, Eigen::Vector3d(1, -1, 1).asDiagonal().toDenseMatrix());
  EXPECT_EQ(r->placement.origin, Eigen::Vector3d(-90, 126, -72));
  EXPECT_EQ(r->placement.toPatient({45, 63, 36}), Eigen::Vector3d::Zero());
  EXPECT_EQ(r->metadata["nifti.descrip"], "MNI-like affine");
  EXPECT_TRUE(r->warnings.empty());
  EXPECT_EQ(r->source, path);
}

TEST(NiftiReader, QformWithQfacMinusOne) {
  test::TempDir dir;
  // Quaternion (b,c,d) = (1,0,0): a 180-degree rotation about x, R = diag(1,-1,-1). With
  // pixdim = (-1, 2, 3, 4) (qfac = -1) the RAS affine is R * diag(2, 3, -4) = diag(2, -3, 4);
  // in LPS diag(-2, 3, 4): spacing (2,3,4), direction diag(-1, 1, 1). The qoffset (10, 20, 30)
  // becomes the LPS origin (-10, -20, 30).
  NiftiSpec s;
  s.qformCode = 1;
  s.quatern = {1, 0, 0};
  s.qoffset = {10, 20, 30};
  s.pixdim = {-1, 2, 3, 4, 1, 1, 1, 1};
  const std::string path = dir.file("qform.nii");
  writeFile(path, niftiHeader(s) + std::string(8, '\x03'));
  Result<ScalarVolume> r = readNifti(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->placement.spacing, Eigen::Vector3d(2, 3, 4));
  EXPECT_EQ(r->placement.direction, Eigen::Vector3d(-1, 1, 1).asDiagonal().toDenseMatrix());
  EXPECT_EQ(r->placement.origin, Eigen::Vector3d(-10, -20, 30));

  // A 90-degree rotation about z: (b,c,d) = (0, 0, sqrt(1/2)), R maps x to y and y to -x. With
  // qfac = 1 and pixdim (1.5, 2.5, 3.5) the RAS columns are (0,1.5,0), (-2.5,0,0), (0,0,3.5); in
  // LPS (0,-1.5,0), (2.5,0,0), (0,0,3.5).
  s.quatern = {0, 0, std::sqrt(0.5)};
  s.pixdim = {1, 1.5, 2.5, 3.5, 1, 1, 1, 1};
  writeFile(path, niftiHeader(s) + std::string(8, '\x03'));
  r = readNifti(path);
  ASSERT_TRUE(r) << r.error().message;
  Eigen::Matrix3d expected;
  expected << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  EXPECT_TRUE(r->placement.direction.isApprox(expected, 1e-6)) << r->placement.direction;
  EXPECT_TRUE(r->placement.spacing.isApprox(Eigen::Vector3d(1.5, 2.5, 3.5), 1e-6));
  EXPECT_EQ(r->placement.origin, Eigen::Vector3d(-10, -20, 30));
  EXPECT_TRUE(r->warnings.empty());
}

TEST(NiftiReader, SformTakesPrecedenceOverQform) {
  test::TempDir dir;
  NiftiSpec s;
  s.qformCode = 1;
  s.quatern = {1, 0, 0};
  s.qoffset = {5, 5, 5};
  s.sformCode = 2;
  s.srow = {{{0, 0, 3, 1}, {0, -2, 0, 2}, {1.5, 0, 0, 3}}};
  const std::string path = dir.file("both.nii");
  writeFile(path, niftiHeader(s) + std::string(8, '\0'));
  Result<ScalarVolume> r = readNifti(path);
  ASSERT_TRUE(r) << r.error().message;
  // LPS columns: (0, 0, 1.5), (0, 2, 0), (-3, 0, 0).
  Eigen::Matrix3d expected;
  expected << 0, 0, -1, 0, 1, 0, 1, 0, 0;
  EXPECT_EQ(r->placement.direction, expected);
  EXPECT_EQ(r->placement.spacing, Eigen::Vector3d(1.5, 2, 3));
  EXPECT_EQ(r->placement.origin, Eigen::Vector3d(-1, -2, 3));
}

TEST(NiftiReader, SclSlopeAndIntercept) {
  test::TempDir dir;
  const std::vector<std::int16_t> values = {-4, -1, 0, 1, 2, 100, 1000, 32767};
  NiftiSpec s;
  s.datatype = 4;
  s.bitpix = 16;
  s.sclSlope = 2.5;
  s.sclInter = -10;
  const std::string path = dir.file("scaled.nii");
  writeFile(path, niftiHeader(s) + bytesOf(values, false));
  Result<ScalarVolume> r = readNifti(path);
  ASSERT_TRUE(r) << r.error().message;
  std::vector<float> expected;
  for (std::int16_t v : values)
    expected.push_back(static_cast<float>(2.5 * v - 10.0));
  EXPECT_EQ(r->data, expected);

  // A zero or non-finite slope means no scaling.
  for (double slope : {0.0, std::nan("")}) {
    s.sclSlope = slope;
    writeFile(path, niftiHeader(s) + bytesOf(values, false));
    r = readNifti(path);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->data, toFloats(values));
  }
}

TEST(NiftiReader, GzipCompressedFileAndMemory) {
  test::TempDir dir;
  const std::vector<float> values = rampFloats(4 * 3 * 2, -5.0f, 0.75f);
  NiftiSpec s;
  s.dim = {3, 4, 3, 2, 1, 1, 1, 1};
  s.datatype = 16;
  s.bitpix = 32;
  s.sformCode = 1;
  s.srow = {{{-1, 0, 0, 0}, {0, -1, 0, 0}, {0, 0, 1, 0}}};
  const std::string bytes = niftiHeader(s) + bytesOf(values, false);
  const std::string path = dir.file("img.nii.gz");
  writeGzip(path, bytes);
  Result<ScalarVolume> r = readNifti(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(4, 3, 2));
  EXPECT_EQ(r->data, values);
  EXPECT_EQ(r->placement.direction, Eigen::Matrix3d::Identity());

  Result<ScalarVolume> m = readNiftiMemory(readFile(path), "img.nii.gz");
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_EQ(m->data, values);
  m = readNiftiMemory(bytes, "img.nii");
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_EQ(m->data, values);

  // Truncated compressed data: the message names the byte counts.
  writeGzip(path, bytes.substr(0, bytes.size() - 10));
  expectError(readNifti(path), niftiPrefix(path),
              "holds 86 bytes after vox_offset 352, 96 expected");
  const std::string gz = readFile(path);
  writeFile(path, gz.substr(0, gz.size() * 2 / 3));
  expectError(readNifti(path), niftiPrefix(path), "");
}

TEST(NiftiReader, SwappedByteOrder) {
  test::TempDir dir;
  const std::vector<float> values = {-1.5f, 0.25f, 3.0e4f, 7.125f, -0.0f, 1e-3f, 42.0f, 9.5f};
  NiftiSpec s;
  s.bigEndian = true;
  s.datatype = 16;
  s.bitpix = 32;
  s.qformCode = 1;
  s.quatern = {0, 1, 0}; // 180 degrees about y: R = diag(-1, 1, -1)
  s.pixdim = {1, 0.5, 0.5, 2, 1, 1, 1, 1};
  s.descrip = "big endian";
  const std::string path = dir.file("be.nii");
  writeFile(path, niftiHeader(s) + bytesOf(values, true));
  Result<ScalarVolume> r = readNifti(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, values);
  EXPECT_EQ(r->placement.spacing, Eigen::Vector3d(0.5, 0.5, 2));
  // RAS diag(-0.5, 0.5, -2) is LPS diag(0.5, -0.5, -2).
  EXPECT_EQ(r->placement.direction, Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix());
  EXPECT_EQ(r->metadata["nifti.descrip"], "big endian");

  const std::vector<std::uint16_t> u16 = {1, 258, 65535, 4660, 0, 7, 8, 9};
  s.datatype = 512;
  s.bitpix = 16;
  writeFile(path, niftiHeader(s) + bytesOf(u16, true));
  r = readNifti(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, toFloats(u16));
}

TEST(NiftiReader, AllDatatypes) {
  test::TempDir dir;
  const std::string path = dir.file("types.nii");
  const auto check = [&](int datatype, int bitpix, const std::string &data,
                         const std::vector<float> &expected) {
    SCOPED_TRACE(datatype);
    NiftiSpec s;
    s.dim = {2, 2, 2, 1, 1, 1, 1, 1};
    s.datatype = datatype;
    s.bitpix = bitpix;
    writeFile(path, niftiHeader(s) + data);
    Result<ScalarVolume> r = readNifti(path);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->dims, Eigen::Vector3i(2, 2, 1));
    EXPECT_EQ(r->data, expected);
  };
  check(2, 8, bytesOf(std::vector<std::uint8_t>{0, 1, 200, 255}, false), {0, 1, 200, 255});
  check(256, 8, bytesOf(std::vector<std::int8_t>{-128, -1, 0, 127}, false), {-128, -1, 0, 127});
  check(4, 16, bytesOf(std::vector<std::int16_t>{-32768, -1, 0, 32767}, false),
        {-32768, -1, 0, 32767});
  check(512, 16, bytesOf(std::vector<std::uint16_t>{0, 1, 2, 65535}, false), {0, 1, 2, 65535});
  check(8, 32, bytesOf(std::vector<std::int32_t>{-100000, -1, 0, 100000}, false),
        {-100000, -1, 0, 100000});
  check(768, 32, bytesOf(std::vector<std::uint32_t>{0, 1, 2, 16777216}, false),
        {0, 1, 2, 16777216});
  check(16, 32, bytesOf(std::vector<float>{-1.5f, 0, 2.25f, 1e6f}, false), {-1.5f, 0, 2.25f, 1e6f});
  check(64, 64, bytesOf(std::vector<double>{-1.5, 0, 2.25, 1e6}, false), {-1.5f, 0, 2.25f, 1e6f});

  for (const auto &[code, name] : {std::pair{128, "RGB24"}, std::pair{32, "complex64"},
                                   std::pair{1024, "int64"}, std::pair{1, "binary"}}) {
    NiftiSpec s;
    s.datatype = code;
    writeFile(path, niftiHeader(s) + std::string(64, '\0'));
    expectError(readNifti(path), niftiPrefix(path),
                "datatype " + std::to_string(code) + " (" + name + ") is not supported");
  }
}

TEST(NiftiReader, FourDimensionalLoadsTheFirstVolume) {
  test::TempDir dir;
  NiftiSpec s;
  s.dim = {4, 2, 2, 1, 3, 1, 1, 1};
  std::string data;
  for (int i = 0; i < 12; ++i)
    data.push_back(static_cast<char>(10 + i));
  const std::string path = dir.file("4d.nii");
  writeFile(path, niftiHeader(s) + data);
  Result<ScalarVolume> r = readNifti(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(2, 2, 1));
  EXPECT_EQ(r->data, (std::vector<float>{10, 11, 12, 13}));
  ASSERT_EQ(r->warnings.size(), 2u); // the 4-D warning and the missing orientation
  EXPECT_NE(r->warnings[0].find("3 volumes; only the first is loaded"), std::string::npos);

  s.dim = {5, 2, 2, 1, 1, 2, 1, 1};
  writeFile(path, niftiHeader(s) + data);
  r = readNifti(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_NE(r->warnings[0].find("2 volumes"), std::string::npos);
}

TEST(NiftiReader, TwoDimensionalIsOneSlice) {
  test::TempDir dir;
  NiftiSpec s;
  s.dim = {2, 3, 2, 0, 0, 0, 0, 0};
  s.pixdim = {1, 0.5, 0.25, 0, 0, 0, 0, 0};
  s.qformCode = 1;
  const std::string path = dir.file("slice.nii");
  writeFile(path, niftiHeader(s) + "abcdef");
  Result<ScalarVolume> r = readNifti(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(3, 2, 1));
  EXPECT_EQ(r->at(2, 1, 0), static_cast<float>('f'));
  EXPECT_EQ(r->placement.spacing, Eigen::Vector3d(0.5, 0.25, 1));
  EXPECT_TRUE(r->warnings.empty()) << r->warnings[0];

  // An sform whose third column is zero gets a unit normal for the single slice.
  s.sformCode = 1;
  s.srow = {{{0.5, 0, 0, 0}, {0, 0.25, 0, 0}, {0, 0, 0, 0}}};
  writeFile(path, niftiHeader(s) + "abcdef");
  r = readNifti(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->placement.spacing, Eigen::Vector3d(0.5, 0.25, 1));
  EXPECT_EQ(r->placement.direction, Eigen::Vector3d(-1, -1, 1).asDiagonal().toDenseMatrix());
}

TEST(NiftiReader, Nifti2InBothByteOrders) {
  test::TempDir dir;
  const std::vector<std::int32_t> values = {-7, 0, 7, 1 << 20, -(1 << 20), 3, 2, 1};
  for (bool big : {false, true}) {
    SCOPED_TRACE(big);
    NiftiSpec s;
    s.version = 2;
    s.bigEndian = big;
    s.dim = {3, 2, 2, 2, 1, 1, 1, 1};
    s.datatype = 8;
    s.bitpix = 32;
    s.sformCode = 1;
    s.srow = {{{0.1, 0, 0, -5.5}, {0, 0.2, 0, 6.25}, {0, 0, 0.3, 7}}};
    s.descrip = "nifti-2";
    const std::string path = dir.file(big ? "v2be.nii" : "v2le.nii");
    writeFile(path, niftiHeader(s) + bytesOf(values, big));
    Result<ScalarVolume> r = readNifti(path);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->dims, Eigen::Vector3i(2, 2, 2));
    EXPECT_EQ(r->data, toFloats(values));
    EXPECT_EQ(r->placement.spacing, Eigen::Vector3d(0.1, 0.2, 0.3));
    EXPECT_EQ(r->placement.direction, Eigen::Vector3d(-1, -1, 1).asDiagonal().toDenseMatrix());
    EXPECT_EQ(r->placement.origin, Eigen::Vector3d(5.5, -6.25, 7));
    EXPECT_EQ(r->metadata["nifti.descrip"], "nifti-2");
    Result<ScalarVolume> m = readNiftiMemory(readFile(path), "v2.nii");
    ASSERT_TRUE(m) << m.error().message;
    EXPECT_EQ(m->data, r->data);
  }
}

TEST(NiftiReader, HdrImgPairsAndAnalyze) {
  test::TempDir dir;
  NiftiSpec s;
  s.magic = "ni1";
  s.voxOffset = 0;
  s.qformCode = 1;
  s.qoffset = {1, 2, 3};
  const std::string data = "\x01\x02\x03\x04\x05\x06\x07\x08";
  writeFile(dir.file("pair.hdr"), niftiHeader(s));
  writeFile(dir.file("pair.img"), data);
  for (const char *name : {"pair.hdr", "pair.img"}) {
    SCOPED_TRACE(name);
    Result<ScalarVolume> r = readNifti(dir.file(name));
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->data, (std::vector<float>{1, 2, 3, 4, 5, 6, 7, 8}));
    EXPECT_EQ(r->placement.origin, Eigen::Vector3d(-1, -2, 3));
    EXPECT_EQ(r->placement.direction, Eigen::Vector3d(-1, -1, 1).asDiagonal().toDenseMatrix());
  }

  // A compressed data file beside the header.
  fs::remove(dir.file("pair.img"));
  writeGzip(dir.file("pair.img.gz"), data);
  Result<ScalarVolume> r = readNifti(dir.file("pair.hdr"));
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, (std::vector<float>{1, 2, 3, 4, 5, 6, 7, 8}));
  fs::remove(dir.file("pair.img.gz"));
  expectError(readNifti(dir.file("pair.hdr")), niftiPrefix(dir.file("pair.hdr")),
              "data file pair.img: file not found");
  writeFile(dir.file("pair.img"), data.substr(0, 5));
  expectError(readNifti(dir.file("pair.hdr")), niftiPrefix(dir.file("pair.hdr")),
              "data file pair.img has 5 bytes after vox_offset 0, 8 expected");

  // Analyze 7.5: no magic, no orientation (a warning), the pixdim spacing.
  NiftiSpec a;
  a.magic = "";
  a.voxOffset = 0;
  a.pixdim = {0, 0.9, 0.8, 3, 0, 0, 0, 0};
  writeFile(dir.file("old.hdr"), niftiHeader(a));
  writeFile(dir.file("old.img"), data);
  r = readNifti(dir.file("old.hdr"));
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, (std::vector<float>{1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(r->placement.spacing, Eigen::Vector3d(0.9f, 0.8f, 3));
  EXPECT_EQ(r->placement.direction, Eigen::Matrix3d::Identity());
  EXPECT_EQ(r->placement.origin, Eigen::Vector3d::Zero());
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_NE(r->warnings[0].find("no orientation"), std::string::npos);

  // A pair cannot be read from memory.
  expectError(readNiftiMemory(niftiHeader(s) + data, "pair.hdr"),
              "NIfTI pair.hdr: ", "only single-file NIfTI");
}

TEST(NiftiReader, NoOrientationUnitsAndShear) {
  test::TempDir dir;
  const std::string path = dir.file("plain.nii");
  NiftiSpec s;
  s.pixdim = {1, 0.5, 0.25, 2, 1, 1, 1, 1};
  writeFile(path, niftiHeader(s) + std::string(8, '\0'));
  Result<ScalarVolume> r = readNifti(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->placement.spacing, Eigen::Vector3d(0.5, 0.25, 2));
  EXPECT_EQ(r->placement.direction, Eigen::Matrix3d::Identity());
  EXPECT_EQ(r->placement.origin, Eigen::Vector3d::Zero());
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_NE(r->warnings[0].find("no orientation"), std::string::npos);

  // Spatial unit metre (xyzt_units 1): the affine is scaled to millimetres.
  s.xyztUnits = 1;
  s.sformCode = 1;
  s.srow = {{{-0.5, 0, 0, 0.25}, {0, -0.5, 0, 0.5}, {0, 0, 0.25, -1}}};
  writeFile(path, niftiHeader(s) + std::string(8, '\0'));
  r = readNifti(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->placement.spacing, Eigen::Vector3d(500, 500, 250));
  EXPECT_EQ(r->placement.origin, Eigen::Vector3d(-250, -500, -1000));

  // A sheared sform is kept, with a warning.
  s.xyztUnits = 2;
  s.srow = {{{1, 0.5, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}};
  writeFile(path, niftiHeader(s) + std::string(8, '\0'));
  r = readNifti(path);
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_NE(r->warnings[0].find("sheared affine"), std::string::npos);

  // A degenerate sform is an error.
  s.srow = {{{1, 2, 0, 0}, {1, 2, 0, 0}, {0, 0, 1, 0}}};
  writeFile(path, niftiHeader(s) + std::string(8, '\0'));
  expectError(readNifti(path), niftiPrefix(path), "sform: the axis directions are degenerate");
}

TEST(NiftiReader, HeaderErrorsNameTheProblem) {
  test::TempDir dir;
  const std::string path = dir.file("bad.nii");
  const auto expectFor = [&](const NiftiSpec &s, std::size_t dataBytes,
                             const std::string &fragment) {
    writeFile(path, niftiHeader(s) + std::string(dataBytes, '\0'));
    expectError(readNifti(path), niftiPrefix(path), fragment);
  };
  NiftiSpec s;
  s.dim = {0, 2, 2, 2, 1, 1, 1, 1};
  expectFor(s, 8, "dim[0] is 0; 2 to 7 expected");
  s.dim = {8, 2, 2, 2, 1, 1, 1, 1};
  expectFor(s, 8, "dim[0] is 8");
  s.dim = {3, 2, 0, 2, 1, 1, 1, 1};
  expectFor(s, 8, "dim[2] is 0");
  s.dim = {3, 2, 2, 2, 1, 1, 1, 1};
  s.voxOffset = 100;
  expectFor(s, 8, "vox_offset 100 lies inside the 348-byte header");
  s.voxOffset = 352.5;
  expectFor(s, 8, "bad vox_offset");
  s.voxOffset = 352;
  expectFor(s, 5,
            "the image data are truncated: the file has 5 bytes after vox_offset 352, 8 expected");
  s.voxOffset = 4096;
  expectFor(s, 0, "has 0 bytes after vox_offset 4096, 8 expected");
  s.voxOffset = 352;
  s.sformCode = 1;
  s.srow = {{{1, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 1, 0}}};
  expectFor(s, 8, "sform: the direction of axis 1 is zero");

  writeFile(path, std::string("\x10\x00\x00\x00", 4) + std::string(400, '\0'));
  expectError(readNifti(path), niftiPrefix(path), "not a NIfTI file (sizeof_hdr is 16");
  writeFile(path, niftiHeader(NiftiSpec{}).substr(0, 200));
  expectError(readNifti(path), niftiPrefix(path), "the header is truncated: 200 of 348 bytes");
  NiftiSpec v2;
  v2.version = 2;
  v2.magic = "xyz";
  writeFile(path, niftiHeader(v2) + std::string(8, '\0'));
  expectError(readNifti(path), niftiPrefix(path), "bad magic");
  writeFile(path, "");
  expectError(readNifti(path), niftiPrefix(path), "the file is empty");
  expectError(readNifti(dir.file("absent.nii")), niftiPrefix(dir.file("absent.nii")),
              "file not found");
}

TEST(NiftiReader, TruncatedAndGarbageFiles) {
  test::TempDir dir;
  NiftiSpec s1;
  s1.datatype = 4;
  s1.bitpix = 16;
  s1.dim = {3, 3, 2, 2, 1, 1, 1, 1};
  NiftiSpec s2 = s1;
  s2.version = 2;
  s2.bigEndian = true;
  const std::string data(24, '\x11');
  const std::string files[] = {niftiHeader(s1) + data, niftiHeader(s2) + data};
  const std::string path = dir.file("cut.nii");
  const std::string gzPath = dir.file("cut.nii.gz");
  for (const std::string &whole : files) {
    // Every length short of the whole file.
    for (std::size_t n = 0; n < whole.size(); ++n) {
      SCOPED_TRACE(n);
      writeFile(path, whole.substr(0, n));
      expectError(readNifti(path), niftiPrefix(path), "");
      expectError(readNiftiMemory(whole.substr(0, n), "cut.nii"), "NIfTI cut.nii: ", "");
    }
    // Compressed, cut at several lengths.
    for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{100}, std::size_t{348},
                          std::size_t{360}, whole.size() - 1}) {
      SCOPED_TRACE(n);
      writeGzip(gzPath, whole.substr(0, n));
      expectError(readNifti(gzPath), niftiPrefix(gzPath), "");
      expectError(readNiftiMemory(readFile(gzPath), "cut.nii.gz"), "NIfTI cut.nii.gz: ", "");
    }
    writeGzip(gzPath, whole);
    const std::string gz = readFile(gzPath);
    for (std::size_t n = 0; n < gz.size(); n += 3) {
      SCOPED_TRACE(n);
      writeFile(gzPath, gz.substr(0, n));
      expectError(readNifti(gzPath), niftiPrefix(gzPath), "");
    }
  }
  std::mt19937 rng(99);
  for (int i = 0; i < 50; ++i) {
    writeFile(path, randomBytes(1 + rng() % 2000, rng));
    expectError(readNifti(path), niftiPrefix(path), "");
  }
}

TEST(NiftiReader, SurvivesMutatedHeaders) {
  NiftiSpec a;
  a.dim = {4, 2, 2, 2, 2, 1, 1, 1};
  a.sformCode = 1;
  a.sclSlope = 2;
  NiftiSpec b = a;
  b.version = 2;
  b.bigEndian = true;
  b.sformCode = 0;
  b.qformCode = 1;
  b.quatern = {0.5, 0.5, 0.5};
  const std::string seeds[] = {niftiHeader(a) + std::string(16, '\x05'),
                               niftiHeader(b) + std::string(16, '\x05')};
  std::mt19937 rng(4242);
  int ok = 0;
  for (int iter = 0; iter < 4000; ++iter) {
    std::string s = seeds[static_cast<std::size_t>(iter) % std::size(seeds)];
    // Random bytes in the header fields, as a header is binary.
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e)
      s[rng() % std::min<std::size_t>(s.size(), 560)] = static_cast<char>(rng() & 0xff);
    if (rng() % 8 == 0)
      s.resize(rng() % s.size());
    Result<ScalarVolume> r = readNiftiMemory(s, "fuzz.nii");
    expectErrorOrConsistent(r, "NIfTI fuzz.nii: ");
    ok += r ? 1 : 0;
  }
  EXPECT_GT(ok, 0);
}

// ---------------------------------------------------------------------------------------------
// SLC

std::string slcPrefix(const std::string &path) {
  return "SLC " + path + ": ";
}

/// A small run-length encoder in the SLC scheme: runs of equal bytes as (count, value), other
/// bytes as literal groups (0x80 | count, bytes...), counts up to 127, and a 0 at the end.
std::string slcRle(const std::vector<std::uint8_t> &in) {
  std::string out;
  std::size_t i = 0;
  while (i < in.size()) {
    std::size_t run = 1;
    while (i + run < in.size() && in[i + run] == in[i] && run < 127)
      ++run;
    if (run >= 3) {
      out.push_back(static_cast<char>(run));
      out.push_back(static_cast<char>(in[i]));
      i += run;
      continue;
    }
    std::size_t lit = 0;
    while (i + lit < in.size() && lit < 127) {
      if (i + lit + 2 < in.size() && in[i + lit] == in[i + lit + 1] &&
          in[i + lit] == in[i + lit + 2])
        break;
      ++lit;
    }
    out.push_back(static_cast<char>(0x80 | lit));
    for (std::size_t k = 0; k < lit; ++k)
      out.push_back(static_cast<char>(in[i + k]));
    i += lit;
  }
  out.push_back('\0');
  return out;
}

/// An SLC file of the given slices (x fastest), run-length encoded or raw.
std::string slcFile(int nx, int ny, const std::vector<std::vector<std::uint8_t>> &slices, bool rle,
                    const std::string &spacing = "1.5 0.5 2.25", int iconW = 3, int iconH = 2) {
  std::string out = "11111\n" + std::to_string(nx) + " " + std::to_string(ny) + " " +
                    std::to_string(slices.size()) + " 8\n" + spacing + "\n1 6 0 " +
                    (rle ? "1" : "0") + "\n" + std::to_string(iconW) + " " + std::to_string(iconH) +
                    " X";
  for (int i = 0; i < 3 * iconW * iconH; ++i)
    out.push_back(static_cast<char>(i));
  for (const auto &slice : slices) {
    if (rle) {
      const std::string enc = slcRle(slice);
      out += std::to_string(enc.size()) + " X" + enc;
    } else {
      out.append(slice.begin(), slice.end());
    }
  }
  return out;
}

std::vector<std::vector<std::uint8_t>> slcTestSlices(int nx, int ny, int nz) {
  std::vector<std::vector<std::uint8_t>> slices;
  std::mt19937 rng(3);
  for (int k = 0; k < nz; ++k) {
    std::vector<std::uint8_t> s(static_cast<std::size_t>(nx * ny));
    for (std::size_t i = 0; i < s.size(); ++i) {
      // Long runs, short runs and noise.
      if (i < s.size() / 3)
        s[i] = 0;
      else if (i < s.size() / 2)
        s[i] = static_cast<std::uint8_t>(i / 4);
      else
        s[i] = static_cast<std::uint8_t>(rng() & 0xff);
    }
    s.back() = static_cast<std::uint8_t>(k);
    slices.push_back(s);
  }
  return slices;
}

std::vector<float> flatten(const std::vector<std::vector<std::uint8_t>> &slices) {
  std::vector<float> out;
  for (const auto &s : slices)
    out.insert(out.end(), s.begin(), s.end());
  return out;
}

TEST(SlcReader, RunLengthRoundTrip) {
  test::TempDir dir;
  const auto slices = slcTestSlices(37, 11, 4); // 407 bytes a slice: runs longer than 127
  const std::string path = dir.file("rle.slc");
  writeFile(path, slcFile(37, 11, slices, true));
  Result<ScalarVolume> r = readSlc(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(37, 11, 4));
  EXPECT_EQ(r->data, flatten(slices));
  EXPECT_EQ(r->placement.spacing, Eigen::Vector3d(1.5, 0.5, 2.25));
  EXPECT_EQ(r->placement.direction, Eigen::Matrix3d::Identity());
  EXPECT_EQ(r->placement.origin, Eigen::Vector3d::Zero());
  EXPECT_EQ(r->source, path);

  Result<ScalarVolume> m = readSlcMemory(readFile(path), "rle.slc");
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_EQ(m->data, r->data);

  // Without the end marker, and with no icon.
  const std::string noEnd = "11111 2 2 1 8 1 1 1 0 0 0 1 0 0 X2 X\x04\x09";
  m = readSlcMemory(noEnd, "noend.slc");
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_EQ(m->data, (std::vector<float>{9, 9, 9, 9}));
}

TEST(SlcReader, UncompressedSlices) {
  test::TempDir dir;
  const auto slices = slcTestSlices(5, 4, 3);
  const std::string path = dir.file("raw.slc");
  writeFile(path, slcFile(5, 4, slices, false, "1 1 1", 0, 0));
  Result<ScalarVolume> r = readSlc(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(5, 4, 3));
  EXPECT_EQ(r->data, flatten(slices));
  EXPECT_EQ(r->placement.spacing, Eigen::Vector3d(1, 1, 1));
}

/// Bytes from small integers (the run-length data of the tests).
std::string bin(std::initializer_list<int> bytes) {
  std::string out;
  for (int b : bytes)
    out.push_back(static_cast<char>(b));
  return out;
}

TEST(SlcReader, BadSlicesAreNamed) {
  const std::string name = "bad.slc";
  const std::string head = "11111\n2 2 3 8\n1 1 1\n1 6 0 1\n0 0 X";
  const std::string good = "3 X" + bin({4, 7, 0});
  Result<ScalarVolume> r = readSlcMemory(head + good + good + good, name);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, std::vector<float>(12, 7.0f));
  // Slice 1 decodes to 3 bytes.
  expectError(readSlcMemory(head + good + "3 X" + bin({3, 7, 0}) + good, name), slcPrefix(name),
              "slice 1: decodes to 3 bytes, 4 expected");
  // Slice 2 decodes to more than 4 bytes.
  expectError(readSlcMemory(head + good + good + "3 X" + bin({5, 7, 0}), name), slcPrefix(name),
              "slice 2: decodes to more than 4 bytes");
  // Runs that go past the slice's data.
  expectError(readSlcMemory(head + good + good + "3 X" + bin({0x84, 1, 2}), name), slcPrefix(name),
              "slice 2: run-length data end inside a literal run");
  expectError(readSlcMemory(head + good + good + "1 X" + bin({4}), name), slcPrefix(name),
              "slice 2: run-length data end inside a run");
  // A slice byte count beyond the end of the file, and a malformed slice header.
  expectError(readSlcMemory(head + good + "300 X" + bin({4, 7, 0}) + good, name), slcPrefix(name),
              "slice 1: the header gives 300 bytes");
  expectError(readSlcMemory(head + good + "three X" + bin({4, 7, 0}) + good, name), slcPrefix(name),
              "slice 1: bad slice header");

  expectError(readSlcMemory("11111\n2 2 3 16\n1 1 1\n1 6 0 1\n0 0 X", name), slcPrefix(name),
              "bits per voxel is 16; only 8 is supported");
  expectError(readSlcMemory("11112\n2 2 3 8\n", name), slcPrefix(name), "not an SLC file");
  expectError(readSlcMemory("11111\n2 2 3 8\n1 1 1\n1 6 0 2\n0 0 X", name), slcPrefix(name),
              "compression is 2");
  expectError(readSlcMemory("11111\n2 0 3 8\n1 1 1\n1 6 0 1\n0 0 X", name), slcPrefix(name),
              "bad size 0 on axis 1");
  expectError(readSlcMemory("11111\n2 2 3 8\n1 -1 1\n1 6 0 1\n0 0 X", name), slcPrefix(name),
              "spacing");
  expectError(readSlcMemory("11111\n2 2 3 8\n1 1 1\n1 6 0 1\n100 100 X" + good, name),
              slcPrefix(name), "the 100x100 icon needs 30000 bytes");
  expectError(readSlcMemory("11111\n2 2 3 8\n1 1 1\n1 6 0 1\n0 0 Y", name), slcPrefix(name),
              "bad icon header");
  expectError(readSlcMemory("11111\n60000 60000 60000 8\n1 1 1\n1 6 0 1\n0 0 X" + good, name),
              slcPrefix(name), "too large");
  expectError(readSlcMemory("11111\n4000 4000 400 8\n1 1 1\n1 6 0 1\n0 0 X" + good, name),
              slcPrefix(name), "too few for 400 run-length slices");
  expectError(readSlcMemory("11111\n2 2 3 8\n1 1 1\n1 6 0 0\n0 0 X12345678", name), slcPrefix(name),
              "too few for 3 raw slices");
}

TEST(SlcReader, TruncatedZeroLengthAndGarbageFiles) {
  test::TempDir dir;
  const std::string path = dir.file("cut.slc");
  for (bool rle : {true, false}) {
    const std::string whole = slcFile(9, 3, slcTestSlices(9, 3, 3), rle);
    for (std::size_t n = 0; n < whole.size(); ++n) {
      SCOPED_TRACE(n);
      writeFile(path, whole.substr(0, n));
      expectError(readSlc(path), slcPrefix(path), "");
    }
  }
  writeFile(path, "");
  expectError(readSlc(path), slcPrefix(path), "the file is empty");
  expectError(readSlc(dir.file("absent.slc")), slcPrefix(dir.file("absent.slc")), "file not found");
  std::mt19937 rng(5);
  for (int i = 0; i < 50; ++i) {
    writeFile(path, randomBytes(1 + rng() % 2000, rng));
    expectError(readSlc(path), slcPrefix(path), "");
  }
}

TEST(SlcReader, SurvivesMutatedFiles) {
  const std::string seeds[] = {slcFile(9, 3, slcTestSlices(9, 3, 3), true),
                               slcFile(4, 2, slcTestSlices(4, 2, 2), false, "1 2 3", 1, 1)};
  std::mt19937 rng(777);
  int ok = 0;
  for (int iter = 0; iter < 4000; ++iter) {
    const std::string s = mutate(seeds[static_cast<std::size_t>(iter) % std::size(seeds)], rng);
    Result<ScalarVolume> r = readSlcMemory(s, "fuzz.slc");
    expectErrorOrConsistent(r, "SLC fuzz.slc: ");
    ok += r ? 1 : 0;
  }
  EXPECT_GT(ok, 0);
}

TEST(SlcReader, SharedDataVtkNeghip) {
  const std::string path = test::sharedDataDir() + "/vtk-neghip-slc/neghip.slc";
  if (!fs::exists(path))
    GTEST_SKIP() << "shared data not found at " << test::sharedDataDir();
  Result<ScalarVolume> r = readSlc(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(66, 66, 66));
  EXPECT_EQ(r->placement.spacing, Eigen::Vector3d(1, 1, 1));
  const auto [lo, hi] = std::minmax_element(r->data.begin(), r->data.end());
  EXPECT_EQ(*lo, 0.0f);
  EXPECT_EQ(*hi, 255.0f);
  EXPECT_EQ(std::accumulate(r->data.begin(), r->data.end(), 0.0), 4824177.0);
}

// ---------------------------------------------------------------------------------------------
// Synthetic signals

double marschnerLobb(double x, double y, double z) {
  const double pi = std::numbers::pi;
  const double fM = 6.0;
  const double alpha = 0.25;
  const double r = std::sqrt(x * x + y * y);
  return (1.0 - std::sin(pi * z / 2.0) +
          alpha * (1.0 + std::cos(2.0 * pi * fM * std::cos(pi * r / 2.0)))) /
         (2.0 * (1.0 + alpha));
}

TEST(Synthetic, SpecsAreRecognised) {
  EXPECT_TRUE(isSyntheticSpec("ml:41"));
  EXPECT_TRUE(isSyntheticSpec("sphere:64"));
  EXPECT_TRUE(isSyntheticSpec("ml:abc"));
  EXPECT_FALSE(isSyntheticSpec("ml"));
  EXPECT_TRUE(isSyntheticSpec("ml:")); // recognised, so that its bad size is reported
  EXPECT_FALSE(isSyntheticSpec("mlx:3"));
  EXPECT_FALSE(isSyntheticSpec("head.nrrd"));
  EXPECT_FALSE(isSyntheticSpec("C:/scans/head.nrrd"));
  EXPECT_FALSE(isSyntheticSpec(""));
}

TEST(Synthetic, MarschnerLobbValues) {
  Result<ScalarVolume> r = makeSynthetic("ml:41");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(41, 41, 41));
  EXPECT_EQ(r->source, "ml:41");
  EXPECT_EQ(r->metadata["modality"], "synthetic");
  EXPECT_DOUBLE_EQ(r->placement.spacing[0], 0.05);
  EXPECT_EQ(r->placement.spacing, Eigen::Vector3d::Constant(2.0 / 40));
  EXPECT_EQ(r->placement.origin, Eigen::Vector3d::Constant(-1));
  EXPECT_EQ(r->placement.direction, Eigen::Matrix3d::Identity());
  const int points[][3] = {{0, 0, 0},   {40, 40, 40}, {20, 20, 20},
                           {3, 17, 29}, {40, 0, 11},  {25, 31, 8}};
  for (const auto &p : points) {
    const auto coord = [](int i) { return -1.0 + 2.0 * i / 40; };
    SCOPED_TRACE(::testing::Message() << p[0] << "," << p[1] << "," << p[2]);
    EXPECT_NEAR(r->at(p[0], p[1], p[2]), marschnerLobb(coord(p[0]), coord(p[1]), coord(p[2])),
                1e-6);
  }
  // At the centre r = 0 and z = 0: (1 - 0 + 0.25 * (1 + cos(12 pi))) / 2.5 = 0.6.
  EXPECT_NEAR(r->at(20, 20, 20), 0.6, 1e-7);
  // The lattice point (i,j,k) sits at x_i = -1 + 2i/40 in patient space.
  EXPECT_TRUE(r->placement.toPatient({40, 0, 20}).isApprox(Eigen::Vector3d(1, -1, 0)));
  const auto [lo, hi] = std::minmax_element(r->data.begin(), r->data.end());
  EXPECT_GE(*lo, 0.0f);
  EXPECT_LE(*hi, 1.0f);
}

TEST(Synthetic, SphereDistances) {
  Result<ScalarVolume> r = makeSynthetic("sphere:5");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(5, 5, 5));
  EXPECT_EQ(r->at(2, 2, 2), 0.0f);
  EXPECT_EQ(r->at(0, 2, 2), 2.0f);
  EXPECT_EQ(r->at(2, 4, 2), 2.0f);
  EXPECT_FLOAT_EQ(r->at(0, 0, 0), static_cast<float>(std::sqrt(12.0)));
  EXPECT_EQ(r->placement, Placement{});
  EXPECT_EQ(r->metadata["modality"], "synthetic");
  EXPECT_EQ(r->source, "sphere:5");

  r = makeSynthetic("sphere:4"); // centre 1.5
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_FLOAT_EQ(r->at(0, 0, 0), static_cast<float>(std::sqrt(3 * 2.25)));
  EXPECT_FLOAT_EQ(r->at(1, 2, 1), static_cast<float>(std::sqrt(0.75)));
  EXPECT_FLOAT_EQ(r->at(3, 3, 3), r->at(0, 0, 0));
}

TEST(Synthetic, BadSpecsGiveClearErrors) {
  for (const char *spec :
       {"ml:abc", "ml:1", "ml:1025", "ml:", "ml:-3", "sphere:0", "ml:99999999", "sphere:4.5"}) {
    SCOPED_TRACE(spec);
    expectError(makeSynthetic(spec), "synthetic signal '" + std::string(spec) + "': ",
                "size must be a whole number from 2 to 1024");
  }
  for (const char *spec : {"foo:3", "ml", "", "cube:8"}) {
    SCOPED_TRACE(spec);
    Result<ScalarVolume> r = makeSynthetic(spec);
    expectError(r, "synthetic signal '" + std::string(spec) + "': ", "unknown signal");
    if (!r) {
      EXPECT_NE(r.error().message.find("ml:N"), std::string::npos);
      EXPECT_NE(r.error().message.find("sphere:N"), std::string::npos);
    }
  }
}

TEST(Synthetic, ReportsProgressAndHonoursCancel) {
  auto runs = test::runWithProgressThenCancel(
      [](const ProgressSink &s) { return makeSynthetic("ml:16", s); }, 16);
  expectError(runs.cancelled, "synthetic signal 'ml:16': ", "cancelled");
  CancelToken token;
  token.cancel();
  expectError(makeSynthetic("sphere:16", ProgressSink{nullptr, &token}),
              "synthetic signal 'sphere:16': ", "cancelled");
}

} // namespace
} // namespace btv
