// The GPU renderer against a CPU reference ray caster on the same BT volume (label "gl").
#include "GLTestSupport.h"

#include "render/CpuRayCaster.h"

#include "core/Convolve.h"
#include "filters/FilterLibrary.h"
#include "io/LoadScan.h"

#include <algorithm>
#include <limits>

namespace btv {
namespace {

TEST_F(RendererTest, SphereDepthMatchesCpuFreudenthal) {
  const BTVolume v =
      convertSignal("sphere:16", PartitionKind::Freudenthal, Continuity::C0, Precision::Float32);
  compareWithCpu(v, 5.0f, Camera::standard(v, StandardView::Anterior, 20, 15), 48);
}

TEST_F(RendererTest, SphereDepthMatchesCpuFaceDivided) {
  const BTVolume v = convertSignal("sphere:16", PartitionKind::FaceDivided, Continuity::C1Soft,
                                   Precision::Float32);
  compareWithCpu(v, 4.5f, Camera::standard(v, StandardView::Superior, 10, -25), 48);
}

TEST_F(RendererTest, MirroredPlacementStillShowsTheNearSurface) {
  BTVolume v =
      convertSignal("sphere:16", PartitionKind::FaceCentered, Continuity::C0, Precision::Float32);
  v.placement.direction.col(0) *= -1.0; // x runs the other way: a left-handed lattice
  compareWithCpu(v, 5.0f, Camera::standard(v, StandardView::Anterior, 25, 10), 48);
}

TEST_F(RendererTest, SphereDepthMatchesCpuFaceCenteredFp16) {
  const BTVolume v =
      convertSignal("sphere:16", PartitionKind::FaceCentered, Continuity::C0, Precision::Float16);
  compareWithCpu(v, 5.0f, Camera::standard(v, StandardView::Left, -30, 40), 48);
}

TEST_F(RendererTest, CullKeepsExactlyTheStraddlingTetrahedra) {
  for (PartitionKind pk : kAllPartitions) {
    const BTVolume v = convertSignal("sphere:12", pk, Continuity::C0, Precision::Float32);
    auto r = Renderer::create();
    ASSERT_TRUE(r) << r.error().message;
    ASSERT_TRUE(r.value()->upload(v));
    for (float iso : {2.0f, 3.5f, 5.0f}) {
      std::size_t expected = 0;
      for (int z = 0; z < v.dims()[2]; ++z)
        for (int y = 0; y < v.dims()[1]; ++y)
          for (int x = 0; x < v.dims()[0]; ++x)
            for (int h = 0; h < v.partition().tetCount(); ++h) {
              const auto w = v.gather({x, y, z}, h);
              const auto [lo, hi] = std::minmax_element(w.begin(), w.end());
              expected += (*lo <= iso && *hi >= iso) ? 1 : 0;
            }
      auto n = r.value()->cull(iso);
      ASSERT_TRUE(n) << n.error().message;
      EXPECT_EQ(n.value(), expected) << "iso " << iso;
    }
  }
}

TEST_F(RendererTest, Fp16SphereIsWatertightFromEveryAngle) {
  const BTVolume v =
      convertSignal("sphere:16", PartitionKind::FaceDivided, Continuity::C0, Precision::Float16);
  auto r = Renderer::create();
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_TRUE(r.value()->upload(v));
  const int size = 40;
  for (auto [az, el] : {std::pair{0.0, 0.0}, {33.0, 17.0}, {71.0, -40.0}, {45.0, 45.0}}) {
    SCOPED_TRACE(testing::Message() << "azimuth " << az << " elevation " << el);
    const Camera cam = Camera::standard(v, StandardView::Anterior, az, el);
    RenderOptions o;
    o.width = o.height = size;
    o.surfaces = {IsoSurface{5.0f}};
    auto img = r.value()->render(cam, o);
    ASSERT_TRUE(img) << img.error().message;
    const auto ref = referenceDistances(v, viewMatrices(cam, v, size, size), size, size, 5.0);
    auto hitRef = [&](int x, int y) {
      return x >= 0 && y >= 0 && x < size && y < size &&
             !std::isnan(ref[static_cast<std::size_t>(y) * size + x]);
    };
    int interior = 0, holes = 0;
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        // Inside the silhouette: the pixel and its 8 neighbours hit on the CPU.
        bool inside = true;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            inside = inside && hitRef(x + dx, y + dy);
        if (!inside)
          continue;
        ++interior;
        if (std::isnan(img->distance[static_cast<std::size_t>(y) * size + x])) {
          ++holes;
          std::printf("hole at %d,%d (CPU distance %.4f)\n", x, y,
                      ref[static_cast<std::size_t>(y) * size + x]);
        }
      }
    EXPECT_GT(interior, 100);
    EXPECT_EQ(holes, 0) << "background pixels inside the silhouette";
  }
}

TEST_F(RendererTest, InnerSurfaceShowsThroughTranslucentOuterOne) {
  const BTVolume v =
      convertSignal("sphere:20", PartitionKind::FaceCentered, Continuity::C0, Precision::Float32);
  auto r = Renderer::create();
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_TRUE(r.value()->upload(v));
  const int size = 48;
  RenderOptions o;
  o.width = o.height = size;
  // Distance field: the inner sphere (radius 3) is isovalue 3, the outer (radius 7) isovalue 7.
  o.surfaces = {IsoSurface{7.0f, {1.0f, 0.0f, 0.0f}, 0.3f},
                IsoSurface{3.0f, {0.0f, 0.0f, 1.0f}, 1.0f}};
  o.background = {0.0f, 0.0f, 0.0f, 1.0f};
  auto img = r.value()->render(Camera::standard(v, StandardView::Anterior), o);
  ASSERT_TRUE(img) << img.error().message;
  ASSERT_EQ(img->survivors.size(), 2u);
  auto px = [&](int x, int y) {
    const std::uint8_t *p = &img->rgba[(static_cast<std::size_t>(y) * size + x) * 4];
    return Eigen::Vector3i(p[0], p[1], p[2]);
  };
  // Reverse the order of the surfaces: the composite must not change.
  RenderOptions swapped = o;
  std::swap(swapped.surfaces[0], swapped.surfaces[1]);
  auto img2 = r.value()->render(Camera::standard(v, StandardView::Anterior), swapped);
  ASSERT_TRUE(img2) << img2.error().message;
  const Eigen::Vector3i centre = px(size / 2, size / 2);
  // Centre: 30% of the red outer surface over the opaque blue inner one: blue dominates, with
  // some red. Gooch keeps some blue in every colour, so compare the channels' balance.
  EXPECT_GT(centre[2], centre[0]) << centre.transpose();
  // Half-way between the two radii (about 5 voxels out): only the outer surface over black
  // background: red dominates blue minus Gooch's cool tone, and the pixel is dim (alpha 0.3).
  const double voxelsPerPixel = 2.0 * Camera::standard(v, StandardView::Anterior).halfHeight / size;
  const int ring = size / 2 + static_cast<int>(std::lround(5.0 / voxelsPerPixel));
  const Eigen::Vector3i outer = px(ring, size / 2);
  EXPECT_GT(outer[0], 0) << outer.transpose();
  EXPECT_LT(outer.maxCoeff(), centre.maxCoeff())
      << outer.transpose() << " vs " << centre.transpose();
  EXPECT_GT(centre[0], outer[0] / 2) << "red of the outer surface over the centre";
  // Outside both: background.
  EXPECT_EQ(px(1, 1), Eigen::Vector3i(0, 0, 0));
  EXPECT_EQ(img->rgba, img2->rgba) << "compositing depends on the order the surfaces are given";
}

TEST_F(RendererTest, MarschnerLobbDepthMatchesCpuExactC1) {
  const BTVolume v =
      convertSignal("ml:41", PartitionKind::FaceCentered, Continuity::C1, Precision::Float32);
  compareWithCpu(v, 0.5f, Camera::standard(v, StandardView::Anterior, 35, 25), 40);
}

TEST_F(RendererTest, RealCtDepthMatchesCpu) {
  // A 24^3 block of the bundled head CT (skin at 500).
  const ScalarVolume block = headScan(24, {4, 20, 30});
  for (PartitionKind pk : kAllPartitions) {
    SCOPED_TRACE(static_cast<int>(pk));
    auto f = FilterLibrary::get(FilterKind::CatmullRom, pk, Continuity::C0);
    ASSERT_TRUE(f) << f.error().message;
    auto v = convolve(block, *f.value(), {});
    ASSERT_TRUE(v) << v.error().message;
    compareWithCpu(v.value(), 500.0f, Camera::standard(v.value(), StandardView::Right, 20, 10), 40);
  }
}

// Tiles of an image, in both projections and zoomed in (tetrahedra outside the tile are
// dropped by the ray pass), reassemble the image rendered whole.
TEST_F(RendererTest, TilesReassembleTheWholeImage) {
  const BTVolume v =
      convertSignal("ml:21", PartitionKind::FaceDivided, Continuity::C1Soft, Precision::Float32);
  auto r = Renderer::create();
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_TRUE(r.value()->upload(v));
  const int w = 61, h = 47; // odd sizes: tiles of unequal widths
  for (bool perspective : {false, true}) {
    SCOPED_TRACE(perspective ? "perspective" : "orthographic");
    Camera cam = Camera::standard(v, StandardView::Anterior, 30, 20);
    cam.perspective = perspective;
    cam.zoom = 1.6;
    RenderOptions o;
    o.width = w;
    o.height = h;
    o.surfaces = {IsoSurface{0.5f}};
    auto whole = r.value()->render(cam, o);
    ASSERT_TRUE(whole) << whole.error().message;
    int hits = 0;
    for (float d : whole->distance)
      hits += std::isnan(d) ? 0 : 1;
    ASSERT_GT(hits, w * h / 5);
    int compared = 0, mismatched = 0;
    double worst = 0.0;
    for (const PixelRect t : {PixelRect{0, 0, 25, 20}, PixelRect{25, 0, 36, 20},
                              PixelRect{0, 20, 25, 27}, PixelRect{25, 20, 36, 27}}) {
      o.tile = t;
      auto part = r.value()->render(cam, o);
      ASSERT_TRUE(part) << part.error().message;
      ASSERT_EQ(part->width, t.width);
      ASSERT_EQ(part->height, t.height);
      for (int y = 0; y < t.height; ++y)
        for (int x = 0; x < t.width; ++x) {
          const float a = part->distance[static_cast<std::size_t>(y) * t.width + x];
          const float b = whole->distance[static_cast<std::size_t>(y + t.y) * w + x + t.x];
          ++compared;
          if (std::isnan(a) != std::isnan(b)) {
            ++mismatched; // a ray grazing the silhouette, within rounding
            continue;
          }
          if (!std::isnan(a))
            worst = std::max(worst, static_cast<double>(std::abs(a - b)));
        }
    }
    EXPECT_EQ(compared, w * h);
    EXPECT_LE(mismatched, 2);
    EXPECT_LT(worst, 1e-3) << "lattice units";
  }
  RenderOptions bad;
  bad.width = bad.height = 32;
  bad.tile = PixelRect{20, 0, 16, 16};
  auto refused = r.value()->render(Camera::standard(v, StandardView::Anterior), bad);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("outside the 32x32 image"), std::string::npos);
}

TEST_F(RendererTest, RefusesWhatTheGpuCannotHold) {
  auto r = Renderer::create();
  ASSERT_TRUE(r) << r.error().message;
  BTVolume empty;
  auto s = r.value()->upload(empty);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("empty"), std::string::npos) << s.error().message;

  // A volume of 15×15×31 voxels has 16×16×32 storage voxels: 128 full storage bricks of 4³,
  // 64 × 27 weights of 4 bytes each (Freudenthal, fp32). Unpruned, all of them are uploaded,
  // whole bricks to a buffer, in at most 8 buffers (the renderer's limit, as its refusal says).
  ScalarVolume scan;
  scan.dims = {16, 16, 32};
  scan.data.resize(scan.sampleCount());
  for (int z = 0; z < 32; ++z)
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x)
        scan.data[scan.index(x, y, z)] = static_cast<float>(x + 2 * y + 3 * z);
  const BTVolume v = convertScan(scan, FilterKind::BSpline, PartitionKind::Freudenthal,
                                 Continuity::C0, Precision::Float32);
  ASSERT_EQ(v.partition().pointTypeCount(), 27);
  constexpr std::uint64_t kBrickBytes = 64u * 27u * 4u, kBricks = 128;
  constexpr std::uint64_t kMaxWeightChunks = 8;
  UploadOptions fits;
  fits.prune = false;
  // Buffers of exactly 16 bricks: the 128 bricks fill the 8 buffers allowed.
  fits.maxChunkBytes = kBricks / kMaxWeightChunks * kBrickBytes;
  auto ok = r.value()->upload(v, fits);
  ASSERT_TRUE(ok) << ok.error().message;
  EXPECT_EQ(r.value()->uploadStats().weightChunks, kMaxWeightChunks);
  EXPECT_EQ(r.value()->uploadStats().weightBytes, kBricks * kBrickBytes);
  // One byte less a buffer holds 15 bricks: 9 buffers, one more than allowed, refused by name.
  UploadOptions over = fits;
  over.maxChunkBytes = fits.maxChunkBytes - 1;
  auto refused = r.value()->upload(v, over);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find(std::to_string(kMaxWeightChunks) + " shader buffers"),
            std::string::npos)
      << refused.error().message;
  EXPECT_NE(refused.error().message.find("MiB"), std::string::npos) << refused.error().message;
}

// Pixels whose ray distance differs between two images of one size (NaN where either misses
// and the other hits); all of them when the sizes differ.
int differingDistances(const RenderedImage &a, const RenderedImage &b) {
  if (a.distance.size() != b.distance.size() || a.distance.empty())
    return static_cast<int>(std::max(a.distance.size(), std::size_t{1}));
  int differ = 0;
  for (std::size_t i = 0; i < a.distance.size(); ++i) {
    const float x = a.distance[i], y = b.distance[i];
    if (std::isnan(x) != std::isnan(y) || (!std::isnan(x) && x != y))
      ++differ;
  }
  return differ;
}

// Pass 1 per voxel (the software renderers' cull) keeps the tetrahedra that the cull per
// tetrahedron keeps, in the same order (the order refined frames draw them in), on every
// partition, with C0 and C1 storage, in fp32 and fp16; the frames are the same.
TEST_F(RendererTest, CullPerVoxelKeepsWhatTheCullPerTetrahedronKeeps) {
  auto perTet = Renderer::create(CullPass::PerTetrahedron);
  auto perVoxel = Renderer::create(CullPass::PerVoxel);
  ASSERT_TRUE(perTet) << perTet.error().message;
  ASSERT_TRUE(perVoxel) << perVoxel.error().message;
  struct Case {
    PartitionKind partition;
    Continuity continuity;
    Precision precision;
  };
  for (const Case &c : {Case{PartitionKind::Freudenthal, Continuity::C0, Precision::Float32},
                        Case{PartitionKind::FaceDivided, Continuity::C1Soft, Precision::Float16},
                        Case{PartitionKind::FaceCentered, Continuity::C0, Precision::Float16},
                        Case{PartitionKind::FaceCentered, Continuity::C1, Precision::Float32}}) {
    const BTVolume v = convertSignal("ml:14", c.partition, c.continuity, c.precision);
    SCOPED_TRACE(static_cast<int>(c.partition) * 10 + static_cast<int>(c.continuity));
    ASSERT_TRUE(perTet.value()->upload(v));
    ASSERT_TRUE(perVoxel.value()->upload(v));
    RenderOptions o;
    o.width = o.height = 40;
    o.surfaces = {IsoSurface{0.5f, {1.0f, 0.6f, 0.4f}, 0.5f}, IsoSurface{0.2f}};
    const Camera cam = Camera::standard(v, StandardView::Anterior, 25, 15);
    auto a = perTet.value()->render(cam, o);
    auto b = perVoxel.value()->render(cam, o);
    ASSERT_TRUE(a) << a.error().message;
    ASSERT_TRUE(b) << b.error().message;
    for (int k = 0; k < 2; ++k) {
      const float iso = o.surfaces[static_cast<std::size_t>(k)].value;
      const std::vector<std::uint32_t> ids = perTet.value()->survivorIds(iso);
      EXPECT_GT(ids.size(), 500u);
      EXPECT_EQ(ids.size(), a->survivors[static_cast<std::size_t>(k)]);
      EXPECT_TRUE(ids == perVoxel.value()->survivorIds(iso)) << "surface " << k;
    }
    EXPECT_EQ(a->survivors, b->survivors);
    EXPECT_EQ(a->rgba, b->rgba);
    EXPECT_EQ(differingDistances(a.value(), b.value()), 0);
  }

  // More survivors than the cull output holds (65536), culled chunk by chunk of bricks (a
  // refined frame, the output growing in place) and whole: the same ids either way.
  const BTVolume big =
      convertSignal("sphere:64", PartitionKind::FaceCentered, Continuity::C0, Precision::Float16);
  RenderOptions o;
  o.width = o.height = 32;
  o.surfaces = {IsoSurface{20.0f}};
  // From the front: the chunks go in brick order (a view down z would take them from the end),
  // so the survivors of a chunked cull come in the order of a whole one.
  const Camera cam = Camera::standard(big, StandardView::Anterior, 10, 0);
  ASSERT_FALSE(looksDownZ(cam, latticeToPatient(big)));
  std::vector<std::uint32_t> whole;
  for (const bool refined : {true, false}) {
    SCOPED_TRACE(refined ? "refined" : "whole");
    // The cull outputs were sized for ml:14 (65536): the chunked cull grows them as it goes.
    Renderer *tets = perTet.value().get(), *voxels = perVoxel.value().get();
    ASSERT_TRUE(tets->upload(big));
    ASSERT_TRUE(voxels->upload(big));
    RenderOptions ro = o;
    int partials = 0;
    if (refined) {
      ro.refineEveryMs = 0.0;
      ro.refineFirstChunk = 4000;
      ro.onRefine = [&](RenderedImage &&) {
        ++partials;
        return true;
      };
    }
    auto a = tets->render(cam, ro);
    auto b = voxels->render(cam, ro);
    ASSERT_TRUE(a) << a.error().message;
    ASSERT_TRUE(b) << b.error().message;
    if (refined)
      EXPECT_GE(partials, 4); // culled in chunks
    const std::vector<std::uint32_t> ids = tets->survivorIds(20.0f);
    EXPECT_GT(ids.size(), 65536u);
    EXPECT_TRUE(ids == voxels->survivorIds(20.0f));
    if (whole.empty())
      whole = ids;
    else
      EXPECT_TRUE(ids == whole) << "chunked and whole culls differ";
    EXPECT_EQ(a->rgba, b->rgba);
    EXPECT_EQ(differingDistances(a.value(), b.value()), 0);
  }
}

// The ray-cast pass drawn in parts (as a software renderer draws a large frame, so that its
// binning stays bounded) gives the image of one draw per surface: the same depths and pixels.
TEST_F(RendererTest, RayDrawPartsGiveTheSameImage) {
  const BTVolume v =
      convertSignal("sphere:20", PartitionKind::Freudenthal, Continuity::C0, Precision::Float32);
  auto r = Renderer::create();
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_TRUE(r.value()->upload(v));
  RenderOptions o;
  o.width = o.height = 48;
  o.surfaces = {IsoSurface{7.0f, {1.0f, 0.6f, 0.4f}, 0.4f}, IsoSurface{3.0f}};
  const Camera cam = Camera::standard(v, StandardView::Superior, 20, 30);
  o.rayDrawPart = std::numeric_limits<std::size_t>::max();
  auto whole = r.value()->render(cam, o);
  ASSERT_TRUE(whole) << whole.error().message;
  ASSERT_GT(whole->survivors[0], 3000u);
  ASSERT_GT(whole->survivors[1], 600u);
  for (const std::size_t part : {std::size_t{0}, std::size_t{257}, std::size_t{13}}) {
    o.rayDrawPart = part;
    auto parts = r.value()->render(cam, o);
    ASSERT_TRUE(parts) << parts.error().message;
    EXPECT_EQ(parts->survivors, whole->survivors) << "part " << part;
    EXPECT_EQ(parts->rgba, whole->rgba) << "part " << part;
    EXPECT_EQ(differingDistances(parts.value(), whole.value()), 0) << "part " << part;
  }
}

// A frame refined in chunks (the interactive path for slow frames) shows partial images that
// grow towards the whole one, can be stopped between chunks, shows its preview where nothing is
// drawn yet, and ends as the frame drawn at once.
TEST_F(RendererTest, RefinedFrameEndsAsTheWholeFrame) {
  const BTVolume v =
      convertSignal("sphere:20", PartitionKind::Freudenthal, Continuity::C0, Precision::Float32);
  auto r = Renderer::create();
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_TRUE(r.value()->upload(v));
  const int size = 40;
  RenderOptions o;
  o.width = o.height = size;
  o.surfaces = {IsoSurface{7.0f, {1.0f, 0.6f, 0.4f}, 0.4f}, IsoSurface{3.0f}};
  o.background = {1.0f, 0.0f, 1.0f, 1.0f};
  for (const Camera &cam : {Camera::standard(v, StandardView::Anterior),
                            Camera::standard(v, StandardView::Superior, 20, 30),
                            Camera::standard(v, StandardView::Inferior, 10, 20)}) {
    auto whole = r.value()->render(cam, o);
    ASSERT_TRUE(whole) << whole.error().message;
    ASSERT_GT(whole->survivors[0] + whole->survivors[1], 4000u);
    RenderOptions refining = o;
    refining.refineEveryMs = 0.0; // every chunk
    refining.refineFirstChunk = 500;
    std::vector<double> fractions;
    refining.onRefine = [&](RenderedImage &&partial) {
      EXPECT_EQ(partial.rgba.size(), static_cast<std::size_t>(size) * size * 4);
      EXPECT_TRUE(partial.distance.empty());
      fractions.push_back(partial.refined);
      return true;
    };
    auto refined = r.value()->render(cam, refining);
    ASSERT_TRUE(refined) << refined.error().message;
    EXPECT_EQ(refined->refined, 1.0);
    ASSERT_GE(fractions.size(), 3u);
    EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
    EXPECT_GT(fractions.front(), 0.0);
    EXPECT_LT(fractions.back(), 1.0);
    EXPECT_EQ(refined->survivors, whole->survivors);
    int differ = 0;
    double worst = 0.0;
    for (std::size_t i = 0; i < whole->distance.size(); ++i) {
      const float a = whole->distance[i], b = refined->distance[i];
      if (std::isnan(a) != std::isnan(b))
        ++differ;
      else if (!std::isnan(a))
        worst = std::max(worst, static_cast<double>(std::abs(a - b)));
    }
    EXPECT_EQ(differ, 0);
    EXPECT_LT(worst, 1e-6) << "lattice units";
  }

  // Stopped at the first partial image: no image, the fraction drawn; the next frame is whole.
  const Camera cam = Camera::standard(v, StandardView::Anterior, 30, 20);
  RenderOptions stopping = o;
  stopping.refineEveryMs = 0.0;
  stopping.refineFirstChunk = 500;
  std::vector<std::uint8_t> plain, over;
  stopping.onRefine = [&](RenderedImage &&partial) {
    plain = partial.rgba;
    return false;
  };
  auto stopped = r.value()->render(cam, stopping);
  ASSERT_TRUE(stopped) << stopped.error().message;
  EXPECT_LT(stopped->refined, 1.0);
  EXPECT_TRUE(stopped->rgba.empty());
  ASSERT_FALSE(plain.empty());

  // The preview under a partial image: where no surface is drawn yet, its pixels (here the
  // whole frame on green).
  RenderOptions toTexture = o;
  toTexture.toTexture = true;
  toTexture.background = {0.0f, 1.0f, 0.0f, 1.0f};
  auto preview = r.value()->render(cam, toTexture);
  ASSERT_TRUE(preview) << preview.error().message;
  const unsigned underlay = copyFrameTexture(preview->texture, size, size);
  releaseFrameTexture(preview->texture, preview->fence);
  std::vector<std::uint8_t> previewPixels(static_cast<std::size_t>(size) * size * 4);
  readFrameTexture(underlay, size, size, previewPixels.data());
  stopping.underlay = underlay;
  stopping.onRefine = [&](RenderedImage &&partial) {
    over = partial.rgba;
    return false;
  };
  ASSERT_TRUE(r.value()->render(cam, stopping));
  releaseFrameTexture(underlay, nullptr);
  ASSERT_EQ(over.size(), plain.size());
  int fromPreview = 0, wrong = 0;
  for (std::size_t p = 0; p < plain.size(); p += 4) {
    const bool background = plain[p] == 255 && plain[p + 1] == 0 && plain[p + 2] == 255;
    const std::uint8_t *expected = background ? &previewPixels[p] : &plain[p];
    wrong += std::equal(expected, expected + 4, &over[p]) ? 0 : 1;
    fromPreview += background && !(over[p] == 255 && over[p + 1] == 0 && over[p + 2] == 255);
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(fromPreview, 0) << "the preview shows nowhere";
  auto after = r.value()->render(cam, o);
  ASSERT_TRUE(after) << after.error().message;
  EXPECT_EQ(after->refined, 1.0);

  // Isovalues not culled yet are culled chunk by chunk as the frame refines: stopped half-way,
  // nothing of the partial cull stays; completed, the same survivors and image as drawn at once.
  auto fresh = Renderer::create();
  ASSERT_TRUE(fresh) << fresh.error().message;
  ASSERT_TRUE(fresh.value()->upload(v));
  int shown = 0;
  stopping.underlay = 0;
  stopping.onRefine = [&](RenderedImage &&) { return ++shown < 3; };
  auto halfway = fresh.value()->render(cam, stopping);
  ASSERT_TRUE(halfway) << halfway.error().message;
  EXPECT_EQ(shown, 3);
  EXPECT_LT(halfway->refined, 1.0);
  std::vector<double> fractions;
  stopping.onRefine = [&](RenderedImage &&partial) {
    fractions.push_back(partial.refined);
    return true;
  };
  auto culledAsDrawn = fresh.value()->render(cam, stopping);
  ASSERT_TRUE(culledAsDrawn) << culledAsDrawn.error().message;
  EXPECT_GE(fractions.size(), 3u);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_EQ(culledAsDrawn->survivors, after->survivors);
  EXPECT_EQ(culledAsDrawn->distance.size(), after->distance.size());
  int differ = 0;
  for (std::size_t i = 0; i < after->distance.size(); ++i) {
    const float a = after->distance[i], b = culledAsDrawn->distance[i];
    differ += std::isnan(a) != std::isnan(b) || (!std::isnan(a) && std::abs(a - b) > 1e-6f);
  }
  EXPECT_EQ(differ, 0);
  // Its cull output is kept: the next frame draws it at once.
  auto again = fresh.value()->render(cam, o);
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ(again->survivors, after->survivors);
  EXPECT_EQ(again->rgba, after->rgba);
}

} // namespace
} // namespace btv

namespace btv {
namespace {

TEST_F(RendererTest, ClippingIsTheCpuBackendsAndRunsNoCull) {
  // A sphere cut by a plane facing the camera and a crop box: the GPU's image is the CPU ray
  // caster's (the same rays, bounded by the same planes before their roots), no hit lies beyond
  // a plane, and moving the plane runs no cull pass.
  const BTVolume v =
      convertSignal("sphere:24", PartitionKind::FaceCentered, Continuity::C0, Precision::Float32);
  const Camera cam = Camera::standard(v, StandardView::Anterior, 20, 10);
  auto gl = Renderer::create();
  ASSERT_TRUE(gl) << gl.error().message;
  ASSERT_TRUE(gl.value()->upload(v));
  const CpuRayCaster cpu(v);
  const glm::dmat4 toPatient = latticeToPatient(v);
  const glm::dvec4 centre =
      toPatient * glm::dvec4(11.5 - v.latticeOffset()[0], 11.5 - v.latticeOffset()[1],
                             11.5 - v.latticeOffset()[2], 1.0);
  RenderOptions o;
  o.width = o.height = 48;
  o.surfaces = {IsoSurface{8.0f}};
  ClipPlane plane;
  plane.normal = -Eigen::Vector3d(cam.forward.x, cam.forward.y, cam.forward.z).normalized();
  plane.offset = plane.normal.dot(Eigen::Vector3d(centre.x, centre.y, centre.z)) + 2.0;
  o.clipping.plane = plane;
  o.clipping.box = {Eigen::Vector3d(centre.x - 30, centre.y - 30, centre.z - 5.0),
                    Eigen::Vector3d(centre.x + 30, centre.y + 30, centre.z + 30)};
  auto a = gl.value()->render(cam, o);
  ASSERT_TRUE(a) << a.error().message;
  const std::uint64_t culls = gl.value()->cullPasses();
  auto b = cpu.render(cam, o);
  ASSERT_TRUE(b) << b.error().message;
  const ViewMatrices vm = viewMatrices(cam, v, o.width, o.height);
  int both = 0, close = 0, onlyOne = 0;
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * o.width + x;
      const bool g = !std::isnan(a->distance[i]), c = !std::isnan(b->distance[i]);
      onlyOne += g != c;
      if (!g || !c)
        continue;
      ++both;
      close += std::abs(a->distance[i] - b->distance[i]) <= 1e-3f;
      // The GPU's hit is kept by the clipping.
      const PixelRay ray = pixelRay(vm, x, y, o.width, o.height);
      const Eigen::Vector3d l = ray.at(a->distance[i]);
      const glm::dvec4 p = toPatient * glm::dvec4(l.x(), l.y(), l.z(), 1.0);
      EXPECT_TRUE(o.clipping.keeps(Eigen::Vector3d(p.x, p.y, p.z), 1e-3))
          << "pixel " << x << "," << y;
    }
  EXPECT_GT(both, 150);
  EXPECT_GE(close, both - both / 100);
  EXPECT_LT(onlyOne, o.width); // silhouettes only
  // Moving the plane: a new image, the same survivors.
  o.clipping.plane->offset -= 3.0;
  auto moved = gl.value()->render(cam, o);
  ASSERT_TRUE(moved) << moved.error().message;
  EXPECT_EQ(gl.value()->cullPasses(), culls);
  EXPECT_NE(moved->distance, a->distance);
}

// Caps on a block of the real head CT (skin at 500 over bone at 1150), cut by a plane through
// it facing the camera, skin translucent: the GPU composites the cut faces as the CPU ray caster
// does (the same layer, Capper), pixel for pixel within 2/255, in both projections and tile by
// tile, and they change the image.
TEST_F(RendererTest, CapsAreTheCpuBackends) {
  auto scan = std::make_shared<ScalarVolume>(headScan(32, {16, 16, 30}));
  BTVolume v = convertScan(*scan, FilterKind::BSpline, PartitionKind::FaceCentered, Continuity::C0,
                           Precision::Float32);
  v.source = scan;
  const Camera cam = Camera::standard(v, StandardView::Anterior, 20, 10);
  auto gl = Renderer::create();
  ASSERT_TRUE(gl) << gl.error().message;
  ASSERT_TRUE(gl.value()->upload(v));
  const CpuRayCaster cpu(v);
  const glm::dvec4 centre = latticeToPatient(v) * glm::dvec4(16.0, 16.0, 16.0, 1.0);
  RenderOptions o;
  o.width = o.height = 64;
  o.surfaces = {IsoSurface{500.0f, Eigen::Vector3f(0.92f, 0.61f, 0.49f), 0.4f},
                IsoSurface{1150.0f, Eigen::Vector3f(0.95f, 0.93f, 0.87f), 1.0f}};
  ClipPlane plane;
  plane.normal = -Eigen::Vector3d(cam.forward.x, cam.forward.y, cam.forward.z).normalized();
  plane.offset = plane.normal.dot(Eigen::Vector3d(centre.x, centre.y, centre.z));
  o.clipping.plane = plane;
  o.clipping.capWidth = 1500.0;
  o.clipping.capLevel = 900.0;
  o.clipping.caps = true;
  for (const bool perspective : {false, true}) {
    SCOPED_TRACE(perspective ? "perspective" : "orthographic");
    Camera c = cam;
    c.perspective = perspective;
    RenderOptions uncapped = o;
    uncapped.clipping.caps = false;
    auto open = gl.value()->render(c, uncapped);
    auto a = gl.value()->render(c, o);
    auto b = cpu.render(c, o);
    ASSERT_TRUE(open && a && b);
    int differ = 0, capped = 0;
    for (std::size_t i = 0; i < a->rgba.size(); i += 4) {
      bool off = false;
      for (int ch = 0; ch < 4; ++ch)
        off = off || std::abs(a->rgba[i + ch] - b->rgba[i + ch]) > 2;
      // Away from the surfaces' silhouettes, where the two backends may hit and miss apart.
      const std::size_t p = i / 4;
      const bool both = std::isnan(a->distance[p]) == std::isnan(b->distance[p]);
      differ += off && both;
      capped += a->rgba[i] != open->rgba[i] || a->rgba[i + 1] != open->rgba[i + 1];
    }
    EXPECT_LE(differ, 4) << "of " << o.width * o.height;
    EXPECT_GT(capped, o.width * o.height / 8) << "the caps changed too little of the image";
    // Tiles: each tile's cut faces are the whole image's there.
    RenderOptions tile = o;
    tile.tile = {16, 8, 32, 40};
    auto t = gl.value()->render(c, tile);
    ASSERT_TRUE(t) << t.error().message;
    int tileOff = 0;
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 32; ++x)
        for (int ch = 0; ch < 4; ++ch)
          tileOff +=
              std::abs(t->rgba[(static_cast<std::size_t>(y) * 32 + x) * 4 + ch] -
                       a->rgba[(static_cast<std::size_t>(y + 8) * 64 + x + 16) * 4 + ch]) > 2;
    EXPECT_LE(tileOff, 4);
  }
}

} // namespace
} // namespace btv
