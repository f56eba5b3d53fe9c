// Tests of the SLC reader.
#include "ReaderTestSupport.h"

namespace btv {
namespace {

using namespace test;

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

} // namespace
} // namespace btv
