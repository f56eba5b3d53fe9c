// Scan import throughput: DICOM header scanning and series loading (straight, gapped and tilted
// series), and the other readers, on the real data in ../shared/data (skipped when absent).
#include "io/Dicom.h"
#include "io/LoadScan.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

using namespace btv;

namespace {

std::string shared(const std::string &rel) {
  return std::string(BTV_SOURCE_DIR) + "/../shared/data/" + rel;
}

void scanFolder(benchmark::State &state, const std::string &rel) {
  const std::string path = shared(rel);
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("missing " + path).c_str());
    return;
  }
  int files = 0;
  for (auto _ : state) {
    auto scan = scanDicom(path);
    if (!scan) {
      state.SkipWithError(scan.error().message.c_str());
      return;
    }
    files = scan->filesExamined;
    benchmark::DoNotOptimize(scan->series.data());
  }
  state.counters["files/s"] =
      benchmark::Counter(static_cast<double>(files), benchmark::Counter::kIsIterationInvariantRate);
}

void load(benchmark::State &state, const std::string &input) {
  const bool synthetic = input.find(':') != std::string::npos;
  const std::string path = synthetic ? input : shared(input);
  if (!synthetic && !std::filesystem::exists(path)) {
    state.SkipWithError(("missing " + path).c_str());
    return;
  }
  std::size_t samples = 0;
  for (auto _ : state) {
    auto vol = loadScan(path);
    if (!vol) {
      state.SkipWithError(vol.error().message.c_str());
      return;
    }
    samples = vol->sampleCount();
    benchmark::DoNotOptimize(vol->data.data());
  }
  state.counters["Msamples/s"] = benchmark::Counter(static_cast<double>(samples) * 1e-6,
                                                    benchmark::Counter::kIsIterationInvariantRate);
}

} // namespace

BENCHMARK_CAPTURE(scanFolder, all_shared_data, "")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(scanFolder, pet_299_files, "fnndsc-pet-wb")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, dicom_ct_straight_512x512x28, "ct-head-phantom-philips-dcmqa")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, dicom_ct_tilted_uneven_512x611x37, "ct-head-ge-tilt-dcmqa")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, dicom_mr_gap_192x192x176, "fnndsc-mr-head-memprage")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, dicom_ct_implicit_512x512x55, "lidc-0314-chest-ct-every5th")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, dicom_pet_128x128x299, "fnndsc-pet-wb")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, nrrd_gzip_float, "fnndsc-mr-avf-nrrd/avf_float_32.nrrd")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, nrrd_slices_256x256x113_be, "stanford-CThead/CThead.nhdr")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, metaimage, "vtk-HeadMRVolume/HeadMRVolume.mhd")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, slc_rle, "vtk-neghip-slc/neghip.slc")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, synthetic_ml_41, "ml:41")->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
