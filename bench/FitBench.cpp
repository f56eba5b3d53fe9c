// Fit time of each library filter (all partitions and continuity modes).
#include "filters/FilterLibrary.h"

#include <benchmark/benchmark.h>

using namespace btv;

int main(int argc, char **argv) {
  benchmark::Initialize(&argc, argv);
  for (FilterKind f : kAllFilters)
    for (PartitionKind p : kAllPartitions)
      for (Continuity c : kAllContinuities)
        benchmark::RegisterBenchmark(
            FilterLibrary::name(f, p, c).c_str(),
            [f, p, c](benchmark::State &st) {
              FitOptions o;
              o.continuity = c;
              o.softWeight = FilterLibrary::kSoftWeight;
              for (auto _ : st) {
                auto r = fitFunction([f](const Eigen::Vector3d &x) { return kernelValue(f, x); }, p,
                                     IVec3::Constant(6), IVec3::Constant(-3), o);
                benchmark::DoNotOptimize(r.ok());
              }
            })
            ->Unit(benchmark::kSecond)
            ->Iterations(1)
            ->UseRealTime();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
