// libFuzzer target for the DICOM path: the input is written to a file and goes through exactly
// what a user's file goes through: scanDicom (header scan, series grouping, geometry planning),
// loadDicomSeries for every series with a usable geometry, and readDicomFrame (full parse and
// pixel decoding through DCMTK's codecs). Any error result is fine; a crash, a hang, a leak or
// an ASan report is a bug.
#include "io/Dicom.h"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace {
const std::string &inputPath() {
  static const std::string path = [] {
    auto d =
        std::filesystem::temp_directory_path() / ("btv-fuzz-dicom-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return (d / "input.dcm").string();
  }();
  return path;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
  const std::string &path = inputPath();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char *>(data), static_cast<std::streamsize>(size));
  }
  auto scan = btv::scanDicom(path);
  if (scan) {
    for (const btv::DicomSeries &s : scan.value().series)
      if (s.geometry && s.geometry.value().dims.cast<double>().prod() < 1 << 24)
        (void)btv::loadDicomSeries(s);
  }
  (void)btv::readDicomFrame(path);
  return 0;
}
