#include "io/LoadScan.h"

#include "io/NrrdReader.h"

#include <algorithm>
#include <filesystem>

namespace btv {

Result<ScalarVolume> loadScan(const std::string &path, const std::optional<RawDescription> &raw,
                              const ProgressSink &progress) {
  if (raw)
    return readRaw(path, *raw, progress);
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".nrrd" || ext == ".nhdr")
    return readNrrd(path, progress);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    return makeError("open " + path + ": no such file");
  return makeError("open " + path + ": unknown format '" + ext +
                   "' (give --dims and --type to read it as raw, or use an NRRD header)");
}

} // namespace btv
