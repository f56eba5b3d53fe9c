#include "render/CpuRayCaster.h"

#include "core/BezierTet.h"
#include "core/Progress.h"
#include "render/Shading.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <atomic>
#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>

namespace btv {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// The most tetrahedra a voxel holds (face-centred).
constexpr int kMaxVoxelTetrahedra = 24;

int signChanges(const std::array<double, 4> &c) {
  int n = 0;
  double last = 0.0;
  for (double x : c) {
    if (x == 0.0)
      continue;
    if (last != 0.0 && (x < 0.0) != (last < 0.0))
      ++n;
    last = x;
  }
  return n;
}

double bernstein(const std::array<double, 4> &c, double u) {
  const double v = 1.0 - u;
  return v * v * v * c[0] + 3.0 * v * v * u * c[1] + 3.0 * v * u * u * c[2] + u * u * u * c[3];
}

// One root on (0, 1) of a cubic whose end values differ in sign.
double bisect(const std::array<double, 4> &k) {
  double l = 0.0, r = 1.0, fl = k[0];
  for (int i = 0; i < 52; ++i) {
    const double m = 0.5 * (l + r), fm = bernstein(k, m);
    if ((fm < 0.0) == (fl < 0.0)) {
      l = m;
      fl = fm;
    } else {
      r = m;
    }
  }
  return 0.5 * (l + r);
}

/// Visits, front to back, the cells of edge `cell` of the grid [lo, hi) (cell units from `lo`;
/// `cells` per axis) that the ray crosses within [t0, t1], with the parameter where it enters
/// each. `visit(cell, tEnter, tExit)` returns false to stop.
template <class F>
void traverse(const glm::dvec3 &o, const glm::dvec3 &d, const glm::dvec3 &lo, double cell,
              const IVec3 &cells, double t0, double t1, const F &visit) {
  if (t0 > t1)
    return;
  const glm::dvec3 start = o + (t0 + 0.5 * (std::min(t1 - t0, 1e-9))) * d;
  IVec3 c;
  glm::dvec3 tMax, tDelta;
  IVec3 step;
  for (int a = 0; a < 3; ++a) {
    c[a] = std::clamp(static_cast<int>(std::floor((start[a] - lo[a]) / cell)), 0, cells[a] - 1);
    if (d[a] > 0.0) {
      step[a] = 1;
      tMax[a] = (lo[a] + (c[a] + 1) * cell - o[a]) / d[a];
      tDelta[a] = cell / d[a];
    } else if (d[a] < 0.0) {
      step[a] = -1;
      tMax[a] = (lo[a] + c[a] * cell - o[a]) / d[a];
      tDelta[a] = -cell / d[a];
    } else {
      step[a] = 0;
      tMax[a] = kInf;
      tDelta[a] = kInf;
    }
  }
  double t = t0;
  while (t <= t1) {
    const int a = tMax[0] < tMax[1] ? (tMax[0] < tMax[2] ? 0 : 2) : (tMax[1] < tMax[2] ? 1 : 2);
    const double exit = std::min(tMax[a], t1);
    if (!visit(c, t, exit))
      return;
    t = tMax[a];
    c[a] += step[a];
    if (c[a] < 0 || c[a] >= cells[a])
      return;
    tMax[a] += tDelta[a];
  }
}

} // namespace

double firstBernsteinRoot(const std::array<double, 4> &c) {
  if (c[0] == 0.0)
    return 0.0;
  struct Piece {
    double a, b;
    std::array<double, 4> k;
  };
  std::array<Piece, 64> stack;
  int sp = 0;
  stack[sp++] = {0.0, 1.0, c};
  for (int iter = 0; iter < 1024 && sp > 0; ++iter) {
    const Piece p = stack[--sp];
    const int n = signChanges(p.k);
    if (n == 0)
      continue;
    const bool endsDiffer = (p.k[0] < 0.0) != (p.k[3] < 0.0) && p.k[3] != 0.0;
    if (n == 1)
      return p.a + (p.b - p.a) * (p.k[3] == 0.0 ? 1.0 : bisect(p.k));
    if (p.b - p.a < 1e-9 || sp >= 62) {
      if (endsDiffer)
        return p.a + (p.b - p.a) * bisect(p.k);
      continue;
    }
    // Split at the midpoint (de Casteljau) and look at the left half first.
    const std::array<double, 3> d1{0.5 * (p.k[0] + p.k[1]), 0.5 * (p.k[1] + p.k[2]),
                                   0.5 * (p.k[2] + p.k[3])};
    const std::array<double, 2> d2{0.5 * (d1[0] + d1[1]), 0.5 * (d1[1] + d1[2])};
    const double d3 = 0.5 * (d2[0] + d2[1]);
    const double m = 0.5 * (p.a + p.b);
    stack[sp++] = {m, p.b, {d3, d2[1], d1[2], p.k[3]}};
    stack[sp++] = {p.a, m, {p.k[0], d1[0], d2[0], d3}};
  }
  return -1.0;
}

Eigen::Vector3f shadeSurface(Eigen::Vector3f n, const Eigen::Vector3f &base, bool phong) {
  if (n.z() < 0.0f)
    n = -n; // two-sided: the surface is seen from the camera's side
  const Eigen::Vector3f light = lightEye();
  const float ndl = n.dot(light);
  if (phong) {
    const Eigen::Vector3f h = (light + Eigen::Vector3f(0.0f, 0.0f, 1.0f)).normalized();
    return base * (0.15f + 0.85f * std::max(ndl, 0.0f)) +
           Eigen::Vector3f::Constant(0.3f * std::pow(std::max(n.dot(h), 0.0f), 40.0f));
  }
  const Eigen::Vector3f cool = Eigen::Vector3f(0.0f, 0.0f, kGooch.blue) + kGooch.alpha * base;
  const Eigen::Vector3f warm =
      Eigen::Vector3f(kGooch.yellow, kGooch.yellow, 0.0f) + kGooch.beta * base;
  const float s = 0.5f * (1.0f + ndl);
  return cool + s * (warm - cool);
}

std::optional<CapHit> putCutFace(const Capper &capper, const PixelRay &ray,
                                 const std::vector<float> &isovalues,
                                 std::vector<std::optional<SurfaceHit>> &hits, bool *capped) {
  const std::optional<CapHit> cap = capper.at(ray);
  if (!cap)
    return std::nullopt;
  for (std::size_t k = 0; k < isovalues.size() && k < hits.size(); ++k)
    if (cap->value >= isovalues[k]) {
      hits[k] = SurfaceHit{cap->distance, Eigen::Vector3d::Zero(), IVec3::Zero(), 0};
      if (capped != nullptr)
        capped[k] = true;
    }
  return cap;
}

CpuRayCaster::CpuRayCaster(const BTVolume &volume, int brickSize)
    : m_volume(volume),
      m_ranges(volume.coverage && volume.coverage->present
                   ? brickRanges(volume, volume.coverage->brickSize, volume.coverage->present.get())
                   : brickRanges(volume, brickSize)) {
  assert(volume.partition().tetCount() <= kMaxVoxelTetrahedra);
}

namespace {
BrickRanges rangesAfter(const BTVolume &volume, const CpuRayCaster &earlier) {
  const BTVolume &was = earlier.volume();
  if (volume.sharesWeightsWith(was) && volume.coverage && volume.coverage->present &&
      was.coverage && was.coverage->present &&
      was.coverage->brickSize == volume.coverage->brickSize &&
      earlier.ranges().brickSize == volume.coverage->brickSize)
    return extendBrickRanges(volume, earlier.ranges(), *was.coverage->present,
                             *volume.coverage->present);
  return volume.coverage && volume.coverage->present
             ? brickRanges(volume, volume.coverage->brickSize, volume.coverage->present.get())
             : brickRanges(volume, earlier.ranges().brickSize);
}
} // namespace

CpuRayCaster::CpuRayCaster(const BTVolume &volume, const CpuRayCaster &earlier)
    : m_volume(volume), m_ranges(rangesAfter(volume, earlier)) {
  assert(volume.partition().tetCount() <= kMaxVoxelTetrahedra);
}

void CpuRayCaster::walk(const PixelRay &ray, const std::vector<float> &isovalues,
                        std::vector<std::optional<SurfaceHit>> &hits, std::size_t *solved,
                        const std::vector<Eigen::Vector4d> &clip) const {
  const BTVolume &v = m_volume;
  const Partition &part = v.partition();
  const IVec3 &dims = v.dims();
  const glm::dvec3 o = ray.origin, d = ray.direction;
  hits.assign(isovalues.size(), std::nullopt);
  auto [t0, t1] =
      segmentInBox(o, d, glm::dvec3(0.0), glm::dvec3(dims[0], dims[1], dims[2]), 0.0, ray.length);
  // The clip planes bound the interval: no root is sought beyond them.
  const std::optional<std::pair<double, double>> kept = keptInterval(o, d, clip, 0.0, ray.length);
  if (!kept)
    return;
  const auto [c0, c1] = *kept;
  t0 = std::max(t0, c0);
  t1 = std::min(t1, c1);
  if (t0 > t1 || isovalues.empty())
    return;
  const std::vector<std::uint8_t> *present =
      v.coverage && v.coverage->present ? v.coverage->present.get() : nullptr;
  const int B = m_ranges.brickSize;
  std::size_t pending = isovalues.size();
  const Eigen::Vector3d dir(d.x, d.y, d.z);
  std::vector<double> best(isovalues.size());
  std::vector<SurfaceHit> found(isovalues.size());
  struct Crossing {
    double tIn, tOut;
    int h;
    Eigen::Vector4d l0, dl;
  };
  std::array<Crossing, kMaxVoxelTetrahedra> crossings;
  // Each tetrahedron's barycentric coordinates as an affine function of the voxel-local point
  // (gradient rows and the value at the voxel's corner), how they change along the ray (the same
  // in every voxel), and those rates' reciprocals: a face's crossing is a product, not a
  // quotient.
  const int tets = part.tetCount();
  std::array<Eigen::Vector4d, kMaxVoxelTetrahedra> along, atCorner, perRate;
  for (int h = 0; h < tets; ++h) {
    const auto k = static_cast<std::size_t>(h);
    along[k] = part.baryGradient(h) * dir;
    atCorner[k] = part.barycentric(h, Eigen::Vector3d::Zero());
    for (int i = 0; i < 4; ++i)
      perRate[k][i] = std::abs(along[k][i]) <= 1e-12 ? 0.0 : 1.0 / along[k][i];
  }
  const float *w32 = v.precision() == Precision::Float32 ? v.weights32().data() : nullptr;
  const std::uint16_t *w16 = v.precision() == Precision::Float16 ? v.weights16().data() : nullptr;
  const float *halfTable = halfToFloatTable();
  traverse(
      o, d, glm::dvec3(0.0), B, m_ranges.brickDims, t0, t1,
      [&](const IVec3 &brick, double b0, double b1) {
        const std::size_t bi = m_ranges.index(brick);
        if (present != nullptr && (*present)[bi] == 0)
          return true; // not converted: no surface the volume holds
        bool active = false;
        for (std::size_t k = 0; k < isovalues.size(); ++k)
          active = active ||
                   (!hits[k] && m_ranges.lo[bi] <= isovalues[k] && isovalues[k] <= m_ranges.hi[bi]);
        if (!active)
          return true;
        const IVec3 first = brick * B;
        const IVec3 count = (dims - first).cwiseMin(IVec3::Constant(B));
        traverse(
            o, d, glm::dvec3(first[0], first[1], first[2]), 1.0, count, b0, b1,
            [&](const IVec3 &local, double tv, double) {
              const IVec3 voxel = first + local;
              const glm::dvec3 pv = o + tv * d;
              const Eigen::Vector3d q(pv.x - voxel[0], pv.y - voxel[1], pv.z - voxel[2]);
              // The tetrahedra the ray crosses in this voxel, in the order it crosses
              // them: the first root per surface is the first found in that order.
              int crossed = 0;
              for (int h = 0; h < tets; ++h) {
                const auto k = static_cast<std::size_t>(h);
                const Eigen::Vector4d l0 = atCorner[k] + part.baryGradient(h) * q;
                const Eigen::Vector4d &dl = along[k];
                double tIn = -kInf, tOut = kInf;
                bool outside = false;
                for (int i = 0; i < 4 && !outside; ++i) {
                  if (perRate[k][i] == 0.0)
                    outside = l0[i] < -1e-9; // parallel to this face
                  else if (dl[i] > 0.0)
                    tIn = std::max(tIn, -l0[i] * perRate[k][i]);
                  else
                    tOut = std::min(tOut, -l0[i] * perRate[k][i]);
                }
                if (outside || tIn > tOut + 1e-9)
                  continue;
                tOut = std::max(tOut, tIn);
                // Overlap the neighbours' segments a little, as the GPU pass does: C0
                // continuity makes the cubics agree just past the shared faces.
                tIn -= 1e-9;
                tOut += 1e-9;
                // Within the clipped interval only: a surface ends exactly at a plane.
                tIn = std::max(tIn, c0 - tv);
                tOut = std::min(tOut, c1 - tv);
                if (tIn > tOut || tv + tOut < 0.0 || tv + tIn > ray.length)
                  continue;
                int at = crossed++;
                for (; at > 0 && crossings[at - 1].tIn > tIn; --at)
                  crossings[at] = crossings[at - 1];
                crossings[at] = {tIn, tOut, h, l0, dl};
              }
              std::fill(best.begin(), best.end(), kInf);
              std::size_t here = 0; // surfaces found in this voxel
              const std::size_t base = v.voxelBase(voxel);
              for (int i = 0; i < crossed && here < pending; ++i) {
                const Crossing &x = crossings[i];
                BezierTet::Weights w;
                if (w32 != nullptr)
                  for (int a = 0; a < kCubicCount; ++a)
                    w[a] = w32[base + static_cast<std::size_t>(v.gatherDelta(x.h, a))];
                else
                  for (int a = 0; a < kCubicCount; ++a)
                    w[a] = halfTable[w16[base + static_cast<std::size_t>(v.gatherDelta(x.h, a))]];
                const BezierTet::Bounds range = BezierTet::bounds(w);
                const Eigen::Vector4d bIn = x.l0 + x.tIn * x.dl, bOut = x.l0 + x.tOut * x.dl;
                std::optional<std::array<double, 4>> c;
                for (std::size_t k = 0; k < isovalues.size(); ++k) {
                  const double iso = isovalues[k];
                  if (hits[k] || best[k] < kInf || range.min > iso || range.max < iso)
                    continue;
                  if (!c)
                    c = BezierTet::restrictToSegment(w, bIn, bOut);
                  if (solved != nullptr)
                    ++solved[k];
                  const std::array<double, 4> ck{(*c)[0] - iso, (*c)[1] - iso, (*c)[2] - iso,
                                                 (*c)[3] - iso};
                  const double s = firstBernsteinRoot(ck);
                  if (s < 0.0)
                    continue;
                  const double t = tv + x.tIn + s * (x.tOut - x.tIn);
                  if (t < 0.0 || t > ray.length)
                    continue;
                  best[k] = t;
                  ++here;
                  const Eigen::Vector4d b = bIn + s * (bOut - bIn);
                  found[k] = {t, BezierTet::gradient(w, b, part.baryGradient(x.h)), voxel, x.h};
                }
              }
              for (std::size_t k = 0; k < isovalues.size(); ++k)
                if (!hits[k] && best[k] < kInf) {
                  hits[k] = found[k];
                  --pending;
                }
              return pending > 0;
            });
        return pending > 0;
      });
}

std::optional<SurfaceHit> CpuRayCaster::firstHit(const PixelRay &ray, float iso,
                                                 const std::vector<Eigen::Vector4d> &clip) const {
  std::vector<std::optional<SurfaceHit>> hits;
  walk(ray, {iso}, hits, nullptr, clip);
  return hits.front();
}

std::vector<std::optional<SurfaceHit>>
CpuRayCaster::firstHits(const PixelRay &ray, const std::vector<float> &isovalues,
                        const std::vector<Eigen::Vector4d> &clip) const {
  std::vector<std::optional<SurfaceHit>> hits;
  walk(ray, isovalues, hits, nullptr, clip);
  return hits;
}

void CpuRayCaster::shadePixel(const Frame &f, int x, int y,
                              std::vector<std::optional<SurfaceHit>> &hits, std::size_t *solved,
                              std::uint8_t *px, float *distance) const {
  const RenderOptions &o = *f.options;
  const std::size_t n = f.isovalues.size();
  const PixelRay ray = pixelRay(f.vm, x, y, o.width, o.height);
  walk(ray, f.isovalues, hits, solved, f.clip);
  *distance =
      hits[0] ? static_cast<float>(hits[0]->distance) : std::numeric_limits<float>::quiet_NaN();
  // A cut face: each surface whose solid the plane opens here shows the scan's value at the
  // plane, nearer than any of its hits behind it.
  std::array<bool, kMaxSurfaces> capped{};
  float capGrey = 0.0f;
  if (f.capper != nullptr)
    if (const std::optional<CapHit> cap =
            putCutFace(*f.capper, ray, f.isovalues, hits, capped.data()))
      capGrey = f.capper->grey(cap->value);
  // Front to back, in depth order, as the deferred pass composites.
  std::array<int, kMaxSurfaces> order{};
  int count = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!hits[k])
      continue;
    int i = count++;
    while (i > 0 && hits[static_cast<std::size_t>(order[i - 1])]->distance > hits[k]->distance) {
      order[i] = order[i - 1];
      --i;
    }
    order[i] = static_cast<int>(k);
  }
  Eigen::Vector3f color = Eigen::Vector3f::Zero();
  float alpha = 0.0f;
  for (int i = 0; i < count; ++i) {
    const auto k = static_cast<std::size_t>(order[i]);
    if (capped[k]) {
      // Flat, as a slice shows it: the cut face is not lit, and not a shell seen at a slant.
      const float a = std::clamp(o.surfaces[k].opacity, 0.0f, 1.0f) * (1.0f - alpha);
      color += a * Eigen::Vector3f::Constant(capGrey);
      alpha += a;
      continue;
    }
    const glm::dvec3 g(hits[k]->gradient.x(), hits[k]->gradient.y(), hits[k]->gradient.z());
    const glm::dvec3 ne = glm::normalize(f.toEye * g);
    const IsoSurface &s = o.surfaces[k];
    const Eigen::Vector3f n(static_cast<float>(ne.x), static_cast<float>(ne.y),
                            static_cast<float>(ne.z));
    const float a = slantOpacity(std::clamp(s.opacity, 0.0f, 1.0f), n.z()) * (1.0f - alpha);
    color += a * shadeSurface(n, s.color, o.phong);
    alpha += a;
  }
  const float bgA = o.background.w() * (1.0f - alpha);
  color += bgA * o.background.head<3>();
  alpha += bgA;
  if (alpha > 0.0f)
    color /= alpha;
  for (int c = 0; c < 3; ++c)
    px[c] = static_cast<std::uint8_t>(std::lround(std::clamp(color[c], 0.0f, 1.0f) * 255.0f));
  px[3] = static_cast<std::uint8_t>(std::lround(std::clamp(alpha, 0.0f, 1.0f) * 255.0f));
}

Result<RenderedImage> CpuRayCaster::render(const Camera &camera, const RenderOptions &o,
                                           const CancelToken *cancel) const {
  if (o.toTexture)
    return makeError("render: the CPU backend draws into memory, not into a texture");
  if (o.surfaces.empty() || o.surfaces.size() > static_cast<std::size_t>(kMaxSurfaces))
    return makeError("render: 1 to " + std::to_string(kMaxSurfaces) + " isosurfaces, not " +
                     std::to_string(o.surfaces.size()));
  if (o.width < 1 || o.height < 1)
    return makeError("render: an image of " + std::to_string(o.width) + "x" +
                     std::to_string(o.height) + " pixels");
  if (m_volume.weightCount() == 0)
    return makeError("render: the BT volume is empty");
  // An on-demand volume holds the bricks of its isovalues alone: another would be drawn with
  // holes where its bricks were never converted.
  if (m_volume.coverage)
    for (const IsoSurface &s : o.surfaces)
      if (!m_volume.coverage->covers(s.value))
        return makeError("render: isovalue " + std::to_string(s.value) +
                         " is not one the volume's converted bricks cover; convert them for it");
  const PixelRect tile = o.tile.empty() ? PixelRect{0, 0, o.width, o.height} : o.tile;
  Frame f;
  f.options = &o;
  f.vm = viewMatrices(camera, m_volume, o.width, o.height);
  f.toEye = normalToEye(f.vm);
  for (const IsoSurface &s : o.surfaces)
    f.isovalues.push_back(s.value);
  f.clip = o.clipping.latticeHalfSpaces(latticeToPatient(m_volume));
  std::optional<Capper> capper;
  if (Capper::wanted(m_volume.source.get(), o)) {
    capper.emplace(m_volume, o.clipping);
    f.capper = &*capper;
  }
  const std::size_t n = f.isovalues.size();

  RenderedImage img;
  img.width = tile.width;
  img.height = tile.height;
  img.rgba.assign(static_cast<std::size_t>(tile.width) * tile.height * 4, 0);
  img.distance.assign(static_cast<std::size_t>(tile.width) * tile.height,
                      std::numeric_limits<float>::quiet_NaN());
  std::vector<std::size_t> solved(n, 0);
  std::atomic<bool> stopped{false};
  const auto at = [&](int x, int y) { return static_cast<std::size_t>(y) * tile.width + x; };
  // Rows [y0, y1) at full resolution, or (`step` 4) the pixels of every fourth row and column,
  // each drawn over its 4×4 block: the quarter-resolution pass. Pixels the quarter pass drew
  // are not drawn again.
  const auto pass = [&](int y0, int y1, int step, bool skipQuarter) {
#pragma omp parallel
    {
      std::vector<std::size_t> mine(n, 0);
      std::vector<std::optional<SurfaceHit>> hits;
#pragma omp for schedule(dynamic, 1)
      for (int y = y0; y < y1; y += step) {
        if (stopped.load(std::memory_order_relaxed))
          continue;
        if (cancel != nullptr && cancel->cancelled()) {
          stopped.store(true, std::memory_order_relaxed);
          continue;
        }
        for (int x = 0; x < tile.width; x += step) {
          if (skipQuarter && x % 4 == 0 && y % 4 == 0)
            continue;
          float d = 0.0f;
          std::uint8_t px[4];
          shadePixel(f, tile.x + x, tile.y + y, hits, mine.data(), px, &d);
          if (step == 1) {
            std::copy(px, px + 4, img.rgba.data() + at(x, y) * 4);
            img.distance[at(x, y)] = d;
            continue;
          }
          for (int by = y; by < std::min(y + step, tile.height); ++by)
            for (int bx = x; bx < std::min(x + step, tile.width); ++bx) {
              std::copy(px, px + 4, img.rgba.data() + at(bx, by) * 4);
              img.distance[at(bx, by)] = d;
            }
        }
      }
#pragma omp critical
      for (std::size_t k = 0; k < n; ++k)
        solved[k] += mine[k];
    }
  };
  if (!o.onRefine) {
    pass(0, tile.height, 1, false);
  } else {
    // Progressive: the quarter-resolution image first, then bands of full-resolution rows,
    // each shown about every refineEveryMs. Every partial image holds every surface; the last
    // is the image drawn at once.
    using Clock = std::chrono::steady_clock;
    auto last = Clock::now();
    const auto show = [&](double refined) {
      RenderedImage partial = img;
      partial.refined = refined;
      partial.survivors = solved;
      last = Clock::now();
      return o.onRefine(std::move(partial));
    };
    const auto due = [&] {
      return std::chrono::duration<double, std::milli>(Clock::now() - last).count() >=
             o.refineEveryMs;
    };
    pass(0, tile.height, 4, false);
    if (!stopped.load() && due() && !show(1.0 / 16.0))
      stopped.store(true);
    constexpr int kBand = 16;
    for (int y0 = 0; y0 < tile.height && !stopped.load(); y0 += kBand) {
      // The quarter pass drew rows divisible by 4 at every fourth pixel: the band redraws the
      // rest of them.
      pass(y0, std::min(tile.height, y0 + kBand), 1, true);
      const double done = static_cast<double>(std::min(tile.height, y0 + kBand)) / tile.height;
      if (done < 1.0 && !stopped.load() && due() && !show(done))
        stopped.store(true);
    }
    if (stopped.load() && (cancel == nullptr || !cancel->cancelled())) {
      // Stopped for something newer: no pixels, and how far it came.
      RenderedImage none;
      none.refined = 0.0;
      none.survivors = solved;
      return none;
    }
  }
  if (stopped.load())
    return makeError("render: cancelled");
  img.survivors = solved;
  return img;
}

} // namespace btv
