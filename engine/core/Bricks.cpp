#include "core/Bricks.h"

#include <algorithm>
#include <cassert>
#include <cstring>
#include <limits>

#include <unistd.h>

namespace btv {

namespace {

/// The range of the in-domain weights voxel brick `bi` reads (its storage voxels and the +1
/// neighbours' shared points).
std::pair<float, float> rangeOf(const BTVolume &v, int brickSize, const IVec3 &brickDims,
                                std::size_t bi, const std::vector<IVec3> &typePoint,
                                const float *halfTable) {
  const IVec3 n = v.dims();
  const int types = static_cast<int>(typePoint.size());
  const bool half = v.precision() == Precision::Float16;
  const auto &w32 = v.weights32();
  const auto &w16 = v.weights16();
  const IVec3 b(static_cast<int>(bi % static_cast<std::size_t>(brickDims[0])),
                static_cast<int>((bi / static_cast<std::size_t>(brickDims[0])) %
                                 static_cast<std::size_t>(brickDims[1])),
                static_cast<int>(bi / (static_cast<std::size_t>(brickDims[0]) * brickDims[1])));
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
          const float w = half ? halfTable[w16[k]] : w32[k];
          lo = std::min(lo, w);
          hi = std::max(hi, w);
        }
      }
  return {lo, hi};
}

std::vector<IVec3> typePoints(const Partition &p) {
  std::vector<IVec3> points(static_cast<std::size_t>(p.pointTypeCount()));
  for (int t = 0; t < p.pointTypeCount(); ++t)
    points[static_cast<std::size_t>(t)] = p.pointType(t);
  return points;
}

} // namespace

namespace {
BrickRanges rangesWith(const BTVolume &v, int brickSize, const std::vector<std::uint8_t> *present,
                       const BrickRanges *earlier, const std::vector<std::uint8_t> *earlierPresent);
} // namespace

BrickRanges brickRanges(const BTVolume &v, int brickSize,
                        const std::vector<std::uint8_t> *present) {
  return rangesWith(v, brickSize, present, nullptr, nullptr);
}

BrickRanges extendBrickRanges(const BTVolume &v, const BrickRanges &earlier,
                              const std::vector<std::uint8_t> &earlierPresent,
                              const std::vector<std::uint8_t> &present) {
  if (earlier.brickDims != brickGrid(v.dims(), earlier.brickSize) ||
      earlierPresent.size() != earlier.count() || present.size() != earlier.count())
    return brickRanges(v, earlier.brickSize, &present);
  return rangesWith(v, earlier.brickSize, &present, &earlier, &earlierPresent);
}

namespace {
BrickRanges rangesWith(const BTVolume &v, int brickSize, const std::vector<std::uint8_t> *present,
                       const BrickRanges *earlier,
                       const std::vector<std::uint8_t> *earlierPresent) {
  assert(brickSize >= 1 && brickSize <= 64 && (brickSize & (brickSize - 1)) == 0);
  BrickRanges r;
  r.brickSize = brickSize;
  const IVec3 n = v.dims();
  r.brickDims = brickGrid(n, brickSize);
  const std::size_t count = static_cast<std::size_t>(r.brickDims.prod());
  r.lo.assign(count, std::numeric_limits<float>::infinity());
  r.hi.assign(count, -std::numeric_limits<float>::infinity());
  // A slot (storage voxel s, type t) holds the point 6s + pointType(t); it is in the domain when
  // that point lies in [0, 6N]. Only the last storage layer on each axis can fall outside.
  const std::vector<IVec3> typePoint = typePoints(v.partition());
  const float *halfTable = halfToFloatTable();
  const std::int64_t bricks = static_cast<std::int64_t>(count);
  assert(present == nullptr || present->size() == count);
#pragma omp parallel for schedule(dynamic, 16)
  for (std::int64_t bi = 0; bi < bricks; ++bi) {
    if (present != nullptr && (*present)[static_cast<std::size_t>(bi)] == 0) {
      r.lo[static_cast<std::size_t>(bi)] = 0.0f;
      r.hi[static_cast<std::size_t>(bi)] = 0.0f;
      continue;
    }
    if (earlier != nullptr && (*earlierPresent)[static_cast<std::size_t>(bi)] != 0) {
      r.lo[static_cast<std::size_t>(bi)] = earlier->lo[static_cast<std::size_t>(bi)];
      r.hi[static_cast<std::size_t>(bi)] = earlier->hi[static_cast<std::size_t>(bi)];
      continue;
    }
    const std::pair<float, float> range =
        rangeOf(v, brickSize, r.brickDims, static_cast<std::size_t>(bi), typePoint, halfTable);
    r.lo[static_cast<std::size_t>(bi)] = range.first;
    r.hi[static_cast<std::size_t>(bi)] = range.second;
  }
  if (count > 0) {
    r.volumeLo = *std::min_element(r.lo.begin(), r.lo.end());
    r.volumeHi = *std::max_element(r.hi.begin(), r.hi.end());
  }
  return r;
}
} // namespace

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

void boxMinMax(const float *values, const IVec3 &dims, const std::array<AxisWindows, 3> &windows,
               std::vector<float> *lo, std::vector<float> &hi) {
  const AxisWindows &wx = windows[0], &wy = windows[1], &wz = windows[2];
  const std::size_t nx = wx.size(), ny = wy.size(), nz = wz.size();
  const std::size_t outCount = nx * ny * nz;
  if (lo != nullptr)
    lo->assign(outCount, 0.0f);
  hi.assign(outCount, 0.0f);
  if (outCount == 0)
    return;
  const bool wantLo = lo != nullptr;
  const auto rowLength = static_cast<std::size_t>(dims[0]);
  const auto sliceRows = static_cast<std::size_t>(dims[1]);
  // Output z-slabs of this many, each reading the input slices its windows span: a slice two
  // slabs share is reduced twice, a small part of the work.
  constexpr std::size_t kSlab = 8;
  std::vector<float> xyLo, xyHi; // per input slice of the slab: nx * ny
  for (std::size_t k0 = 0; k0 < nz; k0 += kSlab) {
    const std::size_t k1 = std::min(nz, k0 + kSlab);
    int z0 = wz[k0].first, z1 = wz[k0].second;
    for (std::size_t k = k0; k < k1; ++k) {
      z0 = std::min(z0, wz[k].first);
      z1 = std::max(z1, wz[k].second);
    }
    const auto slices = static_cast<std::size_t>(z1 - z0 + 1);
    xyLo.resize(wantLo ? slices * nx * ny : 0);
    xyHi.resize(slices * nx * ny);
    // Passes X and Y, slice by slice.
#pragma omp parallel
    {
      std::vector<float> rowLo(wantLo ? nx * sliceRows : 0), rowHi(nx * sliceRows);
#pragma omp for schedule(static)
      for (std::int64_t zi = 0; zi < static_cast<std::int64_t>(slices); ++zi) {
        const float *slice = values + static_cast<std::size_t>(z0 + zi) * sliceRows * rowLength;
        for (std::size_t y = 0; y < sliceRows; ++y) {
          const float *row = slice + y * rowLength;
          for (std::size_t i = 0; i < nx; ++i) {
            float l = row[wx[i].first], h = l;
            for (int x = wx[i].first + 1; x <= wx[i].second; ++x) {
              l = std::min(l, row[x]);
              h = std::max(h, row[x]);
            }
            if (wantLo)
              rowLo[y * nx + i] = l;
            rowHi[y * nx + i] = h;
          }
        }
        const std::size_t out = static_cast<std::size_t>(zi) * nx * ny;
        for (std::size_t j = 0; j < ny; ++j)
          for (std::size_t i = 0; i < nx; ++i) {
            const std::size_t first = static_cast<std::size_t>(wy[j].first) * nx + i;
            float l = wantLo ? rowLo[first] : 0.0f, h = rowHi[first];
            for (int y = wy[j].first + 1; y <= wy[j].second; ++y) {
              const std::size_t at = static_cast<std::size_t>(y) * nx + i;
              if (wantLo)
                l = std::min(l, rowLo[at]);
              h = std::max(h, rowHi[at]);
            }
            if (wantLo)
              xyLo[out + j * nx + i] = l;
            xyHi[out + j * nx + i] = h;
          }
      }
    }
    // Pass Z.
    const std::size_t plane = nx * ny;
#pragma omp parallel for schedule(static)
    for (std::int64_t kj = 0; kj < static_cast<std::int64_t>((k1 - k0) * ny); ++kj) {
      const std::size_t k = k0 + static_cast<std::size_t>(kj) / ny,
                        j = static_cast<std::size_t>(kj) % ny;
      const std::size_t first = static_cast<std::size_t>(wz[k].first - z0) * plane + j * nx;
      const std::size_t out = (k * ny + j) * nx;
      for (std::size_t i = 0; i < nx; ++i) {
        float l = wantLo ? xyLo[first + i] : 0.0f, h = xyHi[first + i];
        for (int z = wz[k].first + 1; z <= wz[k].second; ++z) {
          const std::size_t at = static_cast<std::size_t>(z - z0) * plane + j * nx + i;
          if (wantLo)
            l = std::min(l, xyLo[at]);
          h = std::max(h, xyHi[at]);
        }
        if (wantLo)
          (*lo)[out + i] = l;
        hi[out + i] = h;
      }
    }
  }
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

void subtractSegments(std::vector<std::pair<int, int>> &runs,
                      const std::vector<std::pair<int, int>> &remove) {
  if (remove.empty() || runs.empty())
    return;
  std::vector<std::pair<int, int>> left;
  left.reserve(runs.size() + remove.size());
  std::size_t j = 0;
  for (auto [a, b] : runs) {
    while (j < remove.size() && remove[j].second <= a)
      ++j;
    for (std::size_t k = j; k < remove.size() && remove[k].first < b; ++k) {
      if (remove[k].first > a)
        left.emplace_back(a, remove[k].first);
      a = std::max(a, remove[k].second);
    }
    if (a < b)
      left.emplace_back(a, b);
  }
  runs = std::move(left);
}

std::uint64_t pageBytes() {
  static const std::uint64_t bytes = [] {
    const long page = sysconf(_SC_PAGESIZE);
    return page > 0 ? static_cast<std::uint64_t>(page) : std::uint64_t{4096};
  }();
  return bytes;
}

std::uint64_t touchedWeightBytes(const std::vector<std::uint8_t> &bricks, const IVec3 &brickDims,
                                 int B, const IVec3 &storageDims, int types, int elementBytes) {
  const IVec3 &sd = storageDims;
  const std::uint64_t voxelBytes = static_cast<std::uint64_t>(types) * elementBytes;
  const std::uint64_t pageSize = pageBytes();
  // Per storage slice: its pages, and its first and last, to count once a page that the last
  // row of one slice shares with the first row of the next. Rows ascend in memory, so within a
  // slice a page is shared only with the one counted just before.
  struct Slice {
    std::uint64_t pages = 0;
    std::int64_t first = -1, last = -1;
  };
  std::vector<Slice> slices(static_cast<std::size_t>(sd[2]));
#pragma omp parallel
  {
    std::vector<std::pair<int, int>> segments;
#pragma omp for schedule(dynamic, 4)
    for (int z = 0; z < sd[2]; ++z) {
      Slice &out = slices[static_cast<std::size_t>(z)];
      for (int y = 0; y < sd[1]; ++y) {
        brickRowSegments(bricks, brickDims, B, sd[0], y, z, segments);
        const std::uint64_t row =
            ((static_cast<std::uint64_t>(z) * sd[1] + y) * sd[0]) * voxelBytes;
        for (const auto &[x0, x1] : segments) {
          auto p0 = static_cast<std::int64_t>((row + x0 * voxelBytes) / pageSize);
          const auto p1 = static_cast<std::int64_t>((row + x1 * voxelBytes - 1) / pageSize);
          if (p0 <= out.last)
            p0 = out.last + 1;
          if (p0 > p1)
            continue;
          if (out.first < 0)
            out.first = p0;
          out.pages += static_cast<std::uint64_t>(p1 - p0 + 1);
          out.last = p1;
        }
      }
    }
  }
  std::uint64_t pages = 0;
  std::int64_t last = -1;
  for (const Slice &s : slices) {
    if (s.first < 0)
      continue;
    pages += s.pages - (s.first == last ? 1 : 0);
    last = s.last;
  }
  return pages * pageSize;
}

namespace {
/// The first storage voxel of storage brick `s` and its extent per axis.
std::pair<IVec3, IVec3> storageBrickBox(const BTVolume &v, int B, std::size_t s) {
  const IVec3 sb = storageBrickGrid(v.dims(), B);
  const IVec3 sdims = v.storageDims();
  const IVec3 corner(
      static_cast<int>(s % static_cast<std::size_t>(sb[0])) * B,
      static_cast<int>((s / static_cast<std::size_t>(sb[0])) % static_cast<std::size_t>(sb[1])) * B,
      static_cast<int>(s / (static_cast<std::size_t>(sb[0]) * sb[1])) * B);
  IVec3 extent;
  for (int c = 0; c < 3; ++c)
    extent[c] = std::min(B, sdims[c] - corner[c]);
  return {corner, extent};
}
} // namespace

std::uint64_t storageBrickVoxels(const BTVolume &v, int B, std::size_t s) {
  const IVec3 e = storageBrickBox(v, B, s).second;
  return static_cast<std::uint64_t>(e[0]) * e[1] * e[2];
}

void copyStorageBrick(const BTVolume &v, int B, std::size_t s, std::uint8_t *dst) {
  const std::pair<IVec3, IVec3> box = storageBrickBox(v, B, s);
  const IVec3 &c = box.first, &e = box.second;
  const std::size_t elem = v.precision() == Precision::Float16 ? 2 : 4;
  const auto *src = v.precision() == Precision::Float16
                        ? reinterpret_cast<const std::uint8_t *>(v.weights16().data())
                        : reinterpret_cast<const std::uint8_t *>(v.weights32().data());
  const std::size_t row = static_cast<std::size_t>(e[0]) *
                          static_cast<std::size_t>(v.partition().pointTypeCount()) * elem;
  for (int z = 0; z < e[2]; ++z)
    for (int y = 0; y < e[1]; ++y) {
      // A row of a storage brick is contiguous in the volume's storage: e[0] voxels, all types.
      std::memcpy(dst, src + v.slot({c[0], c[1] + y, c[2] + z}, 0) * elem, row);
      dst += row;
    }
}

void storageBricksOf(const IVec3 &b, const IVec3 &sb, std::vector<std::uint32_t> &out) {
  for (int d = 0; d < 8; ++d) {
    const int x = b[0] + (d & 1), y = b[1] + ((d >> 1) & 1), z = b[2] + ((d >> 2) & 1);
    // The +1 storage brick exists only when the voxel brick ends on its first layer.
    if (x < sb[0] && y < sb[1] && z < sb[2])
      out.push_back(static_cast<std::uint32_t>((static_cast<std::size_t>(z) * sb[1] + y) * sb[0] +
                                               static_cast<std::size_t>(x)));
  }
}

std::vector<std::uint32_t> bricksInSlices(const IVec3 &voxels, int B,
                                          const std::vector<std::uint8_t> *selected, int zFrom,
                                          int zTo) {
  const IVec3 grid = brickGrid(voxels, B);
  std::vector<std::uint32_t> out;
  for (int bz = 0; bz < grid[2]; ++bz) {
    // Storage slices [bz·B, min(bz·B + B, voxels)] (inclusive).
    const int first = bz * B, last = std::min(first + B, voxels[2]);
    if (first < zFrom || last >= zTo)
      continue;
    const std::size_t begin = static_cast<std::size_t>(bz) * grid[1] * grid[0];
    const std::size_t end = begin + static_cast<std::size_t>(grid[1]) * grid[0];
    for (std::size_t i = begin; i < end; ++i)
      if (selected == nullptr || (*selected)[i] != 0)
        out.push_back(static_cast<std::uint32_t>(i));
  }
  return out;
}

BrickBatch packBricks(const BTVolume &v, int B, const std::vector<std::uint32_t> &bricks,
                      const std::vector<float> &isovalues) {
  BrickBatch batch;
  batch.brickSize = B;
  batch.precision = v.precision();
  batch.types = v.partition().pointTypeCount();
  batch.bricks = bricks;
  const IVec3 grid = brickGrid(v.dims(), B);
  const IVec3 sb = storageBrickGrid(v.dims(), B);
  const std::vector<IVec3> typePoint = typePoints(v.partition());
  const float *halfTable = halfToFloatTable();
  const auto count = static_cast<std::int64_t>(bricks.size());
  batch.lo.resize(bricks.size());
  batch.hi.resize(bricks.size());
  batch.holds.resize(bricks.size());
#pragma omp parallel for schedule(dynamic, 16)
  for (std::int64_t i = 0; i < count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const std::pair<float, float> range = rangeOf(v, B, grid, bricks[k], typePoint, halfTable);
    batch.lo[k] = range.first;
    batch.hi[k] = range.second;
    batch.holds[k] =
        std::any_of(isovalues.begin(), isovalues.end(),
                    [&](float iso) { return range.first <= iso && iso <= range.second; })
            ? 1
            : 0;
  }
  for (std::size_t k = 0; k < bricks.size(); ++k)
    if (batch.holds[k] != 0) {
      const std::size_t b = bricks[k];
      const IVec3 c(static_cast<int>(b % static_cast<std::size_t>(grid[0])),
                    static_cast<int>((b / static_cast<std::size_t>(grid[0])) %
                                     static_cast<std::size_t>(grid[1])),
                    static_cast<int>(b / (static_cast<std::size_t>(grid[0]) * grid[1])));
      storageBricksOf(c, sb, batch.storage);
    }
  std::sort(batch.storage.begin(), batch.storage.end());
  batch.storage.erase(std::unique(batch.storage.begin(), batch.storage.end()), batch.storage.end());
  const std::uint64_t voxelBytes =
      static_cast<std::uint64_t>(batch.types) * (v.precision() == Precision::Float16 ? 2u : 4u);
  batch.start.resize(batch.storage.size());
  std::uint64_t bytes = 0;
  for (std::size_t k = 0; k < batch.storage.size(); ++k) {
    batch.start[k] = bytes;
    bytes += storageBrickVoxels(v, B, batch.storage[k]) * voxelBytes;
  }
  batch.data.resize(bytes);
  const auto storageCount = static_cast<std::int64_t>(batch.storage.size());
#pragma omp parallel for schedule(dynamic, 8)
  for (std::int64_t i = 0; i < storageCount; ++i)
    copyStorageBrick(v, B, batch.storage[static_cast<std::size_t>(i)],
                     batch.data.data() + batch.start[static_cast<std::size_t>(i)]);
  return batch;
}

} // namespace btv
