// btvol info: describe a .btv file or a scan.
#include "Common.h"

#include "core/Orientation.h"
#include "io/BtvFile.h"

#include <filesystem>

#include <cstdio>
#include <memory>

namespace btvol {

namespace {
int scanInfo(const ScanInput &in) {
  using namespace btv;
  auto lo = loadOptions(in);
  if (!lo)
    return fail("info: " + lo.error().message, 2);
  ProgressSink progress{terminalProgress("reading   "), nullptr};
  auto vol = loadScan(in.input, lo.value(), progress);
  if (!vol)
    return fail(vol.error().message);
  const ScalarVolume &v = vol.value();
  const auto [lo_, hi] = valueRange(v);
  const ScanFormat format = lo.value().raw ? ScanFormat::Raw : detectFormat(in.input);
  std::printf("input:          %s\n", in.input.c_str());
  std::printf("format:         %s\n", std::string(toString(format)).c_str());
  std::printf("dims:           %d %d %d samples\n", v.dims[0], v.dims[1], v.dims[2]);
  std::printf("spacing:        %.6g %.6g %.6g mm\n", v.placement.spacing[0], v.placement.spacing[1],
              v.placement.spacing[2]);
  std::printf("orientation:    %s\n", orientationSummary(v.placement).c_str());
  for (int c = 0; c < 3; ++c)
    std::printf("direction %c:    %.6g %.6g %.6g\n", "xyz"[c], v.placement.direction(0, c),
                v.placement.direction(1, c), v.placement.direction(2, c));
  std::printf("origin:         %.6g %.6g %.6g mm (LPS)\n", v.placement.origin[0],
              v.placement.origin[1], v.placement.origin[2]);
  std::printf("values:         %g .. %g\n", lo_, hi);
  for (const auto &[k, val] : v.metadata)
    if (!val.empty())
      std::printf("meta %-10s %s\n", (k + ":").c_str(), val.c_str());
  for (const std::string &w : v.warnings)
    std::printf("warning:        %s\n", w.c_str());
  return 0;
}
} // namespace

void addInfo(CLI::App &app, Action &action) {
  auto in = std::make_shared<ScanInput>();
  auto *cmd = app.add_subcommand(
      "info", "Describe a .btv file or a scan (dims, spacing, orientation, value range)");
  addScanInput(cmd, *in);
  cmd->callback([in, &action] {
    action = [in]() -> int {
      using namespace btv;
      const std::string *path = &in->input;
      std::string ext = std::filesystem::path(*path).extension().string();
      if (ext != ".btv" || !in->dims.empty())
        return scanInfo(*in);
      auto h = readBtvHeader(*path);
      if (!h)
        return fail(h.error().message);
      const BtvHeader &b = h.value();
      const Partition &p = Partition::get(b.partition);
      std::printf("file:           %s\n", path->c_str());
      std::printf("format version: %u\n", b.version);
      std::printf("dims:           %d %d %d voxels\n", b.dims[0], b.dims[1], b.dims[2]);
      std::printf("lattice offset: %d %d %d\n", b.latticeOffset[0], b.latticeOffset[1],
                  b.latticeOffset[2]);
      std::printf("spacing:        %g %g %g mm\n", b.placement.spacing[0], b.placement.spacing[1],
                  b.placement.spacing[2]);
      for (int c = 0; c < 3; ++c)
        std::printf("direction %c:    %g %g %g\n", "xyz"[c], b.placement.direction(0, c),
                    b.placement.direction(1, c), b.placement.direction(2, c));
      std::printf("orientation:    %s\n", orientationSummary(b.placement).c_str());
      std::printf("origin:         %g %g %g mm (LPS)\n", b.placement.origin[0],
                  b.placement.origin[1], b.placement.origin[2]);
      std::printf("partition:      %s (%d tetrahedra, %d weights per voxel)\n",
                  std::string(toString(b.partition)).c_str(), p.tetCount(), p.pointTypeCount());
      std::printf("continuity:     %s\n", std::string(toString(b.continuity)).c_str());
      std::printf("precision:      %s\n", b.precision == Precision::Float16 ? "fp16" : "fp32");
      std::printf("weights:        %llu (%s)\n", static_cast<unsigned long long>(b.weightCount),
                  formatBytes(static_cast<double>(b.weightCount) *
                              (b.precision == Precision::Float16 ? 2 : 4))
                      .c_str());
      std::printf("pruned:         %s\n", b.pruned ? "yes" : "no");
      for (const auto &[k, v] : b.metadata)
        std::printf("meta %-10s %s\n", (k + ":").c_str(), v.c_str());
      return 0;
    };
  });
}

} // namespace btvol
