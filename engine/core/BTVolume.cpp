#include "core/BTVolume.h"

#include <Eigen/Core>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace btv {

void *allocateZeroed(std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_NOHUGEPAGE)
  if (bytes >= kPagedBlockBytes) {
    void *p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED)
      return nullptr;
    madvise(p, bytes, MADV_NOHUGEPAGE);
    return p;
  }
#endif
  return std::calloc(std::max<std::size_t>(bytes, 1), 1);
}

void freeZeroed(void *p, std::size_t bytes) noexcept {
  if (p == nullptr)
    return;
#if defined(__linux__) && defined(MADV_NOHUGEPAGE)
  if (bytes >= kPagedBlockBytes) {
    munmap(p, bytes);
    return;
  }
#endif
  std::free(p);
}

const float *halfToFloatTable() {
  static const std::vector<float> table = [] {
    std::vector<float> t(65536);
    for (std::size_t h = 0; h < t.size(); ++h)
      t[h] =
          static_cast<float>(Eigen::numext::bit_cast<Eigen::half>(static_cast<std::uint16_t>(h)));
    return t;
  }();
  return table.data();
}

std::uint16_t floatToHalf(float f) {
  return Eigen::numext::bit_cast<std::uint16_t>(Eigen::half(f));
}

BTVolume::BTVolume(PartitionKind partition, const IVec3 &dims, const IVec3 &latticeOffset,
                   Continuity continuity, Precision precision)
    : m_partition(&Partition::get(partition)), m_continuity(continuity), m_precision(precision),
      m_dims(dims), m_offset(latticeOffset) {
  assert(dims.minCoeff() >= 1);
  m_types = m_partition->pointTypeCount();
  const IVec3 s = storageDims();
  m_count = static_cast<std::size_t>(s[0]) * s[1] * s[2] * m_types;
  if (precision == Precision::Float32)
    m_store.w32().resize(m_count); // zero, untouched until written
  else
    m_store.w16().resize(m_count);
  m_gather.resize(static_cast<std::size_t>(m_partition->tetCount()) * kCubicCount);
  const std::int64_t base = static_cast<std::int64_t>(slot(IVec3::Zero(), 0));
  for (int h = 0; h < m_partition->tetCount(); ++h)
    for (int a = 0; a < kCubicCount; ++a) {
      const PointRef &r = m_partition->pointRef(h, a);
      m_gather[h * kCubicCount + a] = static_cast<std::int64_t>(slot(r.voxelOffset, r.type)) - base;
    }
}

void BTVolume::slotCoords(std::size_t s, IVec3 &storageVoxel, int &type) const {
  const IVec3 sd = storageDims();
  type = static_cast<int>(s % m_types);
  std::size_t v = s / m_types;
  storageVoxel[0] = static_cast<int>(v % sd[0]);
  v /= sd[0];
  storageVoxel[1] = static_cast<int>(v % sd[1]);
  storageVoxel[2] = static_cast<int>(v / sd[1]);
}

IVec3 BTVolume::slotPoint(std::size_t s) const {
  IVec3 v;
  int t = 0;
  slotCoords(s, v, t);
  return 6 * v + m_partition->pointType(t);
}

bool BTVolume::slotInDomain(std::size_t s) const {
  const IVec3 p = slotPoint(s);
  return (p.array() <= 6 * m_dims.array()).all();
}

std::int64_t BTVolume::slotOfPoint(const IVec3 &sixths) const {
  if ((sixths.array() < 0).any() || (sixths.array() > 6 * m_dims.array()).any())
    return -1;
  auto ref = m_partition->classify(sixths);
  if (!ref)
    return -1;
  return static_cast<std::int64_t>(slot(ref->voxelOffset, ref->type));
}

float BTVolume::weight(std::size_t s) const {
  return m_precision == Precision::Float32 ? m_store.w32()[s] : halfToFloat(m_store.w16()[s]);
}

void BTVolume::setWeight(std::size_t s, float w) {
  if (m_precision == Precision::Float32)
    m_store.w32()[s] = w;
  else
    m_store.w16()[s] = floatToHalf(w);
}

void BTVolume::setPrecision(Precision p) {
  if (p == m_precision)
    return;
  // A volume of its own afterwards: the converted weights are new storage.
  WeightStorage converted;
  if (p == Precision::Float16) {
    auto &w16 = converted.w16();
    w16.resize(m_count);
    const auto &w32 = m_store.w32();
    for (std::size_t i = 0; i < m_count; ++i)
      w16[i] = floatToHalf(w32[i]);
  } else {
    auto &w32 = converted.w32();
    w32.resize(m_count);
    const auto &w16 = std::as_const(m_store).w16();
    for (std::size_t i = 0; i < m_count; ++i)
      w32[i] = halfToFloat(w16[i]);
  }
  m_store = std::move(converted);
  m_precision = p;
}

bool BTVolume::shareWeights(const BTVolume &earlier) {
  if (earlier.m_dims != m_dims || earlier.m_partition != m_partition ||
      earlier.m_precision != m_precision || earlier.m_count != m_count)
    return false;
  m_store.share(earlier.m_store);
  return true;
}

const WeightStorage::Store &WeightStorage::empty() {
  static const Store none;
  return none;
}

BezierTet::Weights BTVolume::gather(const IVec3 &voxel, int h) const {
  BezierTet::Weights w{};
  const auto base = static_cast<std::int64_t>(voxelBase(voxel));
  for (int a = 0; a < kCubicCount; ++a)
    w[a] = weight(static_cast<std::size_t>(base + m_gather[h * kCubicCount + a]));
  return w;
}

bool BTVolume::contains(const Eigen::Vector3d &lattice) const {
  constexpr double tol = 1e-9;
  const Eigen::Vector3d u = lattice - m_offset.cast<double>();
  return (u.array() >= -tol).all() && (u.array() <= m_dims.cast<double>().array() + tol).all();
}

BTVolume::Sample BTVolume::sample(const Eigen::Vector3d &lattice) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!contains(lattice))
    return {nan, Eigen::Vector3d::Constant(nan)};
  const Eigen::Vector3d u = lattice - m_offset.cast<double>();
  IVec3 voxel;
  for (int c = 0; c < 3; ++c)
    voxel[c] = std::clamp(static_cast<int>(std::floor(u[c])), 0, m_dims[c] - 1);
  const Eigen::Vector3d q = u - voxel.cast<double>();
  const Location loc = m_partition->locate(q);
  const BezierTet::Weights w = gather(voxel, loc.tet);
  return {BezierTet::evaluate(w, loc.bary),
          BezierTet::gradient(w, loc.bary, m_partition->baryGradient(loc.tet))};
}

} // namespace btv
