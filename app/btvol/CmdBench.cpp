// btvol bench render: timings of the renderer on one .btv (not a test): GPU memory in fp32 and
// fp16, surviving tetrahedra, median frame time at two sizes, and the isovalue-change latency.
#include "Common.h"

#include "io/BtvFile.h"
#include "render/HeadlessContext.h"
#include "render/Renderer.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

namespace btvol {

namespace {
struct BenchCli {
  std::string input;
  std::vector<float> iso;
  int frames = 9;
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
  cmd->add_option("file", o->input, "A .btv file")->required();
  cmd->add_option("--iso", o->iso, "Isovalue (repeat for the isovalue-change latency)")->required();
  cmd->add_option("--frames", o->frames, "Frames per measurement")->capture_default_str();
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
      for (Precision prec : {Precision::Float32, Precision::Float16}) {
        BTVolume v = vol.value();
        v.setPrecision(prec);
        auto r = Renderer::create();
        if (!r)
          return fail(r.error().message);
        const char *name = prec == Precision::Float16 ? "fp16" : "fp32";
        if (auto s = r.value()->upload(v); !s) {
          std::printf("%s refused: %s\n", name, s.error().message.c_str());
          continue;
        }
        const Camera cam = Camera::standard(v, StandardView::Anterior, 30, 15);
        for (auto [w, h] : {std::pair{640, 480}, std::pair{1600, 1200}}) {
          RenderOptions ro;
          ro.width = w;
          ro.height = h;
          ro.surfaces = {IsoSurface{o->iso.front()}};
          std::vector<double> times;
          std::size_t survivors = 0;
          for (int f = 0; f < o->frames + 1; ++f) {
            const auto t0 = clock::now();
            auto img = r.value()->render(cam, ro);
            glFinish();
            const auto t1 = clock::now();
            if (!img)
              return fail(img.error().message);
            survivors = img->survivors.front();
            if (f > 0) // the first frame includes the cull and allocation
              times.push_back(ms(t0, t1));
          }
          std::printf("%s %4dx%-4d GPU buffers %s, %zu surviving tetrahedra, median frame %.1f "
                      "ms\n",
                      name, w, h, formatBytes(static_cast<double>(r.value()->gpuBytes())).c_str(),
                      survivors, medianMs(times));
        }
        // Isovalue change: the cull alone, alternating between the given isovalues.
        std::vector<double> cullTimes;
        for (int f = 0; f < o->frames; ++f) {
          const float iso = o->iso[static_cast<std::size_t>(f + 1) % o->iso.size()] +
                            (o->iso.size() == 1 ? 1e-3f * static_cast<float>(f + 1) : 0.0f);
          const auto t0 = clock::now();
          auto n = r.value()->cull(iso);
          glFinish();
          const auto t1 = clock::now();
          if (!n)
            return fail(n.error().message);
          cullTimes.push_back(ms(t0, t1));
        }
        std::printf("%s isovalue change (cull pass): median %.1f ms\n", name, medianMs(cullTimes));
      }
      return 0;
    };
  });
}

} // namespace btvol
