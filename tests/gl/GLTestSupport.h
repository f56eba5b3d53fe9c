#pragma once
// Shared by the renderer tests (label "gl"; headless on Mesa llvmpipe through EGL): the GL
// fixture that fails a test on any GL error or KHR_debug message, signal conversion, and the CPU
// reference ray caster.
#include "core/Convolve.h"
#include "core/RootScan.h"
#include "filters/FilterLibrary.h"
#include "io/LoadScan.h"
#include "render/HeadlessContext.h"
#include "render/Renderer.h"

#include <Eigen/LU>
#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace btv {

/// KHR_debug messages of high and medium severity (errors, undefined behaviour, performance
/// warnings the driver considers serious) seen during a test.
inline std::vector<std::string> g_debugMessages;

inline void GLAPIENTRY onDebugMessage(GLenum, GLenum type, GLuint, GLenum severity, GLsizei,
                                      const GLchar *message, const void *) {
  if (severity == GL_DEBUG_SEVERITY_HIGH || severity == GL_DEBUG_SEVERITY_MEDIUM ||
      type == GL_DEBUG_TYPE_ERROR)
    g_debugMessages.emplace_back(message);
}

class RendererTest : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    auto ctx = HeadlessContext::create();
    ASSERT_TRUE(ctx) << ctx.error().message;
    s_context = std::move(ctx).value();
    std::printf("%s\n", s_context->description().c_str());
    if (epoxy_has_gl_extension("GL_KHR_debug") || epoxy_gl_version() >= 43) {
      glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
      glDebugMessageCallback(onDebugMessage, nullptr);
      glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
    }
  }
  static void TearDownTestSuite() { s_context.reset(); }
  void SetUp() override { g_debugMessages.clear(); }
  void TearDown() override {
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    for (const std::string &m : g_debugMessages)
      ADD_FAILURE() << "GL debug message: " << m;
  }
  inline static std::unique_ptr<HeadlessContext> s_context;
};

/// `scan` (a loadScan() input: a file or a synthetic signal) convolved with a library filter.
inline BTVolume convertScan(const ScalarVolume &scan, FilterKind filter, PartitionKind p,
                            Continuity c, Precision prec) {
  auto f = FilterLibrary::get(filter, p, c);
  EXPECT_TRUE(f) << f.error().message;
  ConvolveOptions o;
  o.precision = prec;
  auto v = convolve(scan, *f.value(), o);
  EXPECT_TRUE(v) << v.error().message;
  return std::move(v).value();
}

inline BTVolume convertInput(const std::string &input, FilterKind filter, PartitionKind p,
                             Continuity c, Precision prec) {
  auto scan = loadScan(input);
  EXPECT_TRUE(scan) << scan.error().message;
  return convertScan(scan.value(), filter, p, c, prec);
}

/// A synthetic signal ("sphere:16", "ml:41") with the B-spline filter.
inline BTVolume convertSignal(const std::string &spec, PartitionKind p, Continuity c,
                              Precision prec) {
  return convertInput(spec, FilterKind::BSpline, p, c, prec);
}

/// The bundled head CT (tests/data/vtk-headsq), or a block of it of `size`^3 from `corner`.
inline ScalarVolume headScan(int size = 0, const IVec3 &corner = IVec3::Zero()) {
  auto scan = loadScan(std::string(BTV_SOURCE_DIR) + "/tests/data/vtk-headsq/quarter.nhdr");
  EXPECT_TRUE(scan) << scan.error().message;
  if (size == 0)
    return std::move(scan).value();
  ScalarVolume block;
  block.dims = {size, size, size};
  block.placement = scan->placement;
  block.data.resize(block.sampleCount());
  for (int z = 0; z < size; ++z)
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x)
        block.data[block.index(x, y, z)] = scan->at(x + corner[0], y + corner[1], z + corner[2]);
  return block;
}

/// First-hit distance along each pixel's ray by dense sampling (every 0.05 voxel) and bisection
/// on the CPU, in double precision.
inline std::vector<float> referenceDistances(const BTVolume &v, const ViewMatrices &vm, int w,
                                             int h, double iso) {
  const Eigen::Vector3d offset = v.latticeOffset().cast<double>();
  std::vector<float> out(static_cast<std::size_t>(w) * h, std::nanf(""));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const PixelRay r = pixelRay(vm, x, y, w, h);
      auto f = [&](double t) { return v.value(r.at(t) + offset) - iso; };
      out[static_cast<std::size_t>(y) * w + x] =
          static_cast<float>(firstCrossing(f, 0.0, r.length, 0.05));
    }
  return out;
}

/// Whether pixel `i` of a size² image lies on the silhouette of both hit masks: within its 3×3
/// neighbourhood each mask has a hit and a miss.
inline bool onBothSilhouettes(const std::vector<float> &a, const std::vector<float> &b,
                              std::size_t i, int size) {
  const int px = static_cast<int>(i % static_cast<std::size_t>(size));
  const int py = static_cast<int>(i / static_cast<std::size_t>(size));
  bool hitA = false, missA = false, hitB = false, missB = false;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int x = px + dx, y = py + dy;
      if (x < 0 || y < 0 || x >= size || y >= size) {
        missA = missB = true; // beyond the image nothing is hit
        continue;
      }
      const std::size_t j = static_cast<std::size_t>(y) * size + x;
      (std::isnan(a[j]) ? missA : hitA) = true;
      (std::isnan(b[j]) ? missB : hitB) = true;
    }
  return hitA && missA && hitB && missB;
}

/// Two frames have the same first-hit distances (to 1e-6 voxel) and misses.
inline void expectSameDepth(const RenderedImage &a, const RenderedImage &b) {
  ASSERT_EQ(a.distance.size(), b.distance.size());
  for (std::size_t i = 0; i < a.distance.size(); ++i) {
    const float da = a.distance[i], db = b.distance[i];
    ASSERT_EQ(std::isnan(da), std::isnan(db)) << "pixel " << i;
    if (!std::isnan(da))
      ASSERT_LE(std::abs(da - db), 1e-6f) << "pixel " << i;
  }
}

/// Renders `v` at `iso` and checks the first-hit depth against the CPU reference: within 1e-3
/// voxel wherever both hit, and disagreements about hitting only on the silhouette.
inline void compareWithCpu(const BTVolume &v, float iso, const Camera &cam, int size,
                           const UploadOptions &upload = {}) {
  auto r = Renderer::create();
  ASSERT_TRUE(r) << r.error().message;
  auto up = r.value()->upload(v, upload);
  ASSERT_TRUE(up) << up.error().message;
  RenderOptions o;
  o.width = o.height = size;
  o.surfaces = {IsoSurface{iso}};
  auto img = r.value()->render(cam, o);
  ASSERT_TRUE(img) << img.error().message;
  EXPECT_GT(img->survivors.at(0), 0u);
  const ViewMatrices vm = viewMatrices(cam, v, size, size);
  const auto ref = referenceDistances(v, vm, size, size, iso);
  int both = 0, onlyOne = 0, inside = 0;
  double worst = 0;
  const Eigen::Vector3d off = v.latticeOffset().cast<double>();
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const bool g = !std::isnan(img->distance[i]), c = !std::isnan(ref[i]);
    const int px = static_cast<int>(i % static_cast<std::size_t>(size)),
              py = static_cast<int>(i / static_cast<std::size_t>(size));
    const PixelRay ray = pixelRay(vm, px, py, size, size);
    auto f = [&](double t) { return v.value(ray.at(t) + off) - iso; };
    const double gpu = img->distance[i];
    if (g && c) {
      ++both;
      double cpu = ref[i];
      // The coarse scan misses root pairs closer than its step: where the GPU reports an earlier
      // hit, scan that stretch again 100 times finer before calling it a disagreement.
      if (gpu < cpu - 1e-3) {
        const double fine = firstCrossing(f, std::max(0.0, gpu - 0.05), cpu, 5e-4);
        if (!std::isnan(fine))
          cpu = fine;
      }
      worst = std::max(worst, std::abs(gpu - cpu));
      if (std::abs(gpu - cpu) > 1e-3) {
        // The CPU value at the GPU's depth says whether the GPU's hit is a true root.
        std::printf("pixel %d,%d: GPU %.5f (CPU value there %+.2e), CPU %.5f voxels\n", px, py, gpu,
                    f(gpu), cpu);
      }
    } else if (g != c) {
      ++onlyOne;
      // A pixel hit by one side only is a ray that grazes the surface: where the GPU alone
      // hits, a root pair closer than the reference's step that a scan 100 times finer around
      // the GPU's depth finds; anywhere else it lies where both images pass from hits to misses.
      // Any other is a hole or a stray hit, whichever side it is on.
      bool grazing = false;
      if (g) {
        const double fine = firstCrossing(f, std::max(0.0, gpu - 0.05), gpu + 0.05, 5e-4);
        grazing = !std::isnan(fine) && std::abs(fine - gpu) < 1e-3;
      }
      if (!grazing && !onBothSilhouettes(img->distance, ref, i, size)) {
        ++inside;
        ADD_FAILURE() << "pixel " << px << "," << py << " is hit by the "
                      << (g ? "GPU" : "CPU reference") << " alone, away from the silhouette";
      }
    }
  }
  // The views of the renderer tests show 112 to 700 pixels of surface (of 40² to 56²).
  EXPECT_GT(both, 100) << "too few pixels hit to compare";
  EXPECT_LT(worst, 1e-3) << "max |GPU - CPU| depth, voxels";
  // Rays that graze the surface are decided differently by the exact root and the 0.05-voxel
  // scan (a root pair closer than the step, or a tangent): a few pixels of the silhouette. Over
  // the renderer tests' views at most 4 pixels, 1% of those hit, disagree; the bound is 4 or
  // 2%, whichever is more.
  EXPECT_LE(onlyOne, std::max(4, both / 50)) << "of " << both << " hit by both";
  EXPECT_EQ(inside, 0);
  std::printf("%d pixels hit by both, max depth difference %.2e voxels, %d silhouette "
              "disagreements\n",
              both, worst, onlyOne);
}

} // namespace btv
