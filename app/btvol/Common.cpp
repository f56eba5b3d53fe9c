#include "Common.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <sstream>

namespace btvol {

namespace {
template <typename Parse>
CLI::Validator nameValidator(const std::string &what, const std::string &names, Parse parse) {
  return CLI::Validator(
      [=](std::string &s) -> std::string {
        if (parse(s))
          return {};
        return what + " '" + s + "' is not one of: " + names;
      },
      names);
}
} // namespace

btv::FilterSpec FilterInput::spec() const {
  return {*btv::parseFilter(filter), *btv::parsePartition(partition),
          *btv::parseContinuity(continuity)};
}

void addFilterInput(CLI::App *cmd, FilterInput &in, const std::string &what) {
  cmd->add_option("--filter", in.filter, "Reconstruction filter" + what)
      ->check(filterValidator())
      ->capture_default_str();
  cmd->add_option("--partition", in.partition, "Tetrahedral partition" + what)
      ->check(partitionValidator())
      ->capture_default_str();
  cmd->add_option("--continuity", in.continuity, "Continuity mode" + what)
      ->check(continuityValidator())
      ->capture_default_str();
}

CLI::Validator filterValidator() {
  return nameValidator("filter", "bspline, catmull-rom, gauss0.5, gauss0.6, gauss0.7",
                       [](const std::string &s) { return btv::parseFilter(s).has_value(); });
}
CLI::Validator partitionValidator() {
  return nameValidator("partition", "freudenthal, face-divided, face-centered",
                       [](const std::string &s) { return btv::parsePartition(s).has_value(); });
}
CLI::Validator continuityValidator() {
  return nameValidator("continuity", "c0, c1, c1-soft",
                       [](const std::string &s) { return btv::parseContinuity(s).has_value(); });
}

int fail(const std::string &message, int status) {
  std::cerr << "btvol: " << message << "\n";
  return status;
}

std::string formatBytes(double bytes) {
  const char *units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  int u = 0;
  while (bytes >= 1024.0 && u < 4) {
    bytes /= 1024.0;
    ++u;
  }
  std::ostringstream s;
  s.precision(u == 0 ? 0 : 1);
  s << std::fixed << bytes << " " << units[u];
  return s.str();
}

std::function<void(double)> terminalProgress(const std::string &label) {
  if (!isatty(STDERR_FILENO))
    return {};
  return [label, last = -1](double f) mutable {
    const int pct = static_cast<int>(f * 100.0);
    if (pct == last)
      return;
    last = pct;
    std::fprintf(stderr, "\r%s %3d%%%s", label.c_str(), pct, pct >= 100 ? "\n" : "");
    std::fflush(stderr);
  };
}

} // namespace btvol

namespace btvol {

void addScanInput(CLI::App *cmd, ScanInput &in) {
  cmd->add_option("input", in.input,
                  "Scan: DICOM folder, file or DICOMDIR; .nrrd/.nhdr; .mhd/.mha; .nii/.nii.gz; "
                  ".slc; a raw file with --dims and --type; or a signal ml:N / sphere:N")
      ->required();
  cmd->add_option("--series", in.series,
                  "DICOM: the series to use, by index (as 'btvol scan' lists) or UID");
  cmd->add_option("--volume", in.volume,
                  "DICOM: the volume of a series with several (echoes, magnitude and phase, time "
                  "points), 1-based, as 'btvol scan' lists them")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--dims", in.dims, "Raw input: samples per axis X Y Z")->expected(3);
  cmd->add_option("--type", in.type,
                  "Raw input: uint8|int8|uint16|int16|float32 (also uint32, int32, float64)");
  cmd->add_option("--endian", in.endian, "Raw input: little|big")
      ->check(CLI::IsMember({"little", "big"}));
  cmd->add_option("--spacing", in.spacing, "Raw input: sample spacing SX SY SZ in mm")->expected(3);
  cmd->add_option("--header-skip", in.headerSkip, "Raw input: bytes to skip before the samples");
  cmd->add_option("--crop", in.crop,
                  "Keep only the samples X0:X1,Y0:Y1,Z0:Z1 (inclusive indices; an empty end runs "
                  "to the edge, as in 0:,100:399,:)");
  cmd->add_option("--orientation", in.orientation,
                  "For a file that gives no orientation: the patient directions its x, y and z "
                  "run towards, such as LPI (x left, y back, z down); default LPS");
}

btv::Result<btv::LoadOptions> loadOptions(const ScanInput &in) {
  btv::LoadOptions o;
  o.series = in.series;
  o.volume = in.volume;
  if (!in.orientation.empty()) {
    if (auto m = btv::orientationMatrix(in.orientation); !m)
      return m.error();
    o.orientation = in.orientation;
  }
  if (!in.crop.empty()) {
    auto region = btv::Region::parse(in.crop);
    if (!region)
      return region.error();
    o.crop = region.value();
  }
  if (in.dims.empty() && in.type.empty())
    return o;
  if (in.dims.size() != 3 || in.type.empty())
    return btv::makeError("raw input needs both --dims X Y Z and --type");
  auto t = btv::parseSampleType(in.type);
  if (!t)
    return btv::makeError("unknown sample type '" + in.type + "'");
  btv::RawDescription d;
  d.dims = {in.dims[0], in.dims[1], in.dims[2]};
  d.type = *t;
  d.endian = in.endian == "big" ? btv::Endian::Big : btv::Endian::Little;
  if (in.spacing.size() == 3)
    d.spacing = {in.spacing[0], in.spacing[1], in.spacing[2]};
  d.headerSkip = in.headerSkip;
  o.raw = d;
  return o;
}

void printWarnings(const btv::ScalarVolume &volume) {
  for (const std::string &w : volume.warnings)
    std::fprintf(stderr, "btvol: warning: %s: %s\n", volume.source.c_str(), w.c_str());
}

} // namespace btvol
