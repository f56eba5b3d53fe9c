// View passes: the views of one volume share its upload and its cull outputs, and each draws in
// a pass of its own (its G-buffer, the frame it continues), so that one view's frames neither
// re-cull nor disturb another's.
#include "GLTestSupport.h"

#include "core/Convolve.h"
#include "io/LoadScan.h"
#include "render/Residency.h"
#include "scene/BrickStream.h"
#include "scene/Pipeline.h"

#include <cmath>

namespace btv {

namespace {

void expectSameImage(const RenderedImage &a, const RenderedImage &b) {
  EXPECT_EQ(a.survivors, b.survivors);
  EXPECT_EQ(a.rgba, b.rgba);
  expectSameDepth(a, b);
}

} // namespace

TEST_F(RendererTest, ViewsOfOneVolumeShareItsCullsAndKeepTheirOwnPasses) {
  const BTVolume v =
      convertSignal("sphere:24", PartitionKind::FaceDivided, Continuity::C0, Precision::Float32);
  // Two views: one of the skin from the front, one of bone under skin from the side, at
  // another size.
  RenderOptions front, side;
  front.width = front.height = 48;
  front.surfaces = {IsoSurface{5.0f}};
  front.pass = 1;
  side.width = 40;
  side.height = 56;
  side.surfaces = {IsoSurface{8.0f, {0.9f, 0.9f, 0.8f}, 1.0f},
                   IsoSurface{5.0f, {1, 0.6f, 0.5f}, 0.4f}};
  side.pass = 2;
  const Camera frontCam = Camera::standard(v, StandardView::Anterior, 20.0, 10.0);
  const Camera sideCam = Camera::standard(v, StandardView::Left, -15.0, 30.0);

  // Each frame as a renderer of its own draws it.
  auto alone = Renderer::create();
  ASSERT_TRUE(alone);
  ASSERT_TRUE(alone.value()->upload(v));
  auto wantFront = alone.value()->render(frontCam, front);
  ASSERT_TRUE(wantFront) << wantFront.error().message;
  ASSERT_TRUE(alone.value()->upload(v));
  auto wantSide = alone.value()->render(sideCam, side);
  ASSERT_TRUE(wantSide) << wantSide.error().message;

  auto r = Renderer::create();
  ASSERT_TRUE(r);
  Renderer &shared = *r.value();
  ASSERT_TRUE(shared.upload(v));
  for (int turn = 0; turn < 3; ++turn) {
    SCOPED_TRACE(turn);
    auto a = shared.render(frontCam, front);
    ASSERT_TRUE(a) << a.error().message;
    expectSameImage(a.value(), wantFront.value());
    auto b = shared.render(sideCam, side);
    ASSERT_TRUE(b) << b.error().message;
    expectSameImage(b.value(), wantSide.value());
    // The isovalue both views show is culled once, for both: taking turns culls nothing more.
    EXPECT_EQ(shared.cullPasses(), 2u);
  }
  EXPECT_EQ(shared.passIds(), (std::vector<int>{1, 2}));
  EXPECT_EQ(shared.cullOutputs(), 2u);

  // The side view goes: its pass with it, its isovalue kept as a spare.
  const std::uint64_t bytes = shared.gpuBytes();
  shared.releasePass(2);
  EXPECT_EQ(shared.passIds(), (std::vector<int>{1}));
  EXPECT_EQ(shared.cullOutputs(), 2u);
  EXPECT_EQ(shared.gpuBytes(), bytes);
  auto back = shared.render(sideCam, side); // a view that comes back draws at once
  ASSERT_TRUE(back);
  EXPECT_EQ(shared.cullPasses(), 2u);
  expectSameImage(back.value(), wantSide.value());
  shared.releasePass(2);

  // An isovalue dragged through many values leaves the one shown and kSpareCulls spares.
  for (int i = 0; i < 10; ++i) {
    RenderOptions dragged = front;
    dragged.surfaces = {IsoSurface{3.0f + 0.5f * static_cast<float>(i)}};
    ASSERT_TRUE(shared.render(frontCam, dragged));
  }
  EXPECT_EQ(shared.cullOutputs(), 1u + kSpareCulls);
  EXPECT_LT(shared.gpuBytes(), bytes + (kSpareCulls + 1) * shared.uploadStats().keptTetrahedra * 4);
  // The spares are the most recent: the last values but one draw without a cull.
  const std::uint64_t culls = shared.cullPasses();
  RenderOptions recent = front;
  recent.surfaces = {IsoSurface{3.0f + 0.5f * 8}};
  ASSERT_TRUE(shared.render(frontCam, recent));
  EXPECT_EQ(shared.cullPasses(), culls);
  recent.surfaces = {IsoSurface{3.0f}};
  ASSERT_TRUE(shared.render(frontCam, recent));
  EXPECT_EQ(shared.cullPasses(), culls + 1); // the oldest was freed
}

TEST_F(RendererTest, TwoViewsOfAStreamEachContinueTheirOwnFrame) {
  auto loaded = loadScan("sphere:80");
  ASSERT_TRUE(loaded) << loaded.error().message;
  const ScalarVolume &scan = loaded.value();
  const auto [lo, hi] = valueRange(scan);
  const std::vector<float> isos = {lo + 0.3f * (hi - lo), lo + 0.6f * (hi - lo)};
  const FilterSpec spec{FilterKind::BSpline, PartitionKind::Freudenthal, Continuity::C0};
  Pipeline::Options po;
  auto plan = Pipeline::planOnDemand(scan, spec, isos, po, 0, 4);
  ASSERT_TRUE(plan) << plan.error().message;
  auto stream = std::make_shared<BrickStream>(plan->brickSize, plan->needed, isos, 1ull << 40);
  po.onSlab = [&](const BTVolume &v, int z0, int z1) { stream->onSlab(v, z0, z1); };
  auto vol = Pipeline::convertOnDemand(scan, spec, plan.value(), isos, po);
  ASSERT_TRUE(vol) << vol.error().message;
  const auto batches = stream->take();
  ASSERT_GE(batches.size(), 3u);

  BTVolume geometry(spec.partition, scan.dims - IVec3::Ones(), IVec3::Zero(), Continuity::C0,
                    plan->precision);
  geometry.placement = scan.placement;
  auto r = Renderer::create();
  ASSERT_TRUE(r);
  StreamOptions so;
  so.brickSize = plan->brickSize;
  so.planned = plan->needed;
  so.isovalues = isos;
  ASSERT_TRUE(r.value()->beginStream(geometry, so));
  Renderer &streamed = *r.value();

  // Two views of the arriving volume, taking turns after each batch, each continuing its own
  // last frame: the skin from the front, the bone from above.
  RenderOptions front, top;
  front.width = front.height = 48;
  front.surfaces = {IsoSurface{isos[0]}};
  front.continueFrame = true;
  front.pass = 7;
  top.width = top.height = 40;
  top.surfaces = {IsoSurface{isos[1]}, IsoSurface{isos[0], {1, 0.6f, 0.5f}, 0.3f}};
  top.continueFrame = true;
  top.pass = 9;
  const Camera frontCam = Camera::standard(geometry, StandardView::Anterior, 30.0, 20.0);
  const Camera topCam = Camera::standard(geometry, StandardView::Superior, 10.0, -20.0);
  ASSERT_TRUE(streamed.render(frontCam, front));
  ASSERT_TRUE(streamed.render(topCam, top));
  for (const auto &batch : batches) {
    ASSERT_TRUE(streamed.append(*batch));
    for (const auto &[cam, o] : {std::pair{frontCam, front}, std::pair{topCam, top}}) {
      SCOPED_TRACE(o.pass);
      auto cont = streamed.render(cam, o);
      ASSERT_TRUE(cont) << cont.error().message;
      EXPECT_TRUE(cont->continued); // the other view's frame in between did not break it
      // The same pass drawn whole gives the same image; that frame is then the one continued.
      RenderOptions whole = o;
      whole.continueFrame = false;
      auto redrawn = streamed.render(cam, whole);
      ASSERT_TRUE(redrawn) << redrawn.error().message;
      EXPECT_FALSE(redrawn->continued);
      expectSameImage(cont.value(), redrawn.value());
    }
  }
  // Each view ends with the image of an upload of the finished volume.
  auto uploaded = Renderer::create();
  ASSERT_TRUE(uploaded);
  ASSERT_TRUE(uploaded.value()->upload(vol.value()));
  for (const auto &[cam, o] : {std::pair{frontCam, front}, std::pair{topCam, top}}) {
    auto got = streamed.render(cam, o);
    ASSERT_TRUE(got);
    RenderOptions fresh = o;
    fresh.continueFrame = false;
    auto want = uploaded.value()->render(cam, fresh);
    ASSERT_TRUE(want);
    expectSameImage(got.value(), want.value());
  }
}

TEST_F(RendererTest, ResidencyFreesThePassesOfViewsThatMovedOn) {
  auto a = std::make_shared<const BTVolume>(
      convertSignal("sphere:16", PartitionKind::Freudenthal, Continuity::C0, Precision::Float32));
  Residency gpu;
  auto ra = gpu.acquire(a, 5.0f);
  ASSERT_TRUE(ra) << ra.error().message;
  RenderOptions o;
  o.width = o.height = 32;
  o.surfaces = {IsoSurface{5.0f}};
  for (int view : {3, 4, 5}) {
    o.pass = view;
    ASSERT_TRUE(ra.value()->render(Camera::standard(*a, StandardView::Anterior), o));
  }
  EXPECT_EQ(ra.value()->passIds(), (std::vector<int>{3, 4, 5}));
  gpu.retainPasses([](const BTVolume &, int pass) { return pass != 4; });
  EXPECT_EQ(ra.value()->passIds(), (std::vector<int>{3, 5}));
  EXPECT_EQ(gpu.uploads(), 1u);
}

} // namespace btv
