#include "io/LoadScan.h"

#include "io/Dicom.h"
#include "io/MetaImageReader.h"
#include "io/NiftiReader.h"
#include "io/NrrdReader.h"
#include "io/SlcReader.h"
#include "io/Synthetic.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>

namespace btv {

namespace fs = std::filesystem;

namespace {
std::string lowerExtension(const std::string &path) {
  std::string name = fs::path(path).filename().string();
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (name.size() > 7 && name.compare(name.size() - 7, 7, ".nii.gz") == 0)
    return ".nii.gz";
  return fs::path(name).extension().string();
}
} // namespace

std::string_view toString(ScanFormat format) {
  switch (format) {
  case ScanFormat::Dicom:
    return "DICOM";
  case ScanFormat::Nrrd:
    return "NRRD";
  case ScanFormat::MetaImage:
    return "MetaImage";
  case ScanFormat::Nifti:
    return "NIfTI";
  case ScanFormat::Slc:
    return "SLC";
  case ScanFormat::Raw:
    return "raw";
  case ScanFormat::Synthetic:
    return "synthetic";
  case ScanFormat::Unknown:
    break;
  }
  return "unknown";
}

ScanFormat detectFormat(const std::string &input) {
  if (isSyntheticSpec(input))
    return ScanFormat::Synthetic;
  std::error_code ec;
  if (fs::is_directory(input, ec))
    return ScanFormat::Dicom;
  const std::string ext = lowerExtension(input);
  if (ext == ".nrrd" || ext == ".nhdr")
    return ScanFormat::Nrrd;
  if (ext == ".mhd" || ext == ".mha")
    return ScanFormat::MetaImage;
  if (ext == ".nii" || ext == ".nii.gz" || ext == ".hdr" || ext == ".img")
    return ScanFormat::Nifti;
  if (ext == ".slc")
    return ScanFormat::Slc;
  std::string name = fs::path(input).filename().string();
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".dcm" || ext == ".dicom" || name == "dicomdir" || looksLikeDicom(input))
    return ScanFormat::Dicom;
  return ScanFormat::Unknown;
}

Result<ScalarVolume> applyCrop(Result<ScalarVolume> scan, const std::optional<Region> &crop) {
  if (!scan || !crop)
    return scan;
  return cropScan(scan.value(), *crop);
}

namespace {

Result<ScalarVolume> loadWhole(const std::string &input, const LoadOptions &options,
                               const ProgressSink &progress) {
  if (options.raw)
    return readRaw(input, *options.raw, progress);
  const ScanFormat format = detectFormat(input);
  switch (format) {
  case ScanFormat::Synthetic:
    return makeSynthetic(input, progress);
  case ScanFormat::Nrrd:
    return readNrrd(input, progress);
  case ScanFormat::MetaImage:
    return readMetaImage(input, progress);
  case ScanFormat::Nifti:
    return readNifti(input, progress);
  case ScanFormat::Slc:
    return readSlc(input, progress);
  case ScanFormat::Dicom: {
    // Scanning is the first tenth of the work; decoding the slices the rest.
    ProgressSink scanSink{[&](double f) { progress.report(0.1 * f); }, progress.cancel};
    auto scan = scanDicom(input, scanSink);
    if (!scan)
      return scan.error();
    auto series = selectSeries(scan.value(), options.series, options.volume);
    if (!series)
      return series.error();
    ProgressSink loadSink{[&](double f) { progress.report(0.1 + 0.9 * f); }, progress.cancel};
    return loadDicomSeries(*series.value(), loadSink);
  }
  case ScanFormat::Raw:
  case ScanFormat::Unknown:
    break;
  }
  std::error_code ec;
  if (!fs::exists(input, ec))
    return makeError("open " + input + ": no such file or folder");
  return makeError("open " + input + ": unknown format '" + lowerExtension(input) +
                   "' (give --dims and --type to read it as raw; known formats are DICOM, NRRD, "
                   "MetaImage, NIfTI and SLC, and the signals ml:N and sphere:N)");
}

} // namespace

Result<ScalarVolume> loadScan(const std::string &input, const LoadOptions &options,
                              const ProgressSink &progress) {
  if (!options.orientation.empty())
    if (auto m = orientationMatrix(options.orientation); !m)
      return makeError(input + ": " + m.error().message);
  return applyCrop(applyOrientation(loadWhole(input, options, progress), options.orientation),
                   options.crop);
}

Result<Eigen::Matrix3d> orientationMatrix(const std::string &letters) {
  const std::string usage = "orientation '" + letters +
                            "' is not three letters of L/R, P/A and S/I, one of each pair "
                            "(such as LPS or LPI)";
  if (letters.size() != 3)
    return makeError(usage);
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  bool used[3] = {false, false, false};
  for (int a = 0; a < 3; ++a) {
    const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(letters[a])));
    const int axis = (c == 'L' || c == 'R')   ? 0
                     : (c == 'P' || c == 'A') ? 1
                     : (c == 'S' || c == 'I') ? 2
                                              : -1;
    if (axis < 0 || used[axis])
      return makeError(usage);
    used[axis] = true;
    m(axis, a) = (c == 'L' || c == 'P' || c == 'S') ? 1.0 : -1.0;
  }
  return m;
}

Result<ScalarVolume> applyOrientation(Result<ScalarVolume> scan, const std::string &letters) {
  if (!scan || letters.empty())
    return scan;
  auto m = orientationMatrix(letters);
  if (!m)
    return makeError(scan->source + ": " + m.error().message);
  if (!scan->placement.assumed) {
    scan->warnings.push_back("the orientation " + letters + " was not applied: " +
                             std::filesystem::path(scan->source).filename().string() +
                             " gives its own");
    return scan;
  }
  scan->placement.direction = m.value();
  scan->metadata["orientation.assumed"] = letters;
  return scan;
}

std::pair<float, float> valueRange(const ScalarVolume &volume) {
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (float v : volume.data) {
    if (!std::isfinite(v))
      continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (lo > hi)
    return {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::quiet_NaN()};
  return {lo, hi};
}

} // namespace btv
