// Streamed on-demand uploads: the bricks go to the renderer slab by slab while the rest convert,
// each frame continues the last one with just the new survivors, and once every brick is in, the
// image is the upload of the finished volume's, exactly.
#include "GLTestSupport.h"

#include "core/Convolve.h"
#include "io/LoadScan.h"
#include "scene/BrickStream.h"
#include "scene/Pipeline.h"

#include <cmath>

namespace btv {

namespace {

std::size_t hitCount(const RenderedImage &image) {
  std::size_t n = 0;
  for (float d : image.distance)
    n += std::isnan(d) ? 0 : 1;
  return n;
}

// `got`, a frame of `streamed` after every brick arrived, is the frame of a fresh upload of the
// finished volume `v` drawn whole: the same survivors and depths, the same bricks and tetrahedra
// kept.
void expectAsUploaded(const Renderer &streamed, const RenderedImage &got, const BTVolume &v,
                      const Camera &cam, RenderOptions o, const UploadOptions &upload = {}) {
  auto uploaded = Renderer::create();
  ASSERT_TRUE(uploaded);
  ASSERT_TRUE(uploaded.value()->upload(v, upload));
  o.continueFrame = false;
  auto want = uploaded.value()->render(cam, o);
  ASSERT_TRUE(want) << want.error().message;
  EXPECT_EQ(got.survivors, want->survivors);
  expectSameDepth(got, want.value());
  EXPECT_EQ(streamed.uploadStats().keptBricks, uploaded.value()->uploadStats().keptBricks);
  EXPECT_EQ(streamed.uploadStats().keptTetrahedra, uploaded.value()->uploadStats().keptTetrahedra);
}

// A renderer with a streamed upload begun for `plan`'s bricks of `geometry` (none drawn yet).
std::unique_ptr<Renderer> beginStreamFor(const BTVolume &geometry, const OnDemandPlan &plan,
                                         const std::vector<float> &isos,
                                         std::uint64_t maxChunkBytes = 0) {
  auto r = Renderer::create();
  EXPECT_TRUE(r);
  if (!r)
    return nullptr;
  StreamOptions so;
  so.brickSize = plan.brickSize;
  so.planned = plan.needed;
  so.isovalues = isos;
  so.maxChunkBytes = maxChunkBytes;
  const Status begun = r.value()->beginStream(geometry, so);
  EXPECT_TRUE(begun) << (begun ? "" : begun.error().message);
  return begun ? std::move(r).value() : nullptr;
}

} // namespace

TEST_F(RendererTest, StreamedBricksRenderAsTheFinishedVolume) {
  auto loaded = loadScan("sphere:80"); // three slabs of 32 storage slices
  ASSERT_TRUE(loaded) << loaded.error().message;
  const ScalarVolume &scan = loaded.value();
  const auto [lo, hi] = valueRange(scan);
  const std::vector<float> isos = {lo + 0.3f * (hi - lo), lo + 0.6f * (hi - lo)};
  struct Case {
    PartitionKind partition;
    PrecisionPolicy precision;
    bool fromTheEnd;
  };
  for (const Case &c : {Case{PartitionKind::Freudenthal, PrecisionPolicy::Float32, false},
                        Case{PartitionKind::FaceCentered, PrecisionPolicy::Float16, true}}) {
    SCOPED_TRACE(testing::Message()
                 << toString(c.partition) << (c.fromTheEnd ? " from the end" : ""));
    const FilterSpec spec{FilterKind::BSpline, c.partition, Continuity::C0};
    Pipeline::Options po;
    po.precision = c.precision;
    auto plan = Pipeline::planOnDemand(scan, spec, isos, po, 0, 4);
    ASSERT_TRUE(plan) << plan.error().message;
    auto stream = std::make_shared<BrickStream>(plan->brickSize, plan->needed, isos, 1ull << 40);
    po.onSlab = [&](const BTVolume &v, int z0, int z1) { stream->onSlab(v, z0, z1); };
    po.fromTheEnd = c.fromTheEnd;

    // The stream's renderer is set up before any brick converts, from the geometry alone.
    BTVolume geometry(c.partition, scan.dims - IVec3::Ones(), IVec3::Zero(), Continuity::C0,
                      plan->precision);
    geometry.placement = scan.placement;
    auto streamed = beginStreamFor(geometry, plan.value(), isos, 16u << 20); // several buffers
    ASSERT_TRUE(streamed);
    EXPECT_GT(streamed->uploadStats().weightChunks, 1u);
    EXPECT_TRUE(streamed->streaming());
    RenderOptions o;
    o.width = o.height = 64;
    o.surfaces = {IsoSurface{isos[0]}, IsoSurface{isos[1]}};
    o.continueFrame = true;
    const Camera cam = Camera::standard(geometry, StandardView::Anterior, 30.0, 20.0);
    auto none = streamed->render(cam, o);
    ASSERT_TRUE(none) << none.error().message;
    EXPECT_EQ(none->survivors, (std::vector<std::size_t>{0, 0}));
    EXPECT_EQ(hitCount(none.value()), 0u);

    auto vol = Pipeline::convertOnDemand(scan, spec, plan.value(), isos, po);
    ASSERT_TRUE(vol) << vol.error().message;
    const std::vector<std::shared_ptr<const BrickBatch>> batches = stream->take();
    ASSERT_GE(batches.size(), 3u);
    EXPECT_EQ(stream->batches(), batches.size());
    // Slab by slab: more survivors and more pixels each time; a frame that continues the last
    // one is the frame drawn whole.
    std::vector<std::size_t> last = {0, 0};
    std::size_t lastHits = 0;
    for (const auto &batch : batches) {
      auto kept = streamed->append(*batch);
      ASSERT_TRUE(kept) << kept.error().message;
      auto cont = streamed->render(cam, o);
      ASSERT_TRUE(cont) << cont.error().message;
      for (std::size_t k = 0; k < 2; ++k)
        EXPECT_GE(cont->survivors[k], last[k]);
      EXPECT_GE(hitCount(cont.value()), lastHits);
      RenderOptions whole = o;
      whole.continueFrame = false;
      auto redrawn = streamed->render(cam, whole);
      ASSERT_TRUE(redrawn) << redrawn.error().message;
      EXPECT_EQ(redrawn->survivors, cont->survivors);
      SCOPED_TRACE(testing::Message()
                   << "a frame continued, against the frame drawn whole, after "
                   << stream->batches() << " batches, survivors " << cont->survivors[0] << " "
                   << cont->survivors[1] << " from " << last[0] << " " << last[1]);
      expectSameDepth(cont.value(), redrawn.value());
      last = cont->survivors;
      lastHits = hitCount(cont.value());
    }
    EXPECT_GT(lastHits, 0u);
    // The bricks no slab sent (none here: the queue had room) come from the finished volume.
    EXPECT_TRUE(stream->unsent().empty());
    EXPECT_EQ(stream->sentBricks(), plan->neededCount);

    auto got = streamed->render(cam, o);
    ASSERT_TRUE(got) << got.error().message;
    SCOPED_TRACE("the stream, against the upload of the finished volume");
    expectAsUploaded(*streamed, got.value(), vol.value(), cam, o);
  }
}

TEST_F(RendererTest, StreamedExtensionSendsTheKeptBricksWithTheNew) {
  // An isovalue change converts only the bricks the earlier conversion lacks and keeps the
  // others: streamed, its slabs carry both, the kept ones copied in before the first slab, and
  // the complete stream is the upload of the finished volume for the new isovalues.
  auto loaded = loadScan("sphere:80");
  ASSERT_TRUE(loaded) << loaded.error().message;
  const ScalarVolume &scan = loaded.value();
  const auto [lo, hi] = valueRange(scan);
  const float skin = lo + 0.3f * (hi - lo), bone = lo + 0.6f * (hi - lo),
              moved = lo + 0.7f * (hi - lo);
  for (const bool fromTheEnd : {false, true}) {
    SCOPED_TRACE(fromTheEnd ? "from the end" : "from the start");
    const FilterSpec spec{FilterKind::CatmullRom, PartitionKind::FaceDivided, Continuity::C0};
    Pipeline::Options po;
    const std::vector<float> before = {skin, bone};
    auto first = Pipeline::convertFor(scan, spec, before, po, {}, 4);
    ASSERT_TRUE(first) << first.error().message;
    const std::vector<float> isos = {skin, moved};
    auto plan = Pipeline::planOnDemand(scan, spec, isos, po, 0, 4);
    ASSERT_TRUE(plan) << plan.error().message;
    // The premise: some of the bricks the new isovalues need are kept, some are new.
    std::size_t kept = 0;
    for (std::size_t i = 0; i < plan->needed->size(); ++i)
      kept += (*plan->needed)[i] != 0 && (*first->coverage->present)[i] != 0 ? 1 : 0;
    ASSERT_GT(kept, 0u);
    ASSERT_LT(kept, plan->neededCount);

    auto stream = std::make_shared<BrickStream>(plan->brickSize, plan->needed, isos, 1ull << 40);
    po.onSlab = [&](const BTVolume &v, int z0, int z1) { stream->onSlab(v, z0, z1); };
    po.fromTheEnd = fromTheEnd;
    auto vol = Pipeline::convertOnDemand(scan, spec, plan.value(), isos, po, {}, &first.value());
    ASSERT_TRUE(vol) << vol.error().message;
    EXPECT_TRUE(vol->coverage->covers(bone)); // the earlier bricks are all kept
    EXPECT_GE(stream->batches(), 3u);
    EXPECT_TRUE(stream->unsent().empty());
    EXPECT_EQ(stream->sentBricks(), plan->neededCount);

    auto streamed = beginStreamFor(vol.value(), plan.value(), isos);
    ASSERT_TRUE(streamed);
    for (const auto &batch : stream->take())
      ASSERT_TRUE(streamed->append(*batch));
    RenderOptions o;
    o.width = o.height = 64;
    o.surfaces = {IsoSurface{skin}, IsoSurface{moved}};
    o.continueFrame = true;
    const Camera cam = Camera::standard(vol.value(), StandardView::Anterior, 30.0, 20.0);
    auto got = streamed->render(cam, o);
    ASSERT_TRUE(got) << got.error().message;
    EXPECT_GT(got->survivors[0], 0u);
    EXPECT_GT(got->survivors[1], 0u);
    UploadOptions upload;
    upload.activeFor = isos; // what the views show: the finished volume covers `bone` too
    SCOPED_TRACE("the streamed extension, against the upload of the finished volume");
    expectAsUploaded(*streamed, got.value(), vol.value(), cam, o, upload);
  }
}

TEST_F(RendererTest, StreamHoldsBackWhatTheRendererHasNotTakenAndSendsTheRestAfter) {
  auto loaded = loadScan("sphere:80");
  ASSERT_TRUE(loaded) << loaded.error().message;
  const ScalarVolume &scan = loaded.value();
  const auto [lo, hi] = valueRange(scan);
  const std::vector<float> isos = {lo + 0.45f * (hi - lo)};
  const FilterSpec spec{FilterKind::BSpline, PartitionKind::Freudenthal, Continuity::C0};
  Pipeline::Options po;
  auto plan = Pipeline::planOnDemand(scan, spec, isos, po, 0, 4);
  ASSERT_TRUE(plan) << plan.error().message;
  // A queue of one byte: the first slab's bricks are queued, the later ones wait while nothing
  // takes them.
  BrickStream stream(plan->brickSize, plan->needed, isos, 1);
  po.onSlab = [&](const BTVolume &v, int z0, int z1) { stream.onSlab(v, z0, z1); };
  auto vol = Pipeline::convertOnDemand(scan, spec, plan.value(), isos, po);
  ASSERT_TRUE(vol) << vol.error().message;
  EXPECT_EQ(stream.batches(), 1u);
  const std::vector<std::uint32_t> rest = stream.unsent();
  EXPECT_FALSE(rest.empty());
  EXPECT_EQ(stream.sentBricks() + rest.size(), plan->neededCount);

  auto r = beginStreamFor(vol.value(), plan.value(), isos);
  ASSERT_TRUE(r);
  RenderOptions o;
  o.width = o.height = 64;
  o.surfaces = {IsoSurface{isos[0]}};
  o.continueFrame = true;
  const Camera cam = Camera::standard(vol.value(), StandardView::Left, 20.0, 10.0);
  for (const auto &batch : stream.take())
    ASSERT_TRUE(r->append(*batch));
  auto part = r->render(cam, o);
  ASSERT_TRUE(part) << part.error().message;
  ASSERT_TRUE(r->append(packBricks(vol.value(), plan->brickSize, rest, isos)));
  auto whole = r->render(cam, o);
  ASSERT_TRUE(whole) << whole.error().message;
  EXPECT_LT(part->survivors[0], whole->survivors[0]);
  EXPECT_LT(hitCount(part.value()), hitCount(whole.value()));

  expectAsUploaded(*r, whole.value(), vol.value(), cam, o);

  // Bricks of another brick size are refused; the stream stays drawable.
  BrickBatch other = packBricks(vol.value(), 2, {0}, isos);
  EXPECT_FALSE(r->append(other));
  RenderOptions fresh = o;
  fresh.continueFrame = false;
  auto again = r->render(cam, fresh);
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ(again->survivors, whole->survivors); // the upload's, as checked above
}

} // namespace btv
