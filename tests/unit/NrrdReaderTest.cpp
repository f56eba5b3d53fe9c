#include "io/NrrdReader.h"

#include "ReaderTestSupport.h"
#include "TestUtil.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace btv {
namespace {

using namespace test;

/// Appends one gzip member holding `bytes` to `path` (creating it if needed).
void appendGzip(const std::string &path, const std::string &bytes) {
  gzFile f = gzopen(path.c_str(), "ab");
  ASSERT_NE(f, nullptr);
  if (!bytes.empty()) {
    ASSERT_EQ(gzwrite(f, bytes.data(), static_cast<unsigned>(bytes.size())),
              static_cast<int>(bytes.size()));
  }
  ASSERT_EQ(gzclose(f), Z_OK);
}

/// `values` as 16-bit integers in the given byte order.
std::string int16Bytes(const std::vector<int> &values, bool bigEndian) {
  std::vector<std::int16_t> words;
  for (int v : values)
    words.push_back(static_cast<std::int16_t>(v));
  return bytesOf(words, bigEndian);
}

std::vector<int> ramp(int n, int start, int step) {
  std::vector<int> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    v[static_cast<std::size_t>(i)] = start + i * step;
  return v;
}

/// Expects `r` to be an error whose message names `path` (as "NRRD <path>: ") and contains
/// `fragment`.
void expectNrrdError(const Result<ScalarVolume> &r, const std::string &path,
                     const std::string &fragment) {
  ASSERT_FALSE(r) << "expected an error containing '" << fragment << "'";
  const std::string &m = r.error().message;
  EXPECT_NE(m.find("NRRD " + path + ": "), std::string::npos) << m;
  EXPECT_NE(m.find(fragment), std::string::npos) << m;
}

// ---------------------------------------------------------------------------------------------
// Well-formed files

TEST(NrrdReader, AttachedRawUInt8) {
  test::TempDir dir;
  const std::string path = dir.file("small.nrrd");
  std::string data;
  for (int i = 0; i < 12; ++i)
    data.push_back(static_cast<char>(i * 20));
  writeFile(path, "NRRD0004\n# a comment\ntype: unsigned char\ndimension: 3\nsizes: 3 2 2\n"
                  "encoding: raw\ncontent:=ignored key\n\n" +
                      data);
  Result<ScalarVolume> r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(3, 2, 2));
  ASSERT_EQ(r->data.size(), 12u);
  EXPECT_EQ(r->at(0, 0, 0), 0.0f);
  EXPECT_EQ(r->at(2, 0, 0), 40.0f);
  EXPECT_EQ(r->at(0, 1, 0), 60.0f);
  EXPECT_EQ(r->at(2, 1, 1), 220.0f);
  // No "space": the lattice axes stand for the patient's, and the file says so.
  Placement assumed;
  assumed.assumed = true;
  EXPECT_EQ(r->placement, assumed);
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_NE(r->warnings[0].find("gives no patient orientation"), std::string::npos);
  EXPECT_NE(r->warnings[0].find(std::filesystem::path(path).filename().string()),
            std::string::npos);
  EXPECT_EQ(r->source, path);
}

TEST(NrrdReader, DetachedBigEndianInt16WithSpacings) {
  test::TempDir dir;
  const std::string path = dir.file("be.nhdr");
  const std::vector<int> values = ramp(4 * 3 * 2, -1000, 97);
  writeFile(dir.file("be.raw"), int16Bytes(values, true));
  writeFile(path, "NRRD0004\ntype: short\ndimension: 3\nsizes: 4 3 2\nspacings: 0.5 0.75 2\n"
                  "endian: big\nencoding: raw\ndata file: be.raw\n");
  Result<ScalarVolume> r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(4, 3, 2));
  EXPECT_EQ(r->data, toFloats(values));
  EXPECT_EQ(r->placement.spacing, Eigen::Vector3d(0.5, 0.75, 2.0));
  EXPECT_EQ(r->placement.direction, Eigen::Matrix3d::Identity());
}

TEST(NrrdReader, LittleAndBigEndianFloat32) {
  test::TempDir dir;
  const std::vector<float> values = {-1.5f, 0.25f, 3.0e4f, 7.125f, -0.0f, 1e-3f, 42.0f, 9.5f};
  for (bool big : {false, true}) {
    const std::string path = dir.file(big ? "f32be.nrrd" : "f32le.nrrd");
    writeFile(path, std::string("NRRD0005\ntype: float\ndimension: 3\nsizes: 2 2 2\nendian: ") +
                        (big ? "big" : "little") + "\nencoding: raw\n\n" + bytesOf(values, big));
    Result<ScalarVolume> r = readNrrd(path);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->data, values);
  }
}

TEST(NrrdReader, CrlfLinesAndOldFieldSpellings) {
  test::TempDir dir;
  const std::string path = dir.file("old.nhdr");
  writeFile(dir.file("old.raw"), std::string("\x01\x02\x03\x04\x05\x06\x07\x08", 8));
  writeFile(path, "NRRD0001\r\ncontent: old\r\ndimension: 3\r\ntype: uchar\r\nsizes: 2 2 2\r\n"
                  "spacings: 1 1 1\r\ndatafile: ./old.raw\r\nencoding: raw\r\n");
  Result<ScalarVolume> r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, (std::vector<float>{1, 2, 3, 4, 5, 6, 7, 8}));
}

TEST(NrrdReader, GzipAttached) {
  test::TempDir dir;
  const std::string path = dir.file("gz.nrrd");
  std::vector<float> values(5 * 4 * 3);
  for (std::size_t i = 0; i < values.size(); ++i)
    values[i] = static_cast<float>(i) * 0.5f - 3.0f;
  writeFile(path, "NRRD0004\ntype: float\ndimension: 3\nsizes: 5 4 3\nendian: little\n"
                  "encoding: gzip\n\n");
  appendGzip(path, bytesOf(values, false));
  Result<ScalarVolume> r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(5, 4, 3));
  EXPECT_EQ(r->data, values);
}

TEST(NrrdReader, GzipDetachedSlicesAndConcatenatedMembers) {
  test::TempDir dir;
  const std::vector<int> values = ramp(3 * 2 * 4, 10, 3);
  // One gzip file per slice, written as pattern "s%02d.gz 0 6 2" (names s00, s02, s04, s06).
  for (int k = 0; k < 4; ++k) {
    const std::vector<int> slice(values.begin() + k * 6, values.begin() + (k + 1) * 6);
    const std::string name = dir.file("s0" + std::to_string(2 * k) + ".gz");
    // Slice data in two concatenated gzip members.
    appendGzip(name, int16Bytes({slice.begin(), slice.begin() + 2}, false));
    appendGzip(name, int16Bytes({slice.begin() + 2, slice.end()}, false));
  }
  const std::string path = dir.file("slices.nhdr");
  writeFile(path, "NRRD0004\ntype: int16\ndimension: 3\nsizes: 3 2 4\nendian: little\n"
                  "encoding: gz\ndata file: s%02d.gz 0 6 2\n");
  Result<ScalarVolume> r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, toFloats(values));
}

TEST(NrrdReader, PatternOfRawSlices) {
  test::TempDir dir;
  const std::vector<int> values = ramp(4 * 4 * 5, 0, 41);
  for (int k = 0; k < 5; ++k)
    writeFile(dir.file("quarter." + std::to_string(k + 1)),
              int16Bytes({values.begin() + k * 16, values.begin() + (k + 1) * 16}, false));
  const std::string path = dir.file("quarter.nhdr");
  writeFile(path, "NRRD0004\ndimension: 3\nsizes: 4 4 5\nspacings: 3.2 3.2 1.5\n"
                  "endian: little\ntype: short\nencoding: raw\nspace: 3D-left-handed\n"
                  "data file: quarter.%d 1 5 1\n");
  Result<ScalarVolume> r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, toFloats(values));
  EXPECT_TRUE(r->placement.spacing.isApprox(Eigen::Vector3d(3.2, 3.2, 1.5)));

  // The same with an explicit sub-dimension and a descending range.
  for (int k = 0; k < 5; ++k)
    writeFile(dir.file("rev" + std::to_string(5 - k) + ".raw"),
              int16Bytes({values.begin() + k * 16, values.begin() + (k + 1) * 16}, false));
  writeFile(path, "NRRD0004\ndimension: 3\nsizes: 4 4 5\nendian: little\ntype: short\n"
                  "encoding: raw\ndata file: rev%d.raw 5 1 -1 2\n");
  r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, toFloats(values));
}

TEST(NrrdReader, ListOfFiles) {
  test::TempDir dir;
  fs::create_directories(dir.file("sub"));
  writeFile(dir.file("sub/a.raw"), std::string("\x01\x02\x03\x04", 4));
  writeFile(dir.file("b.raw"), std::string("\x05\x06\x07\x08", 4));
  writeFile(dir.file("sub/c.raw"), std::string("\x09\x0a\x0b\x0c", 4));
  const std::string path = dir.file("list.nhdr");
  writeFile(path, "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 3\nencoding: raw\n"
                  "data file: LIST\nsub/a.raw\nb.raw\nsub/c.raw\n");
  Result<ScalarVolume> r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, (std::vector<float>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}));

  // Sub-dimension 1: one row per file.
  writeFile(dir.file("r0"), std::string("\x01\x02", 2));
  writeFile(dir.file("r1"), std::string("\x03\x04", 2));
  writeFile(path, "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 1\nencoding: raw\n"
                  "data file: LIST 1\nr0\nr1\n");
  r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, (std::vector<float>{1, 2, 3, 4}));
}

TEST(NrrdReader, SpaceDirectionsGiveSpacingDirectionAndOrigin) {
  test::TempDir dir;
  const std::string path = dir.file("lps.nrrd");
  writeFile(path, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\n"
                  "space: left-posterior-superior\n"
                  "space directions: (0,2,0) (-3,0,0) (0, 0, 4)\n"
                  "space origin: (10.5,-20,30)\nkinds: domain domain domain\nencoding: raw\n\n" +
                      std::string(8, '\0'));
  Result<ScalarVolume> r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  const Placement &p = r->placement;
  EXPECT_TRUE(p.spacing.isApprox(Eigen::Vector3d(2, 3, 4)));
  Eigen::Matrix3d dirExpected;
  dirExpected << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  EXPECT_TRUE(p.direction.isApprox(dirExpected)) << p.direction;
  EXPECT_TRUE(p.origin.isApprox(Eigen::Vector3d(10.5, -20, 30)));
  EXPECT_TRUE(p.toPatient({1, 1, 1}).isApprox(Eigen::Vector3d(7.5, -18, 34)));
}

TEST(NrrdReader, RasIsConvertedToLps) {
  test::TempDir dir;
  const std::string path = dir.file("ras.nrrd");
  writeFile(path, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1 1 1\n"
                  "space: right-anterior-superior\n"
                  "space directions: (0.5,0,0) (0,0.5,0) (0,0.1,2)\n"
                  "space origin: (10,20,30)\nencoding: raw\n\n" +
                      std::string(1, '\0'));
  Result<ScalarVolume> r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  const Placement &p = r->placement;
  EXPECT_TRUE(p.origin.isApprox(Eigen::Vector3d(-10, -20, 30)));
  EXPECT_TRUE(p.direction.col(0).isApprox(Eigen::Vector3d(-1, 0, 0)));
  EXPECT_TRUE(p.direction.col(1).isApprox(Eigen::Vector3d(0, -1, 0)));
  EXPECT_TRUE(p.direction.col(2).isApprox(Eigen::Vector3d(0, -0.1, 2).normalized()));
  EXPECT_NEAR(p.spacing[2], std::sqrt(4.01), 1e-12);
  // A lattice point maps to the LPS image of its RAS position.
  const Eigen::Vector3d ras = Eigen::Vector3d(10, 20, 30) + Eigen::Vector3d(0.5, 0.5 + 0.1, 2);
  EXPECT_TRUE(p.toPatient({1, 1, 1}).isApprox(Eigen::Vector3d(-ras[0], -ras[1], ras[2])));
}

TEST(NrrdReader, SpaceDimensionWithoutNamedSpace) {
  test::TempDir dir;
  const std::string path = dir.file("scanner.nrrd");
  writeFile(path, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1 1 1\nspace dimension: 3\n"
                  "space directions: (1.5,0,0) (0,1.5,0) (0,0,2.5)\nencoding: raw\n\n" +
                      std::string(1, '\0'));
  Result<ScalarVolume> r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_TRUE(r->placement.spacing.isApprox(Eigen::Vector3d(1.5, 1.5, 2.5)));
  EXPECT_TRUE(r->placement.direction.isApprox(Eigen::Matrix3d::Identity()));
}

TEST(NrrdReader, LongHeaders) {
  test::TempDir dir;
  const std::string path = dir.file("long.nrrd");
  std::string comments;
  for (int i = 0; i < 5000; ++i)
    comments += "# comment line " + std::to_string(i) + " padding padding padding\n";
  ASSERT_GT(comments.size(), std::size_t{64} << 10);
  writeFile(path, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 1 1\n" + comments +
                      "encoding: raw\n\n\x07\x09");
  Result<ScalarVolume> r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, (std::vector<float>{7, 9}));

  // A "header" of more than 16 MiB with no blank line.
  writeFile(path, "NRRD0004\n" + std::string((std::size_t{16} << 20) + 10, 'a'));
  expectNrrdError(readNrrd(path), path, "header is longer than 16 MiB");
}

TEST(NrrdReader, FourDimensionalWithSingletonFirstAxis) {
  test::TempDir dir;
  const std::string path = dir.file("4d.nrrd");
  writeFile(path, "NRRD0004\ntype: uchar\ndimension: 4\nsizes: 1 3 2 2\nspace: RAS\n"
                  "space directions: none (2,0,0) (0,2,0) (0,0,3)\n"
                  "kinds: list domain domain domain\nencoding: raw\n\n" +
                      std::string("abcdefghijkl"));
  Result<ScalarVolume> r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(3, 2, 2));
  EXPECT_EQ(r->at(0, 0, 0), static_cast<float>('a'));
  EXPECT_EQ(r->at(2, 1, 1), static_cast<float>('l'));
  EXPECT_TRUE(r->placement.spacing.isApprox(Eigen::Vector3d(2, 2, 3)));
  Eigen::Matrix3d dirExpected = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  EXPECT_TRUE(r->placement.direction.isApprox(dirExpected));
}

TEST(NrrdReader, TwoDimensionalIsOneSlice) {
  test::TempDir dir;
  const std::string path = dir.file("2d.nrrd");
  writeFile(path, "NRRD0004\ntype: ushort\ndimension: 2\nsizes: 3 2\nspacings: 0.5 0.25\n"
                  "endian: big\nencoding: raw\n\n" +
                      int16Bytes({1, 2, 3, 4, 5, 60000}, true));
  Result<ScalarVolume> r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(3, 2, 1));
  EXPECT_EQ(r->data, (std::vector<float>{1, 2, 3, 4, 5, 60000}));
  EXPECT_TRUE(r->placement.spacing.isApprox(Eigen::Vector3d(0.5, 0.25, 1)));
}

TEST(NrrdReader, LineSkipAndByteSkip) {
  test::TempDir dir;
  writeFile(dir.file("skip.pgm"), "P5\n# junk\n2 2\nXYZ" + std::string("\x0a\x0b\x0c\x0d", 4));
  const std::string path = dir.file("skip.nhdr");
  writeFile(path, "NRRD0004\ntype: uchar\ndimension: 2\nsizes: 2 2\nencoding: raw\n"
                  "data file: skip.pgm\nline skip: 3\nbyte skip: 3\n");
  Result<ScalarVolume> r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, (std::vector<float>{10, 11, 12, 13}));

  // Byte skip -1: the data are the last bytes of the file.
  writeFile(path, "NRRD0004\ntype: uchar\ndimension: 2\nsizes: 2 2\nencoding: raw\n"
                  "data file: skip.pgm\nbyte skip: -1\n");
  r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, (std::vector<float>{10, 11, 12, 13}));

  // Byte skip with gzip applies to the decompressed data.
  const std::string gz = dir.file("skip.gz");
  appendGzip(gz, "abcde" + std::string("\x0a\x0b\x0c\x0d", 4));
  writeFile(path, "NRRD0004\ntype: uchar\ndimension: 2\nsizes: 2 2\nencoding: gzip\n"
                  "data file: skip.gz\nbyte skip: 5\n");
  r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, (std::vector<float>{10, 11, 12, 13}));
}

TEST(NrrdReader, TextAndHexEncodings) {
  test::TempDir dir;
  const std::string path = dir.file("text.nrrd");
  writeFile(path, "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 1\nencoding: text\n\n"
                  "1.5 -2\n3e2,\t4\n");
  Result<ScalarVolume> r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, (std::vector<float>{1.5f, -2.0f, 300.0f, 4.0f}));

  writeFile(path, "NRRD0004\ntype: short\ndimension: 3\nsizes: 2 1 1\nendian: big\n"
                  "encoding: hex\n\nfc18\n0F 56\n");
  r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, (std::vector<float>{-1000.0f, 3926.0f}));
}

TEST(NrrdReader, ReportsProgressAndHonoursCancel) {
  test::TempDir dir;
  const std::string path = dir.file("prog.nrrd");
  writeFile(path, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1024 1024 9\nencoding: raw\n\n" +
                      std::string(std::size_t{9} << 20, '\x05'));
  auto runs =
      test::runWithProgressThenCancel([&](const ProgressSink &s) { return readNrrd(path, s); }, 3);
  expectNrrdError(runs.cancelled, path, "cancelled");
}

TEST(NrrdReader, TypeNames) {
  EXPECT_EQ(parseNrrdType("short"), SampleType::Int16);
  EXPECT_EQ(parseNrrdType("signed  short"), SampleType::Int16);
  EXPECT_EQ(parseNrrdType("Unsigned Char"), SampleType::UInt8);
  EXPECT_EQ(parseNrrdType("ushort"), SampleType::UInt16);
  EXPECT_EQ(parseNrrdType("unsigned short int"), SampleType::UInt16);
  EXPECT_EQ(parseNrrdType("signed char"), SampleType::Int8);
  EXPECT_EQ(parseNrrdType("int"), SampleType::Int32);
  EXPECT_EQ(parseNrrdType("uint32_t"), SampleType::UInt32);
  EXPECT_EQ(parseNrrdType("float"), SampleType::Float32);
  EXPECT_EQ(parseNrrdType("double"), SampleType::Float64);
  EXPECT_FALSE(parseNrrdType("int64").has_value());
  EXPECT_FALSE(parseNrrdType("block").has_value());
  EXPECT_FALSE(parseNrrdType("quaternion").has_value());
}

// ---------------------------------------------------------------------------------------------
// Bad input: each error names the file and the problem.

TEST(NrrdReader, TruncatedAttachedData) {
  test::TempDir dir;
  const std::string path = dir.file("trunc.nrrd");
  writeFile(path, "NRRD0004\ntype: short\ndimension: 3\nsizes: 4 4 4\nendian: little\n"
                  "encoding: raw\n\n" +
                      std::string(100, '\0'));
  expectNrrdError(readNrrd(path), path, "attached data has 100 bytes, 128 expected");
}

TEST(NrrdReader, TruncatedDetachedSlice) {
  test::TempDir dir;
  for (int k = 1; k <= 3; ++k)
    writeFile(dir.file("quarter." + std::to_string(k)), std::string(k == 2 ? 100 : 8192, '\0'));
  const std::string path = dir.file("quarter.nhdr");
  writeFile(path, "NRRD0004\ndimension: 3\nsizes: 64 64 3\nendian: little\ntype: short\n"
                  "encoding: raw\ndata file: quarter.%d 1 3 1\n");
  expectNrrdError(readNrrd(path), path, "data file quarter.2 has 100 bytes, 8192 expected");
}

TEST(NrrdReader, TruncatedGzip) {
  test::TempDir dir;
  const std::string gz = dir.file("t.gz");
  appendGzip(gz, std::string(4000, 'x'));
  const std::string path = dir.file("t.nhdr");
  writeFile(path, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 10 10 50\nencoding: gzip\n"
                  "data file: t.gz\n");
  expectNrrdError(readNrrd(path), path, "gzip data in data file t.gz ends after 4000 bytes, 5000");

  // Cut the compressed stream in half.
  std::ifstream in(gz, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  writeFile(gz, bytes.substr(0, bytes.size() / 2));
  Result<ScalarVolume> r = readNrrd(path);
  expectNrrdError(r, path, "t.gz");

  writeFile(gz, "this is not gzip data at all, not even close, definitely not");
  expectNrrdError(readNrrd(path), path, "corrupt");
}

TEST(NrrdReader, MissingDataFile) {
  test::TempDir dir;
  const std::string path = dir.file("missing.nhdr");
  writeFile(path, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n"
                  "data file: nowhere.raw\n");
  expectNrrdError(readNrrd(path), path, "data file nowhere.raw not found");

  writeFile(dir.file("p1"), std::string(4, '\0'));
  writeFile(path, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n"
                  "data file: p%d 1 2 1\n");
  expectNrrdError(readNrrd(path), path, "data file p2 not found");
}

TEST(NrrdReader, MissingHeaderFile) {
  test::TempDir dir;
  const std::string path = dir.file("absent.nrrd");
  expectNrrdError(readNrrd(path), path, "not found");
}

TEST(NrrdReader, MalformedSizes) {
  test::TempDir dir;
  const std::string path = dir.file("sizes.nrrd");
  const char *bad[] = {
      "4 x 2",          "4 -2 2", "4 0 2",  "4 2", "4 2 2 2", "99999999999999999999 1 1",
      "3000000000 1 1", "",       "1e3 2 2"};
  for (const char *sizes : bad) {
    writeFile(path, std::string("NRRD0004\ntype: uchar\ndimension: 3\nsizes: ") + sizes +
                        "\nencoding: raw\n\n" + std::string(16, '\0'));
    SCOPED_TRACE(sizes);
    expectNrrdError(readNrrd(path), path, "sizes");
  }
  writeFile(path, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 100000 100000 100000\n"
                  "encoding: raw\n\n");
  expectNrrdError(readNrrd(path), path, "too large");
  writeFile(path, "NRRD0004\ntype: uchar\ndimension: 5\nsizes: 2 2 2 2 2\nencoding: raw\n\n");
  expectNrrdError(readNrrd(path), path, "dimension 5 is not supported");
  writeFile(path, "NRRD0004\ntype: uchar\ndimension: 4\nsizes: 2 2 2 2\nencoding: raw\n\n");
  expectNrrdError(readNrrd(path), path, "dimension 4 is not supported");
  writeFile(path, "NRRD0004\ntype: uchar\ndimension: three\nsizes: 2 2 2\nencoding: raw\n\n");
  expectNrrdError(readNrrd(path), path, "bad dimension");
}

TEST(NrrdReader, UnknownOrUnsupportedType) {
  test::TempDir dir;
  const std::string path = dir.file("type.nrrd");
  writeFile(path, "NRRD0004\ntype: quaternion\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n\n"
                  "\x01");
  expectNrrdError(readNrrd(path), path, "unknown type 'quaternion'");
  writeFile(path, "NRRD0004\ntype: int64\ndimension: 3\nsizes: 1 1 1\nendian: little\n"
                  "encoding: raw\n\n12345678");
  expectNrrdError(readNrrd(path), path, "type 'int64' is not supported");
}

TEST(NrrdReader, UnsupportedEncodingAndMissingFields) {
  test::TempDir dir;
  const std::string path = dir.file("enc.nrrd");
  writeFile(path, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1 1 1\nencoding: bzip2\n\nBZ");
  expectNrrdError(readNrrd(path), path, "encoding 'bzip2' is not supported");
  writeFile(path, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1 1 1\nencoding: zstd\n\nBZ");
  expectNrrdError(readNrrd(path), path, "unknown encoding");
  writeFile(path, "NRRD0004\ntype: uchar\ndimension: 3\nencoding: raw\n\n\x01");
  expectNrrdError(readNrrd(path), path, "missing field 'sizes'");
  writeFile(path, "NRRD0004\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n\n\x01");
  expectNrrdError(readNrrd(path), path, "missing field 'type'");
  writeFile(path, "NRRD0004\ntype: short\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n\n\x01\x02");
  expectNrrdError(readNrrd(path), path, "missing field 'endian'");
  writeFile(path, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n");
  expectNrrdError(readNrrd(path), path, "no data");
  writeFile(path, "NRRD0004\ntype: uchar\ntype: uchar\ndimension: 3\nsizes: 1 1 1\n"
                  "encoding: raw\n\n\x01");
  expectNrrdError(readNrrd(path), path, "given twice");
  writeFile(path, "NRRD0004\ntype: uchar\nthis line has no colon\n\n\x01");
  expectNrrdError(readNrrd(path), path, "not 'field: value'");
}

TEST(NrrdReader, BadOrientationAndDataFileFields) {
  test::TempDir dir;
  const std::string path = dir.file("orient.nrrd");
  const std::string head = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n";
  const std::pair<const char *, const char *> cases[] = {
      {"space: mars\n", "unknown space"},
      {"space: RAS\nspace directions: (1,0,0) (0,1,0)\n", "space directions has 2 entries"},
      {"space: RAS\nspace directions: (1,0,0) (0,1,0) (0,0\n", "missing ')'"},
      {"space: RAS\nspace directions: (1,0,0) (0,1,0) (0,0,0)\n", "is zero"},
      {"space: RAS\nspace directions: (1,0,0) (2,0,0) (0,0,1)\n", "degenerate"},
      {"space: RAS\nspace directions: (1,0) (0,1,0) (0,0,1)\n", "components"},
      {"space: RAS\nspace directions: none (0,1,0) (0,0,1)\n", "'none'"},
      {"space: RAS\nspace directions: (a,0,0) (0,1,0) (0,0,1)\n", "bad number"},
      {"space origin: (1,2,nope)\n", "bad space origin"},
      {"spacings: 1 0 1\n", "bad spacing"},
      {"spacings: 1 1\n", "spacings"},
      {"line skip: -3\n", "bad line skip"},
      {"byte skip: lots\n", "bad byte skip"},
      {"data file: x%d%d 1 2 1\n", "more than one"},
      {"data file: x%s 1 2 1\n", "integer conversion"},
      {"data file: x%d 1 2 0\n", "step is 0"},
      {"data file: x%d 5 1 1\n", "names no files"},
      {"data file: x%d 1 2 1 7\n", "sub-dimension"},
      {"data file: LIST\n", "names no files"},
      {"endian: middle\n", "bad endian"},
  };
  for (const auto &[extra, fragment] : cases) {
    SCOPED_TRACE(extra);
    writeFile(path, head + extra + "\n\x01");
    expectNrrdError(readNrrd(path), path, fragment);
  }
  // A pattern naming too many files for the sizes.
  writeFile(path, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n"
                  "data file: x%d 1 3 1\n");
  expectNrrdError(readNrrd(path), path, "gives 3 files");
  // A range naming millions of files is refused on its count, before any name is made (the
  // fuzzer found one that took 15 s to list).
  writeFile(path, "NRRD0004\ntype: short\ndimension: 3\nsizes: 256 512 113\nencoding: raw\n"
                  "endian: little\ndata file: CT.%d 2 8888106 1\n");
  expectNrrdError(readNrrd(path), path, "gives 8888105 files, sizes '256 512 113' need 113");
}

TEST(NrrdReader, ZeroLengthFile) {
  test::TempDir dir;
  const std::string path = dir.file("empty.nrrd");
  writeFile(path, "");
  expectNrrdError(readNrrd(path), path, "empty");
}

TEST(NrrdReader, NotANrrdFile) {
  test::TempDir dir;
  const std::string path = dir.file("image.png");
  writeFile(path, "\x89PNG\r\n\x1a\n" + std::string(64, '\0'));
  expectNrrdError(readNrrd(path), path, "not a NRRD file");
  writeFile(path, "NRRD0009\n");
  expectNrrdError(readNrrd(path), path, "unsupported NRRD version");
  writeFile(path, "NRRD");
  expectNrrdError(readNrrd(path), path, "NRRD");
}

TEST(NrrdReader, SurvivesMutatedHeaders) {
  test::TempDir dir;
  const std::string path = dir.file("fuzz.nrrd");
  writeFile(dir.file("slice.1"), std::string(8, '\x01'));
  writeFile(dir.file("slice.2"), std::string(8, '\x02'));
  const std::string seeds[] = {
      "NRRD0004\ntype: short\ndimension: 3\nsizes: 2 2 2\nendian: big\nencoding: raw\n"
      "space: RAS\nspace directions: (1,0,0) (0,1,0) (0,0,1)\nspace origin: (1,2,3)\n\n" +
          std::string(16, '\x07'),
      "NRRD0004\ntype: short\ndimension: 3\nsizes: 2 2 2\nendian: little\nencoding: raw\n"
      "data file: slice.%d 1 2 1\nbyte skip: 0\nline skip: 0\n",
      "NRRD0004\ntype: uchar\ndimension: 4\nsizes: 1 2 2 2\nencoding: text\n"
      "spacings: nan 1 2 3\n\n1 2 3 4 5 6 7 8\n",
      "NRRD0004\ntype: short\ndimension: 3\nsizes: 2 2 2\nendian: little\nencoding: raw\n"
      "data file: LIST\nslice.1\nslice.2\n",
  };
  std::mt19937 rng(12345);
  const std::string alphabet = "0123456789 -+.:,()%\n#abcdefnoxyzNRD\x01\xff";
  int ok = 0;
  for (int iter = 0; iter < 3000; ++iter) {
    std::string s = seeds[static_cast<std::size_t>(iter) % std::size(seeds)];
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % (s.size() + 1);
      switch (rng() % 4) {
      case 0: // replace
        if (at < s.size())
          s[at] = alphabet[rng() % alphabet.size()];
        break;
      case 1: // insert
        s.insert(at, 1, alphabet[rng() % alphabet.size()]);
        break;
      case 2: // delete a run
        s.erase(std::min(at, s.size()), rng() % 6);
        break;
      default: // insert a large number
        s.insert(at, "99999999999");
        break;
      }
    }
    writeFile(path, s);
    Result<ScalarVolume> r = readNrrd(path);
    if (r) {
      ++ok;
      EXPECT_EQ(r->data.size(), r->sampleCount());
    } else {
      EXPECT_NE(r.error().message.find("NRRD " + path + ": "), std::string::npos)
          << r.error().message;
    }
  }
  EXPECT_GT(ok, 0);
}

// ---------------------------------------------------------------------------------------------
// Real data sets in the shared folder (skipped where absent).

TEST(NrrdReader, SharedDataVtkHeadsq) {
  const std::string path = test::sharedDataDir() + "/vtk-headsq/quarter.nhdr";
  if (!fs::exists(path))
    GTEST_SKIP() << "shared data not found at " << test::sharedDataDir();
  Result<ScalarVolume> r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(64, 64, 93));
  EXPECT_TRUE(r->placement.spacing.isApprox(Eigen::Vector3d(3.2, 3.2, 1.5)));
  const auto [lo, hi] = std::minmax_element(r->data.begin(), r->data.end());
  EXPECT_EQ(*lo, 0.0f);
  EXPECT_EQ(*hi, 3926.0f);
}

TEST(NrrdReader, SharedDataStanfordCThead) {
  const std::string path = test::sharedDataDir() + "/stanford-CThead/CThead.nhdr";
  if (!fs::exists(path))
    GTEST_SKIP() << "shared data not found at " << test::sharedDataDir();
  Result<ScalarVolume> r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(256, 256, 113));
  EXPECT_TRUE(r->placement.spacing.isApprox(Eigen::Vector3d(1, 1, 2)));
  const auto [lo, hi] = std::minmax_element(r->data.begin(), r->data.end());
  EXPECT_GE(*lo, 0.0f); // big-endian read: no negative noise
  EXPECT_EQ(*hi, 3272.0f);
}

TEST(NrrdReader, SharedDataGzipFloatWithSpaceDirections) {
  const std::string path = test::sharedDataDir() + "/fnndsc-mr-avf-nrrd/avf_float_32.nrrd";
  if (!fs::exists(path))
    GTEST_SKIP() << "shared data not found at " << test::sharedDataDir();
  Result<ScalarVolume> r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(74, 93, 20));
  EXPECT_NEAR(r->placement.spacing[0], 0.722656, 1e-6);
  EXPECT_NEAR(r->placement.spacing[2], 1.0, 1e-12);
  Eigen::Matrix3d dirExpected = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  EXPECT_TRUE(r->placement.direction.isApprox(dirExpected));
  EXPECT_TRUE(r->placement.origin.isApprox(Eigen::Vector3d(26.376944, 33.242177, -9.5), 1e-6));
  const auto [lo, hi] = std::minmax_element(r->data.begin(), r->data.end());
  EXPECT_GE(*lo, 0.0f);
  EXPECT_NEAR(*hi, 2509.886f, 0.01f);
}

TEST(NrrdReader, SharedDataVoreenNucleon) {
  const std::string path = test::sharedDataDir() + "/voreen-nucleon/nucleon.nrrd";
  if (!fs::exists(path))
    GTEST_SKIP() << "shared data not found at " << test::sharedDataDir();
  Result<ScalarVolume> r = readNrrd(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(41, 41, 41));
  EXPECT_GT(*std::max_element(r->data.begin(), r->data.end()), 0.0f);
}

} // namespace
} // namespace btv
