// btvol convert: convolve a scan with a library filter into a .btv BT volume.
#include "Common.h"

#include "core/Convolve.h"
#include "filters/FilterLibrary.h"
#include "io/BtvFile.h"
#include "io/LoadScan.h"
#include "scene/Pipeline.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

namespace btvol {

namespace {
struct ConvertOptions {
  std::string output;
  FilterInput filter;
  std::string pad = "edge";
  bool fp16 = false;
  std::vector<float> iso;
  ScanInput scan;
};

std::optional<btv::Padding> parsePad(const std::string &s) {
  if (s == "zero")
    return btv::Padding{btv::PadMode::Zero, 0.0f};
  if (s == "edge")
    return btv::Padding{btv::PadMode::Edge, 0.0f};
  try {
    std::size_t used = 0;
    const float v = std::stof(s, &used);
    if (used == s.size())
      return btv::Padding{btv::PadMode::Constant, v};
  } catch (const std::exception &) {
  }
  return std::nullopt;
}
} // namespace

void addConvert(CLI::App &app, Action &action) {
  auto o = std::make_shared<ConvertOptions>();
  auto *cmd =
      app.add_subcommand("convert", "Convolve a scan with a library filter into a .btv file");
  addScanInput(cmd, o->scan);
  cmd->add_option("-o,--output", o->output, "Output .btv file")->required();
  addFilterInput(cmd, o->filter);
  cmd->add_option("--pad", o->pad, "Samples outside the scan: zero|edge|VALUE")
      ->capture_default_str();
  cmd->add_flag("--fp16", o->fp16, "Store the weights as fp16");
  cmd->add_option("--iso", o->iso,
                  "Convert on demand: only the bricks these isovalues can meet (repeatable); "
                  "the file then draws just these isosurfaces");
  cmd->callback([o, &action] {
    action = [o]() -> int {
      using namespace btv;
      auto pad = parsePad(o->pad);
      if (!pad)
        return fail("convert: --pad must be zero, edge or a number, not '" + o->pad + "'", 2);
      auto lo = loadOptions(o->scan);
      if (!lo)
        return fail("convert: " + lo.error().message, 2);
      const FilterSpec spec = o->filter.spec();
      if (auto filter = FilterLibrary::get(spec.filter, spec.partition, spec.continuity); !filter)
        return fail("convert: " + filter.error().message);

      const auto t0 = std::chrono::steady_clock::now();
      ProgressSink loadProgress{terminalProgress("reading   "), nullptr};
      auto scan = loadScan(o->scan.input, lo.value(), loadProgress);
      if (!scan)
        return fail(scan.error().message);
      printWarnings(scan.value());
      const auto t1 = std::chrono::steady_clock::now();

      Pipeline::Options po;
      po.padding = *pad;
      po.precision = o->fp16 ? PrecisionPolicy::Float16 : PrecisionPolicy::Float32;
      po.source = o->scan.input;
      ProgressSink convProgress{terminalProgress("convolving"), nullptr};
      auto vol = o->iso.empty()
                     ? Pipeline::convert(scan.value(), spec, po, convProgress)
                     : Pipeline::convertFor(scan.value(), spec, o->iso, po, convProgress);
      if (!vol)
        return fail(vol.error().message);
      const auto t2 = std::chrono::steady_clock::now();
      BTVolume &v = vol.value();
      v.metadata["padding"] = o->pad;
      if (auto s = writeBtv(v, o->output); !s)
        return fail(s.error().message);
      const auto t3 = std::chrono::steady_clock::now();
      auto sec = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
      const auto &d = scan.value().dims;
      std::printf("input:   %s (%dx%dx%d)\n", o->scan.input.c_str(), d[0], d[1], d[2]);
      std::printf("filter:  %s, %s, %s%s\n", o->filter.filter.c_str(), o->filter.partition.c_str(),
                  o->filter.continuity.c_str(), o->fp16 ? ", fp16" : "");
      std::printf("output:  %s (%dx%dx%d voxels)\n", o->output.c_str(), v.dims()[0], v.dims()[1],
                  v.dims()[2]);
      std::printf("weights: %zu (%s, %.1f bytes/voxel)\n", v.weightCount(),
                  formatBytes(static_cast<double>(v.weightBytes())).c_str(),
                  static_cast<double>(v.weightBytes()) / static_cast<double>(v.voxelCount()));
      if (v.coverage)
        std::printf("bricks:  %zu of %zu converted (%d^3 voxels), about %s of weights\n",
                    v.coverage->converted, v.coverage->present->size(), v.coverage->brickSize,
                    formatBytes(static_cast<double>(v.residentWeightBytes())).c_str());
      std::printf("time:    read %.3f s, convolve %.3f s (%.3g voxels/s), write %.3f s\n",
                  sec(t0, t1), sec(t1, t2),
                  static_cast<double>(scan.value().sampleCount()) / sec(t1, t2), sec(t2, t3));
      return 0;
    };
  });
}

} // namespace btvol
