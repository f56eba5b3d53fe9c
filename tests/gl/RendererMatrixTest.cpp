// The GPU depth against the CPU reference for every combination the renderer supports: three
// signals (sphere, Marschner-Lobb, a block of real CT) x three partitions x C0/C1 x fp32/fp16
// (label "gl").
#include "GLTestSupport.h"

#include "core/Convolve.h"
#include "filters/FilterLibrary.h"
#include "io/LoadScan.h"
#include "render/CpuRayCaster.h"

#include <tuple>

namespace btv {
namespace {

enum class Signal { Sphere, MarschnerLobb, HeadCt };

struct Case {
  Signal signal;
  PartitionKind partition;
  Continuity continuity;
  Precision precision;
};

std::string caseName(const testing::TestParamInfo<Case> &info) {
  const Case &c = info.param;
  const char *sig[] = {"Sphere", "MarschnerLobb", "HeadCt"};
  std::string p(toString(c.partition));
  p.erase(std::remove(p.begin(), p.end(), '-'), p.end());
  return std::string(sig[static_cast<int>(c.signal)]) + "_" + p + "_" +
         std::string(c.continuity == Continuity::C0   ? "C0"
                     : c.continuity == Continuity::C1 ? "C1"
                                                      : "C1soft") +
         "_" + (c.precision == Precision::Float16 ? "fp16" : "fp32");
}

class RendererMatrixTest : public RendererTest, public testing::WithParamInterface<Case> {};

// The case's volume and isovalue.
BTVolume caseVolume(const Case &c, float &iso) {
  ScalarVolume scan;
  switch (c.signal) {
  case Signal::Sphere:
    scan = loadScan("sphere:14").value();
    iso = 4.5f;
    break;
  case Signal::MarschnerLobb:
    scan = loadScan("ml:41").value();
    iso = 0.5f;
    break;
  case Signal::HeadCt:
    scan = headScan(20, {6, 22, 32}); // around the skin of the cheek
    iso = 500.0f;
    break;
  }
  return convertScan(scan, FilterKind::BSpline, c.partition, c.continuity, c.precision);
}

// A different oblique view per case, so that rays cross faces, edges and vertices differently.
int caseIndex(const Case &c) {
  return static_cast<int>(c.partition) * 4 + (c.continuity == Continuity::C0 ? 0 : 2) +
         (c.precision == Precision::Float16 ? 1 : 0);
}
Camera caseCamera(const Case &c, const BTVolume &v) {
  const int k = caseIndex(c);
  return Camera::standard(v, static_cast<StandardView>(k % 6), 17.0 + 11.0 * k, -20.0 + 7.0 * k);
}

TEST_P(RendererMatrixTest, DepthMatchesCpu) {
  const Case c = GetParam();
  float iso = 0.0f;
  const BTVolume v = caseVolume(c, iso);
  compareWithCpu(v, iso, caseCamera(c, v), c.signal == Signal::Sphere ? 40 : 56);
}

// The CPU backend (CpuRayCaster) draws what the GPU draws: the same pixels hit (but for rays
// that graze the surface, on both silhouettes), depths within 1e-3 voxel on at least 99.9% of
// the pixels both hit and never more than a voxel apart, colours within 2/255 where both hit,
// and two surfaces, the nearer translucent, composited alike; Gooch and Phong.
TEST_P(RendererMatrixTest, CpuBackendDrawsTheGpusImage) {
  const Case c = GetParam();
  float iso = 0.0f;
  const BTVolume v = caseVolume(c, iso);
  const Camera cam = caseCamera(c, v);
  const int size = c.signal == Signal::Sphere ? 40 : 56;
  auto gl = Renderer::create();
  ASSERT_TRUE(gl) << gl.error().message;
  ASSERT_TRUE(gl.value()->upload(v));
  const CpuRayCaster cpu(v);
  RenderOptions o;
  o.width = o.height = size;
  o.phong = caseIndex(c) % 2 == 1;
  o.surfaces = {IsoSurface{iso, Eigen::Vector3f(0.95f, 0.75f, 0.6f), 1.0f}};
  auto a = gl.value()->render(cam, o);
  auto b = cpu.render(cam, o);
  ASSERT_TRUE(a) << a.error().message;
  ASSERT_TRUE(b) << b.error().message;
  ASSERT_EQ(a->distance.size(), b->distance.size());
  int both = 0, onlyOne = 0, close = 0, colourOff = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < a->distance.size(); ++i) {
    const bool g = !std::isnan(a->distance[i]), p = !std::isnan(b->distance[i]);
    if (g && p) {
      ++both;
      const double d = std::abs(static_cast<double>(a->distance[i]) - b->distance[i]);
      worst = std::max(worst, d);
      close += d <= 1e-3;
      for (int ch = 0; ch < 4; ++ch)
        colourOff += std::abs(a->rgba[i * 4 + ch] - b->rgba[i * 4 + ch]) > 2;
    } else if (g != p) {
      ++onlyOne;
      EXPECT_TRUE(onBothSilhouettes(a->distance, b->distance, i, size))
          << "pixel " << i % static_cast<std::size_t>(size) << ","
          << i / static_cast<std::size_t>(size) << " is hit by the " << (g ? "GPU" : "CPU backend")
          << " alone, away from the silhouette";
    }
  }
  EXPECT_GT(both, 100);
  EXPECT_GE(close, both - both / 1000) << "of " << both << " within 1e-3 voxel";
  EXPECT_LT(worst, 1.0);
  EXPECT_LE(onlyOne, std::max(4, both / 50)) << "of " << both << " hit by both";
  EXPECT_EQ(colourOff, 0);
  // A translucent surface over an opaque one (skin over bone): the composite is the same.
  RenderOptions two = o;
  two.surfaces = {IsoSurface{iso, Eigen::Vector3f(0.95f, 0.75f, 0.6f), 0.35f},
                  IsoSurface{iso * 1.4f, Eigen::Vector3f(0.95f, 0.92f, 0.84f), 1.0f}};
  auto a2 = gl.value()->render(cam, two);
  auto b2 = cpu.render(cam, two);
  ASSERT_TRUE(a2 && b2);
  int differ = 0;
  for (std::size_t i = 0; i < a2->distance.size(); ++i)
    for (int ch = 0; ch < 4; ++ch)
      if (std::abs(a2->rgba[i * 4 + ch] - b2->rgba[i * 4 + ch]) > 2) {
        ++differ;
        break;
      }
  // Only where the two differ about a grazing ray of either surface.
  EXPECT_LE(differ, std::max(8, size * size / 50)) << "pixels of " << size * size;
  std::printf("%d pixels hit by both, %d within 1e-3 voxel (worst %.1e), %d by one alone; "
              "composite: %d pixels differ\n",
              both, close, worst, onlyOne, differ);
}

std::vector<Case> allCases() {
  std::vector<Case> out;
  for (Signal s : {Signal::Sphere, Signal::MarschnerLobb, Signal::HeadCt})
    for (PartitionKind p : kAllPartitions)
      // C1: exact C1 where the partition admits it (face-centred); elsewhere exact C1 with zero
      // borders leaves only the zero function, and the library's C1 fit is the soft one.
      for (Continuity c :
           {Continuity::C0, p == PartitionKind::FaceCentered ? Continuity::C1 : Continuity::C1Soft})
        for (Precision q : {Precision::Float32, Precision::Float16})
          out.push_back({s, p, c, q});
  return out;
}

INSTANTIATE_TEST_SUITE_P(AllCombinations, RendererMatrixTest, testing::ValuesIn(allCases()),
                         caseName);

} // namespace
} // namespace btv
