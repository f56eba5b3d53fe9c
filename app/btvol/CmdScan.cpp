// btvol scan: list the series (or the single volume) found at a path.
#include "Common.h"

#include "core/Orientation.h"
#include "io/Dicom.h"

#include <cstdio>
#include <memory>

namespace btvol {

namespace {

struct ScanOptions {
  std::string path;
  bool allSkipped = false;
};

void printSeries(const btv::DicomSeries &s, std::size_t index, std::size_t count) {
  std::printf("series %zu of %zu\n", index + 1, count);
  std::printf("  uid:          %s\n", s.seriesUid.c_str());
  std::printf("  modality:     %s\n", s.modality.c_str());
  std::printf("  description:  %s\n", s.description.c_str());
  if (s.volumes > 1)
    std::printf("  volume:       %d of %d (%s)\n", s.volume, s.volumes, s.volumeLabel.c_str());
  std::printf("  date:         %s%s%s\n", s.date.c_str(), s.time.empty() ? "" : " ",
              s.time.c_str());
  std::printf("  number:       %d\n", s.seriesNumber);
  std::printf("  slices:       %zu\n", s.slices.size());
  if (!s.slices.empty())
    std::printf("  image:        %d x %d pixels\n", s.slices[0].columns, s.slices[0].rows);
  if (s.geometry) {
    const btv::DicomGeometry &g = s.geometry.value();
    std::printf("  dims:         %d x %d x %d\n", g.dims[0], g.dims[1], g.dims[2]);
    std::printf("  spacing:      %.6g x %.6g x %.6g mm\n", g.placement.spacing[0],
                g.placement.spacing[1], g.placement.spacing[2]);
    std::printf("  orientation:  %s\n", btv::orientationSummary(g.placement).c_str());
    for (const std::string &w : g.warnings)
      std::printf("  warning:      %s\n", w.c_str());
  } else {
    std::printf("  not loadable: %s\n", s.geometry.error().message.c_str());
  }
  std::printf("  position:     %s\n", s.patientPosition.c_str());
  std::printf("  transfer:     %s\n", s.transferSyntax.c_str());
}

} // namespace

void addScan(CLI::App &app, Action &action) {
  auto o = std::make_shared<ScanOptions>();
  auto *cmd = app.add_subcommand(
      "scan", "List the series in a DICOM folder, DICOMDIR or file (or describe a volume file)");
  cmd->add_option("path", o->path, "A folder, DICOMDIR, DICOM file or other scan")->required();
  cmd->add_flag("--all-skipped", o->allSkipped, "List every skipped file, not only the first 10");
  cmd->callback([o, &action] {
    action = [o]() -> int {
      using namespace btv;
      const ScanFormat format = detectFormat(o->path);
      if (format != ScanFormat::Dicom) {
        auto vol = loadScan(o->path);
        if (!vol)
          return fail(vol.error().message);
        const ScalarVolume &v = vol.value();
        const auto [lo, hi] = valueRange(v);
        std::printf("volume 1 of 1\n");
        std::printf("  format:       %s\n", std::string(toString(format)).c_str());
        std::printf("  dims:         %d x %d x %d\n", v.dims[0], v.dims[1], v.dims[2]);
        std::printf("  spacing:      %.6g x %.6g x %.6g mm\n", v.placement.spacing[0],
                    v.placement.spacing[1], v.placement.spacing[2]);
        std::printf("  orientation:  %s\n", orientationSummary(v.placement).c_str());
        std::printf("  values:       %g .. %g\n", lo, hi);
        for (const std::string &w : v.warnings)
          std::printf("  warning:      %s\n", w.c_str());
        return 0;
      }
      ProgressSink progress{terminalProgress("scanning  "), nullptr};
      auto scan = scanDicom(o->path, progress);
      if (!scan)
        return fail(scan.error().message);
      const DicomScan &s = scan.value();
      for (std::size_t i = 0; i < s.series.size(); ++i) {
        if (i > 0)
          std::printf("\n");
        printSeries(s.series[i], i, s.series.size());
      }
      std::printf("\n%d file(s) examined, %zu series, %zu file(s) skipped\n", s.filesExamined,
                  s.series.size(), s.skipped.size());
      const std::size_t shown =
          o->allSkipped ? s.skipped.size() : std::min<std::size_t>(10, s.skipped.size());
      for (std::size_t i = 0; i < shown; ++i)
        std::printf("  skipped: %s\n", s.skipped[i].c_str());
      if (shown < s.skipped.size())
        std::printf("  ... %zu more (--all-skipped lists them)\n", s.skipped.size() - shown);
      return 0;
    };
  });
}

} // namespace btvol
