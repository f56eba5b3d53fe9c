// Tests of the MetaImage reader.
#include "ReaderTestSupport.h"

namespace btv {
namespace {

using namespace test;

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

} // namespace
} // namespace btv
