// Image baselines (label "gl"): small renders compared with committed PNGs in
// tests/gl/baselines/ with stated thresholds. A failure saves NAME.actual.png and NAME.diff.png in
// the build tree's Testing/Temporary/. BTV_UPDATE_BASELINES=1 rewrites the baselines; see
// docs/rendering.md.
#include "GLTestSupport.h"
#include "ImageCompare.h"

#include "core/Convolve.h"
#include "filters/FilterLibrary.h"
#include "io/LoadScan.h"

namespace btv {
namespace {

// Thresholds for all baselines. Mesa llvmpipe reproduces its own images bit for bit; other
// drivers differ in float rounding, which moves shading by a level or two (mean) and flips the
// hit/miss decision of a few pixels exactly on a silhouette (up to the full background contrast,
// hence outliers rather than a maximum).
constexpr test::Thresholds kThresholds{0.75, 24, 0.004};

void checkBaseline(const std::string &name, const RenderedImage &img) {
  const test::Rgba8 actual{img.width, img.height, img.rgba};
  const auto c = test::compareWithBaseline(name, actual, kThresholds,
                                           std::string(BTV_SOURCE_DIR) + "/tests/gl/baselines",
                                           std::string(BTV_BINARY_DIR) + "/Testing/Temporary");
  EXPECT_TRUE(c.passed) << c.message;
  std::printf("%s\n", c.message.c_str());
}

TEST_F(RendererTest, BaselineSphereGooch) {
  const BTVolume v =
      convertSignal("sphere:16", PartitionKind::FaceCentered, Continuity::C0, Precision::Float16);
  auto r = Renderer::create();
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_TRUE(r.value()->upload(v));
  RenderOptions o;
  o.width = o.height = 256;
  o.surfaces = {IsoSurface{6.0f}};
  auto img = r.value()->render(Camera::standard(v, StandardView::Anterior, 30, 20), o);
  ASSERT_TRUE(img) << img.error().message;
  checkBaseline("sphere-gooch", img.value());
}

TEST_F(RendererTest, BaselineMarschnerLobbPhongPerspective) {
  const BTVolume v =
      convertSignal("ml:41", PartitionKind::FaceCentered, Continuity::C1, Precision::Float32);
  auto r = Renderer::create();
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_TRUE(r.value()->upload(v, UploadOptions{.prune = false}));
  RenderOptions o;
  o.width = o.height = 256;
  o.surfaces = {IsoSurface{0.5f, {0.85f, 0.8f, 0.7f}, 1.0f}};
  o.phong = true;
  Camera cam = Camera::standard(v, StandardView::Anterior, 35, 25);
  cam.perspective = true;
  auto img = r.value()->render(cam, o);
  ASSERT_TRUE(img) << img.error().message;
  checkBaseline("ml41-phong-perspective", img.value());
}

TEST_F(RendererTest, BaselineHeadSkinOverBone) {
  const BTVolume v = convertInput(
      std::string(BTV_SOURCE_DIR) + "/tests/data/vtk-headsq/quarter-lps.nhdr", FilterKind::BSpline,
      PartitionKind::Freudenthal, Continuity::C0, Precision::Float16);
  auto r = Renderer::create();
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_TRUE(r.value()->upload(v));
  RenderOptions o;
  o.width = o.height = 256;
  o.surfaces = {IsoSurface{500.0f, {0.95f, 0.75f, 0.6f}, 0.3f},
                IsoSurface{1150.0f, {0.95f, 0.93f, 0.85f}, 1.0f}};
  o.background = {0.0f, 0.0f, 0.0f, 0.0f};
  auto img = r.value()->render(Camera::standard(v, StandardView::Anterior, 30, 10), o);
  ASSERT_TRUE(img) << img.error().message;
  checkBaseline("headsq-skin-over-bone", img.value());
}

} // namespace
} // namespace btv
