#include "core/Convolve.h"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <string>

#if __has_include(<malloc.h>)
#include <malloc.h> // malloc_trim (glibc)
#endif

namespace btv {

namespace {

struct Tap {
  int dx;
  float w;
};
struct TapRow {
  int dy, dz;
  std::vector<Tap> taps;
};
// For each point type: the filter weights of that type, as (dz, dy) rows of dx taps.
// R_u[v] = Σ_taps w · Ã[v - d].
struct Stencil {
  std::vector<std::vector<TapRow>> rows; // [type]
  IVec3 dMin = IVec3::Constant(1 << 20), dMax = IVec3::Constant(-(1 << 20));
};

/// Taps whose weight is below this fraction of the filter's largest are the fits' zeros in
/// floating point: in the prefit library they lie below 1e-15 (their sum per point type below
/// 1e-16), the smallest significant weights above 1e-7, so the bound sits in the gap.
constexpr float kNegligibleTap = 1e-10f;

/// Output slices convolved from one padded copy of the slices they read.
constexpr int kSlab = 32;

/// With `dropNegligible`, taps below kNegligibleTap of the largest weight are left out.
Stencil buildStencil(const BTVolume &filter, bool dropNegligible = false) {
  float largest = 0.0f;
  if (dropNegligible)
    for (std::size_t i = 0; i < filter.weightCount(); ++i)
      largest = std::max(largest, std::abs(filter.weight(i)));
  const float negligible = kNegligibleTap * largest;
  const Partition &part = filter.partition();
  const int types = part.pointTypeCount();
  const IVec3 o = filter.latticeOffset();
  const IVec3 m = filter.dims();
  Stencil st;
  st.rows.resize(types);
  for (int u = 0; u < types; ++u) {
    const IVec3 r = part.pointType(u);
    // Filter point of type u for offset d: 6(d - o) + r, inside [0, 6m].
    for (int dz = o[2]; dz <= o[2] + m[2]; ++dz)
      for (int dy = o[1]; dy <= o[1] + m[1]; ++dy) {
        TapRow row{dy, dz, {}};
        for (int dx = o[0]; dx <= o[0] + m[0]; ++dx) {
          const IVec3 d(dx, dy, dz);
          const std::int64_t s = filter.slotOfPoint(6 * (d - o) + r);
          if (s < 0)
            continue;
          const float w = filter.weight(static_cast<std::size_t>(s));
          if (w == 0.0f || std::abs(w) < negligible)
            continue;
          row.taps.push_back({dx, w});
          st.dMin = st.dMin.cwiseMin(d);
          st.dMax = st.dMax.cwiseMax(d);
        }
        if (!row.taps.empty())
          st.rows[u].push_back(std::move(row));
      }
  }
  if ((st.dMin.array() > st.dMax.array()).any()) { // all-zero filter
    st.dMin.setZero();
    st.dMax.setZero();
  }
  return st;
}

// acc[x] += w * in[x] over a row; cloned for AVX2 where the CPU has it. Not under
// ThreadSanitizer: the clone's resolver runs while the program is being loaded, before the
// sanitizer's runtime, and its instrumentation crashes there.
#if defined(BTV_TSAN)
#define BTV_CLONE_AVX2
#else
#define BTV_CLONE_AVX2 __attribute__((target_clones("avx2", "default")))
#endif
BTV_CLONE_AVX2 void axpyRow(float *__restrict acc, const float *__restrict in, float w, int n) {
  for (int x = 0; x < n; ++x)
    acc[x] += w * in[x];
}

// Four taps of one row at once: acc[x] += w0·a[x], then w1·b[x], … in that order, so the sums are
// those of four axpyRow calls bit for bit, but the accumulator is loaded and stored once instead
// of four times (the convolution is bound by those loads and stores, not by the arithmetic).
BTV_CLONE_AVX2 void axpyRow4(float *__restrict acc, const float *__restrict a,
                             const float *__restrict b, const float *__restrict c,
                             const float *__restrict d, float wa, float wb, float wc, float wd,
                             int n) {
  for (int x = 0; x < n; ++x) {
    float s = acc[x];
    s += wa * a[x];
    s += wb * b[x];
    s += wc * c[x];
    s += wd * d[x];
    acc[x] = s;
  }
}

/// out[x] = Σ_t w[t] · base[offset[t] + x] for x in [0, n), the taps summed in their order
/// from zero, 32 points at a time in registers (the products and the order of their sums are
/// accumulateRow's, so the result is the same bit for bit).
BTV_CLONE_AVX2 void stencilRow(float *__restrict out, const float *__restrict base,
                               const std::ptrdiff_t *__restrict offset, const float *__restrict w,
                               int taps, int n) {
  using v8 = float __attribute__((vector_size(32)));
  int x = 0;
  for (; x + 32 <= n; x += 32) {
    v8 s0{}, s1{}, s2{}, s3{};
    for (int t = 0; t < taps; ++t) {
      const float *in = base + offset[t] + x;
      v8 a, b, c, d;
      std::memcpy(&a, in, sizeof a);
      std::memcpy(&b, in + 8, sizeof b);
      std::memcpy(&c, in + 16, sizeof c);
      std::memcpy(&d, in + 24, sizeof d);
      const v8 wt = v8{} + w[t];
      s0 += wt * a;
      s1 += wt * b;
      s2 += wt * c;
      s3 += wt * d;
    }
    std::memcpy(out + x, &s0, sizeof s0);
    std::memcpy(out + x + 8, &s1, sizeof s1);
    std::memcpy(out + x + 16, &s2, sizeof s2);
    std::memcpy(out + x + 24, &s3, sizeof s3);
  }
  for (; x + 8 <= n; x += 8) {
    v8 s{};
    for (int t = 0; t < taps; ++t) {
      v8 a;
      std::memcpy(&a, base + offset[t] + x, sizeof a);
      s += (v8{} + w[t]) * a;
    }
    std::memcpy(out + x, &s, sizeof s);
  }
  for (; x < n; ++x) {
    float s = 0.0f;
    for (int t = 0; t < taps; ++t)
      s += w[t] * base[offset[t] + x];
    out[x] = s;
  }
}

/// One point type's stencil flattened in the order accumulateRow sums it: the input offset of
/// each tap relative to the output's own position in the padded scan, and its weight.
struct FlatStencil {
  std::vector<std::ptrdiff_t> offset;
  std::vector<float> weight;
};

std::vector<FlatStencil> flatten(const Stencil &st, const IVec3 &pn) {
  std::vector<FlatStencil> out(st.rows.size());
  for (std::size_t u = 0; u < st.rows.size(); ++u)
    for (const TapRow &row : st.rows[u])
      for (const Tap &t : row.taps) {
        out[u].offset.push_back(
            -((static_cast<std::ptrdiff_t>(row.dz) * pn[1] + row.dy) * pn[0] + t.dx));
        out[u].weight.push_back(t.w);
      }
  return out;
}

/// acc += Σ taps of one row, in tap order.
void accumulateRow(float *acc, const float *in, const std::vector<Tap> &taps, int lo, int n) {
  std::size_t t = 0;
  for (; t + 4 <= taps.size(); t += 4)
    axpyRow4(acc, in + (-taps[t].dx - lo), in + (-taps[t + 1].dx - lo), in + (-taps[t + 2].dx - lo),
             in + (-taps[t + 3].dx - lo), taps[t].w, taps[t + 1].w, taps[t + 2].w, taps[t + 3].w,
             n);
  for (; t < taps.size(); ++t)
    axpyRow(acc, in + (-taps[t].dx - lo), taps[t].w, n);
}

} // namespace

Status copyBricks(const BTVolume &from, BTVolume &to, const std::vector<std::uint8_t> &bricks,
                  int brickSize) {
  const int B = brickSize;
  if (from.dims() != to.dims() || from.partitionKind() != to.partitionKind() ||
      from.precision() != to.precision())
    return makeError("copy bricks: the volumes differ in size, partition or precision");
  if (B < 1)
    return makeError("copy bricks: brick size " + std::to_string(B) + " is not positive");
  const IVec3 brickDims = brickGrid(from.dims(), B);
  if (bricks.size() != static_cast<std::size_t>(brickDims.prod()))
    return makeError("copy bricks: the selection does not match the volume's bricks");
  const IVec3 sd = from.storageDims();
  const auto types = static_cast<std::size_t>(from.partition().pointTypeCount());
  const bool half = from.precision() == Precision::Float16;
#pragma omp parallel
  {
    std::vector<std::pair<int, int>> segments;
#pragma omp for schedule(dynamic, 16)
    for (int row = 0; row < sd[1] * sd[2]; ++row) {
      const int y = row % sd[1], z = row / sd[1];
      brickRowSegments(bricks, brickDims, B, sd[0], y, z, segments);
      const std::size_t base = from.slot(IVec3(0, y, z), 0);
      for (const auto &[x0, x1] : segments) {
        const std::size_t a = base + static_cast<std::size_t>(x0) * types,
                          n = static_cast<std::size_t>(x1 - x0) * types;
        if (half)
          std::copy_n(from.weights16().data() + a, n, to.weights16().data() + a);
        else
          std::copy_n(from.weights32().data() + a, n, to.weights32().data() + a);
      }
    }
  }
  return Ok{};
}

BrickRanges convolutionBounds(const ScalarVolume &scan, const BTVolume &filter, int brickSize,
                              const Padding &padding) {
  const Stencil st = buildStencil(filter);
  const int types = filter.partition().pointTypeCount();
  // The fitted filters have a small core of significant weights and a tail of tiny ones (fit
  // noise) out to the fit's domain. The core is bounded with the samples it reaches, exactly;
  // the tail by its absolute sum times the largest sample magnitude of the wider box.
  float peak = 0.0f;
  for (const auto &rows : st.rows)
    for (const TapRow &row : rows)
      for (const Tap &t : row.taps)
        peak = std::max(peak, std::abs(t.w));
  const float significant = 1e-3f * peak;
  IVec3 cMin = IVec3::Constant(1 << 20), cMax = IVec3::Constant(-(1 << 20));
  std::vector<double> pos(static_cast<std::size_t>(types), 0.0),
      neg(static_cast<std::size_t>(types), 0.0), tail(static_cast<std::size_t>(types), 0.0);
  for (int u = 0; u < types; ++u)
    for (const TapRow &row : st.rows[static_cast<std::size_t>(u)])
      for (const Tap &t : row.taps) {
        const auto k = static_cast<std::size_t>(u);
        if (std::abs(t.w) < significant) {
          tail[k] += std::abs(static_cast<double>(t.w));
          continue;
        }
        (t.w > 0.0f ? pos : neg)[k] += std::abs(static_cast<double>(t.w));
        const IVec3 d(t.dx, row.dy, row.dz);
        cMin = cMin.cwiseMin(d);
        cMax = cMax.cwiseMax(d);
      }
  if ((cMin.array() > cMax.array()).any()) {
    cMin.setZero();
    cMax.setZero();
  }

  const IVec3 n = scan.dims;
  const IVec3 nv = n - IVec3::Ones(); // the result's voxels
  const int B = brickSize;
  BrickRanges r;
  r.brickSize = B;
  r.brickDims = brickGrid(nv, B);
  // Sample blocks of B³: their largest magnitude, for the tail.
  IVec3 blocks;
  for (int c = 0; c < 3; ++c)
    blocks[c] = (n[c] + B - 1) / B;
  const std::size_t blockCount = static_cast<std::size_t>(blocks.prod());
  std::vector<float> bmag(blockCount);
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < static_cast<std::int64_t>(blockCount); ++k) {
    const IVec3 b(static_cast<int>(k % blocks[0]), static_cast<int>((k / blocks[0]) % blocks[1]),
                  static_cast<int>(k / (static_cast<std::int64_t>(blocks[0]) * blocks[1])));
    float m = 0.0f;
    for (int z = b[2] * B; z < std::min(n[2], b[2] * B + B); ++z)
      for (int y = b[1] * B; y < std::min(n[1], b[1] * B + B); ++y)
        for (int x = b[0] * B; x < std::min(n[0], b[0] * B + B); ++x)
          m = std::max(m, std::abs(scan.at(x, y, z)));
    bmag[static_cast<std::size_t>(k)] = m;
  }
  const float pad = padding.mode == PadMode::Zero       ? 0.0f
                    : padding.mode == PadMode::Constant ? padding.value
                                                        : 0.0f;
  // Per axis, for each brick: the samples its storage voxels v (with the +1 neighbours it
  // shares) read, v - d, clamped to the scan (edge padding repeats the border ones), and
  // whether the window reached beyond it; for the core's offsets d, and in blocks for the whole
  // support's.
  std::array<AxisWindows, 3> core, wide;
  std::array<std::vector<std::uint8_t>, 3> coreOut, wideOut;
  for (int c = 0; c < 3; ++c) {
    const auto count = static_cast<std::size_t>(r.brickDims[c]);
    core[c].resize(count);
    wide[c].resize(count);
    coreOut[c].resize(count);
    wideOut[c].resize(count);
    for (std::size_t b = 0; b < count; ++b) {
      const int v0 = static_cast<int>(b) * B, v1 = std::min(v0 + B, nv[c]);
      const int a = v0 - cMax[c], e = v1 - cMin[c];
      core[c][b] = {std::clamp(a, 0, n[c] - 1), std::clamp(e, 0, n[c] - 1)};
      coreOut[c][b] = a < 0 || e > n[c] - 1;
      const int wa = v0 - st.dMax[c], we = v1 - st.dMin[c];
      wide[c][b] = {std::clamp(wa, 0, n[c] - 1) / B, std::clamp(we, 0, n[c] - 1) / B};
      wideOut[c][b] = wa < 0 || we > n[c] - 1;
    }
  }
  // Core: the exact range of the samples each brick reaches. Tail: the largest magnitude over
  // the whole support (blocks: a superset, which is safe).
  std::vector<float> coreLo, coreHi, tailMag;
  boxMinMax(scan.data.data(), n, core, &coreLo, coreHi);
  boxMinMax(bmag.data(), blocks, wide, nullptr, tailMag);
  // Point types whose sums agree to 1e-9 of the largest bound alike: one box of their sums
  // each, taken at its corners, so the bound is the per-type one or wider by that much. The
  // face-centred partition's 111 types fall into a few groups by the filter's symmetry.
  struct TypeGroup {
    double pLo, pHi, nLo, nHi, t;
  };
  std::vector<TypeGroup> groups;
  {
    double scale = 0.0;
    for (int u = 0; u < types; ++u)
      scale = std::max({scale, pos[static_cast<std::size_t>(u)], neg[static_cast<std::size_t>(u)]});
    const double tol = 1e-9 * scale;
    for (int u = 0; u < types; ++u) {
      const auto q = static_cast<std::size_t>(u);
      auto g = std::find_if(groups.begin(), groups.end(), [&](const TypeGroup &h) {
        return pos[q] >= h.pLo - tol && pos[q] <= h.pHi + tol && neg[q] >= h.nLo - tol &&
               neg[q] <= h.nHi + tol;
      });
      if (g == groups.end()) {
        groups.push_back({pos[q], pos[q], neg[q], neg[q], tail[q]});
        continue;
      }
      g->pLo = std::min(g->pLo, pos[q]);
      g->pHi = std::max(g->pHi, pos[q]);
      g->nLo = std::min(g->nLo, neg[q]);
      g->nHi = std::max(g->nHi, neg[q]);
      g->t = std::max(g->t, tail[q]);
    }
  }
  const std::size_t count = static_cast<std::size_t>(r.brickDims.prod());
  r.lo.resize(count);
  r.hi.resize(count);
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < static_cast<std::int64_t>(count); ++k) {
    const IVec3 b(
        static_cast<int>(k % r.brickDims[0]),
        static_cast<int>((k / r.brickDims[0]) % r.brickDims[1]),
        static_cast<int>(k / (static_cast<std::int64_t>(r.brickDims[0]) * r.brickDims[1])));
    const auto at = static_cast<std::size_t>(k);
    float lo = coreLo[at], hi = coreHi[at], mag = tailMag[at];
    if (padding.mode != PadMode::Edge) {
      if (coreOut[0][b[0]] || coreOut[1][b[1]] || coreOut[2][b[2]]) {
        lo = std::min(lo, pad);
        hi = std::max(hi, pad);
      }
      if (wideOut[0][b[0]] || wideOut[1][b[1]] || wideOut[2][b[2]])
        mag = std::max(mag, std::abs(pad));
    }
    double wlo = std::numeric_limits<double>::infinity(), whi = -wlo;
    for (const TypeGroup &g : groups) {
      // The extremes of P·lo − N·hi − T·mag and P·hi − N·lo + T·mag over the group's box.
      const double t = g.t * mag;
      wlo =
          std::min(wlo, (lo >= 0.0f ? g.pLo : g.pHi) * lo - (hi >= 0.0f ? g.nHi : g.nLo) * hi - t);
      whi =
          std::max(whi, (hi >= 0.0f ? g.pHi : g.pLo) * hi - (lo >= 0.0f ? g.nLo : g.nHi) * lo + t);
    }
    // fp16 storage rounds to 11 significant bits, and fp32 sums round too.
    const double slack = std::max(std::abs(wlo), std::abs(whi)) / 1024.0 + 1e-6;
    r.lo[static_cast<std::size_t>(k)] = static_cast<float>(wlo - slack);
    r.hi[static_cast<std::size_t>(k)] = static_cast<float>(whi + slack);
  }
  r.volumeLo = *std::min_element(r.lo.begin(), r.lo.end());
  r.volumeHi = *std::max_element(r.hi.begin(), r.hi.end());
  return r;
}

float paddedSample(const ScalarVolume &scan, const IVec3 &i, const Padding &padding) {
  const IVec3 &n = scan.dims;
  if ((i.array() >= 0).all() && (i.array() < n.array()).all())
    return scan.at(i[0], i[1], i[2]);
  switch (padding.mode) {
  case PadMode::Zero:
    return 0.0f;
  case PadMode::Constant:
    return padding.value;
  case PadMode::Edge:
    break;
  }
  return scan.at(std::clamp(i[0], 0, n[0] - 1), std::clamp(i[1], 0, n[1] - 1),
                 std::clamp(i[2], 0, n[2] - 1));
}

std::uint64_t residentMemoryBytes() {
  std::ifstream in("/proc/self/statm");
  std::uint64_t size = 0, resident = 0;
  const long pageSize = sysconf(_SC_PAGESIZE);
  if (!(in >> size >> resident) || pageSize <= 0)
    return 0;
  return resident * static_cast<std::uint64_t>(pageSize);
}

std::uint64_t availableMemoryBytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit)
    if (key == "MemAvailable:")
      return kb * 1024ull;
  const long pages = sysconf(_SC_AVPHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGESIZE);
  return pages > 0 && pageSize > 0 ? static_cast<std::uint64_t>(pages) * pageSize : 0;
}

std::uint64_t convolutionBufferBytes(const IVec3 &scanDims, const BTVolume &filter) {
  const std::uint64_t types = filter.partition().pointTypeCount();
  const IVec3 pad = filter.dims() + IVec3::Constant(2);
  // The padded copy of one slab's slices (convolve).
  const std::uint64_t padded =
      static_cast<std::uint64_t>(scanDims[0] + 2 * pad[0]) * (scanDims[1] + 2 * pad[1]) *
      static_cast<std::uint64_t>(std::min(kSlab + 2 * pad[2], scanDims[2] + 2 * pad[2]));
  const std::uint64_t workers = static_cast<std::uint64_t>(omp_get_max_threads()) * types *
                                static_cast<std::uint64_t>(scanDims[0]) * sizeof(float);
  return padded * sizeof(float) + workers;
}

std::uint64_t estimateConvolutionBytes(const IVec3 &scanDims, const BTVolume &filter,
                                       Precision precision) {
  const std::uint64_t types = filter.partition().pointTypeCount();
  const std::uint64_t slots =
      static_cast<std::uint64_t>(scanDims[0]) * scanDims[1] * scanDims[2] * types;
  return slots * (precision == Precision::Float16 ? 2 : 4) +
         convolutionBufferBytes(scanDims, filter);
}

Result<BTVolume> convolve(const ScalarVolume &scan, const BTVolume &filter,
                          const ConvolveOptions &options, const ProgressSink &progress) {
  const IVec3 n = scan.dims;
  const std::string name = scan.source.empty() ? std::string("scan") : scan.source;
  if ((n.array() < 2).any()) {
    std::ostringstream msg;
    msg << "convolve " << name << ": needs at least 2 samples along each axis, the scan has "
        << n[0] << "x" << n[1] << "x" << n[2];
    return makeError(msg.str());
  }
  if (scan.data.size() != scan.sampleCount())
    return makeError("convolve " + name + ": sample count does not match the dims");

  const int B = options.brickSize;
  if (options.bricks && B < 1)
    return makeError("convolve " + name + ": brick size " + std::to_string(B) + " is not positive");
  const IVec3 brickDims = options.bricks ? brickGrid(n - IVec3::Ones(), B) : IVec3::Ones();
  if (options.bricks && options.bricks->size() != static_cast<std::size_t>(brickDims.prod()))
    return makeError("convolve " + name + ": the brick selection does not match the scan's " +
                     std::to_string(brickDims.prod()) + " bricks of " + std::to_string(B) + "³");
  // On demand, only the selected bricks' pages of the weights are written.
  const std::uint64_t need =
      options.bricks ? touchedWeightBytes(*options.bricks, brickDims, B, n,
                                          filter.partition().pointTypeCount(),
                                          options.precision == Precision::Float16 ? 2 : 4) +
                           convolutionBufferBytes(n, filter)
                     : estimateConvolutionBytes(n, filter, options.precision);
  const std::uint64_t limit = options.memoryLimit ? options.memoryLimit : availableMemoryBytes();
  if (limit != 0 && need > limit) {
    std::ostringstream msg;
    msg << "convolve " << name << ": needs about " << (need >> 20) << " MiB but only "
        << (limit >> 20) << " MiB are available; use --fp16, a coarser partition, or crop the scan";
    return makeError(msg.str());
  }

  const Stencil st = buildStencil(filter, options.dropNegligibleTaps);
  const Partition &part = filter.partition();
  const int types = part.pointTypeCount();

  // Padded input: Ã[v - d] for v ∈ [0, n-1], d ∈ [dMin, dMax]. Output slice z reads the padded
  // slices [z, z + span]; the output is computed in slabs of kSlab slices, each from a padded
  // copy of just the slices it reads, so the copy takes a few dozen slices, not the whole scan.
  const IVec3 lo = -st.dMax;                      // lowest index reached
  const IVec3 hi = (n - IVec3::Ones()) - st.dMin; // highest index reached
  const IVec3 pn = hi - lo + IVec3::Ones();
  const int span = st.dMax[2] - st.dMin[2];
  const std::size_t slicePoints = static_cast<std::size_t>(pn[0]) * pn[1];
  // Every sample of a slab is written before it is read: fresh pages, not zeroed first.
  std::vector<float, ZeroedAllocator<float>> padded(
      slicePoints * static_cast<std::size_t>(std::min(kSlab + span, pn[2])));

  BTVolume out(part.kind(), n - IVec3::Ones(), IVec3::Zero(), filter.continuity(),
               options.precision);
  out.placement = scan.placement;
  if (options.prefill)
    if (Status s = options.prefill(out); !s)
      return s.error();

  const std::vector<FlatStencil> flat = flatten(st, pn);
  const bool blocked = options.kernel == ConvolveKernel::Blocked;
  const int rowCount = n[1] * n[2];
  std::atomic<int> done{0};
  std::atomic<bool> cancelled{false};
  std::mutex progressMutex;
  const int nx = n[0];
  if (options.skip && (!options.bricks || options.skip->size() != options.bricks->size()))
    return makeError("convolve " + name + ": the bricks held do not match the selection");
  // The runs of storage row (y, z) to compute and write: the selected bricks' (each with its +1
  // layer), less those of the bricks the result holds already.
  const auto rowSegments = [&](int y, int z, std::vector<std::pair<int, int>> &out,
                               std::vector<std::pair<int, int>> &scratch) {
    brickRowSegments(*options.bricks, brickDims, B, nx, y, z, out);
    if (!options.skip)
      return;
    brickRowSegments(*options.skip, brickDims, B, nx, y, z, scratch);
    subtractSegments(out, scratch);
  };
  // On demand: the storage slices some selected brick writes (a brick of layer k writes the
  // slices [kB, kB + B]); the slabs without any are neither padded nor visited.
  std::vector<std::uint8_t> sliceWritten;
  if (options.bricks) {
    sliceWritten.assign(static_cast<std::size_t>(n[2]), 0);
    const std::size_t layer = static_cast<std::size_t>(brickDims[0]) * brickDims[1];
    for (int k = 0; k < brickDims[2]; ++k) {
      const auto *first = options.bricks->data() + static_cast<std::size_t>(k) * layer;
      if (std::any_of(first, first + layer, [](std::uint8_t b) { return b != 0; }))
        for (int z = k * B; z <= std::min(n[2] - 1, k * B + B); ++z)
          sliceWritten[static_cast<std::size_t>(z)] = 1;
    }
  }
  const int slabCount = (n[2] + kSlab - 1) / kSlab;
  int doneFrom = options.fromTheEnd ? n[2] : 0, doneTo = doneFrom; // storage slices converted
  for (int slab = 0; slab < slabCount && !cancelled.load(); ++slab) {
    const int z0 = (options.fromTheEnd ? slabCount - 1 - slab : slab) * kSlab;
    const int z1 = std::min(n[2], z0 + kSlab);
    if (!sliceWritten.empty() && std::none_of(sliceWritten.begin() + z0, sliceWritten.begin() + z1,
                                              [](std::uint8_t w) { return w != 0; })) {
      // No selected brick here: nothing to read or write (its rows count as done).
      const int d = done.fetch_add((z1 - z0) * n[1], std::memory_order_relaxed) + (z1 - z0) * n[1];
      if (progress.cancelled())
        cancelled.store(true, std::memory_order_relaxed);
      if (progress.onProgress)
        progress.report(static_cast<double>(d) / rowCount);
      doneFrom = std::min(doneFrom, z0);
      doneTo = std::max(doneTo, z1);
      if (options.onSlab && !cancelled.load())
        options.onSlab(out, doneFrom, doneTo);
      continue;
    }
    // The padded slices [z0, z1 + span) this slab reads.
    const int slices = std::min(z1 + span, pn[2]) - z0;
#pragma omp parallel for collapse(2) schedule(static)
    for (int s = 0; s < slices; ++s)
      for (int y = 0; y < pn[1]; ++y) {
        float *row = padded.data() + static_cast<std::size_t>(s) * slicePoints +
                     static_cast<std::size_t>(y) * pn[0];
        for (int x = 0; x < pn[0]; ++x)
          row[x] = paddedSample(scan, IVec3(x, y, z0 + s) + lo, options.padding);
      }
#pragma omp parallel
    {
      std::vector<float> acc(static_cast<std::size_t>(types) * nx);
      std::vector<std::pair<int, int>> segments, held;
#pragma omp for schedule(dynamic, 4)
      for (int row = z0 * n[1]; row < z1 * n[1]; ++row) {
        if (cancelled.load(std::memory_order_relaxed))
          continue;
        const int y = row % n[1];
        const int z = row / n[1];
        // The runs [x0, x1) of storage voxels this row needs: all of it, or (on demand) those of
        // the selected bricks, each with its +1 layer.
        segments.clear();
        if (!options.bricks) {
          segments.emplace_back(0, nx);
        } else {
          rowSegments(y, z, segments, held);
        }
        const std::size_t base = out.slot(IVec3(0, y, z), 0);
        // Writes the run [x0, x1) from the accumulators, which hold the points from `from` on.
        const auto write = [&](int x0, int x1, int from) {
          const int len = x1 - x0;
          const float *a = acc.data() + (x0 - from);
          if (options.precision == Precision::Float32) {
            float *dst = out.weights32().data() + base + static_cast<std::size_t>(x0) * types;
            for (int x = 0; x < len; ++x)
              for (int u = 0; u < types; ++u)
                dst[static_cast<std::size_t>(x) * types + u] =
                    a[static_cast<std::size_t>(u) * nx + x];
          } else {
            std::uint16_t *dst =
                out.weights16().data() + base + static_cast<std::size_t>(x0) * types;
            for (int x = 0; x < len; ++x)
              for (int u = 0; u < types; ++u)
                dst[static_cast<std::size_t>(x) * types + u] =
                    floatToHalf(a[static_cast<std::size_t>(u) * nx + x]);
          }
        };
        if (blocked) {
          // Runs closer than kBridge points are computed as one range, gap included, so that the
          // kernel runs whole blocks of 32 even over the runs of 3 that bricks of 2³ give; only
          // the runs are written (the gaps' bricks stay unconverted, their memory untouched).
          constexpr int kBridge = 32;
          for (std::size_t i = 0; i < segments.size();) {
            std::size_t j = i + 1;
            while (j < segments.size() && segments[j].first - segments[j - 1].second < kBridge)
              ++j;
            const int c0 = segments[i].first, c1 = segments[j - 1].second;
            // The output's own position in the padded scan, at c0.
            const float *origin = padded.data() +
                                  (static_cast<std::size_t>(z - lo[2] - z0) * pn[1] +
                                   static_cast<std::size_t>(y - lo[1])) *
                                      pn[0] +
                                  static_cast<std::size_t>(c0 - lo[0]);
            for (int u = 0; u < types; ++u) {
              const FlatStencil &f = flat[static_cast<std::size_t>(u)];
              stencilRow(acc.data() + static_cast<std::size_t>(u) * nx, origin, f.offset.data(),
                         f.weight.data(), static_cast<int>(f.weight.size()), c1 - c0);
            }
            for (; i < j; ++i)
              write(segments[i].first, segments[i].second, c0);
          }
        } else {
          for (const auto &[x0, x1] : segments) {
            std::fill(acc.begin(), acc.end(), 0.0f);
            for (int u = 0; u < types; ++u) {
              float *a = acc.data() + static_cast<std::size_t>(u) * nx;
              for (const TapRow &tr : st.rows[u]) {
                const int py = y - tr.dy - lo[1];
                const int pz = z - tr.dz - lo[2] - z0;
                const float *in =
                    padded.data() + (static_cast<std::size_t>(pz) * pn[1] + py) * pn[0] + x0;
                accumulateRow(a, in, tr.taps, lo[0], x1 - x0);
              }
            }
            write(x0, x1, x0);
          }
        }
        const int d = done.fetch_add(1, std::memory_order_relaxed) + 1;
        if (progress.cancelled())
          cancelled.store(true, std::memory_order_relaxed);
        if (progress.onProgress && (d % 64 == 0 || d == rowCount)) {
          std::lock_guard lock(progressMutex);
          progress.report(static_cast<double>(d) / rowCount);
        }
      }
    }
    doneFrom = std::min(doneFrom, z0);
    doneTo = std::max(doneTo, z1);
    if (options.onSlab && !cancelled.load())
      options.onSlab(out, doneFrom, doneTo);
  }
  if (cancelled.load())
    return makeError("convolve " + name + ": cancelled");

  // Slots whose point lies outside the closed domain are unused; keep them at zero. Only the
  // storage voxels on the far faces (index == dims) have such slots, and only those the slabs
  // wrote are cleared, found from the brick selection rather than by reading the weights: a read
  // of an on-demand volume's untouched page makes some systems hand it out as well (a page per
  // storage row on the x face alone).
  const IVec3 &nd = out.dims();
  std::vector<std::pair<int, int>> written, held;
  for (int z = 0; z <= nd[2]; ++z)
    for (int y = 0; y <= nd[1]; ++y) {
      const bool farRow = y == nd[1] || z == nd[2];
      if (options.bricks)
        rowSegments(y, z, written, held);
      else
        written.assign(1, {0, nx});
      for (const auto &[x0, x1] : written)
        for (int x = farRow ? x0 : std::max(x0, nd[0]); x < x1; ++x)
          for (int t = 0; t < types; ++t) {
            const std::size_t s = out.slot(IVec3(x, y, z), t);
            if (!out.slotInDomain(s))
              out.setWeight(s, 0.0f);
          }
    }
  return out;
}

std::vector<std::uint8_t> bricksFor(const BrickRanges &bound, const std::vector<float> &isovalues) {
  std::vector<std::uint8_t> need(bound.count(), 0);
  for (std::size_t i = 0; i < bound.count(); ++i)
    for (float iso : isovalues)
      if (bound.lo[i] <= iso && iso <= bound.hi[i]) {
        need[i] = 1;
        break;
      }
  return need;
}

void returnFreedMemory() {
#if __has_include(<malloc.h>) && defined(__GLIBC__)
  malloc_trim(0);
#endif
}

} // namespace btv
