// Near-background pruning and brick culling on the GPU (label "gl"): they change what is uploaded
// and visited, never the image.
#include "GLTestSupport.h"

#include "core/Convolve.h"
#include "filters/FilterLibrary.h"
#include "io/LoadScan.h"

namespace btv {
namespace {

BTVolume headCt(PartitionKind p, Precision prec) {
  return convertScan(headScan(), FilterKind::BSpline, p, Continuity::C0, prec);
}

bool sameDistances(const std::vector<float> &a, const std::vector<float> &b) {
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i]))))
      return false;
  return true;
}

TEST_F(RendererTest, PruningKeepsTheImageAndSavesMemory) {
  const BTVolume v = headCt(PartitionKind::Freudenthal, Precision::Float16);
  auto r = Renderer::create();
  ASSERT_TRUE(r) << r.error().message;
  RenderOptions o;
  o.width = o.height = 48;
  o.surfaces = {IsoSurface{500.0f}, IsoSurface{1150.0f}};
  const Camera cam = Camera::standard(v, StandardView::Anterior, 30, 10);

  UploadOptions full;
  full.prune = false;
  ASSERT_TRUE(r.value()->upload(v, full));
  const UploadStats a = r.value()->uploadStats();
  auto imgA = r.value()->render(cam, o);
  ASSERT_TRUE(imgA) << imgA.error().message;
  EXPECT_FALSE(a.pruned);
  EXPECT_EQ(a.keptBricks, a.bricks);
  EXPECT_EQ(a.keptTetrahedra, a.tetrahedra);
  // Unpruned, the bricked layout holds exactly the dense weights (rounded up to whole fp16 pairs).
  EXPECT_LE(a.weightBytes - a.denseWeightBytes, 2u);

  ASSERT_TRUE(r.value()->upload(v)); // pruning on: background 0 (not CT), epsilon 1% of the span
  const UploadStats b = r.value()->uploadStats();
  auto imgB = r.value()->render(cam, o);
  ASSERT_TRUE(imgB) << imgB.error().message;
  EXPECT_TRUE(b.pruned);
  EXPECT_EQ(b.background, 0.0f);
  EXPECT_GT(b.epsilon, 0.0f);
  EXPECT_LT(b.keptBricks, b.bricks);
  EXPECT_LT(b.weightBytes, a.weightBytes);
  std::printf("head CT 64x64x93 fp16: %zu of %zu bricks kept, weights %.2f MiB of %.2f MiB (%.0f%% "
              "saved)\n",
              b.keptBricks, b.bricks, b.weightBytes / 1048576.0, a.weightBytes / 1048576.0,
              100.0 * (1.0 - static_cast<double>(b.weightBytes) / a.weightBytes));
  EXPECT_EQ(imgA->survivors, imgB->survivors);
  EXPECT_TRUE(sameDistances(imgA->distance, imgB->distance));
  EXPECT_EQ(imgA->rgba, imgB->rgba);

  // An isovalue inside the pruned band cannot be drawn from the pruned upload: refused, clearly.
  auto n = r.value()->cull(b.background + 0.5f * b.epsilon);
  ASSERT_FALSE(n);
  EXPECT_NE(n.error().message.find("pruned background band"), std::string::npos)
      << n.error().message;
  // The earlier culls are intact.
  auto again = r.value()->render(cam, o);
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ(again->rgba, imgB->rgba);
}

TEST_F(RendererTest, CtAirAndPaddingArePrunedAgainstMinus1000) {
  // A CT-like volume: −3024 padding outside a cylinder field of view, −1000 air inside, and a
  // box of tissue (+40) in the middle.
  ScalarVolume s;
  s.dims = {32, 32, 16};
  s.data.resize(s.sampleCount());
  s.metadata["modality"] = "CT";
  for (int z = 0; z < 16; ++z)
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        const double rr = std::hypot(x - 15.5, y - 15.5);
        float val = rr > 15.0 ? -3024.0f : -1000.0f;
        if (std::abs(x - 15.5) < 4 && std::abs(y - 15.5) < 4 && z > 4 && z < 11)
          val = 40.0f;
        s.data[s.index(x, y, z)] = val;
      }
  auto f = FilterLibrary::get(FilterKind::BSpline, PartitionKind::FaceDivided, Continuity::C0);
  ASSERT_TRUE(f) << f.error().message;
  auto v = convolve(s, *f.value(), {});
  ASSERT_TRUE(v) << v.error().message;
  v->metadata["modality"] = "CT";
  auto r = Renderer::create();
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_TRUE(r.value()->upload(v.value()));
  const UploadStats st = r.value()->uploadStats();
  EXPECT_EQ(st.background, -1000.0f);
  EXPECT_LT(st.keptBricks * 2, st.bricks) << "air and padding bricks should be dropped";
  EXPECT_LT(st.weightBytes, st.denseWeightBytes);
  // The tissue surface is unaffected.
  compareWithCpu(v.value(), -500.0f, Camera::standard(v.value(), StandardView::Anterior, 25, 20),
                 64);
}

TEST_F(RendererTest, BrickCullingCountsTheSameSurvivors) {
  const BTVolume v = headCt(PartitionKind::FaceDivided, Precision::Float32);
  auto r = Renderer::create();
  ASSERT_TRUE(r) << r.error().message;
  UploadOptions flat;
  flat.prune = false;
  flat.brickCull = false;
  UploadOptions bricks;
  bricks.prune = false;
  for (float iso : {300.0f, 500.0f, 1150.0f, 2500.0f}) {
    ASSERT_TRUE(r.value()->upload(v, flat));
    auto a = r.value()->cull(iso);
    ASSERT_TRUE(a) << a.error().message;
    ASSERT_TRUE(r.value()->upload(v, bricks));
    auto b = r.value()->cull(iso);
    ASSERT_TRUE(b) << b.error().message;
    EXPECT_EQ(a.value(), b.value()) << "iso " << iso;
    EXPECT_GT(a.value(), 0u);
  }
}

} // namespace
} // namespace btv

namespace btv {
namespace {

TEST_F(RendererTest, WeightsSplitOverSeveralBuffersRenderTheSame) {
  for (Precision prec : {Precision::Float32, Precision::Float16}) {
    SCOPED_TRACE(prec == Precision::Float16 ? "fp16" : "fp32");
    const BTVolume v = convertScan(headScan(24, {4, 20, 30}), FilterKind::CatmullRom,
                                   PartitionKind::FaceCentered, Continuity::C0, prec);
    auto r = Renderer::create();
    ASSERT_TRUE(r) << r.error().message;
    RenderOptions o;
    o.width = o.height = 48;
    o.surfaces = {IsoSurface{500.0f}};
    const Camera cam = Camera::standard(v, StandardView::Right, 20, 10);
    ASSERT_TRUE(r.value()->upload(v));
    EXPECT_EQ(r.value()->uploadStats().weightChunks, 1u);
    auto one = r.value()->render(cam, o);
    ASSERT_TRUE(one) << one.error().message;
    // Buffers of at most 1/6 of the weights: six or seven of them.
    UploadOptions split;
    split.maxChunkBytes = r.value()->uploadStats().weightBytes / 6;
    ASSERT_TRUE(r.value()->upload(v, split));
    EXPECT_GE(r.value()->uploadStats().weightChunks, 6u);
    auto many = r.value()->render(cam, o);
    ASSERT_TRUE(many) << many.error().message;
    EXPECT_GT(many->survivors.at(0), 0u);
    EXPECT_EQ(one->survivors, many->survivors);
    EXPECT_TRUE(sameDistances(one->distance, many->distance));
    // More than eight buffers' worth is refused, and the last upload stays usable.
    UploadOptions tooSmall;
    tooSmall.maxChunkBytes = r.value()->uploadStats().weightBytes / 12;
    auto refused = r.value()->upload(v, tooSmall);
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().message.find("shader buffers"), std::string::npos)
        << refused.error().message;
    auto again = r.value()->render(cam, o);
    ASSERT_TRUE(again) << again.error().message;
    EXPECT_TRUE(sameDistances(one->distance, again->distance));
  }
}

} // namespace
} // namespace btv

namespace btv {
namespace {

TEST_F(RendererTest, UploadForFallsBackToUnprunedInTheBand) {
  const BTVolume v =
      convertSignal("sphere:16", PartitionKind::Freudenthal, Continuity::C0, Precision::Float32);
  auto r = Renderer::create();
  ASSERT_TRUE(r) << r.error().message;
  // The distance field is below 5 only in the 2^3 bricks around the centre: a band up to 5.
  UploadOptions o;
  o.brickSize = 2;
  o.epsilon = 5.0f;
  auto pruned = uploadFor(*r.value(), v, 6.0f, o);
  ASSERT_TRUE(pruned) << pruned.error().message;
  EXPECT_FALSE(pruned.value()) << "no fallback needed above the band";
  EXPECT_TRUE(r.value()->uploadStats().pruned);
  EXPECT_LT(r.value()->uploadStats().keptBricks, r.value()->uploadStats().bricks);
  EXPECT_TRUE(r.value()->canDraw(6.0f));
  EXPECT_FALSE(r.value()->canDraw(2.5f));
  auto full = uploadFor(*r.value(), v, 2.5f, o);
  ASSERT_TRUE(full) << full.error().message;
  EXPECT_TRUE(full.value()) << "inside the band it falls back to the unpruned upload";
  EXPECT_FALSE(r.value()->uploadStats().pruned);
  EXPECT_TRUE(r.value()->canDraw(2.5f));
  auto n = r.value()->cull(2.5f);
  ASSERT_TRUE(n) << n.error().message;
  EXPECT_GT(n.value(), 0u);
  // Pruning that drops nothing restricts nothing.
  UploadOptions thin;
  thin.epsilon = 1e-3f;
  ASSERT_TRUE(r.value()->upload(v, thin));
  EXPECT_EQ(r.value()->uploadStats().keptBricks, r.value()->uploadStats().bricks);
  EXPECT_FALSE(r.value()->uploadStats().pruned);
  EXPECT_TRUE(r.value()->canDraw(0.0f));
}

} // namespace
} // namespace btv
