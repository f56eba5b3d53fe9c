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
    auto series = selectSeries(scan.value(), options.series);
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
  return applyCrop(loadWhole(input, options, progress), options.crop);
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
