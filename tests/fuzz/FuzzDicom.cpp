// libFuzzer target for the DICOM path: parse a file from memory, extract its slices and geometry,
// and decode every frame through DCMTK's codecs. Any error result is fine; a crash, a hang, a leak
// or an ASan report is a bug.
#include "io/Dicom.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
  (void)btv::parseDicomBuffer(std::string_view(reinterpret_cast<const char *>(data), size));
  return 0;
}
