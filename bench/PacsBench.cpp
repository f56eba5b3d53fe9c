// Retrieving the full chest CT from a local Orthanc (started here on loopback, as the tests do):
// a C-GET of the whole series into a fresh folder, against copying the same files from their
// folder (the floor a retrieve cannot beat) and against loading the series from the folder.
#include "../tests/net/OrthancServer.h"

#include "io/LoadScan.h"
#include "net/Pacs.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>

using namespace btv;
namespace fs = std::filesystem;

namespace {

const std::string kChest = std::string(BTV_SOURCE_DIR) + "/../shared/data/lidc-0314-chest-ct-full";

struct Server {
  std::unique_ptr<test::OrthancServer> orthanc;
  std::string series, error;
};

Server &server() {
  static Server s = [] {
    Server out;
    if (!fs::exists(kChest)) {
      out.error = "missing " + kChest;
      return out;
    }
    out.orthanc = std::make_unique<test::OrthancServer>();
    if (!out.orthanc->start(&out.error))
      return out;
    std::vector<fs::path> files;
    for (const auto &e : fs::directory_iterator(kChest))
      if (e.path().extension() == ".dcm")
        files.push_back(e.path());
    PacsClient pacs(out.orthanc->node());
    if (auto stored = pacs.store(files); !stored) {
      out.error = stored.error().message;
      return out;
    }
    auto studies = pacs.find(PacsQuery{});
    if (!studies || studies->empty() || studies->front().series.empty())
      out.error = studies ? "the chest CT is not on the server" : studies.error().message;
    else
      out.series = studies->front().series.front().seriesUid;
    return out;
  }();
  return s;
}

void retrieve(benchmark::State &state) {
  Server &s = server();
  if (!s.error.empty()) {
    state.SkipWithError(s.error.c_str());
    return;
  }
  const fs::path folder = fs::temp_directory_path() / "btv-bench-retrieve";
  std::size_t images = 0;
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(folder);
    state.ResumeTiming();
    auto got = PacsClient(s.orthanc->node()).get(s.series, folder);
    if (!got) {
      state.SkipWithError(got.error().message.c_str());
      return;
    }
    images = got->received;
  }
  fs::remove_all(folder);
  state.counters["images/s"] = benchmark::Counter(static_cast<double>(images),
                                                  benchmark::Counter::kIsIterationInvariantRate);
}

void copyFolder(benchmark::State &state) {
  if (!fs::exists(kChest)) {
    state.SkipWithError(("missing " + kChest).c_str());
    return;
  }
  const fs::path folder = fs::temp_directory_path() / "btv-bench-copy";
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(folder);
    state.ResumeTiming();
    fs::copy(kChest, folder);
  }
  fs::remove_all(folder);
}

void loadFolder(benchmark::State &state) {
  if (!fs::exists(kChest)) {
    state.SkipWithError(("missing " + kChest).c_str());
    return;
  }
  for (auto _ : state) {
    auto scan = loadScan(kChest);
    if (!scan) {
      state.SkipWithError(scan.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(scan->data.data());
  }
}

} // namespace

BENCHMARK(retrieve)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(copyFolder)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(loadFolder)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK_MAIN();
