// btvol bench render: timings of the renderer on one .btv (not a test). For fp32 and fp16, and
// for the dense layout without and with brick culling and the pruned layout: GPU memory,
// surviving tetrahedra, median frame time at 640x480 and 1600x1200, and the isovalue-change
// latency (the cull pass); then tiled rendering against the whole frame.
#include "Common.h"

#include "io/BtvFile.h"
#include "render/FramePresenter.h"
#include "render/HeadlessContext.h"
#include "render/Renderer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <tuple>

namespace btvol {

namespace {
struct BenchCli {
  std::string input;
  std::vector<float> iso;
  int frames = 9;
  float epsilon = -1.0f;
};

double medianMs(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}
} // namespace

void addBench(CLI::App &app, Action &action) {
  auto o = std::make_shared<BenchCli>();
  auto *bench = app.add_subcommand("bench", "Benchmarks (timings, not tests)");
  auto *cmd = bench->add_subcommand("render", "Time the renderer on a .btv file");
  bench->require_subcommand(1);
#ifdef BTV_HAVE_VTK
  addBenchVtk(bench, action);
#endif
  cmd->add_option("file", o->input, "A .btv file")->required();
  cmd->add_option("--iso", o->iso, "Isovalue (repeat for the isovalue-change latency)")->required();
  cmd->add_option("--frames", o->frames, "Frames per measurement")->capture_default_str();
  cmd->add_option("--prune-epsilon", o->epsilon,
                  "Pruning band above the background (default: 1% of the value span)");
  cmd->callback([o, &action] {
    action = [o]() -> int {
      using namespace btv;
      using clock = std::chrono::steady_clock;
      auto ms = [](clock::time_point a, clock::time_point b) {
        return std::chrono::duration<double, std::milli>(b - a).count();
      };
      auto vol = readBtv(o->input);
      if (!vol)
        return fail(vol.error().message);
      auto ctx = HeadlessContext::create();
      if (!ctx)
        return fail("bench: " + ctx.error().message);
      std::printf("device:     %s\n", ctx.value()->description().c_str());
      std::printf("volume:     %s (%dx%dx%d voxels, %s, %d tetrahedra per voxel)\n",
                  o->input.c_str(), vol->dims()[0], vol->dims()[1], vol->dims()[2],
                  std::string(toString(vol->partitionKind())).c_str(), vol->partition().tetCount());
      // One row per precision and layout: unpruned with and without brick culling, and pruned.
      std::printf("%-5s %-22s %10s %10s %12s %12s %10s\n", "prec", "layout", "GPU MiB", "survivors",
                  "640x480 ms", "1600x1200 ms", "cull ms");
      for (Precision prec : {Precision::Float32, Precision::Float16}) {
        BTVolume v = vol.value();
        v.setPrecision(prec);
        const char *name = prec == Precision::Float16 ? "fp16" : "fp32";
        struct Layout {
          const char *label;
          UploadOptions options;
        };
        UploadOptions flat, bricks, pruned;
        flat.prune = false;
        flat.brickCull = false;
        bricks.prune = false;
        if (o->epsilon >= 0.0f)
          pruned.epsilon = o->epsilon;
        for (const Layout &layout :
             {Layout{"dense, no brick cull", flat}, Layout{"dense, brick cull", bricks},
              Layout{"pruned, brick cull", pruned}}) {
          auto r = Renderer::create();
          if (!r)
            return fail(r.error().message);
          if (auto s = r.value()->upload(v, layout.options); !s) {
            std::printf("%-5s %-22s refused: %s\n", name, layout.label, s.error().message.c_str());
            continue;
          }
          const UploadStats &st = r.value()->uploadStats();
          if (st.pruned && o->iso.front() <= st.background + st.epsilon) {
            std::printf("%-5s %-22s isovalue in the pruned band (<= %g)\n", name, layout.label,
                        st.background + st.epsilon);
            continue;
          }
          const Camera cam = Camera::standard(v, StandardView::Anterior, 30, 15);
          double frame[2] = {0, 0};
          std::size_t survivors = 0;
          int sizeIndex = 0;
          for (auto [w, h] : {std::pair{640, 480}, std::pair{1600, 1200}}) {
            RenderOptions ro;
            ro.width = w;
            ro.height = h;
            ro.surfaces = {IsoSurface{o->iso.front()}};
            std::vector<double> times;
            for (int f = 0; f < o->frames + 1; ++f) {
              const auto t0 = clock::now();
              auto img = r.value()->render(cam, ro);
              btv::finishGpu();
              const auto t1 = clock::now();
              if (!img)
                return fail(img.error().message);
              survivors = img->survivors.front();
              if (f > 0) // the first frame includes the cull and allocation
                times.push_back(ms(t0, t1));
            }
            frame[sizeIndex++] = medianMs(times);
          }
          // Isovalue change: the cull alone, alternating between the given isovalues.
          std::vector<double> cullTimes;
          for (int f = 0; f < o->frames; ++f) {
            const float iso = o->iso[static_cast<std::size_t>(f + 1) % o->iso.size()] +
                              (o->iso.size() == 1 ? 1e-3f * static_cast<float>(f + 1) : 0.0f);
            const auto t0 = clock::now();
            auto n = r.value()->cull(iso);
            btv::finishGpu();
            const auto t1 = clock::now();
            if (!n)
              return fail(n.error().message);
            cullTimes.push_back(ms(t0, t1));
          }
          std::printf("%-5s %-22s %10.2f %10zu %12.1f %12.1f %10.1f\n", name, layout.label,
                      static_cast<double>(r.value()->gpuBytes()) / 1048576.0, survivors, frame[0],
                      frame[1], medianMs(cullTimes));
          if (st.pruned)
            std::printf("      pruned: %zu of %zu bricks kept (background %g, epsilon %g); "
                        "weights %.2f of %.2f MiB\n",
                        st.keptBricks, st.bricks, st.background, st.epsilon,
                        static_cast<double>(st.weightBytes) / 1048576.0,
                        static_cast<double>(st.denseWeightBytes) / 1048576.0);
        }
      }
      // Tiling (fp32, default upload) at 1600x1200: the whole frame, the same frame as 4 bands
      // and as 4x4 tiles (the sum over the tiles; each tile expands all survivors again, less the
      // ones outside it), and the whole frame zoomed 4x (most tetrahedra off screen).
      auto r = Renderer::create();
      if (!r)
        return fail(r.error().message);
      if (auto s = uploadFor(*r.value(), vol.value(), o->iso.front()); !s)
        return fail(s.error().message);
      const Camera cam = Camera::standard(vol.value(), StandardView::Anterior, 30, 15);
      auto timeFrame = [&](const Camera &c, int cols, int rows) -> Result<double> {
        std::vector<double> times;
        for (int f = 0; f < o->frames + 1; ++f) {
          double total = 0.0;
          for (int ty = 0; ty < rows; ++ty)
            for (int tx = 0; tx < cols; ++tx) {
              RenderOptions ro;
              ro.width = 1600;
              ro.height = 1200;
              ro.surfaces = {IsoSurface{o->iso.front()}};
              ro.tile = {1600 * tx / cols, 1200 * ty / rows,
                         1600 * (tx + 1) / cols - 1600 * tx / cols,
                         1200 * (ty + 1) / rows - 1200 * ty / rows};
              const auto t0 = clock::now();
              auto img = r.value()->render(c, ro);
              btv::finishGpu();
              const auto t1 = clock::now();
              if (!img)
                return img.error();
              total += ms(t0, t1);
            }
          if (f > 0)
            times.push_back(total);
        }
        return medianMs(times);
      };
      Camera zoomed = cam;
      zoomed.zoom = 4.0;
      std::printf("\ntiling (fp32, default upload, 1600x1200, ms per frame):\n");
      for (auto [label, c, cols, rows] :
           {std::tuple{"whole", cam, 1, 1}, std::tuple{"4 bands", cam, 1, 4},
            std::tuple{"4x4 tiles", cam, 4, 4}, std::tuple{"whole, zoom 4", zoomed, 1, 1}}) {
        auto t = timeFrame(c, cols, rows);
        if (!t)
          return fail(t.error().message);
        std::printf("  %-14s %10.1f\n", label, t.value());
      }
      return 0;
    };
  });
}

} // namespace btvol
