// Convolution throughput and memory of the resulting BT volumes.
#include "core/Convolve.h"
#include "filters/FilterLibrary.h"
#include "io/NrrdReader.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

using namespace btv;

namespace {

ScalarVolume randomScan(int n) {
  ScalarVolume s;
  s.dims = {n, n, n};
  s.data.resize(s.sampleCount());
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0.0f, 255.0f);
  for (float &x : s.data)
    x = u(rng);
  return s;
}

void runConvolve(benchmark::State &state, const ScalarVolume &scan, PartitionKind p, Continuity c,
                 Precision prec, ConvolveKernel kernel = ConvolveKernel::Blocked) {
  auto f = FilterLibrary::getAny(FilterKind::BSpline, p, c);
  if (!f) {
    state.SkipWithError(f.error().message.c_str());
    return;
  }
  ConvolveOptions o;
  o.precision = prec;
  o.kernel = kernel;
  // The reference is the convolution as it was before the blocked kernel: every stored tap.
  o.dropNegligibleTaps = kernel == ConvolveKernel::Blocked;
  std::size_t bytes = 0;
  for (auto _ : state) {
    auto r = convolve(scan, *f.value(), o);
    if (!r) {
      state.SkipWithError(r.error().message.c_str());
      return;
    }
    bytes = r->weightBytes();
    benchmark::DoNotOptimize(r->weightCount());
  }
  const double voxels = static_cast<double>(scan.sampleCount());
  state.counters["voxels/s"] =
      benchmark::Counter(voxels, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
  state.counters["B/voxel"] = static_cast<double>(bytes) / voxels;
  // The thesis's independent storage: 20 weights per tetrahedron, per voxel.
  state.counters["indepB/voxel"] =
      20.0 * Partition::get(p).tetCount() * (prec == Precision::Float16 ? 2 : 4);
}

const char *shortName(PartitionKind p) {
  return p == PartitionKind::Freudenthal ? "F" : p == PartitionKind::FaceDivided ? "FD" : "FC";
}

} // namespace

int main(int argc, char **argv) {
  benchmark::Initialize(&argc, argv);
  static std::vector<ScalarVolume> scans;
  scans.reserve(4);
  for (int n : {64, 128, 256}) {
    scans.push_back(randomScan(n));
    const ScalarVolume *s = &scans.back();
    for (PartitionKind p : kAllPartitions)
      for (Precision prec : {Precision::Float32, Precision::Float16}) {
        const std::string name = "random" + std::to_string(n) + "/" + shortName(p) + "/c0/" +
                                 (prec == Precision::Float16 ? "fp16" : "fp32");
        benchmark::RegisterBenchmark(
            name.c_str(),
            [s, p, prec](benchmark::State &st) { runConvolve(st, *s, p, Continuity::C0, prec); })
            ->Unit(benchmark::kMillisecond)
            ->Iterations(1)
            ->UseRealTime();
      }
    // The reference (every tap, four at a time in memory) beside the blocked kernel, in the same
    // run (fp32).
    for (PartitionKind p : kAllPartitions) {
      const std::string name =
          "random" + std::to_string(n) + "/" + shortName(p) + "/c0/fp32/reference";
      benchmark::RegisterBenchmark(name.c_str(),
                                   [s, p](benchmark::State &st) {
                                     runConvolve(st, *s, p, Continuity::C0, Precision::Float32,
                                                 ConvolveKernel::Rows);
                                   })
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1)
          ->UseRealTime();
    }
  }
  const std::string ct =
      std::string(BTV_SOURCE_DIR) + "/../shared/data/stanford-CThead/CThead.nhdr";
  if (std::filesystem::exists(ct)) {
    auto r = readNrrd(ct);
    if (r) {
      scans.push_back(std::move(r.value()));
      const ScalarVolume *s = &scans.back();
      for (PartitionKind p : kAllPartitions)
        for (Continuity c : kAllContinuities) {
          const std::string name =
              std::string("CThead/") + shortName(p) + "/" + std::string(toString(c));
          benchmark::RegisterBenchmark(
              name.c_str(),
              [s, p, c](benchmark::State &st) { runConvolve(st, *s, p, c, Precision::Float32); })
              ->Unit(benchmark::kMillisecond)
              ->Iterations(1)
              ->UseRealTime();
          if (c == Continuity::C0)
            benchmark::RegisterBenchmark((name + "/reference").c_str(),
                                         [s, p](benchmark::State &st) {
                                           runConvolve(st, *s, p, Continuity::C0,
                                                       Precision::Float32, ConvolveKernel::Rows);
                                         })
                ->Unit(benchmark::kMillisecond)
                ->Iterations(1)
                ->UseRealTime();
        }
    }
  } else {
    std::fprintf(stderr, "CThead not found at %s: skipping the CThead rows\n", ct.c_str());
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
