// Tests of the NIfTI and Analyze reader.
#include "ReaderTestSupport.h"

namespace btv {
namespace {

using namespace test;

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

} // namespace
} // namespace btv
