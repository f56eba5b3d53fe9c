#include "io/BtvFile.h"

#include "TestUtil.h"
#include "io/LoadScan.h"
#include "scene/Pipeline.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <random>

using namespace btv;

namespace {

BTVolume sampleVolume(PartitionKind pk) {
  BTVolume v(pk, {3, 4, 2}, {-1, 2, 5}, Continuity::C1Soft);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1000.0f, 3000.0f);
  for (std::size_t s = 0; s < v.weightCount(); ++s)
    if (v.slotInDomain(s))
      v.setWeight(s, u(rng));
  v.placement.spacing = {0.5, 0.6, 2.5};
  v.placement.direction << 0, 0, -1, 1, 0, 0, 0, -1, 0;
  v.placement.origin = {-120.5, 33.0, 7.25};
  v.metadata["filter"] = "bspline";
  v.metadata["source"] = "head ct";
  return v;
}

std::vector<char> readAll(const std::filesystem::path &p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
void writeAll(const std::filesystem::path &p, const std::vector<char> &b) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(b.data(), static_cast<std::streamsize>(b.size()));
}

} // namespace

class BtvFileP : public ::testing::TestWithParam<PartitionKind> {};

TEST_P(BtvFileP, RoundTripFp32AndFp16) {
  const test::TempDir dir;
  for (Precision prec : {Precision::Float32, Precision::Float16}) {
    BTVolume v = sampleVolume(GetParam());
    v.setPrecision(prec);
    if (prec == Precision::Float16)
      v.pruning = BTVolume::Pruning{-1000.0f, 2.0f, 2, {2, 2, 1}, {1, 0, 0, 1}};
    const std::string path = (dir.path() / "v.btv").string();
    ASSERT_TRUE(writeBtv(v, path));
    auto r = readBtv(path);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->dims(), v.dims());
    EXPECT_EQ(r->latticeOffset(), v.latticeOffset());
    EXPECT_EQ(r->partitionKind(), v.partitionKind());
    EXPECT_EQ(r->continuity(), v.continuity());
    EXPECT_EQ(r->precision(), prec);
    EXPECT_EQ(r->placement, v.placement);
    EXPECT_EQ(r->metadata, v.metadata);
    EXPECT_EQ(r->pruning, v.pruning);
    if (prec == Precision::Float32)
      EXPECT_EQ(r->weights32(), v.weights32());
    else
      EXPECT_EQ(r->weights16(), v.weights16());
    auto h = readBtvHeader(path);
    ASSERT_TRUE(h);
    EXPECT_EQ(h->weightCount, v.weightCount());
    EXPECT_EQ(h->pruned, v.pruning.has_value());
  }
}

INSTANTIATE_TEST_SUITE_P(All, BtvFileP, ::testing::ValuesIn(kAllPartitions), test::PartitionName());

TEST(BtvFile, TruncatedFilesGiveClearErrors) {
  const test::TempDir dir;
  const auto full = dir.path() / "full.btv";
  ASSERT_TRUE(writeBtv(sampleVolume(PartitionKind::FaceDivided), full.string()));
  const auto bytes = readAll(full);
  const auto cut = dir.path() / "cut.btv";
  for (std::size_t n = 0; n + 1 < bytes.size(); n += (n < 400 ? 1 : 97)) {
    writeAll(cut, std::vector<char>(bytes.begin(), bytes.begin() + static_cast<long>(n)));
    auto r = readBtv(cut.string());
    ASSERT_FALSE(r) << "accepted a file cut at " << n << " bytes";
    EXPECT_NE(r.error().message.find("cut.btv"), std::string::npos) << r.error().message;
  }
}

TEST(BtvFile, CorruptBytesAreDetected) {
  const test::TempDir dir;
  const auto full = dir.path() / "full.btv";
  ASSERT_TRUE(writeBtv(sampleVolume(PartitionKind::Freudenthal), full.string()));
  const auto bytes = readAll(full);
  const auto bad = dir.path() / "bad.btv";
  std::mt19937 rng(1);
  for (int n = 0; n < 200; ++n) {
    auto b = bytes;
    const std::size_t at = std::uniform_int_distribution<std::size_t>(0, b.size() - 1)(rng);
    b[at] = static_cast<char>(b[at] ^ (1 << (n % 8)));
    writeAll(bad, b);
    auto r = readBtv(bad.string());
    EXPECT_FALSE(r) << "flipped byte " << at << " was not detected";
  }
}

// A header whose dims disagree with the stored weights (checksum recomputed, so only the
// consistency checks can catch it).
TEST(BtvFile, DimsThatDoNotMatchTheData) {
  const test::TempDir dir;
  const auto path = dir.path() / "dims.btv";
  ASSERT_TRUE(writeBtv(sampleVolume(PartitionKind::Freudenthal), path.string()));
  auto b = readAll(path);
  // HEAD payload starts after magic (8) + tag (4) + length (8); dims follow the version (4).
  const std::size_t payload = 20;
  std::uint64_t len = 0;
  std::memcpy(&len, b.data() + 12, 8);
  const std::int32_t dimsX = 5;
  std::memcpy(b.data() + payload + 4, &dimsX, 4);
  uLong crc = crc32(0L, reinterpret_cast<const Bytef *>(b.data() + 8), 4);
  crc = crc32(crc, reinterpret_cast<const Bytef *>(b.data() + payload), static_cast<uInt>(len));
  const auto c = static_cast<std::uint32_t>(crc);
  std::memcpy(b.data() + payload + len, &c, 4);
  writeAll(path, b);
  auto r = readBtv(path.string());
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("does not match the dims"), std::string::npos)
      << r.error().message;
}

TEST(BtvFile, MissingAndForeignFiles) {
  auto r = readBtv("/nonexistent/x.btv");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("/nonexistent/x.btv"), std::string::npos);
  const test::TempDir dir;
  writeAll(dir.path() / "empty.btv", {});
  EXPECT_FALSE(readBtv((dir.path() / "empty.btv").string()));
  writeAll(dir.path() / "text.btv", {'N', 'R', 'R', 'D', '0', '0', '0', '4', '\n'});
  auto t = readBtv((dir.path() / "text.btv").string());
  ASSERT_FALSE(t);
  EXPECT_NE(t.error().message.find("not a .btv file"), std::string::npos);
}

namespace btv {
namespace {

// Version 2: an on-demand volume stores its brick table and only its converted bricks' weights,
// and reads back the same (the rest zero); version-1 files and dense volumes are unchanged.
TEST(BtvFile, OnDemandVolumeStoresOnlyItsBricks) {
  auto scan = loadScan("ml:24");
  ASSERT_TRUE(scan) << scan.error().message;
  for (PartitionKind pk : kAllPartitions)
    for (PrecisionPolicy prec : {PrecisionPolicy::Float32, PrecisionPolicy::Float16}) {
      SCOPED_TRACE(testing::Message() << toString(pk));
      Pipeline::Options po;
      po.precision = prec;
      auto v = Pipeline::convertFor(scan.value(), {FilterKind::BSpline, pk, Continuity::C0}, {0.5f},
                                    po, {}, 2);
      ASSERT_TRUE(v) << v.error().message;
      ASSERT_LT(v->coverage->converted, v->coverage->present->size());
      const std::string path = testing::TempDir() + "/on-demand.btv";
      ASSERT_TRUE(writeBtv(v.value(), path));
      auto dense = Pipeline::convert(scan.value(), {FilterKind::BSpline, pk, Continuity::C0}, po);
      ASSERT_TRUE(dense);
      const std::string densePath = testing::TempDir() + "/dense.btv";
      ASSERT_TRUE(writeBtv(dense.value(), densePath));
      EXPECT_LT(std::filesystem::file_size(path), std::filesystem::file_size(densePath));
      auto r = readBtv(path);
      ASSERT_TRUE(r) << r.error().message;
      ASSERT_TRUE(r->coverage);
      EXPECT_EQ(*r->coverage->present, *v->coverage->present);
      EXPECT_EQ(r->coverage->isovalues, v->coverage->isovalues);
      EXPECT_EQ(r->coverage->brickSize, 2);
      EXPECT_EQ(r->weights32(), v->weights32());
      EXPECT_EQ(r->weights16(), v->weights16());
      EXPECT_EQ(readBtvHeader(path)->version, 2u);
      EXPECT_EQ(readBtvHeader(densePath)->version, 1u);
      // A cut in the weights is reported, not read as zeros.
      const auto size = std::filesystem::file_size(path);
      std::filesystem::resize_file(path, size - 40);
      EXPECT_FALSE(readBtv(path));
    }
}

} // namespace
} // namespace btv
