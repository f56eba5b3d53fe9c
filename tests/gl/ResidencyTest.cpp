// btv::Residency: one upload per volume, whoever draws it; freed when nothing shows it.
#include "GLTestSupport.h"

#include "render/Residency.h"

namespace btv {

TEST_F(RendererTest, ResidencyUploadsEachVolumeOnce) {
  auto a = std::make_shared<const BTVolume>(
      convertSignal("sphere:16", PartitionKind::Freudenthal, Continuity::C0, Precision::Float32));
  auto b = std::make_shared<const BTVolume>(
      convertSignal("sphere:20", PartitionKind::Freudenthal, Continuity::C0, Precision::Float32));
  Residency gpu;
  auto ra = gpu.acquire(a, 5.0f);
  ASSERT_TRUE(ra) << ra.error().message;
  auto again = gpu.acquire(a, 5.0f);
  ASSERT_TRUE(again);
  EXPECT_EQ(again.value(), ra.value());
  EXPECT_EQ(gpu.uploads(), 1u);
  const std::uint64_t bytesA = gpu.gpuBytes();
  EXPECT_GT(bytesA, 0u);
  EXPECT_EQ(gpu.gpuBytes(a.get()), bytesA);

  auto rb = gpu.acquire(b, 5.0f);
  ASSERT_TRUE(rb);
  EXPECT_NE(rb.value(), ra.value());
  EXPECT_EQ(gpu.uploads(), 2u);
  EXPECT_EQ(gpu.gpuBytes(), bytesA + gpu.gpuBytes(b.get()));

  // Both render what they hold.
  RenderOptions o;
  o.width = o.height = 32;
  o.surfaces = {IsoSurface{5.0f}};
  EXPECT_TRUE(ra.value()->render(Camera::standard(*a, StandardView::Anterior), o));
  EXPECT_TRUE(rb.value()->render(Camera::standard(*b, StandardView::Anterior), o));

  // Nothing shows a any more: its upload goes, b's stays.
  EXPECT_EQ(gpu.retain([&](const BTVolume &v) { return &v == b.get(); }), 1u);
  EXPECT_EQ(gpu.size(), 1u);
  EXPECT_EQ(gpu.gpuBytes(a.get()), 0u);
  // A volume that is gone is freed too.
  b.reset();
  EXPECT_EQ(gpu.retain([](const BTVolume &) { return true; }), 1u);
  EXPECT_EQ(gpu.gpuBytes(), 0u);
}

TEST_F(RendererTest, ResidencyUploadsAgainBelowThePrunedBand) {
  // Pruning drops the bricks near the background; an isovalue inside that band needs the whole
  // volume, so the same residency is uploaded again, unpruned.
  auto v = std::make_shared<const BTVolume>(convertScan(headScan(), FilterKind::BSpline,
                                                        PartitionKind::Freudenthal, Continuity::C0,
                                                        Precision::Float16));
  Residency gpu;
  auto r = gpu.acquire(v, 500.0f);
  ASSERT_TRUE(r) << r.error().message;
  const UploadStats pruned = r.value()->uploadStats();
  ASSERT_TRUE(pruned.pruned);
  const float inBand = pruned.background + pruned.epsilon * 0.5f;
  ASSERT_FALSE(r.value()->canDraw(inBand));
  auto again = gpu.acquire(v, inBand);
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ(again.value(), r.value());
  EXPECT_EQ(gpu.uploads(), 2u);
  EXPECT_TRUE(again.value()->canDraw(inBand));
}

} // namespace btv
