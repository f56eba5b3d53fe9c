// libFuzzer target for the header-driven volume readers: the first input byte picks NRRD,
// MetaImage, NIfTI, SLC or raw; the rest is written to a file with that format's extension and
// opened through loadScan, exactly as a user's file would be. Any error result is fine; a crash,
// a hang, a leak or an ASan report is a bug.
#include "io/LoadScan.h"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {
const std::filesystem::path &workDir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("btv-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
  if (size < 1)
    return 0;
  static const char *const kExt[] = {".nhdr", ".nrrd", ".mhd", ".mha", ".nii", ".slc", ".raw"};
  const unsigned pick = data[0] % 7;
  const auto path = workDir() / (std::string("input") + kExt[pick]);
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char *>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  btv::LoadOptions options;
  if (pick == 6 && size >= 5) {
    // Raw: dims and type from the next bytes, the rest as samples.
    btv::RawDescription d;
    d.dims = {1 + data[1] % 32, 1 + data[2] % 32, 1 + data[3] % 32};
    d.type = static_cast<btv::SampleType>(data[4] % 8);
    d.endian = (data[4] & 0x80) ? btv::Endian::Big : btv::Endian::Little;
    d.headerSkip = 4;
    options.raw = d;
  }
  (void)btv::loadScan(path.string(), options);
  return 0;
}
