#include "io/RawReader.h"

#include "TestUtil.h"

#include <gtest/gtest.h>

#include <algorithm>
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

namespace fs = std::filesystem;

void writeBytes(const std::string &path, const std::vector<unsigned char> &bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char *>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

/// Appends `v` as `n` bytes in the given byte order.
void put(std::vector<unsigned char> &out, std::uint64_t v, int n, Endian e) {
  for (int i = 0; i < n; ++i) {
    const int shift = 8 * (e == Endian::Little ? i : n - 1 - i);
    out.push_back(static_cast<unsigned char>((v >> shift) & 0xff));
  }
}

template <typename T> std::uint64_t bitsOf(T v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof(T));
  return bits;
}

TEST(RawReader, SampleTypeNames) {
  const SampleType all[] = {SampleType::UInt8,   SampleType::Int8,   SampleType::UInt16,
                            SampleType::Int16,   SampleType::UInt32, SampleType::Int32,
                            SampleType::Float32, SampleType::Float64};
  const int bytes[] = {1, 1, 2, 2, 4, 4, 4, 8};
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(parseSampleType(toString(all[i])), all[i]);
    EXPECT_EQ(sampleBytes(all[i]), bytes[i]);
  }
  EXPECT_EQ(parseSampleType("INT16"), SampleType::Int16);
  EXPECT_EQ(toString(SampleType::Float32), "float32");
  EXPECT_FALSE(parseSampleType("short").has_value());
  EXPECT_FALSE(parseSampleType("").has_value());
  EXPECT_FALSE(parseSampleType("int64").has_value());
}

TEST(RawReader, DecodeAllTypesBothEndians) {
  for (Endian e : {Endian::Little, Endian::Big}) {
    std::vector<unsigned char> b;
    std::vector<float> out(2);

    b.clear();
    put(b, 200, 1, e);
    put(b, 0xff, 1, e);
    ASSERT_TRUE(decodeSamples(b.data(), 2, SampleType::UInt8, e, out.data()));
    EXPECT_EQ(out[0], 200.0f);
    EXPECT_EQ(out[1], 255.0f);
    ASSERT_TRUE(decodeSamples(b.data(), 2, SampleType::Int8, e, out.data()));
    EXPECT_EQ(out[0], -56.0f);
    EXPECT_EQ(out[1], -1.0f);

    b.clear();
    put(b, 0xfc18, 2, e); // -1000 as int16
    put(b, 3926, 2, e);
    ASSERT_TRUE(decodeSamples(b.data(), 2, SampleType::Int16, e, out.data()));
    EXPECT_EQ(out[0], -1000.0f);
    EXPECT_EQ(out[1], 3926.0f);
    ASSERT_TRUE(decodeSamples(b.data(), 2, SampleType::UInt16, e, out.data()));
    EXPECT_EQ(out[0], 64536.0f);

    b.clear();
    put(b, 0xfffffffeu, 4, e);
    put(b, 70000, 4, e);
    ASSERT_TRUE(decodeSamples(b.data(), 2, SampleType::Int32, e, out.data()));
    EXPECT_EQ(out[0], -2.0f);
    EXPECT_EQ(out[1], 70000.0f);
    ASSERT_TRUE(decodeSamples(b.data(), 2, SampleType::UInt32, e, out.data()));
    EXPECT_EQ(out[0], 4294967294.0f);

    b.clear();
    put(b, bitsOf(-1.5f), 4, e);
    put(b, bitsOf(1024.25f), 4, e);
    ASSERT_TRUE(decodeSamples(b.data(), 2, SampleType::Float32, e, out.data()));
    EXPECT_EQ(out[0], -1.5f);
    EXPECT_EQ(out[1], 1024.25f);

    b.clear();
    put(b, bitsOf(-2.75), 8, e);
    put(b, bitsOf(1e6), 8, e);
    ASSERT_TRUE(decodeSamples(b.data(), 2, SampleType::Float64, e, out.data()));
    EXPECT_EQ(out[0], -2.75f);
    EXPECT_EQ(out[1], 1e6f);
  }
}

TEST(RawReader, DecodeUnalignedInput) {
  std::vector<unsigned char> b = {0};
  put(b, 0x1234, 2, Endian::Big);
  put(b, 0x5678, 2, Endian::Big);
  std::vector<float> out(2);
  ASSERT_TRUE(decodeSamples(b.data() + 1, 2, SampleType::UInt16, Endian::Big, out.data()));
  EXPECT_EQ(out[0], 4660.0f);
  EXPECT_EQ(out[1], 22136.0f);
  EXPECT_FALSE(decodeSamples(nullptr, 2, SampleType::UInt16, Endian::Big, out.data()));
  EXPECT_TRUE(decodeSamples(nullptr, 0, SampleType::UInt16, Endian::Big, nullptr));
}

TEST(RawReader, ReadsLittleEndianInt16) {
  test::TempDir dir;
  const std::string path = dir.file("vol.raw");
  std::vector<unsigned char> b;
  for (int i = 0; i < 4 * 3 * 2; ++i)
    put(b, static_cast<std::uint64_t>(static_cast<std::uint16_t>(i * 100 - 1000)), 2,
        Endian::Little);
  writeBytes(path, b);

  RawDescription d;
  d.dims = {4, 3, 2};
  d.type = SampleType::Int16;
  d.spacing = {0.5, 0.75, 2.0};
  Result<ScalarVolume> r = readRaw(path, d);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->dims, Eigen::Vector3i(4, 3, 2));
  ASSERT_EQ(r->data.size(), 24u);
  EXPECT_EQ(r->at(0, 0, 0), -1000.0f);
  EXPECT_EQ(r->at(1, 0, 0), -900.0f);
  EXPECT_EQ(r->at(0, 1, 0), -600.0f);
  EXPECT_EQ(r->at(3, 2, 1), 1300.0f);
  EXPECT_EQ(r->placement.spacing, Eigen::Vector3d(0.5, 0.75, 2.0));
  EXPECT_EQ(r->placement.direction, Eigen::Matrix3d::Identity());
  EXPECT_EQ(r->source, path);
}

TEST(RawReader, ReadsBigEndianFloat32AfterHeader) {
  test::TempDir dir;
  const std::string path = dir.file("vol.bin");
  std::vector<unsigned char> b(7, 0xAB); // header to skip
  for (int i = 0; i < 8; ++i)
    put(b, bitsOf(static_cast<float>(i) * 0.5f - 1.0f), 4, Endian::Big);
  writeBytes(path, b);

  RawDescription d;
  d.dims = {2, 2, 2};
  d.type = SampleType::Float32;
  d.endian = Endian::Big;
  d.headerSkip = 7;
  Result<ScalarVolume> r = readRaw(path, d);
  ASSERT_TRUE(r) << r.error().message;
  for (int i = 0; i < 8; ++i)
    EXPECT_EQ(r->data[static_cast<std::size_t>(i)], static_cast<float>(i) * 0.5f - 1.0f);
}

TEST(RawReader, ReadsFloat64) {
  test::TempDir dir;
  const std::string path = dir.file("vol.f64");
  std::vector<unsigned char> b;
  for (int i = 0; i < 3; ++i)
    put(b, bitsOf(i * 1.25), 8, Endian::Little);
  writeBytes(path, b);
  RawDescription d;
  d.dims = {3, 1, 1};
  d.type = SampleType::Float64;
  Result<ScalarVolume> r = readRaw(path, d);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data, (std::vector<float>{0.0f, 1.25f, 2.5f}));
}

TEST(RawReader, ShortFileNamesBothSizes) {
  test::TempDir dir;
  const std::string path = dir.file("short.raw");
  writeBytes(path, std::vector<unsigned char>(100, 0));
  RawDescription d;
  d.dims = {64, 64, 93};
  d.type = SampleType::Int16;
  Result<ScalarVolume> r = readRaw(path, d);
  ASSERT_FALSE(r);
  const std::string &m = r.error().message;
  EXPECT_NE(m.find("raw volume " + path), std::string::npos) << m;
  EXPECT_NE(m.find("expected 761856 bytes"), std::string::npos) << m;
  EXPECT_NE(m.find("64\u00d764\u00d793 int16 after a 0-byte header"), std::string::npos) << m;
  EXPECT_NE(m.find("the file has 100"), std::string::npos) << m;
}

TEST(RawReader, LongFileIsAnError) {
  test::TempDir dir;
  const std::string path = dir.file("long.raw");
  writeBytes(path, std::vector<unsigned char>(30, 0));
  RawDescription d;
  d.dims = {3, 3, 3};
  d.headerSkip = 2;
  Result<ScalarVolume> r = readRaw(path, d);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("expected 29 bytes"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("the file has 30"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("long.raw"), std::string::npos);
}

TEST(RawReader, MissingFile) {
  test::TempDir dir;
  RawDescription d;
  d.dims = {1, 1, 1};
  Result<ScalarVolume> r = readRaw(dir.file("absent.raw"), d);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("absent.raw"), std::string::npos);
  EXPECT_NE(r.error().message.find("not found"), std::string::npos);
}

TEST(RawReader, ZeroLengthFile) {
  test::TempDir dir;
  const std::string path = dir.file("empty.raw");
  writeBytes(path, {});
  RawDescription d;
  d.dims = {2, 2, 2};
  Result<ScalarVolume> r = readRaw(path, d);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("empty.raw"), std::string::npos);
  EXPECT_NE(r.error().message.find("the file has 0"), std::string::npos) << r.error().message;
}

TEST(RawReader, RejectsBadDimsAndSpacing) {
  test::TempDir dir;
  const std::string path = dir.file("one.raw");
  writeBytes(path, {7});
  RawDescription d;
  d.dims = {1, 0, 1};
  Result<ScalarVolume> r = readRaw(path, d);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("positive"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("one.raw"), std::string::npos);

  d.dims = {1, -5, 1};
  EXPECT_FALSE(readRaw(path, d));

  d.dims = {1, 1, 1};
  d.spacing = {1.0, 0.0, 1.0};
  r = readRaw(path, d);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("spacing"), std::string::npos);

  d.spacing = {1.0, 1.0, 1.0};
  r = readRaw(path, d);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->data[0], 7.0f);
}

TEST(RawReader, RefusesHugeVolumes) {
  test::TempDir dir;
  const std::string path = dir.file("one.raw");
  writeBytes(path, {7});
  RawDescription d;
  d.dims = {65536, 65536, 8}; // 2^35 samples
  Result<ScalarVolume> r = readRaw(path, d);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("too large"), std::string::npos) << r.error().message;

  d.dims = {2147483647, 2147483647, 2147483647};
  r = readRaw(path, d);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("too large"), std::string::npos) << r.error().message;

  d.dims = {1, 1, 1};
  d.headerSkip = UINT64_MAX;
  r = readRaw(path, d);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("one.raw"), std::string::npos) << r.error().message;
}

TEST(RawReader, ReportsProgressAndHonoursCancel) {
  test::TempDir dir;
  const std::string path = dir.file("big.raw");
  writeBytes(path, std::vector<unsigned char>(std::size_t{10} << 20, 1)); // several read blocks
  RawDescription d;
  d.dims = {1024, 1024, 5};
  d.type = SampleType::Int16;

  auto runs = test::runWithProgressThenCancel(
      [&](const ProgressSink &s) { return readRaw(path, d, s); }, 2);
  ASSERT_TRUE(runs.first);
  EXPECT_EQ(runs.first->data.back(), 257.0f);
  ASSERT_FALSE(runs.cancelled);
  EXPECT_NE(runs.cancelled.error().message.find("cancelled"), std::string::npos);
  EXPECT_NE(runs.cancelled.error().message.find("big.raw"), std::string::npos);
}

TEST(RawReader, SharedDataSlices) {
  const std::string shared = test::sharedDataDir();
  const std::string quarter = shared + "/vtk-headsq/quarter.50";
  const std::string ct = shared + "/stanford-CThead/CThead.60";
  if (!fs::exists(quarter) || !fs::exists(ct))
    GTEST_SKIP() << "shared data not found at " << shared;

  RawDescription d;
  d.dims = {64, 64, 1};
  d.type = SampleType::Int16;
  Result<ScalarVolume> q = readRaw(quarter, d);
  ASSERT_TRUE(q) << q.error().message;
  const auto [qmin, qmax] = std::minmax_element(q->data.begin(), q->data.end());
  EXPECT_GE(*qmin, 0.0f);
  EXPECT_LE(*qmax, 3926.0f);
  EXPECT_GT(*qmax, 1000.0f);

  d.dims = {256, 256, 1};
  d.endian = Endian::Big;
  Result<ScalarVolume> c = readRaw(ct, d);
  ASSERT_TRUE(c) << c.error().message;
  const auto [cmin, cmax] = std::minmax_element(c->data.begin(), c->data.end());
  EXPECT_GE(*cmin, 0.0f);
  EXPECT_LE(*cmax, 3272.0f);
  EXPECT_GT(*cmax, 1000.0f);
}

} // namespace
} // namespace btv
