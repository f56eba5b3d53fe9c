// The CPU ray caster (render/CpuRayCaster) without a GL context: its root finder, and exact hits
// on a BT volume that holds a sphere exactly (a quadratic is a cubic on every tetrahedron).
#include "render/CpuRayCaster.h"

#include "core/BezierTet.h"
#include "io/Synthetic.h"
#include "render/Caps.h"
#include "render/Shading.h"
#include "scene/IsoSpec.h"
#include "scene/Pipeline.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <random>

namespace btv {
namespace {

// f(x) = |x - c|² - r² on a dims³ lattice, exactly: every tetrahedron's 20 weights are the
// blossom of f (degree-raised to a cubic) at its vertices, F(u1, u2, u3) = (Q(u1, u2) +
// Q(u1, u3) + Q(u2, u3)) / 3 with Q(a, b) = (a - c)·(b - c) - r². Weights shared between
// tetrahedra get the same value from each, since f is one polynomial.
BTVolume exactSphere(PartitionKind p, int dims, const Eigen::Vector3d &c, double r,
                     Precision precision = Precision::Float32) {
  BTVolume v(p, IVec3::Constant(dims), IVec3::Zero(), Continuity::C0, precision);
  const Partition &part = v.partition();
  const auto q = [&](const Eigen::Vector3d &a, const Eigen::Vector3d &b) {
    return (a - c).dot(b - c) - r * r;
  };
  for (int z = 0; z < dims; ++z)
    for (int y = 0; y < dims; ++y)
      for (int x = 0; x < dims; ++x)
        for (int h = 0; h < part.tetCount(); ++h) {
          std::array<Eigen::Vector3d, 4> corner;
          for (int i = 0; i < 4; ++i)
            corner[i] = part.tet(h)[i].cast<double>() / 6.0 + Eigen::Vector3d(x, y, z);
          for (int a = 0; a < kCubicCount; ++a) {
            std::vector<Eigen::Vector3d> u;
            for (int i = 0; i < 4; ++i)
              for (int k = 0; k < cubicMultiIndices()[a][i]; ++k)
                u.push_back(corner[i]);
            const double f = (q(u[0], u[1]) + q(u[0], u[2]) + q(u[1], u[2])) / 3.0;
            const PointRef &ref = part.pointRef(h, a);
            v.setWeight(v.slot(IVec3(x, y, z) + ref.voxelOffset, ref.type), static_cast<float>(f));
          }
        }
  return v;
}

TEST(CpuRayCast, BernsteinRootsAreTheFirstOnes) {
  // (t - 0.25)(t - 0.5)(t - 0.75) in Bernstein form: its first root is 0.25.
  const auto bernsteinOf = [](double a, double b, double c) {
    // The power basis p(t) = (t - a)(t - b)(t - c) = t³ + e2 t² + e1 t + e0.
    const double e2 = -(a + b + c), e1 = a * b + a * c + b * c, e0 = -a * b * c;
    return std::array<double, 4>{e0, e0 + e1 / 3.0, e0 + 2.0 * e1 / 3.0 + e2 / 3.0,
                                 e0 + e1 + e2 + 1.0};
  };
  EXPECT_NEAR(firstBernsteinRoot(bernsteinOf(0.25, 0.5, 0.75)), 0.25, 1e-12);
  EXPECT_NEAR(firstBernsteinRoot(bernsteinOf(0.9, 1.5, 2.0)), 0.9, 1e-12);
  // Two roots 1e-4 apart, then a third: the first of the pair.
  EXPECT_NEAR(firstBernsteinRoot(bernsteinOf(0.3, 0.3001, 0.8)), 0.3, 1e-12);
  // No root in [0, 1].
  EXPECT_LT(firstBernsteinRoot(bernsteinOf(1.2, 1.5, -0.5)), 0.0);
  EXPECT_LT(firstBernsteinRoot({1.0, 0.5, 0.5, 1.0}), 0.0);
  // A double root (tangency) at 0.5: found, or missed, never elsewhere.
  const double touch = firstBernsteinRoot(bernsteinOf(0.5, 0.5, 3.0));
  EXPECT_TRUE(touch < 0.0 || std::abs(touch - 0.5) < 1e-6) << touch;
}

TEST(CpuRayCast, ExactSphereIsHitAtItsRadius) {
  const Eigen::Vector3d c(6.3, 5.8, 6.1);
  const double r = 4.2;
  for (PartitionKind p : kAllPartitions) {
    SCOPED_TRACE(std::string(toString(p)));
    const BTVolume v = exactSphere(p, 12, c, r);
    // The volume holds f exactly (up to fp32 weights).
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 12.0);
    for (int i = 0; i < 50; ++i) {
      const Eigen::Vector3d x(u(rng), u(rng), u(rng));
      EXPECT_NEAR(v.value(x), (x - c).squaredNorm() - r * r, 1e-4);
    }
    const CpuRayCaster caster(v);
    std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI), lift(-1.0, 1.0),
        offset(-1.2 * r, 1.2 * r);
    int hits = 0, misses = 0;
    for (int i = 0; i < 400; ++i) {
      // A ray from outside the lattice towards a point near the centre.
      const double phi = angle(rng), zc = lift(rng);
      const Eigen::Vector3d dir(std::sqrt(1 - zc * zc) * std::cos(phi),
                                std::sqrt(1 - zc * zc) * std::sin(phi), zc);
      Eigen::Vector3d side = dir.unitOrthogonal();
      const Eigen::Vector3d aim = c + offset(rng) * side;
      const Eigen::Vector3d from = aim - 20.0 * dir;
      PixelRay ray;
      ray.origin = {from.x(), from.y(), from.z()};
      ray.direction = {dir.x(), dir.y(), dir.z()};
      ray.length = 40.0;
      const double miss = ((aim - c) - (aim - c).dot(dir) * dir).norm(); // closest approach
      const auto hit = caster.firstHit(ray, 0.0f);
      if (miss < r - 1e-3) {
        ASSERT_TRUE(hit) << "a ray " << miss << " from the centre";
        ++hits;
        const Eigen::Vector3d at = ray.at(hit->distance);
        EXPECT_NEAR((at - c).norm(), r, 1e-4);
        // The first of the two crossings: the near side.
        const double expected = (c - from).dot(dir) - std::sqrt(r * r - miss * miss);
        EXPECT_NEAR(hit->distance, expected, 1e-4);
        // The gradient is f's, 2 (x - c).
        EXPECT_NEAR((hit->gradient - 2.0 * (at - c)).norm(), 0.0, 1e-2);
      } else if (miss > r + 1e-3) {
        EXPECT_FALSE(hit) << "a ray " << miss << " from the centre hit at "
                          << (ray.at(hit->distance) - c).norm();
        ++misses;
      }
    }
    EXPECT_GT(hits, 100);
    EXPECT_GT(misses, 20);
  }
}

TEST(CpuRayCast, GrazingRaysFindTheDoubleRootOrMiss) {
  const Eigen::Vector3d c(6.3, 5.8, 6.1);
  const double r = 4.2;
  const BTVolume v = exactSphere(PartitionKind::FaceCentered, 12, c, r);
  const CpuRayCaster caster(v);
  int found = 0;
  for (int i = 0; i < 64; ++i) {
    // Tangent to the sphere: the closest approach is the radius.
    const double phi = 2.0 * M_PI * i / 64.0;
    const Eigen::Vector3d dir(std::cos(phi), std::sin(phi), 0.3);
    const Eigen::Vector3d d = dir.normalized();
    const Eigen::Vector3d side = d.cross(Eigen::Vector3d(0.2, -0.4, 1.0)).normalized();
    const Eigen::Vector3d touch = c + r * side;
    const Eigen::Vector3d from = touch - 20.0 * d;
    PixelRay ray;
    ray.origin = {from.x(), from.y(), from.z()};
    ray.direction = {d.x(), d.y(), d.z()};
    ray.length = 40.0;
    if (const auto hit = caster.firstHit(ray, 0.0f)) {
      ++found;
      // Only the point of contact: no spurious hit elsewhere along the ray.
      EXPECT_NEAR(hit->distance, 20.0, 2e-2) << i;
      EXPECT_NEAR((ray.at(hit->distance) - c).norm(), r, 1e-4) << i;
    }
  }
  std::printf("%d of 64 grazing rays found the double root, the others missed\n", found);
}

TEST(CpuRayCast, SeveralSurfacesInOneWalk) {
  const Eigen::Vector3d c(6.0, 6.0, 6.0);
  const BTVolume v = exactSphere(PartitionKind::Freudenthal, 12, c, 0.0);
  const CpuRayCaster caster(v);
  // f = |x - c|²: the isovalue s² is the sphere of radius s.
  PixelRay ray;
  ray.origin = {-1.0, 6.0, 6.0};
  ray.direction = {1.0, 0.0, 0.0};
  ray.length = 20.0;
  const auto hits = caster.firstHits(ray, {16.0f, 4.0f, 100.0f});
  ASSERT_EQ(hits.size(), 3u);
  ASSERT_TRUE(hits[0] && hits[1]);
  EXPECT_NEAR(hits[0]->distance, 7.0 - 4.0, 1e-4);
  EXPECT_NEAR(hits[1]->distance, 7.0 - 2.0, 1e-4);
  EXPECT_FALSE(hits[2]); // radius 10 lies outside the lattice
  // An on-demand volume holds only its converted bricks: none, no hit.
  BTVolume none = v;
  BTVolume::Coverage cov;
  cov.present = std::make_shared<std::vector<std::uint8_t>>(27, 0);
  none.coverage = cov;
  const CpuRayCaster empty(none);
  EXPECT_FALSE(empty.firstHit(ray, 16.0f));
}

} // namespace
} // namespace btv

namespace btv {
namespace {

// A progressive frame (RenderOptions::onRefine): the quarter-resolution image first, bands of
// full-resolution rows after it, and the last image the one drawn at once, byte for byte; a
// frame stopped after its first image returns no pixels and how far it came.
TEST(CpuRayCast, ProgressiveFrameEndsAsTheFrameDrawnAtOnce) {
  const BTVolume v = exactSphere(PartitionKind::FaceDivided, 10, {5.2, 4.9, 5.1}, 0.0);
  const CpuRayCaster caster(v);
  const Camera cam = Camera::standard(v, StandardView::Anterior, 25.0, 15.0);
  RenderOptions o;
  o.width = 61;
  o.height = 47;
  o.surfaces = {IsoSurface{9.0f, Eigen::Vector3f(0.9f, 0.7f, 0.6f), 0.4f}, IsoSurface{4.0f}};
  auto once = caster.render(cam, o);
  ASSERT_TRUE(once) << once.error().message;
  std::vector<RenderedImage> partials;
  RenderOptions p = o;
  p.refineEveryMs = 0.0; // every band shows
  p.onRefine = [&](RenderedImage &&img) {
    partials.push_back(std::move(img));
    return true;
  };
  auto progressive = caster.render(cam, p);
  ASSERT_TRUE(progressive) << progressive.error().message;
  EXPECT_EQ(progressive->refined, 1.0);
  EXPECT_EQ(progressive->rgba, once->rgba);
  ASSERT_EQ(progressive->distance.size(), once->distance.size());
  for (std::size_t i = 0; i < once->distance.size(); ++i)
    ASSERT_TRUE(progressive->distance[i] == once->distance[i] ||
                (std::isnan(progressive->distance[i]) && std::isnan(once->distance[i])))
        << i;
  // The quarter pass, then one image per band of 16 rows but the last.
  ASSERT_EQ(partials.size(), 1u + 2u);
  EXPECT_DOUBLE_EQ(partials[0].refined, 1.0 / 16.0);
  EXPECT_LT(partials[1].refined, partials[2].refined);
  // The quarter image: uniform 4×4 blocks, each the pixel at its corner of the final image.
  const RenderedImage &q = partials[0];
  int covered = 0;
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * o.width + x;
      const std::size_t c = static_cast<std::size_t>(y / 4 * 4) * o.width + x / 4 * 4;
      for (int ch = 0; ch < 4; ++ch)
        ASSERT_EQ(q.rgba[i * 4 + ch], once->rgba[c * 4 + ch]) << x << "," << y;
      covered += q.rgba[i * 4 + 3] != 0;
    }
  EXPECT_GT(covered, o.width * o.height / 10);
  // Each later image has the rows done so far at full resolution.
  const int rows = static_cast<int>(partials[1].refined * o.height);
  EXPECT_EQ(rows, 16);
  EXPECT_TRUE(std::equal(partials[1].rgba.begin(),
                         partials[1].rgba.begin() + static_cast<std::ptrdiff_t>(rows) * o.width * 4,
                         once->rgba.begin()));
  // Stopped after the first image (a newer frame came): no pixels, not complete.
  RenderOptions stop = o;
  stop.refineEveryMs = 0.0;
  int shown = 0;
  stop.onRefine = [&](RenderedImage &&) {
    ++shown;
    return false;
  };
  auto stopped = caster.render(cam, stop);
  ASSERT_TRUE(stopped) << stopped.error().message;
  EXPECT_EQ(shown, 1);
  EXPECT_LT(stopped->refined, 1.0);
  EXPECT_TRUE(stopped->rgba.empty());
  // With the default interval (1 s) a frame this quick shows no partial image at all.
  RenderOptions quiet = o;
  int early = 0;
  quiet.onRefine = [&](RenderedImage &&) {
    ++early;
    return true;
  };
  auto whole = caster.render(cam, quiet);
  ASSERT_TRUE(whole);
  EXPECT_EQ(early, 0);
  EXPECT_EQ(whole->rgba, once->rgba);
  // Cancelled: an error that says so.
  CancelToken token;
  token.cancel();
  auto cancelled = caster.render(cam, o, &token);
  ASSERT_FALSE(cancelled);
  EXPECT_NE(cancelled.error().message.find("cancelled"), std::string::npos);
}

TEST(CpuRayCast, AnExtensionSharesTheWeightsAndReusesTheRanges) {
  // An isovalue change on an on-demand volume: the extension continues the earlier volume's
  // weights (no copy), its caster takes the kept bricks' ranges from the earlier caster, and
  // both give exactly what a volume converted afresh for the new isovalues gives: the same
  // ranges, and the same image.
  auto scan = makeSynthetic("sphere:40");
  ASSERT_TRUE(scan);
  const FilterSpec spec{FilterKind::BSpline, PartitionKind::FaceDivided, Continuity::C0};
  Pipeline::Options o;
  auto planA = Pipeline::planOnDemand(scan.value(), spec, {9.0f}, o, 0, 4);
  auto planB = Pipeline::planOnDemand(scan.value(), spec, {9.0f, 15.0f}, o, 0, 4);
  ASSERT_TRUE(planA && planB);
  auto a = Pipeline::convertOnDemand(scan.value(), spec, planA.value(), {9.0f}, o);
  ASSERT_TRUE(a) << a.error().message;
  const CpuRayCaster first(a.value());
  auto b = Pipeline::convertOnDemand(scan.value(), spec, planB.value(), {9.0f, 15.0f}, o, {},
                                     &a.value());
  ASSERT_TRUE(b) << b.error().message;
  ASSERT_TRUE(b->sharesWeightsWith(a.value()));
  auto fresh = Pipeline::convertOnDemand(scan.value(), spec, planB.value(), {9.0f, 15.0f}, o);
  ASSERT_TRUE(fresh) << fresh.error().message;
  ASSERT_EQ(*b->coverage->present, *fresh->coverage->present);
  const CpuRayCaster extended(b.value(), first), afresh(fresh.value());
  EXPECT_EQ(extended.ranges().lo, afresh.ranges().lo);
  EXPECT_EQ(extended.ranges().hi, afresh.ranges().hi);
  Camera cam = Camera::standard(fresh.value(), StandardView::Anterior, 30.0, 20.0);
  RenderOptions ro;
  ro.width = 48;
  ro.height = 40;
  ro.surfaces = {IsoSurface{15.0f}, IsoSurface{9.0f}};
  auto x = extended.render(cam, ro), y = afresh.render(cam, ro);
  ASSERT_TRUE(x && y);
  EXPECT_EQ(x->rgba, y->rgba);
  EXPECT_EQ(std::memcmp(x->distance.data(), y->distance.data(), x->distance.size() * 4), 0);
  // The earlier volume still draws what it drew: the extension wrote none of its bricks.
  RenderOptions inner = ro;
  inner.surfaces = {IsoSurface{9.0f}};
  auto before = first.render(cam, inner);
  auto expected = afresh.render(cam, inner);
  ASSERT_TRUE(before && expected);
  EXPECT_EQ(before->rgba, expected->rgba);
}

} // namespace
} // namespace btv

namespace btv {
namespace {

TEST(CpuRayCast, ClippingEndsTheSurfaceExactlyAtThePlanes) {
  // An exact sphere cut by a free plane and a crop box: along every ray the hit is the first
  // crossing of the sphere that the clipping keeps (the near one, else the far one behind the
  // cut), found exactly, and nothing beyond a plane is ever hit.
  const Eigen::Vector3d c(6.3, 5.8, 6.1);
  const double r = 4.2;
  Clipping clip;
  clip.plane = ClipPlane{Eigen::Vector3d(0.3, -0.5, 0.81).normalized(), 0.0};
  clip.plane->offset = clip.plane->normal.dot(c) + 1.1; // off the centre
  clip.box = {Eigen::Vector3d(1.0, 2.5, 0.5), Eigen::Vector3d(11.0, 9.0, 9.3)};
  for (PartitionKind p : kAllPartitions) {
    SCOPED_TRACE(std::string(toString(p)));
    const BTVolume v = exactSphere(p, 12, c, r);
    const CpuRayCaster caster(v);
    const std::vector<Eigen::Vector4d> halfSpaces = clip.latticeHalfSpaces(latticeToPatient(v));
    ASSERT_EQ(halfSpaces.size(), 7u);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI), lift(-1.0, 1.0),
        offset(-1.1 * r, 1.1 * r);
    int nearKept = 0, farBehindTheCut = 0, cutAway = 0;
    for (int i = 0; i < 600; ++i) {
      const double phi = angle(rng), zc = lift(rng);
      const Eigen::Vector3d dir(std::sqrt(1 - zc * zc) * std::cos(phi),
                                std::sqrt(1 - zc * zc) * std::sin(phi), zc);
      const Eigen::Vector3d aim = c + offset(rng) * dir.unitOrthogonal();
      const Eigen::Vector3d from = aim - 20.0 * dir;
      PixelRay ray;
      ray.origin = {from.x(), from.y(), from.z()};
      ray.direction = {dir.x(), dir.y(), dir.z()};
      ray.length = 40.0;
      const double miss = ((aim - c) - (aim - c).dot(dir) * dir).norm();
      if (std::abs(miss - r) < 1e-2)
        continue; // grazing
      const auto hit = caster.firstHit(ray, 0.0f, halfSpaces);
      // The expected hit: the first of the two crossings that the clipping keeps.
      std::optional<double> expected;
      if (miss < r) {
        const double mid = (c - from).dot(dir), half = std::sqrt(r * r - miss * miss);
        for (double t : {mid - half, mid + half})
          if (!expected && clip.keeps(ray.at(t), 1e-9)) {
            expected = t;
            (t == mid - half ? nearKept : farBehindTheCut) += 1;
          }
        if (!expected)
          ++cutAway;
      }
      if (!expected) {
        // A crossing within 1e-6 of a plane may be kept either way.
        if (hit)
          EXPECT_TRUE(clip.keeps(ray.at(hit->distance), 1e-6) &&
                      !clip.keeps(ray.at(hit->distance), -1e-6))
              << "hit at " << hit->distance << " where the clipping keeps nothing";
        continue;
      }
      ASSERT_TRUE(hit) << "ray " << i << " misses the kept crossing at " << *expected;
      EXPECT_NEAR(hit->distance, *expected, 1e-4);
      EXPECT_TRUE(clip.keeps(ray.at(hit->distance), 1e-9));
    }
    EXPECT_GT(nearKept, 30);
    EXPECT_GT(farBehindTheCut, 10);
    EXPECT_GT(cutAway, 10);
  }
}

} // namespace
} // namespace btv

namespace btv {
namespace {

Eigen::Vector3f presetRgb(const char *name) {
  const auto c = presetColor(name).value();
  return Eigen::Vector3f(c[0], c[1], c[2]) / 255.0f;
}

struct Disc {
  Eigen::Vector3f brightest = Eigen::Vector3f::Zero(); ///< the most lit pixel's colour
  Eigen::Vector3f mean = Eigen::Vector3f::Zero();      ///< over the pixels that hit
  int centreAlpha = 0, rimAlpha = 0;
};

// A sphere of radius 4 seen from the front, 48×48: its shaded colours, and the alpha
// at the centre (seen face-on) and at the rim (seen at a slant), over a transparent background.
Disc renderDisc(const Eigen::Vector3f &color, float opacity) {
  const BTVolume v = exactSphere(PartitionKind::Freudenthal, 12, {6.0, 6.0, 6.0}, 0.0);
  const CpuRayCaster caster(v);
  RenderOptions o;
  o.width = o.height = 48;
  o.surfaces = {IsoSurface{16.0f, color, opacity}};
  o.background = Eigen::Vector4f::Zero();
  const Camera cam = Camera::standard(v, StandardView::Anterior);
  auto img = caster.render(cam, o);
  EXPECT_TRUE(img) << img.error().message;
  Disc d;
  if (!img)
    return d;
  int hit = 0;
  float best = -1.0f;
  for (std::size_t i = 0; i < img->distance.size(); ++i) {
    if (std::isnan(img->distance[i]))
      continue;
    const Eigen::Vector3f c(img->rgba[i * 4], img->rgba[i * 4 + 1], img->rgba[i * 4 + 2]);
    d.mean += c / 255.0f;
    ++hit;
    if (c.sum() > best) {
      best = c.sum();
      d.brightest = c / 255.0f;
    }
  }
  if (hit > 0)
    d.mean /= static_cast<float>(hit);
  // The sphere's centre projects to the image's centre; its radius in pixels from the camera.
  const double pixelsPerVoxel = o.height / (2.0 * cam.halfHeight);
  const int rim = 24 + static_cast<int>(std::floor(3.9 * pixelsPerVoxel));
  d.centreAlpha = img->rgba[(24 * 48 + 24) * 4 + 3];
  d.rimAlpha = img->rgba[(24 * 48 + rim) * 4 + 3];
  return d;
}

float chromaDistance(const Eigen::Vector3f &a, const Eigen::Vector3f &b) {
  return (a.normalized() - b.normalized()).norm();
}

// Gooch shading mixes the cool and warm tones with the surface's colour (Gooch et al. 1998): the
// lit side keeps the surface's hue, and the skin and bone presets stay told apart once shaded,
// which the blue-and-yellow tones of before turned into nearly the same colours.
TEST(CpuRayCast, GoochShadingKeepsEachSurfacesColour) {
  // The warm tone's yellow moves a saturated colour more than a pale one (the tones of before
  // moved the presets by 0.13 and these two by 0.22 and 0.39).
  const std::pair<Eigen::Vector3f, float> cases[] = {{presetRgb("skin"), 0.06f},
                                                     {presetRgb("bone"), 0.06f},
                                                     {Eigen::Vector3f(0.9f, 0.3f, 0.3f), 0.12f},
                                                     {Eigen::Vector3f(0.3f, 0.5f, 0.9f), 0.12f}};
  for (const auto &[base, within] : cases) {
    const Disc d = renderDisc(base, 1.0f);
    EXPECT_LT(chromaDistance(d.brightest, base), within)
        << "base " << base.transpose() << " lit " << d.brightest.transpose();
  }
  const Disc skin = renderDisc(presetRgb("skin"), 1.0f);
  const Disc bone = renderDisc(presetRgb("bone"), 1.0f);
  EXPECT_GT(chromaDistance(skin.brightest, bone.brightest), 0.15f)
      << skin.brightest.transpose() << " vs " << bone.brightest.transpose();
  EXPECT_GT(chromaDistance(skin.mean, bone.mean), 0.15f)
      << skin.mean.transpose() << " vs " << bone.mean.transpose();
}

// A translucent surface is a veil: its stated opacity face-on, more opaque where it is seen at a
// slant (slantOpacity), so its outline reads on a black background.
TEST(CpuRayCast, TranslucentSurfaceIsMoreOpaqueAtASlant) {
  const Disc d = renderDisc(presetRgb("skin"), 0.3f);
  EXPECT_NEAR(d.centreAlpha, 0.3 * 255.0, 3.0);
  EXPECT_GT(d.rimAlpha, 0.6 * 255.0) << "centre " << d.centreAlpha;
  const Disc opaque = renderDisc(presetRgb("skin"), 1.0f);
  EXPECT_EQ(opaque.centreAlpha, 255);
  EXPECT_EQ(opaque.rimAlpha, 255);
  EXPECT_FLOAT_EQ(slantOpacity(0.3f, 1.0f), 0.3f);
  EXPECT_FLOAT_EQ(slantOpacity(1.0f, 0.1f), 1.0f);
  EXPECT_NEAR(slantOpacity(0.3f, 0.5f), 1.0f - 0.49f, 1e-6f);
}

} // namespace
} // namespace btv

namespace btv {
namespace {

// A solid ball of radius 8 on a 24³ lattice: values 8 − |x − c| (the surface at 0, the solid
// inside it above 0), convolved, with the scan kept as its source.
BTVolume solidBall(std::shared_ptr<const ScalarVolume> *scanOut = nullptr) {
  auto scan = std::make_shared<ScalarVolume>();
  scan->dims = Eigen::Vector3i(24, 24, 24);
  scan->data.resize(scan->sampleCount());
  const Eigen::Vector3d c(11.5, 11.5, 11.5);
  for (int z = 0; z < 24; ++z)
    for (int y = 0; y < 24; ++y)
      for (int x = 0; x < 24; ++x)
        scan->data[scan->index(x, y, z)] =
            static_cast<float>(8.0 - (Eigen::Vector3d(x, y, z) - c).norm());
  Pipeline::Options po;
  po.precision = PrecisionPolicy::Float32;
  auto v = Pipeline::convert(*scan, FilterSpec{}, po);
  EXPECT_TRUE(v) << v.error().message;
  BTVolume out = std::move(v).value();
  out.source = scan;
  if (scanOut)
    *scanOut = scan;
  return out;
}

// Caps (Clipping::caps): a plane through the ball's centre, facing the camera, opens it; the cut
// face shows the scan's values on the plane under the window, flat (grey = value / 8 here),
// where without caps the rays see the inside of the far wall, lit. The rim of the
// face is where the scan's value meets the isovalue; beyond the ball, the background.
TEST(CpuRayCast, CapsFillTheCutWithTheScansValues) {
  std::shared_ptr<const ScalarVolume> scan;
  const BTVolume v = solidBall(&scan);
  const CpuRayCaster caster(v);
  const Camera cam = Camera::standard(v, StandardView::Anterior);
  const glm::dmat4 toPatient = latticeToPatient(v);
  const glm::dvec4 centre =
      toPatient * glm::dvec4(11.5 - v.latticeOffset()[0], 11.5 - v.latticeOffset()[1],
                             11.5 - v.latticeOffset()[2], 1.0);
  RenderOptions o;
  o.width = o.height = 64;
  o.surfaces = {IsoSurface{0.0f, Eigen::Vector3f(0.9f, 0.3f, 0.3f), 1.0f}};
  ClipPlane plane;
  plane.normal = -Eigen::Vector3d(cam.forward.x, cam.forward.y, cam.forward.z).normalized();
  plane.offset = plane.normal.dot(Eigen::Vector3d(centre.x, centre.y, centre.z));
  o.clipping.plane = plane;
  o.clipping.capWidth = 8.0; // grey = value / 8
  o.clipping.capLevel = 4.0;
  const ViewMatrices vm = viewMatrices(cam, v, o.width, o.height);
  const double pixelsPerVoxel = o.height / (2.0 * cam.halfHeight);
  auto open = caster.render(cam, o);
  o.clipping.caps = true;
  auto capped = caster.render(cam, o);
  ASSERT_TRUE(open && capped);
  const auto px = [&](const RenderedImage &img, int x, int y) {
    const std::uint8_t *p = &img.rgba[(static_cast<std::size_t>(y) * o.width + x) * 4];
    return Eigen::Vector3i(p[0], p[1], p[2]);
  };
  // The centre: the scan's value there (about 7.1: the samples nearest the peak are 0.87 from
  // it), grey (no red of the lit surface).
  const auto centreCap = Capper(v, o.clipping).at(pixelRay(vm, 32, 32, o.width, o.height));
  ASSERT_TRUE(centreCap);
  EXPECT_GT(centreCap->value, 6.5f);
  const Eigen::Vector3i mid = px(capped.value(), 32, 32);
  EXPECT_NEAR(mid[0], std::lround(255.0 * centreCap->value / 8.0), 1) << mid.transpose();
  EXPECT_LE(mid.maxCoeff() - mid.minCoeff(), 1) << mid.transpose();
  const Eigen::Vector3i inside = px(open.value(), 32, 32);
  EXPECT_GT(inside[0], inside[2] + 40) << "without caps, the far wall: " << inside.transpose();
  // Half-way out (value about 4): mid-grey, as the scan's trilinear value there.
  const int half = 32 + static_cast<int>(std::lround(4.0 * pixelsPerVoxel));
  const PixelRay ray = pixelRay(vm, half, 32, o.width, o.height);
  const auto cap = Capper(v, o.clipping).at(ray);
  ASSERT_TRUE(cap);
  const Eigen::Vector3i grey = px(capped.value(), half, 32);
  EXPECT_NEAR(grey[0], std::lround(255.0 * cap->value / 8.0), 1) << grey.transpose();
  EXPECT_NEAR(cap->value, 4.0, 0.6);
  // The cut face lies in the plane, and the first surface's distance is the surface's own hit
  // (the far wall), not the cap.
  const Eigen::Vector3d at = ray.at(cap->distance);
  const glm::dvec4 p = toPatient * glm::dvec4(at.x(), at.y(), at.z(), 1.0);
  EXPECT_NEAR(plane.normal.dot(Eigen::Vector3d(p.x, p.y, p.z)), plane.offset, 1e-9);
  const std::size_t i = 32 * 64 + 32;
  EXPECT_FLOAT_EQ(capped->distance[i], open->distance[i]);
  EXPECT_GT(capped->distance[i], cap->distance + 4.0);
  // Beyond the ball: the background in both.
  EXPECT_EQ(px(capped.value(), 1, 1), Eigen::Vector3i(0, 0, 0));
  // No source scan (a .btv file): no caps.
  BTVolume bare = v;
  bare.source.reset();
  auto none = CpuRayCaster(bare).render(cam, o);
  ASSERT_TRUE(none);
  EXPECT_EQ(none->rgba, open->rgba);
}

} // namespace
} // namespace btv

namespace btv {
namespace {

// One description of a frame (FrameSpec): every field that changes the picture makes another
// frame; the geometry (what a G-buffer holds) ignores the shading alone.
TEST(FrameSpec, EveryFieldCountsAndTheGeometryIgnoresTheShading) {
  const BTVolume v(PartitionKind::Freudenthal, IVec3(8, 8, 8), IVec3::Zero());
  RenderOptions o;
  o.width = 64;
  o.height = 48;
  o.surfaces = {IsoSurface{3.0f}, IsoSurface{5.0f, Eigen::Vector3f(1, 0, 0), 0.5f}};
  const Camera cam = Camera::standard(v, StandardView::Anterior);
  const FrameSpec base = FrameSpec::of(cam, o);
  EXPECT_EQ(base.tile, (PixelRect{0, 0, 64, 48})); // an empty tile is the whole image
  EXPECT_EQ(FrameSpec::of(cam, o), base);
  struct Change {
    const char *what;
    std::function<void(Camera &, RenderOptions &)> apply;
    bool geometry; ///< changes where the surfaces are hit
  };
  const Change changes[] = {
      {"camera", [](Camera &c, RenderOptions &) { c.zoom *= 1.5; }, true},
      {"width", [](Camera &, RenderOptions &r) { r.width += 1; }, true},
      {"tile",
       [](Camera &, RenderOptions &r) {
         r.tile = {0, 0, 32, 48};
       },
       true},
      {"isovalue", [](Camera &, RenderOptions &r) { r.surfaces[1].value = 5.5f; }, true},
      {"surfaces", [](Camera &, RenderOptions &r) { r.surfaces.pop_back(); }, true},
      {"clip plane",
       [](Camera &, RenderOptions &r) {
         r.clipping.plane = ClipPlane{Eigen::Vector3d::UnitX(), 2.0};
       },
       true},
      {"crop box",
       [](Camera &, RenderOptions &r) {
         r.clipping.box = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(4.0)};
       },
       true},
      {"colour", [](Camera &, RenderOptions &r) { r.surfaces[1].color.x() = 0.5f; }, false},
      {"opacity", [](Camera &, RenderOptions &r) { r.surfaces[0].opacity = 0.3f; }, false},
      {"background", [](Camera &, RenderOptions &r) { r.background.w() = 0.0f; }, false},
      {"lighting", [](Camera &, RenderOptions &r) { r.phong = true; }, false},
      {"caps", [](Camera &, RenderOptions &r) { r.clipping.caps = true; }, false},
      {"caps' window", [](Camera &, RenderOptions &r) { r.clipping.capLevel += 10.0; }, false},
  };
  for (const Change &c : changes) {
    Camera cam2 = cam;
    RenderOptions o2 = o;
    c.apply(cam2, o2);
    const FrameSpec other = FrameSpec::of(cam2, o2);
    EXPECT_FALSE(other == base) << c.what;
    EXPECT_EQ(other.sameGeometry(base), !c.geometry) << c.what;
  }
}

} // namespace
} // namespace btv
