// btvol render: render isosurfaces of a .btv file, or of a scan converted on the way, headless
// (EGL) to a PNG, optionally with a depth image (PFM) and the run's statistics (--stats).
#include "Common.h"
#include "Png.h"

#include "core/Convolve.h"
#include "filters/FilterLibrary.h"
#include "io/BtvFile.h"
#include "io/LoadScan.h"
#include "render/CpuRayCaster.h"
#include "render/HeadlessContext.h"
#include "render/Renderer.h"
#include "scene/Compositor.h"
#include "scene/IsoSpec.h"
#include "scene/Pipeline.h"
#include "scene/Planner.h"
#include "scene/ScanStats.h"
#include "scene/Slice.h"
#include "scene/SurfacePresets.h"

#include <filesystem>
#include <sys/resource.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <omp.h>
#include <optional>
#include <sstream>
#include <string>

namespace btvol {

namespace {

struct RenderCli {
  ScanInput scan; ///< a .btv file, or a scan to convert first
  FilterInput filter;
  bool stats = false;
  std::string output, depth;
  std::vector<std::string> iso;
  std::vector<double> clipBox, clipPlane; ///< --clip-box, --clip-plane
  bool caps = false;                      ///< --caps
  std::string capWindow;                  ///< --cap-window W/L or a preset's name
  std::string view = "anterior";
  double azimuth = 0, elevation = 0;
  std::string size = "800x600";
  std::string projection = "ortho";
  std::string shading = "gooch";
  std::string background = "black";
  bool noPrune = false;
  bool dense = false;
  int brickSize = 0; ///< 0: chosen for the GPU
  float pruneEpsilon = -1.0f;
  std::size_t rayDrawPart = 0; ///< 0: the renderer's choice
  /// gl: the GPU's three passes; cpu: CpuRayCaster; auto: cpu on a software renderer.
  std::string backend = "auto";
  /// "K:V": after the image, surface K's isovalue becomes V; the change is timed to its exact
  /// image (the CPU backend: the bricks V adds on demand, their ranges, the frame), which the
  /// output files then hold.
  std::string thenIso;
};

/// A colour of the command line (btv::parseColor: the workstation's grammar), 0..1.
std::optional<glm::vec3> parseColor(const std::string &s) {
  const auto c = btv::parseColor(s);
  if (!c)
    return std::nullopt;
  return glm::vec3((*c)[0] / 255.0f, (*c)[1] / 255.0f, (*c)[2] / 255.0f);
}

/// The colour of a surface given without one.
constexpr glm::vec3 kDefaultColor{0.9f, 0.85f, 0.75f};

/// "V[:COLOR[:OPACITY]]" (the grammar of btv::parseIsoSpec, shared with btview).
std::optional<btv::Surface> parseIso(const std::string &s, std::string &why) {
  auto spec = btv::parseIsoSpec(s);
  if (!spec) {
    why = spec.error().message;
    return std::nullopt;
  }
  btv::Surface iso{spec->value, kDefaultColor, spec->opacity, true};
  if (!spec->color.empty()) {
    auto c = parseColor(spec->color);
    if (!c) {
      why = "unknown colour '" + spec->color + "' (use a name or #rrggbb)";
      return std::nullopt;
    }
    iso.color = *c;
  }
  return iso;
}

/// Writes the image with `text` as PNG text chunks (the workstation's keys, btv::Compositor).
btv::Status writePng(const std::string &path, const btv::RenderedImage &img,
                     const std::map<std::string, std::string> &text) {
  return btvol::writePng(path, img.width, img.height, img.rgba.data(), text, "render");
}

/// The process's peak resident memory (getrusage: KiB on Linux).
double peakResidentMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

/// Portable float map, one channel, little endian, rows from the bottom (as PFM defines).
btv::Status writePfm(const std::string &path, const btv::RenderedImage &img) {
  std::ofstream out(path, std::ios::binary);
  if (!out)
    return btv::makeError("render: cannot write " + path);
  out << "Pf\n" << img.width << " " << img.height << "\n-1.0\n";
  for (int y = img.height - 1; y >= 0; --y)
    out.write(reinterpret_cast<const char *>(img.distance.data() +
                                             static_cast<std::size_t>(y) * img.width),
              static_cast<std::streamsize>(img.width * sizeof(float)));
  if (!out)
    return btv::makeError("render: cannot write " + path);
  return btv::Ok{};
}

/// The PNG's "Software" where the CPU backend drew (as the workstation writes it).
constexpr const char *kCpuSoftware = "BTView " BTV_VERSION " (CPU ray caster)";

/// --then-iso K:V on the CPU backend: surface K moves to V; prints the change's time to its
/// exact image, and its parts. An on-demand volume converts the bricks V adds (its earlier
/// bricks kept, Pipeline::convertOnDemand with the volume as base) for the same planner's
/// brick size; the caster then makes its ranges and draws.
int changeIsovalue(const RenderCli &o, const btv::ScalarVolume *scan,
                   const btv::Pipeline::Options &po, const btv::CpuRayCaster &earlier,
                   btv::ViewState state, int w, int h, const glm::vec4 &background,
                   const std::function<int(const btv::RenderedImage &)> &write) {
  using namespace btv;
  using Clock = std::chrono::steady_clock;
  const auto ms = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  std::size_t k = 0;
  float value = 0.0f;
  char colon = 0;
  std::istringstream in(o.thenIso);
  std::vector<Surface> &surfaces = state.settings.surfaces;
  if (!(in >> k >> colon >> value) || colon != ':' || !in.eof() || k >= surfaces.size())
    return fail("render: --then-iso takes K:V with K below " + std::to_string(surfaces.size()) +
                    ", not '" + o.thenIso + "'",
                2);
  surfaces[k].value = value;
  const auto t0 = Clock::now();
  const BTVolume &before = earlier.volume();
  const BTVolume *shown = &before;
  Result<BTVolume> extended = makeError("not extended");
  std::size_t added = 0;
  double convertMs = 0.0;
  if (before.coverage && !before.coverage->covers(value)) {
    if (scan == nullptr)
      return fail("render: --then-iso on an on-demand .btv needs the scan it came from");
    PlanRequest q;
    q.asked = {o.filter.spec().filter, before.partitionKind(), before.continuity()};
    q.adapt = false;
    q.mode = PlanMode::OnDemand;
    q.brickSize = before.coverage->brickSize;
    for (const Surface &s : surfaces)
      q.isovalues.push_back(s.value);
    PlanBudget budget;
    budget.backend = RenderBackend::Cpu;
    budget.memoryBytes = PlanBudget::freeMemory();
    const ConversionPlan plan = Planner::plan(*scan, q, budget);
    if (!plan.onDemand())
      return fail("render: --then-iso: " + Planner::describe(plan));
    Pipeline::Options more = po;
    more.memoryBudgetBytes = Pipeline::memoryBudget();
    extended = Pipeline::convertOnDemand(*scan, plan.chosen.spec, *plan.bricks, q.isovalues, more,
                                         {}, &before);
    if (!extended)
      return fail(extended.error().message);
    added = extended->coverage->converted - before.coverage->converted;
    shown = &extended.value();
    convertMs = ms(t0, Clock::now());
  }
  // The extension's ranges: the kept bricks' from the earlier caster (the workstation keeps it
  // too), the new bricks' computed.
  const auto r0 = Clock::now();
  const CpuRayCaster caster(*shown, earlier);
  const double rangesMs = ms(r0, Clock::now());
  const auto f0 = Clock::now();
  auto img = caster.render(state.camera, state.renderOptions(w, h, background));
  if (!img)
    return fail(img.error().message);
  const auto f1 = Clock::now();
  std::printf("isovalue change: %.1f ms (%zu bricks added in %.1f ms, brick ranges %.1f ms, "
              "frame %.1f ms)\n",
              ms(t0, f1), added, convertMs, rangesMs, ms(f0, f1));
  std::printf("peak CPU: %.1f MiB\n", peakResidentMiB());
  return write(img.value());
}

} // namespace

void addRender(CLI::App &app, Action &action) {
  auto o = std::make_shared<RenderCli>();
  auto *cmd = app.add_subcommand(
      "render", "Render isosurfaces of a .btv file, or of a scan (converted first), to a PNG");
  addScanInput(cmd, o->scan);
  cmd->add_option("-o,--output", o->output, "Output PNG")->required();
  addFilterInput(cmd, o->filter, ", for a scan");
  cmd->add_flag("--stats", o->stats,
                "Print, one per line: bricks converted and total, convolution seconds, peak CPU "
                "MiB, GPU MiB, surviving tetrahedra, frame milliseconds, of them the cull pass's");
  cmd->add_option("--clip-box", o->clipBox,
                  "Keep the box X0 X1 Y0 Y1 Z0 Z1 (patient LPS, mm): the surfaces end exactly at "
                  "its faces")
      ->expected(6);
  cmd->add_option("--clip-plane", o->clipPlane,
                  "Keep the half-space NX x + NY y + NZ z <= D (patient LPS, mm)")
      ->expected(4);
  cmd->add_flag("--caps", o->caps,
                "A scan: fill the cuts of --clip-box and --clip-plane with the scan's values on "
                "the planes, where they open a surface");
  cmd->add_option("--cap-window", o->capWindow,
                  "The window of --caps: W/L, or a preset (series, abdomen, brain, bone, lung, "
                  "histogram); default: the scan's first, as the slice views'");
  cmd->add_option(
      "--iso", o->iso,
      "Isosurface VALUE[:COLOR[:OPACITY]], repeatable (up to 4); default for a scan: skin over "
      "bone, as btview");
  cmd->add_option("--view", o->view, "Standard view")
      ->check(CLI::IsMember({"anterior", "posterior", "left", "right", "superior", "inferior"}))
      ->capture_default_str();
  cmd->add_option("--azimuth", o->azimuth, "Rotation about the view's up axis, degrees");
  cmd->add_option("--elevation", o->elevation, "Rotation about the view's right axis, degrees");
  cmd->add_option("--size", o->size, "Image size WxH")->capture_default_str();
  cmd->add_option("--projection", o->projection, "ortho|perspective")
      ->check(CLI::IsMember({"ortho", "perspective"}))
      ->capture_default_str();
  cmd->add_option("--shading", o->shading, "gooch|phong")
      ->check(CLI::IsMember({"gooch", "phong"}))
      ->capture_default_str();
  cmd->add_option("--background", o->background, "COLOR or transparent")->capture_default_str();
  cmd->add_flag("--no-prune", o->noPrune, "Upload near-background bricks too");
  cmd->add_option("--brick-size", o->brickSize,
                  "On demand: voxels per brick edge (1, 2, 4, 8 or 16; 0 chooses 4, or 2 when "
                  "4 would not fit the GPU): finer bricks convert and upload less around a "
                  "surface, for larger tables")
      ->check(CLI::IsMember({0, 1, 2, 4, 8, 16}))
      ->capture_default_str();
  cmd->add_flag("--dense", o->dense,
                "A scan: convert every brick, not only those the --iso values need (on demand, "
                "the default: the same image)");
  cmd->add_option("--prune-epsilon", o->pruneEpsilon,
                  "Pruning band above the background (default: 1% of the value span)");
  cmd->add_option(
         "--ray-draw-part", o->rayDrawPart,
         "Surviving tetrahedra per ray-cast draw call (0: one draw per surface on a GPU, " +
             std::to_string(btv::kSoftwareRayPart) + " on software OpenGL); the image is the same")
      ->capture_default_str();
  cmd->add_option("--backend", o->backend,
                  "gl: the GPU's three passes; cpu: the CPU ray caster (the same image, no GPU "
                  "memory needed); auto: cpu where the GL context is a software renderer or there "
                  "is none, gl on a GPU")
      ->check(CLI::IsMember({"gl", "cpu", "auto"}))
      ->capture_default_str();
  cmd->add_option("--then-iso", o->thenIso,
                  "K:V, with --stats and the CPU backend: then set surface K's isovalue to V and "
                  "time the change to its exact image (the bricks it adds, their ranges, the "
                  "frame); the PNG and --depth hold the image after the change");
  cmd->add_option("--depth", o->depth,
                  "Also write the first isosurface's first-hit distance (PFM, lattice units, "
                  "nan where the ray misses)");
  cmd->callback([o, cmd, &action] {
    action = [o, cmd]() -> int {
      using namespace btv;
      // The view as the workstation holds one (btv::ViewState): the renderer's options and the
      // PNG text both come from it.
      ViewState state;
      int w = 0, h = 0;
      char x = 0;
      std::istringstream sz(o->size);
      if (!(sz >> w >> x >> h) || x != 'x' || w < 1 || h < 1 || w > 16384 || h > 16384 || !sz.eof())
        return fail("render: --size takes WxH (1..16384), not '" + o->size + "'", 2);
      if (o->iso.size() > static_cast<std::size_t>(kMaxSurfaces))
        return fail("render: at most " + std::to_string(kMaxSurfaces) + " --iso", 2);
      std::vector<Surface> &surfaces = state.settings.surfaces;
      for (const std::string &s : o->iso) {
        std::string why;
        auto iso = parseIso(s, why);
        if (!iso)
          return fail("render: " + why, 2);
        surfaces.push_back(*iso);
      }
      glm::vec4 background{0.0f};
      if (o->background != "transparent") {
        auto c = parseColor(o->background);
        if (!c)
          return fail("render: unknown background '" + o->background + "'", 2);
        background = glm::vec4(*c, 1.0f);
      }
      state.settings.phong = o->shading == "phong";
      auto clipping = Clipping::fromArguments(o->clipBox, o->clipPlane);
      if (!clipping)
        return fail("render: " + clipping.error().message, 2);
      state.settings.clipping = clipping.value();
      const std::string &input = o->scan.input;
      std::string suffix = input.size() > 4 ? input.substr(input.size() - 4) : std::string();
      std::transform(suffix.begin(), suffix.end(), suffix.begin(),
                     [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
      const bool isBtv = suffix == ".btv";
      // The context first: the on-demand conversion sizes its bricks for this GPU, and `auto`
      // asks it whether it is one.
      auto ctx = HeadlessContext::create();
      const bool cpu =
          o->backend == "cpu" ||
          (o->backend == "auto" && (!ctx || isSoftwareRenderer(currentContextDescription())));
      if (!ctx && !cpu)
        return fail("render: " + ctx.error().message);
      if (!o->thenIso.empty() && !cpu)
        return fail("render: --then-iso times the CPU backend (--backend cpu)", 2);
      // The CPU backend reads the volume in memory: no GPU capacity bounds its bricks.
      const std::uint64_t gpuCapacity = cpu ? 0 : weightCapacityBytes();
      double convolveSeconds = 0.0;
      Result<BTVolume> vol = makeError("render: nothing read");
      std::optional<std::size_t> converted; // on demand: the bricks convolved
      std::optional<ScalarVolume> kept;     // the scan, for --then-iso's extension
      Pipeline::Options keptOptions;
      if (isBtv) {
        if (o->caps)
          return fail("render: --caps fills the cuts with a scan's values, which a .btv file "
                      "does not hold",
                      2);
        vol = readBtv(input);
      } else {
        // A scan: converted whole here, through the workstation's pipeline (fp16 above 128 MiB).
        auto lo = loadOptions(o->scan);
        if (!lo)
          return fail("render: " + lo.error().message, 2);
        auto scan =
            loadScan(input, lo.value(), ProgressSink{terminalProgress("reading   "), nullptr});
        if (!scan)
          return fail(scan.error().message);
        printWarnings(scan.value());
        std::optional<ScanStats> stats; // for the presets and the caps' window, computed once
        const auto scanStats = [&]() -> const ScanStats & {
          if (!stats)
            stats = ScanStats::compute(scan.value());
          return *stats;
        };
        if (surfaces.empty()) {
          // No --iso: the workstation's preset for a new scan, skin over bone.
          surfaces = SurfacePresets::make(SurfacePresets::SkinOverBone, scanStats());
          std::fprintf(stderr, "btvol: no --iso: skin over bone, at %g and %g\n",
                       static_cast<double>(surfaces[0].value),
                       static_cast<double>(surfaces[1].value));
        }
        // One planner for every program (btv::Planner): the partition, precision and bricks
        // for this backend within its budgets. A --partition given is kept; the default one
        // gives way to a coarser partition where it does not fit.
        PlanRequest q;
        q.asked = o->filter.spec();
        q.adapt = cmd->count("--partition") == 0;
        q.mode = o->dense ? PlanMode::Whole : PlanMode::OnDemand;
        for (const Surface &s : surfaces)
          q.isovalues.push_back(s.value);
        q.brickSize = o->brickSize;
        PlanBudget budget;
        budget.backend = cpu ? RenderBackend::Cpu : RenderBackend::Gl;
        budget.gpuBytes = gpuCapacity;
        budget.memoryBytes = PlanBudget::freeMemory();
        budget.gpuInMemory = !cpu && isSoftwareRenderer(currentContextDescription());
        const ConversionPlan plan = Planner::plan(scan.value(), q, budget);
        std::fprintf(stderr, "btvol: plan: %s\n", Planner::describe(plan).c_str());
        // Nothing fits: said before any convolution, with the numbers.
        if (!plan.possible())
          return fail(
              "render " + input + ": " + Planner::describe(plan) +
              (o->brickSize > 2 || o->brickSize == 0 ? " (--brick-size 2 needs less)" : ""));
        const FilterSpec spec = plan.chosen.spec;
        Pipeline::Options po;
        po.source = input;
        const auto t0 = std::chrono::steady_clock::now();
        if (o->stats)
          std::printf("plan: %s %s%s\n", std::string(toString(spec.partition)).c_str(),
                      plan.onDemand() ? "on demand" : "whole",
                      plan.changed() ? " (coarser than asked)" : "");
        if (!plan.onDemand()) {
          if (o->stats)
            std::printf("bricks needed: all (--dense)\n");
          vol = Pipeline::convert(scan.value(), spec, po,
                                  ProgressSink{terminalProgress("convolving"), nullptr});
        } else {
          // On demand: only the bricks whose bound, from the scan alone, meets an isovalue are
          // convolved, and only those that hold a surface go to the GPU (the volume's coverage).
          const OnDemandPlan &bricks = *plan.bricks;
          if (o->stats) {
            std::printf("brick size: %d (the active set: about %.0f MiB)\n", bricks.brickSize,
                        static_cast<double>(bricks.gpuBytes) / 1048576.0);
            std::printf("bricks needed: %zu of %zu (bound from the scan in %.0f ms)\n",
                        bricks.neededCount, bricks.total, bricks.boundSeconds * 1000.0);
            std::fflush(stdout);
          }
          // The process holds at most what it holds now and three quarters of the free memory,
          // as in the workstation; on software GL the upload that follows lands in it too.
          po.memoryBudgetBytes = Pipeline::memoryBudget();
          if (budget.gpuInMemory)
            po.uploadBytes = bricks.gpuBytes;
          if (po.memoryBudgetBytes > 0 && o->stats)
            std::printf("memory budget: %.0f MiB\n",
                        static_cast<double>(po.memoryBudgetBytes) / 1048576.0);
          vol = Pipeline::convertOnDemand(scan.value(), spec, bricks, q.isovalues, po,
                                          ProgressSink{terminalProgress("convolving"), nullptr});
          if (vol)
            converted = vol->coverage->converted;
        }
        convolveSeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (o->caps && vol) {
          // The cut faces' values, under the slice views' default window or the one asked for.
          auto w = chooseWindow(windowPresets(scan.value(), scanStats()), o->capWindow);
          if (!w)
            return fail("render: --cap-window: " + w.error().message, 2);
          state.settings.clipping.caps = true;
          state.settings.clipping.capWidth = w->width;
          state.settings.clipping.capLevel = w->level;
          vol->source = std::make_shared<const ScalarVolume>(std::move(scan).value());
        }
        if (!o->thenIso.empty()) {
          keptOptions = po;
          kept = vol && vol->source ? *vol->source : std::move(scan).value();
        }
      }
      if (!vol)
        return fail(vol.error().message);
      if (surfaces.empty()) {
        // A .btv without --iso: the middle of the weight range.
        float lo = INFINITY, hi = -INFINITY;
        for (std::size_t i = 0; i < vol->weightCount(); ++i) {
          const float v = vol->weight(i);
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
        surfaces.push_back(Surface{0.5f * (lo + hi), kDefaultColor, 1.0f, true});
      }
      const std::map<std::string, StandardView> views = {
          {"anterior", StandardView::Anterior}, {"posterior", StandardView::Posterior},
          {"left", StandardView::Left},         {"right", StandardView::Right},
          {"superior", StandardView::Superior}, {"inferior", StandardView::Inferior}};
      state.settings.choice = {o->filter.spec().filter, vol->partitionKind(), vol->continuity()};
      state.camera.perspective = o->projection == "perspective";
      state.setHome(vol.value(), {views.at(o->view), o->azimuth, o->elevation});
      const Camera &cam = state.camera;
      const std::string scanName = std::filesystem::path(input).filename().string();
      // The PNG with the view's metadata, the depth file if asked for, and the PNG's path.
      const auto writeImage = [&](const RenderedImage &img, const std::string &software) {
        if (auto s = writePng(o->output, img, Compositor::metadata(scanName, state, software)); !s)
          return fail(s.error().message);
        if (!o->depth.empty())
          if (auto s = writePfm(o->depth, img); !s)
            return fail(s.error().message);
        std::printf("%s\n", o->output.c_str());
        return 0;
      };
      using Clock = std::chrono::steady_clock;
      const auto msSince = [](Clock::time_point t0) {
        return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
      };
      // The backend, prepared: the CPU ray caster makes its bricks' ranges; the GPU uploads.
      // The frame is then drawn through the one interface both keep (btv::FrameRenderer).
      std::unique_ptr<CpuRayCaster> caster;
      std::unique_ptr<Renderer> gl;
      FrameRenderer *backend = nullptr;
      const auto p0 = Clock::now();
      if (cpu) {
        caster = std::make_unique<CpuRayCaster>(vol.value());
        backend = caster.get();
      } else {
        auto r = Renderer::create();
        if (!r)
          return fail("render: " + r.error().message);
        gl = std::move(r).value();
        UploadOptions up;
        up.prune = !o->noPrune;
        if (o->pruneEpsilon >= 0.0f)
          up.epsilon = o->pruneEpsilon;
        const float lowest = state.settings.lowestValue();
        auto fellBack = uploadFor(*gl, vol.value(), lowest, up);
        if (!fellBack)
          return fail(fellBack.error().message);
        if (fellBack.value())
          std::fprintf(stderr,
                       "btvol: isovalue %g lies in the near-background band; rendered without "
                       "pruning\n",
                       lowest);
        backend = gl.get();
      }
      const double prepareMs = msSince(p0);
      RenderOptions ro = state.renderOptions(w, h, background);
      ro.rayDrawPart = o->rayDrawPart;
      const auto f0 = Clock::now();
      double cullMs = 0.0;
      if (gl) {
        // The GPU's cull pass first, timed on its own (it waits for its query results);
        // render() then reuses its output. The frame's time includes it.
        for (std::size_t k = 0; k < ro.surfaces.size(); ++k)
          if (auto n = gl->cull(ro.surfaces[k].value); !n)
            return fail(n.error().message);
        cullMs = msSince(f0);
      }
      // The frame, read back complete (the CPU's ranges are the volume's, made once above).
      auto img = backend->render(cam, ro);
      const double frameMs = msSince(f0);
      if (!img)
        return fail(img.error().message);
      const std::string software = cpu ? kCpuSoftware : "BTView " BTV_VERSION;
      // With --then-iso the files hold the image after the change.
      if (o->thenIso.empty())
        if (const int rc = writeImage(img.value(), software))
          return rc;
      if (cpu)
        std::fprintf(stderr, "btvol: CPU backend, %d threads; %dx%d; tetrahedra solved",
                     omp_get_max_threads(), w, h);
      else
        std::fprintf(stderr, "btvol: %s; %dx%d; surviving tetrahedra",
                     ctx.value()->description().c_str(), w, h);
      for (std::size_t n : img->survivors)
        std::fprintf(stderr, " %zu", n);
      if (gl)
        std::fprintf(stderr, "; GPU buffers %s",
                     formatBytes(static_cast<double>(gl->gpuBytes())).c_str());
      std::fprintf(stderr, "\n");
      if (o->stats) {
        if (cpu) {
          // The progressive frame's first partial image (the quarter-resolution pass), as the
          // window shows it: the frame is stopped there.
          RenderOptions progressive = ro;
          progressive.refineEveryMs = 0.0;
          double firstMs = -1.0;
          const auto q0 = Clock::now();
          progressive.onRefine = [&](RenderedImage &&) {
            firstMs = msSince(q0);
            return false;
          };
          if (auto partial = backend->render(cam, progressive); !partial)
            return fail(partial.error().message);
          std::printf("backend: cpu (%d threads)\n", omp_get_max_threads());
          std::printf("bricks: %zu of %zu converted\n",
                      converted.value_or(caster->ranges().count()), caster->ranges().count());
          std::printf("convolution: %.3f s\n", convolveSeconds);
          std::printf("peak CPU: %.1f MiB\n", peakResidentMiB());
          std::printf("brick ranges: %.1f ms\n", prepareMs);
          std::printf("first partial: %.1f ms\n", firstMs);
          std::printf("frame: %.1f ms\n", frameMs);
        } else {
          // The whole volume is converted (or read); bricks are the renderer's (4^3 voxels).
          const UploadStats &st = gl->uploadStats();
          std::printf("bricks: %zu of %zu converted\n",
                      isBtv ? std::size_t{0} : converted.value_or(st.bricks), st.bricks);
          std::printf("backend: gl\n");
          std::printf("bricks on the GPU: %zu\n", st.keptBricks);
          std::printf("convolution: %.3f s\n", convolveSeconds);
          std::printf("peak CPU: %.1f MiB\n", peakResidentMiB());
          std::printf("GPU: %.1f MiB\n", static_cast<double>(gl->gpuBytes()) / 1048576.0);
          std::printf("survivors:");
          for (std::size_t n : img->survivors)
            std::printf(" %zu", n);
          std::printf("\nframe: %.1f ms\n", frameMs);
          std::printf("cull: %.1f ms\n", cullMs);
        }
      }
      if (!o->thenIso.empty())
        return changeIsovalue(
            *o, kept ? &*kept : nullptr, keptOptions, *caster, state, w, h, background,
            [&](const RenderedImage &after) { return writeImage(after, kCpuSoftware); });
      return 0;
    };
  });
}

} // namespace btvol
