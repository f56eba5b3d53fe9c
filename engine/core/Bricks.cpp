#include "core/Bricks.h"

#include <algorithm>
#include <cassert>
#include <limits>

namespace btv {

BrickRanges brickRanges(const BTVolume &v, int brickSize) {
  assert(brickSize >= 1 && brickSize <= 64 && (brickSize & (brickSize - 1)) == 0);
  BrickRanges r;
  r.brickSize = brickSize;
  const IVec3 n = v.dims();
  r.brickDims = brickGrid(n, brickSize);
  const std::size_t count = static_cast<std::size_t>(r.brickDims.prod());
  r.lo.assign(count, std::numeric_limits<float>::infinity());
  r.hi.assign(count, -std::numeric_limits<float>::infinity());
  const Partition &p = v.partition();
  const int types = p.pointTypeCount();
  // A slot (storage voxel s, type t) holds the point 6s + pointType(t); it is in the domain when
  // that point lies in [0, 6N]. Only the last storage layer on each axis can fall outside.
  std::vector<IVec3> typePoint(static_cast<std::size_t>(types));
  for (int t = 0; t < types; ++t)
    typePoint[static_cast<std::size_t>(t)] = p.pointType(t);
  const bool half = v.precision() == Precision::Float16;
  const auto &w32 = v.weights32();
  const auto &w16 = v.weights16();
  const std::int64_t bricks = static_cast<std::int64_t>(count);
#pragma omp parallel for schedule(dynamic, 16)
  for (std::int64_t bi = 0; bi < bricks; ++bi) {
    const IVec3 b(
        static_cast<int>(bi % r.brickDims[0]),
        static_cast<int>((bi / r.brickDims[0]) % r.brickDims[1]),
        static_cast<int>(bi / (static_cast<std::int64_t>(r.brickDims[0]) * r.brickDims[1])));
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    IVec3 s0, s1;
    for (int c = 0; c < 3; ++c) {
      s0[c] = b[c] * brickSize;
      s1[c] = std::min(s0[c] + brickSize, n[c]); // inclusive: the +1 neighbours' shared points
    }
    for (int z = s0[2]; z <= s1[2]; ++z)
      for (int y = s0[1]; y <= s1[1]; ++y)
        for (int x = s0[0]; x <= s1[0]; ++x) {
          const IVec3 s(x, y, z);
          const std::size_t base = v.slot(s, 0);
          for (int t = 0; t < types; ++t) {
            const IVec3 &pt = typePoint[static_cast<std::size_t>(t)];
            if ((s[0] == n[0] && pt[0] > 0) || (s[1] == n[1] && pt[1] > 0) ||
                (s[2] == n[2] && pt[2] > 0))
              continue;
            const std::size_t k = base + static_cast<std::size_t>(t);
            const float w = half ? halfToFloat(w16[k]) : w32[k];
            lo = std::min(lo, w);
            hi = std::max(hi, w);
          }
        }
    r.lo[static_cast<std::size_t>(bi)] = lo;
    r.hi[static_cast<std::size_t>(bi)] = hi;
  }
  if (count > 0) {
    r.volumeLo = *std::min_element(r.lo.begin(), r.lo.end());
    r.volumeHi = *std::max_element(r.hi.begin(), r.hi.end());
  }
  return r;
}

float defaultBackground(const BTVolume &v, const BrickRanges &ranges) {
  const auto m = v.metadata.find("modality");
  const bool ct = (m != v.metadata.end() && m->second == "CT") || ranges.volumeLo < -500.0f;
  return ct ? -1000.0f : 0.0f;
}

BTVolume::Pruning pruneBackground(const BrickRanges &r, float background, float epsilon) {
  BTVolume::Pruning p;
  p.background = background;
  p.epsilon = epsilon;
  p.brickSize = r.brickSize;
  p.brickDims = r.brickDims;
  p.keep.resize(r.count());
  for (std::size_t i = 0; i < r.count(); ++i)
    p.keep[i] = r.hi[i] > background + epsilon ? 1 : 0;
  return p;
}

void brickRowSegments(const std::vector<std::uint8_t> &bricks, const IVec3 &brickDims, int B,
                      int nx, int y, int z, std::vector<std::pair<int, int>> &segments) {
  segments.clear();
  for (int bz : {z / B, (z % B == 0 && z > 0) ? z / B - 1 : -1})
    for (int by : {y / B, (y % B == 0 && y > 0) ? y / B - 1 : -1}) {
      if (bz < 0 || by < 0 || bz >= brickDims[2] || by >= brickDims[1])
        continue;
      const std::size_t first = (static_cast<std::size_t>(bz) * brickDims[1] + by) * brickDims[0];
      for (int bx = 0; bx < brickDims[0]; ++bx)
        if (bricks[first + static_cast<std::size_t>(bx)] != 0)
          segments.emplace_back(bx * B, std::min(bx * B + B + 1, nx));
    }
  // Neighbouring bricks, and the two brick rows that share a storage row, overlap: merge.
  std::sort(segments.begin(), segments.end());
  std::size_t m = 0;
  for (std::size_t i = 1; i < segments.size(); ++i)
    if (segments[i].first <= segments[m].second)
      segments[m].second = std::max(segments[m].second, segments[i].second);
    else
      segments[++m] = segments[i];
  if (!segments.empty())
    segments.resize(m + 1);
}

} // namespace btv
