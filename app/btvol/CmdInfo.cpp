// btvol info: print the header of a .btv file.
#include "Common.h"

#include "io/BtvFile.h"

#include <cstdio>
#include <memory>

namespace btvol {

void addInfo(CLI::App &app, Action &action) {
  auto path = std::make_shared<std::string>();
  auto *cmd = app.add_subcommand("info", "Print the header of a .btv file");
  cmd->add_option("file", *path, "A .btv file")->required();
  cmd->callback([path, &action] {
    action = [path]() -> int {
      using namespace btv;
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
