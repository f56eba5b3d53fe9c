// A drag on the CPU backend, as the window runs it without its widgets: each frame the window's
// FramePacing picks the resolution that keeps the frame near FramePacing::kInteractiveMs from
// the frames shown so far, and the CPU ray caster draws it exactly (no preview: the CPU backend
// drags with exact frames). Frames per second and the mean resolution of a turntable drag over
// the real scans in ../shared/data (skipped when absent), converted with the planner's
// defaults for the CPU backend, skin over bone as the window opens them.
#include "FramePacing.h"

#include "io/LoadScan.h"
#include "render/CpuRayCaster.h"
#include "scene/Planner.h"
#include "scene/ViewState.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

using namespace btv;

namespace {

struct Prepared {
  std::unique_ptr<BTVolume> volume;
  std::unique_ptr<CpuRayCaster> caster;
  std::string plan;
};

/// The scan converted once per process, with the planner's CPU defaults (face-centred asked).
const Prepared *prepare(const std::string &rel, const std::vector<float> &isovalues,
                        std::string &why) {
  static std::map<std::string, Prepared> cache;
  if (auto it = cache.find(rel); it != cache.end())
    return &it->second;
  const std::string path = std::string(BTV_SOURCE_DIR) + "/../shared/data/" + rel;
  if (!std::filesystem::exists(path)) {
    why = "missing " + path;
    return nullptr;
  }
  auto scan = loadScan(path);
  if (!scan) {
    why = scan.error().message;
    return nullptr;
  }
  PlanRequest q;
  q.isovalues = isovalues;
  PlanBudget b;
  b.backend = RenderBackend::Cpu;
  b.memoryBytes = PlanBudget::freeMemory();
  const ConversionPlan plan = Planner::plan(scan.value(), q, b);
  if (!plan.possible()) {
    why = Planner::describe(plan);
    return nullptr;
  }
  Pipeline::Options po;
  po.memoryBudgetBytes = Pipeline::memoryBudget();
  auto vol = plan.onDemand() ? Pipeline::convertOnDemand(scan.value(), plan.chosen.spec,
                                                         *plan.bricks, isovalues, po)
                             : Pipeline::convert(scan.value(), plan.chosen.spec, po);
  if (!vol) {
    why = vol.error().message;
    return nullptr;
  }
  Prepared p;
  p.volume = std::make_unique<BTVolume>(std::move(vol).value());
  p.caster = std::make_unique<CpuRayCaster>(*p.volume);
  p.plan = std::string(toString(plan.chosen.spec.partition)) +
           (plan.onDemand() ? " on demand" : " whole");
  return &cache.emplace(rel, std::move(p)).first->second;
}

using Clock = std::chrono::steady_clock;

void drag(benchmark::State &state, const std::string &rel, const std::vector<Surface> &surfaces) {
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  std::vector<float> isovalues;
  for (const Surface &s : surfaces)
    isovalues.push_back(s.value);
  std::string why;
  const Prepared *p = prepare(rel, isovalues, why);
  if (p == nullptr) {
    state.SkipWithError(why.c_str());
    return;
  }
  ViewState view;
  view.settings.surfaces = surfaces;
  view.setHome(*p->volume, {StandardView::Anterior, 30.0, 15.0});
  const glm::vec4 black{0.0f, 0.0f, 0.0f, 1.0f};
  const auto frame = [&](double scale) {
    const int w = std::max(1, static_cast<int>(std::lround(width * scale)));
    const int h = std::max(1, static_cast<int>(std::lround(height * scale)));
    const auto t0 = Clock::now();
    auto img = p->caster->render(view.camera, view.renderOptions(w, h, black));
    benchmark::DoNotOptimize(img);
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  };
  // The view's exact frame before the drag, as the window has it when the button goes down.
  btview::FramePacing pacing;
  pacing.shown(false, 1.0, frame(1.0), 1.0);
  double scales = 0.0;
  for (auto _ : state) {
    view.drag(Manipulator::Orbit, 4.0, 1.0, height); // four pixels of turntable
    const btview::FramePacing::Next next = pacing.next(true, false);
    const double ms = frame(next.scale);
    pacing.shown(false, 1.0, ms, next.scale);
    scales += next.scale;
  }
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["scale"] =
      scales / static_cast<double>(std::max<std::int64_t>(state.iterations(), 1));
  state.SetLabel(p->plan);
}

const std::vector<Surface> kCtHead = {{600.0f, {0.9f, 0.75f, 0.65f}, 0.4f, true},
                                      {1300.0f, {0.95f, 0.93f, 0.85f}, 1.0f, true}};
const std::vector<Surface> kChest = {{-500.0f, {0.9f, 0.75f, 0.65f}, 0.3f, true},
                                     {300.0f, {0.95f, 0.93f, 0.85f}, 1.0f, true}};

} // namespace

BENCHMARK_CAPTURE(drag, cthead, std::string("stanford-CThead/CThead.nhdr"), kCtHead)
    ->Args({640, 480})
    ->Args({1600, 1200})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);
BENCHMARK_CAPTURE(drag, chest_ct, std::string("lidc-0314-chest-ct-full"), kChest)
    ->Args({640, 480})
    ->Args({1600, 1200})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

BENCHMARK_MAIN();
