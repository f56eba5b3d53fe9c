#include "core/Partition.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cassert>
#include <map>
#include <stdexcept>
#include <tuple>

namespace btv {

namespace {

std::array<std::array<int, 4>, kCubicCount> makeMultiIndices() {
  std::array<std::array<int, 4>, kCubicCount> out{};
  int n = 0;
  for (int i = 3; i >= 0; --i)
    for (int j = 3 - i; j >= 0; --j)
      for (int k = 3 - i - j; k >= 0; --k)
        out[n++] = {i, j, k, 3 - i - j - k};
  assert(n == kCubicCount);
  return out;
}

double orientedVolume6(const std::array<IVec3, 4> &t) {
  Eigen::Matrix3d m;
  for (int c = 0; c < 3; ++c)
    m.col(c) = (t[c + 1] - t[0]).cast<double>();
  return m.determinant();
}

std::vector<std::array<IVec3, 4>> freudenthalTets() {
  std::vector<std::array<IVec3, 4>> tets;
  std::array<int, 3> perm{0, 1, 2};
  do {
    IVec3 a = IVec3::Zero();
    IVec3 b = a;
    b[perm[0]] = 6;
    IVec3 c = b;
    c[perm[1]] = 6;
    tets.push_back({a, b, c, IVec3(6, 6, 6)});
  } while (std::next_permutation(perm.begin(), perm.end()));
  return tets;
}

// Face-divided, Freudenthal-compatible orientation: each Freudenthal tetrahedron is split at the
// centre of the main diagonal. Every boundary triangle of the Freudenthal cube is joined to the
// cube centre, and opposite faces carry translated diagonals, which makes it shift invariant.
std::vector<std::array<IVec3, 4>> faceDividedTets() {
  const IVec3 centre(3, 3, 3);
  std::vector<std::array<IVec3, 4>> tets;
  for (const auto &t : freudenthalTets()) {
    tets.push_back({t[0], t[1], t[2], centre});
    tets.push_back({centre, t[1], t[2], t[3]});
  }
  return tets;
}

// Face-centred: each face is split into four triangles through its centre, and each triangle is
// joined to the cube centre.
std::vector<std::array<IVec3, 4>> faceCenteredTets() {
  const IVec3 centre(3, 3, 3);
  std::vector<std::array<IVec3, 4>> tets;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    for (int side : {0, 6}) {
      IVec3 fc;
      fc[axis] = side;
      fc[u] = 3;
      fc[v] = 3;
      // The face's corners in cyclic order.
      std::array<IVec3, 4> corners;
      const int cu[4] = {0, 6, 6, 0};
      const int cv[4] = {0, 0, 6, 6};
      for (int n = 0; n < 4; ++n) {
        corners[n][axis] = side;
        corners[n][u] = cu[n];
        corners[n][v] = cv[n];
      }
      for (int n = 0; n < 4; ++n)
        tets.push_back({corners[n], corners[(n + 1) % 4], fc, centre});
    }
  }
  return tets;
}

int floorDiv6(int x) {
  return x >= 0 ? x / 6 : -((-x + 5) / 6);
}

} // namespace

const std::array<std::array<int, 4>, kCubicCount> &cubicMultiIndices() {
  static const auto table = makeMultiIndices();
  return table;
}

int cubicIndex(int i, int j, int k, int l) {
  if (i < 0 || j < 0 || k < 0 || l < 0 || i + j + k + l != 3)
    return -1;
  static const auto lookup = [] {
    std::array<int, 64> t{};
    t.fill(-1);
    const auto &mi = cubicMultiIndices();
    for (int n = 0; n < kCubicCount; ++n)
      t[mi[n][0] * 16 + mi[n][1] * 4 + mi[n][2]] = n;
    return t;
  }();
  return lookup[i * 16 + j * 4 + k];
}

std::string_view toString(PartitionKind kind) {
  switch (kind) {
  case PartitionKind::Freudenthal:
    return "freudenthal";
  case PartitionKind::FaceDivided:
    return "face-divided";
  case PartitionKind::FaceCentered:
    return "face-centered";
  }
  return "?";
}

std::string_view toString(Continuity c) {
  switch (c) {
  case Continuity::C0:
    return "c0";
  case Continuity::C1:
    return "c1";
  case Continuity::C1Soft:
    return "c1-soft";
  }
  return "?";
}

std::optional<PartitionKind> parsePartition(std::string_view name) {
  for (PartitionKind k : kAllPartitions)
    if (toString(k) == name)
      return k;
  if (name == "face-centred")
    return PartitionKind::FaceCentered;
  return std::nullopt;
}

std::optional<Continuity> parseContinuity(std::string_view name) {
  for (Continuity c : kAllContinuities)
    if (toString(c) == name)
      return c;
  return std::nullopt;
}

const Partition &Partition::get(PartitionKind kind) {
  static const Partition parts[3] = {Partition(PartitionKind::Freudenthal),
                                     Partition(PartitionKind::FaceDivided),
                                     Partition(PartitionKind::FaceCentered)};
  return parts[static_cast<int>(kind)];
}

Partition::Partition(PartitionKind kind) : m_kind(kind) {
  switch (kind) {
  case PartitionKind::Freudenthal:
    m_tets = freudenthalTets();
    break;
  case PartitionKind::FaceDivided:
    m_tets = faceDividedTets();
    break;
  case PartitionKind::FaceCentered:
    m_tets = faceCenteredTets();
    break;
  }
  for (auto &t : m_tets)
    if (orientedVolume6(t) < 0)
      std::swap(t[0], t[1]);

  // Domain-point classes modulo translation by whole voxels.
  std::map<std::array<int, 3>, int> typeIndex;
  for (int h = 0; h < tetCount(); ++h)
    for (int a = 0; a < kCubicCount; ++a) {
      const IVec3 p = domainPoint(h, a);
      std::array<int, 3> key{};
      for (int c = 0; c < 3; ++c)
        key[c] = p[c] - 6 * floorDiv6(p[c]);
      typeIndex.emplace(std::array<int, 3>{key[2], key[1], key[0]}, 0);
    }
  int n = 0;
  for (auto &[key, idx] : typeIndex) {
    idx = n++;
    m_types.emplace_back(key[2], key[1], key[0]);
  }
  m_refs.resize(m_tets.size());
  for (int h = 0; h < tetCount(); ++h)
    for (int a = 0; a < kCubicCount; ++a) {
      auto ref = classify(domainPoint(h, a));
      assert(ref);
      m_refs[h][a] = *ref;
    }

  m_layerSpacing = 6;
  for (const IVec3 &t : m_types)
    for (int c = 0; c < 3; ++c)
      if (t[c] > 0)
        m_layerSpacing = std::min({m_layerSpacing, t[c], 6 - t[c]});

  m_baryGrad.resize(m_tets.size());
  for (int h = 0; h < tetCount(); ++h) {
    Eigen::Matrix3d m;
    for (int c = 0; c < 3; ++c)
      m.col(c) = (m_tets[h][c + 1] - m_tets[h][0]).cast<double>() / 6.0;
    const Eigen::Matrix3d inv = m.inverse();
    m_baryGrad[h].row(0) = -inv.colwise().sum();
    m_baryGrad[h].bottomRows<3>() = inv;
  }
}

IVec3 Partition::domainPoint(int h, int a) const {
  const auto &mi = cubicMultiIndices()[a];
  const auto &t = m_tets[h];
  IVec3 s = IVec3::Zero();
  for (int m = 0; m < 4; ++m)
    s += mi[m] * t[m];
  assert(s[0] % 3 == 0 && s[1] % 3 == 0 && s[2] % 3 == 0);
  return s / 3;
}

std::optional<PointRef> Partition::classify(const IVec3 &sixths) const {
  PointRef ref;
  IVec3 local;
  for (int c = 0; c < 3; ++c) {
    ref.voxelOffset[c] = floorDiv6(sixths[c]);
    local[c] = sixths[c] - 6 * ref.voxelOffset[c];
  }
  // m_types is sorted by (z, y, x); a binary search keeps this cheap.
  auto it =
      std::lower_bound(m_types.begin(), m_types.end(), local, [](const IVec3 &a, const IVec3 &b) {
        return std::tie(a[2], a[1], a[0]) < std::tie(b[2], b[1], b[0]);
      });
  if (it == m_types.end() || *it != local)
    return std::nullopt;
  ref.type = static_cast<int>(it - m_types.begin());
  return ref;
}

Eigen::Vector4d Partition::barycentric(int h, const Eigen::Vector3d &q) const {
  const Eigen::Vector3d d = q - m_tets[h][0].cast<double>() / 6.0;
  Eigen::Vector4d b = m_baryGrad[h] * d;
  b[0] += 1.0;
  return b;
}

Location Partition::locate(const Eigen::Vector3d &q) const {
  Location best;
  double bestMin = -1e300;
  for (int h = 0; h < tetCount(); ++h) {
    const Eigen::Vector4d b = barycentric(h, q);
    const double mn = b.minCoeff();
    if (mn > bestMin + 1e-12) { // strict: ties resolve to the lowest index
      bestMin = mn;
      best.tet = h;
      best.bary = b;
      if (mn >= 0.0)
        break;
    }
  }
  return best;
}

double Partition::volume(int h) const {
  return orientedVolume6(m_tets[h]) / (6.0 * 216.0);
}

} // namespace btv
