// On-demand conversion: only the bricks whose bound meets an isovalue are convolved, and only
// those that hold a surface are uploaded; the image is the dense volume's, exactly.
#include "GLTestSupport.h"

#include "render/CpuRayCaster.h"

#include "core/Convolve.h"
#include "io/LoadScan.h"
#include "io/Synthetic.h"
#include "scene/Pipeline.h"

#include <cmath>

namespace btv {

TEST_F(RendererTest, OnDemandRendersAsTheDenseVolume) {
  struct Case {
    std::string name;
    ScalarVolume scan;
  };
  std::vector<Case> cases;
  cases.push_back({"head", headScan()});
  for (const char *signal : {"ml:41", "sphere:24"}) {
    auto s = loadScan(signal);
    ASSERT_TRUE(s) << s.error().message;
    cases.push_back({signal, std::move(s).value()});
  }
  for (const Case &c : cases) {
    const auto [lo, hi] = valueRange(c.scan);
    // Several isovalues, alone and together.
    const std::vector<std::vector<float>> isoSets = {
        {lo + 0.3f * (hi - lo)},
        {lo + 0.55f * (hi - lo)},
        {lo + 0.3f * (hi - lo), lo + 0.7f * (hi - lo)}};
    for (PartitionKind pk : kAllPartitions) {
      const FilterSpec spec{FilterKind::BSpline, pk, Continuity::C0};
      Pipeline::Options po;
      po.precision = PrecisionPolicy::Float32;
      auto dense = Pipeline::convert(c.scan, spec, po);
      ASSERT_TRUE(dense) << dense.error().message;
      for (const std::vector<float> &isos : isoSets) {
        SCOPED_TRACE(testing::Message() << c.name << " " << toString(pk) << " iso " << isos[0]
                                        << (isos.size() > 1 ? " and more" : ""));
        auto od = Pipeline::convertFor(c.scan, spec, isos, po);
        ASSERT_TRUE(od) << od.error().message;
        ASSERT_TRUE(od->coverage);
        EXPECT_LT(od->coverage->converted, od->coverage->present->size());
        RenderOptions o;
        o.width = o.height = 48;
        o.surfaces.clear();
        for (float v : isos)
          o.surfaces.push_back(IsoSurface{v});
        const Camera cam = Camera::standard(dense.value(), StandardView::Anterior, 30.0, 20.0);
        auto rd = Renderer::create();
        ASSERT_TRUE(rd);
        UploadOptions full;
        full.prune = false;
        ASSERT_TRUE(rd.value()->upload(dense.value(), full));
        auto a = rd.value()->render(cam, o);
        ASSERT_TRUE(a) << a.error().message;
        auto rs = Renderer::create();
        ASSERT_TRUE(rs);
        // The volume's coverage names its bricks and isovalues.
        ASSERT_TRUE(rs.value()->upload(od.value()));
        EXPECT_LE(rs.value()->uploadStats().keptBricks, od->coverage->converted);
        EXPECT_LT(rs.value()->uploadStats().weightBytes, rd.value()->uploadStats().weightBytes);
        auto b = rs.value()->render(cam, o);
        ASSERT_TRUE(b) << b.error().message;
        EXPECT_EQ(a->survivors, b->survivors);
        ASSERT_EQ(a->distance.size(), b->distance.size());
        std::size_t hits = 0;
        for (std::size_t i = 0; i < a->distance.size(); ++i) {
          const float da = a->distance[i], db = b->distance[i];
          ASSERT_EQ(std::isnan(da), std::isnan(db)) << "pixel " << i;
          if (!std::isnan(da)) {
            ++hits;
            ASSERT_LE(std::abs(da - db), 1e-6f) << "pixel " << i;
          }
        }
        EXPECT_GT(hits, 0u);
        // The CPU backend draws the on-demand volume from its converted bricks alone: the
        // GPU's image of it, pixel for pixel within 2/255 and 1e-3 voxel.
        auto c = CpuRayCaster(od.value()).render(cam, o);
        ASSERT_TRUE(c) << c.error().message;
        for (std::size_t i = 0; i < b->distance.size(); ++i) {
          const float db = b->distance[i], dc = c->distance[i];
          ASSERT_EQ(std::isnan(db), std::isnan(dc)) << "pixel " << i;
          if (!std::isnan(db))
            ASSERT_LE(std::abs(db - dc), 1e-3f) << "pixel " << i;
          for (int ch = 0; ch < 4; ++ch)
            ASSERT_LE(std::abs(b->rgba[i * 4 + ch] - c->rgba[i * 4 + ch]), 2) << "pixel " << i;
        }
        // Other isovalues are not in the upload: refused, not drawn from missing bricks.
        const float other = lo + 0.45f * (hi - lo);
        EXPECT_FALSE(rs.value()->canDraw(other));
        EXPECT_FALSE(rs.value()->cull(other));
      }
    }
  }
}

TEST_F(RendererTest, OnDemandUploadNeedsItsIsovalues) {
  auto scan = loadScan("sphere:16");
  ASSERT_TRUE(scan);
  auto od = Pipeline::convertFor(scan.value(), FilterSpec{}, {5.0f}, {});
  ASSERT_TRUE(od) << od.error().message;
  auto r = Renderer::create();
  ASSERT_TRUE(r);
  UploadOptions o;
  o.present = od->coverage->present;
  auto s = r.value()->upload(od.value(), o);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("activeFor"), std::string::npos) << s.error().message;
}

TEST_F(RendererTest, OnDemandKeepsItsBricksForANewIsovalue) {
  // An isovalue change converts the bricks newly needed; the earlier ones are copied, and both
  // isovalues render as from the dense volume.
  const ScalarVolume scan = headScan();
  const auto [lo, hi] = valueRange(scan);
  const float a = lo + 0.3f * (hi - lo), b = lo + 0.6f * (hi - lo);
  const FilterSpec spec{FilterKind::BSpline, PartitionKind::Freudenthal, Continuity::C0};
  Pipeline::Options po;
  auto first = Pipeline::convertFor(scan, spec, {a}, po);
  ASSERT_TRUE(first) << first.error().message;
  auto plan = Pipeline::planOnDemand(scan, spec, {b}, po, 0, 4);
  ASSERT_TRUE(plan) << plan.error().message;
  auto both = Pipeline::convertOnDemand(scan, spec, plan.value(), {b}, po, {}, &first.value());
  ASSERT_TRUE(both) << both.error().message;
  EXPECT_TRUE(both->coverage->covers(a));
  EXPECT_TRUE(both->coverage->covers(b));
  auto together = Pipeline::convertFor(scan, spec, {a, b}, po);
  ASSERT_TRUE(together) << together.error().message;
  EXPECT_EQ(*both->coverage->present, *together->coverage->present);
  EXPECT_EQ(both->weights16(), together->weights16());
  EXPECT_EQ(both->weights32(), together->weights32());
}

TEST_F(RendererTest, OnDemandEvictsUnderABudgetAndReconverts) {
  // A budget of about one isovalue's bricks' pages: moving the isovalue back and forth drops
  // the least recently needed bricks and converts them again, and every image is the dense
  // volume's.
  // Two spheres, of radius 20 and 40: rows long enough (96 storage voxels, 10 KiB) that the
  // bricks of the one lie on pages the other's do not touch.
  auto sphere = makeSynthetic("sphere:96");
  ASSERT_TRUE(sphere);
  const ScalarVolume &scan = sphere.value();
  const float a = 20.0f, b = 40.0f;
  const FilterSpec spec{FilterKind::BSpline, PartitionKind::Freudenthal, Continuity::C0};
  Pipeline::Options po;
  po.precision = PrecisionPolicy::Float32;
  auto dense = Pipeline::convert(scan, spec, po);
  ASSERT_TRUE(dense) << dense.error().message;
  auto planA = Pipeline::planOnDemand(scan, spec, {a}, po, 0, 4);
  auto planB = Pipeline::planOnDemand(scan, spec, {b}, po, 0, 4);
  ASSERT_TRUE(planA && planB);
  // The budget counts the pages the bricks' weights take (touchedWeightBytes): about one
  // isovalue's, halfway to both.
  const IVec3 brickDims = brickGrid(scan.dims - IVec3::Ones(), 4);
  const int types = dense->partition().pointTypeCount();
  auto pagesOf = [&](const std::vector<std::uint8_t> &bricks) {
    return touchedWeightBytes(bricks, brickDims, 4, scan.dims, types, 4);
  };
  std::vector<std::uint8_t> either = *planA->needed;
  std::size_t both = 0; // bricks either isovalue needs
  for (std::size_t i = 0; i < either.size(); ++i) {
    either[i] |= (*planB->needed)[i];
    both += either[i] != 0 ? 1 : 0;
  }
  const std::uint64_t larger = std::max(pagesOf(*planA->needed), pagesOf(*planB->needed));
  po.brickBudgetBytes = larger + (pagesOf(either) - larger) / 2;
  ASSERT_LT(po.brickBudgetBytes, pagesOf(either)) << "the two sets together must not fit";

  const Camera cam = Camera::standard(dense.value(), StandardView::Anterior, 30.0, 20.0);
  auto depth = [&](const BTVolume &v, float iso) {
    auto r = Renderer::create();
    EXPECT_TRUE(r);
    UploadOptions up;
    up.prune = false;
    if (v.coverage) {
      up.present = v.coverage->present;
      up.activeFor = {iso};
    }
    EXPECT_TRUE(r.value()->upload(v, up));
    RenderOptions o;
    o.width = o.height = 48;
    o.surfaces = {IsoSurface{iso}};
    auto img = r.value()->render(cam, o);
    EXPECT_TRUE(img) << img.error().message;
    return img ? img->distance : std::vector<float>{};
  };
  auto same = [](const std::vector<float> &x, const std::vector<float> &y) {
    if (x.size() != y.size())
      return false;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (std::isnan(x[i]) != std::isnan(y[i]) ||
          (!std::isnan(x[i]) && std::abs(x[i] - y[i]) > 1e-6f))
        return false;
    return true;
  };
  const std::vector<float> denseA = depth(dense.value(), a), denseB = depth(dense.value(), b);

  auto v1 = Pipeline::convertOnDemand(scan, spec, planA.value(), {a}, po);
  ASSERT_TRUE(v1) << v1.error().message;
  EXPECT_EQ(v1->coverage->evicted, 0u);
  EXPECT_TRUE(same(depth(v1.value(), a), denseA));
  // To b: a's bricks that b does not need make room, least recently used first.
  auto v2 = Pipeline::convertOnDemand(scan, spec, planB.value(), {b}, po, {}, &v1.value());
  ASSERT_TRUE(v2) << v2.error().message;
  EXPECT_GT(v2->coverage->evicted, 0u);
  EXPECT_LT(v2->coverage->converted, both);
  EXPECT_LE(v2->coverage->residentBytes, po.brickBudgetBytes);
  EXPECT_EQ(v2->coverage->residentBytes, pagesOf(*v2->coverage->present));
  EXPECT_TRUE(v2->coverage->covers(b));
  EXPECT_FALSE(v2->coverage->covers(a)); // some of its bricks are gone
  EXPECT_TRUE(same(depth(v2.value(), b), denseB));
  // Back to a: its evicted bricks are converted again.
  auto v3 = Pipeline::convertOnDemand(scan, spec, planA.value(), {a}, po, {}, &v2.value());
  ASSERT_TRUE(v3) << v3.error().message;
  EXPECT_GT(v3->coverage->evicted, 0u);
  EXPECT_LT(v3->coverage->converted, both);
  EXPECT_LE(v3->coverage->residentBytes, po.brickBudgetBytes);
  EXPECT_EQ(v3->coverage->generation, 3u);
  EXPECT_TRUE(same(depth(v3.value(), a), denseA));
  // The bricks a needs hold the dense conversion's weights exactly.
  auto fresh = Pipeline::convertOnDemand(scan, spec, planA.value(), {a}, po);
  ASSERT_TRUE(fresh);
  std::vector<std::uint8_t> onlyA = *planA->needed;
  auto copyA = [&](const BTVolume &from) {
    BTVolume to = fresh.value();
    std::fill(to.weights32().begin(), to.weights32().end(), 0.0f);
    EXPECT_TRUE(copyBricks(from, to, onlyA, 4));
    return to.weights32();
  };
  EXPECT_EQ(copyA(v3.value()), copyA(fresh.value()));

  // A budget below what one isovalue needs is refused before any convolution, with numbers.
  Pipeline::Options tiny = po;
  tiny.brickBudgetBytes = pagesOf(*planA->needed) / 2;
  auto refused = Pipeline::convertOnDemand(scan, spec, planA.value(), {a}, tiny);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("budget"), std::string::npos) << refused.error().message;
  EXPECT_NE(refused.error().message.find("MiB"), std::string::npos);
}

} // namespace btv
