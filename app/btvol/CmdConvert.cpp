// btvol convert: convolve a scan with a library filter into a .btv BT volume.
#include "Common.h"

#include "core/Convolve.h"
#include "filters/FilterLibrary.h"
#include "io/BtvFile.h"
#include "io/LoadScan.h"

#include <chrono>
#include <cstdio>
#include <memory>

namespace btvol {

namespace {
struct ConvertOptions {
  std::string input, output;
  std::string filter = "bspline", partition = "face-centered", continuity = "c0";
  std::string pad = "edge";
  bool fp16 = false;
  std::vector<int> dims;
  std::string type;
  std::string endian = "little";
  std::vector<double> spacing;
  std::uint64_t headerSkip = 0;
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
/// Adds the raw-input options.
void addRawOptions(CLI::App *cmd, std::vector<int> &dims, std::string &type, std::string &endian,
                   std::vector<double> &spacing, std::uint64_t &headerSkip) {
  cmd->add_option("--dims", dims, "Raw input: samples per axis X Y Z")->expected(3);
  cmd->add_option("--type", type,
                  "Raw input: uint8|int8|uint16|int16|float32 (also uint32, int32, float64)");
  cmd->add_option("--endian", endian, "Raw input: little|big")
      ->check(CLI::IsMember({"little", "big"}));
  cmd->add_option("--spacing", spacing, "Raw input: sample spacing SX SY SZ in mm")->expected(3);
  cmd->add_option("--header-skip", headerSkip, "Raw input: bytes to skip before the samples");
}

/// Builds a raw description from the options, or nullopt when no raw option was given.
btv::Result<std::optional<btv::RawDescription>>
rawDescription(const std::vector<int> &dims, const std::string &type, const std::string &endian,
               const std::vector<double> &spacing, std::uint64_t headerSkip) {
  if (dims.empty() && type.empty())
    return std::optional<btv::RawDescription>{};
  if (dims.size() != 3 || type.empty())
    return btv::makeError("raw input needs both --dims X Y Z and --type");
  auto t = btv::parseSampleType(type);
  if (!t)
    return btv::makeError("unknown sample type '" + type + "'");
  btv::RawDescription d;
  d.dims = {dims[0], dims[1], dims[2]};
  d.type = *t;
  d.endian = endian == "big" ? btv::Endian::Big : btv::Endian::Little;
  if (spacing.size() == 3)
    d.spacing = {spacing[0], spacing[1], spacing[2]};
  d.headerSkip = headerSkip;
  return std::optional<btv::RawDescription>{d};
}
} // namespace

void addConvert(CLI::App &app, Action &action) {
  auto o = std::make_shared<ConvertOptions>();
  auto *cmd =
      app.add_subcommand("convert", "Convolve a scan with a library filter into a .btv file");
  cmd->add_option("input", o->input, "Scan: NRRD header (.nhdr/.nrrd) or raw file")->required();
  cmd->add_option("-o,--output", o->output, "Output .btv file")->required();
  cmd->add_option("--filter", o->filter, "Reconstruction filter")
      ->check(filterValidator())
      ->capture_default_str();
  cmd->add_option("--partition", o->partition, "Tetrahedral partition")
      ->check(partitionValidator())
      ->capture_default_str();
  cmd->add_option("--continuity", o->continuity, "Continuity mode")
      ->check(continuityValidator())
      ->capture_default_str();
  cmd->add_option("--pad", o->pad, "Samples outside the scan: zero|edge|VALUE")
      ->capture_default_str();
  cmd->add_flag("--fp16", o->fp16, "Store the weights as fp16");
  addRawOptions(cmd, o->dims, o->type, o->endian, o->spacing, o->headerSkip);
  cmd->callback([o, &action] {
    action = [o]() -> int {
      using namespace btv;
      auto pad = parsePad(o->pad);
      if (!pad)
        return fail("convert: --pad must be zero, edge or a number, not '" + o->pad + "'", 2);
      auto raw = rawDescription(o->dims, o->type, o->endian, o->spacing, o->headerSkip);
      if (!raw)
        return fail("convert: " + raw.error().message, 2);
      const auto fk = *parseFilter(o->filter);
      const auto pk = *parsePartition(o->partition);
      const auto ck = *parseContinuity(o->continuity);
      auto filter = FilterLibrary::get(fk, pk, ck);
      if (!filter)
        return fail("convert: " + filter.error().message);

      const auto t0 = std::chrono::steady_clock::now();
      ProgressSink loadProgress{terminalProgress("reading   "), nullptr};
      auto scan = loadScan(o->input, raw.value(), loadProgress);
      if (!scan)
        return fail(scan.error().message);
      const auto t1 = std::chrono::steady_clock::now();

      ConvolveOptions co;
      co.padding = *pad;
      co.precision = o->fp16 ? Precision::Float16 : Precision::Float32;
      ProgressSink convProgress{terminalProgress("convolving"), nullptr};
      auto vol = convolve(scan.value(), *filter.value(), co, convProgress);
      if (!vol)
        return fail(vol.error().message);
      const auto t2 = std::chrono::steady_clock::now();
      BTVolume &v = vol.value();
      v.metadata["source"] = o->input;
      v.metadata["filter"] = o->filter;
      v.metadata["padding"] = o->pad;
      if (auto s = writeBtv(v, o->output); !s)
        return fail(s.error().message);
      const auto t3 = std::chrono::steady_clock::now();
      auto sec = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
      const auto &d = scan.value().dims;
      std::printf("input:   %s (%dx%dx%d)\n", o->input.c_str(), d[0], d[1], d[2]);
      std::printf("filter:  %s, %s, %s%s\n", o->filter.c_str(), o->partition.c_str(),
                  o->continuity.c_str(), o->fp16 ? ", fp16" : "");
      std::printf("output:  %s (%dx%dx%d voxels)\n", o->output.c_str(), v.dims()[0], v.dims()[1],
                  v.dims()[2]);
      std::printf("weights: %zu (%s, %.1f bytes/voxel)\n", v.weightCount(),
                  formatBytes(static_cast<double>(v.weightBytes())).c_str(),
                  static_cast<double>(v.weightBytes()) / static_cast<double>(v.voxelCount()));
      std::printf("time:    read %.3f s, convolve %.3f s (%.3g voxels/s), write %.3f s\n",
                  sec(t0, t1), sec(t1, t2),
                  static_cast<double>(scan.value().sampleCount()) / sec(t1, t2), sec(t2, t3));
      return 0;
    };
  });
}

} // namespace btvol
