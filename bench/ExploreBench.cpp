// Clinical exploration on the full chest CT (../shared/data/lidc-0314-chest-ct-full; skipped
// when absent), as the window runs it without its widgets, converted with the planner's CPU
// defaults, skin over bone as the window opens it:
//  - cursor: a new cursor, which redraws the three slices through it (renderSlice, with the
//    isosurfaces' exact contours) at 400×400 each; the 3D view only moves its marker;
//  - scroll: the axial slice one further, at 400×400;
//  - clipDrag: the free clip plane moved by 1 mm, then the 3D view's exact frame on the CPU
//    backend (no cull runs: the plane bounds each ray), at full resolution; the third argument
//    1 fills the cut (Clipping::caps).
#include "SliceRender.h"

#include "io/LoadScan.h"
#include "render/CpuRayCaster.h"
#include "scene/Planner.h"
#include "scene/ScanStats.h"
#include "scene/SurfacePresets.h"
#include "scene/ViewState.h"

#include <QGuiApplication>
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>

using namespace btv;

namespace {

struct Chest {
  std::shared_ptr<const ScalarVolume> scan;
  std::shared_ptr<const BTVolume> volume;
  std::unique_ptr<CpuRayCaster> caster;
  std::vector<btview::Surface> surfaces;
  Window window;
};

const Chest *chest(std::string &why) {
  static std::unique_ptr<Chest> cached;
  static std::string failed;
  if (cached || !failed.empty()) {
    why = failed;
    return cached.get();
  }
  const std::string path = std::string(BTV_SOURCE_DIR) + "/../shared/data/lidc-0314-chest-ct-full";
  if (!std::filesystem::exists(path)) {
    why = failed = "missing " + path;
    return nullptr;
  }
  auto scan = loadScan(path);
  if (!scan) {
    why = failed = scan.error().message;
    return nullptr;
  }
  auto c = std::make_unique<Chest>();
  const ScanStats stats = ScanStats::compute(scan.value());
  for (const Surface &s : SurfacePresets::make(SurfacePresets::SkinOverBone, stats))
    c->surfaces.push_back(s);
  std::vector<float> isovalues;
  for (const auto &s : c->surfaces)
    isovalues.push_back(s.value);
  PlanRequest q;
  q.isovalues = isovalues;
  PlanBudget b;
  b.backend = RenderBackend::Cpu;
  b.memoryBytes = PlanBudget::freeMemory();
  const ConversionPlan plan = Planner::plan(scan.value(), q, b);
  if (!plan.possible()) {
    why = failed = Planner::describe(plan);
    return nullptr;
  }
  Pipeline::Options po;
  po.memoryBudgetBytes = Pipeline::memoryBudget();
  auto vol = plan.onDemand() ? Pipeline::convertOnDemand(scan.value(), plan.chosen.spec,
                                                         *plan.bricks, isovalues, po)
                             : Pipeline::convert(scan.value(), plan.chosen.spec, po);
  if (!vol) {
    why = failed = vol.error().message;
    return nullptr;
  }
  c->window = windowPresets(scan.value(), stats).front().window;
  c->scan = std::make_shared<const ScalarVolume>(std::move(scan).value());
  vol->source = c->scan; // what the cut faces show
  c->volume = std::make_shared<const BTVolume>(std::move(vol).value());
  c->caster = std::make_unique<CpuRayCaster>(*c->volume);
  cached = std::move(c);
  return cached.get();
}

btview::SliceScene sceneOf(const Chest &c, const Eigen::Vector3d &cursor) {
  btview::SliceScene s;
  s.scan = c.scan;
  s.volume = c.volume;
  s.surfaces = c.surfaces;
  s.window = c.window;
  s.cursor = cursor;
  return s;
}

// The cursor walks along a rib-level line across the chest, a few mm a step.
void cursor(benchmark::State &state) {
  std::string why;
  const Chest *c = chest(why);
  if (c == nullptr) {
    state.SkipWithError(why.c_str());
    return;
  }
  const auto [lo, hi] = patientBounds(c->scan->dims, c->scan->placement);
  const Eigen::Vector3d mid = 0.5 * (lo + hi);
  double x = lo.x() + 40.0;
  std::size_t segments = 0;
  for (auto _ : state) {
    x = x + 3.0 > hi.x() - 40.0 ? lo.x() + 40.0 : x + 3.0;
    const Eigen::Vector3d p(x, mid.y(), mid.z());
    for (SliceAxis a : {SliceAxis::Axial, SliceAxis::Sagittal, SliceAxis::Coronal}) {
      btview::SliceViewState v{a};
      v.index = SliceGeometry::through(c->scan->dims, c->scan->placement, a, p).index;
      const btview::SliceFrame f = btview::renderSlice(sceneOf(*c, p), v, {400, 400});
      segments += f.contourSegments;
      benchmark::DoNotOptimize(f.image.constBits());
    }
  }
  state.counters["contour segments/frame"] =
      static_cast<double>(segments) /
      static_cast<double>(std::max<std::int64_t>(1, state.iterations()));
}

void scroll(benchmark::State &state) {
  std::string why;
  const Chest *c = chest(why);
  if (c == nullptr) {
    state.SkipWithError(why.c_str());
    return;
  }
  btview::SliceViewState v{SliceAxis::Axial};
  const auto [lo, hi] = patientBounds(c->scan->dims, c->scan->placement);
  const btview::SliceScene scene = sceneOf(*c, 0.5 * (lo + hi));
  const int count = SliceGeometry::of(c->scan->dims, c->scan->placement, SliceAxis::Axial, 0).count;
  v.index = count / 3;
  for (auto _ : state) {
    v.index = v.index + 1 >= 2 * count / 3 ? count / 3 : v.index + 1;
    const btview::SliceFrame f = btview::renderSlice(scene, v, {400, 400});
    benchmark::DoNotOptimize(f.image.constBits());
  }
}

void clipDrag(benchmark::State &state) {
  std::string why;
  const Chest *c = chest(why);
  if (c == nullptr) {
    state.SkipWithError(why.c_str());
    return;
  }
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  ViewState view;
  for (const auto &s : c->surfaces)
    view.settings.surfaces.push_back(s);
  view.setHome(*c->volume, {StandardView::Anterior, 0.0, 0.0});
  const auto [lo, hi] = patientBounds(c->scan->dims, c->scan->placement);
  // A coronal plane facing the front, keeping the back: moved 1 mm deeper each frame.
  double y = lo.y() + 60.0;
  for (auto _ : state) {
    y = y + 1.0 > hi.y() - 60.0 ? lo.y() + 60.0 : y + 1.0;
    view.settings.clipping.plane = ClipPlane{Eigen::Vector3d(0.0, -1.0, 0.0), -y};
    view.settings.clipping.caps = state.range(2) != 0; // and its cut filled
    view.settings.clipping.capWidth = c->window.width;
    view.settings.clipping.capLevel = c->window.level;
    auto img = c->caster->render(view.camera, view.renderOptions(width, height, {0, 0, 0, 1}));
    if (!img) {
      state.SkipWithError(img.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(img->rgba.data());
  }
}

} // namespace

BENCHMARK(cursor)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(scroll)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(clipDrag)
    ->Args({640, 480, 0})
    ->Args({640, 480, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

// The slices draw their letters with Qt's fonts: a QGuiApplication (offscreen) first.
int main(int argc, char **argv) {
  qputenv("QT_QPA_PLATFORM", qgetenv("QT_QPA_PLATFORM").isEmpty() ? QByteArray("offscreen")
                                                                  : qgetenv("QT_QPA_PLATFORM"));
  QGuiApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
