#include "core/Fit.h"

#include "core/C1Conditions.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>

#include <chrono>
#include <cmath>
#include <omp.h>

namespace btv {

namespace {

int boundaryDistance(const IVec3 &p, const IVec3 &dims6) {
  int d = 1 << 30;
  for (int c = 0; c < 3; ++c)
    d = std::min({d, p[c], dims6[c] - p[c]});
  return d;
}

} // namespace

Result<FitReport> fitFunction(const std::function<double(const Eigen::Vector3d &)> &f,
                              PartitionKind partition, const IVec3 &dims,
                              const IVec3 &latticeOffset, const FitOptions &options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (dims.minCoeff() < 1)
    return makeError("fit: volume dims must be positive");
  FitReport rep;
  rep.volume = BTVolume(partition, dims, latticeOffset, options.continuity);
  BTVolume &vol = rep.volume;
  const Partition &part = vol.partition();
  const IVec3 dims6 = 6 * dims;

  // Unknowns: in-domain slots not fixed at zero.
  const int zeroDist =
      options.zeroLayers <= 0 ? -1 : (options.zeroLayers == 1 ? 0 : part.layerSpacing());
  std::vector<int> unknown(vol.weightCount(), -1);
  int n = 0;
  for (std::size_t s = 0; s < vol.weightCount(); ++s) {
    if (!vol.slotInDomain(s))
      continue;
    if (boundaryDistance(vol.slotPoint(s), dims6) <= zeroDist)
      continue;
    unknown[s] = n++;
  }
  rep.unknowns = n;
  if (n == 0)
    return makeError("fit: no free weights remain after fixing the border layers");

  // Normal equations AᵀA x = Aᵀb, assembled tetrahedron by tetrahedron.
  const auto colloc = BezierTet::collocationMatrix();
  const Eigen::Matrix<double, kCubicCount, kCubicCount> gram = colloc.transpose() * colloc;
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  for (int z = 0; z < dims[2]; ++z)
    for (int y = 0; y < dims[1]; ++y)
      for (int x = 0; x < dims[0]; ++x) {
        const IVec3 v(x, y, z);
        const auto base = static_cast<std::int64_t>(vol.voxelBase(v));
        for (int h = 0; h < part.tetCount(); ++h) {
          Eigen::Matrix<double, kCubicCount, 1> g;
          std::array<int, kCubicCount> idx{};
          for (int a = 0; a < kCubicCount; ++a) {
            const Eigen::Vector3d p =
                (latticeOffset + v).cast<double>() + part.domainPoint(h, a).cast<double>() / 6.0;
            g[a] = f(p);
            idx[a] = unknown[static_cast<std::size_t>(base + vol.gatherDelta(h, a))];
          }
          const Eigen::Matrix<double, kCubicCount, 1> bg = colloc.transpose() * g;
          for (int r = 0; r < kCubicCount; ++r) {
            if (idx[r] < 0)
              continue;
            rhs[idx[r]] += bg[r];
            for (int c = 0; c < kCubicCount; ++c)
              if (idx[c] >= 0)
                trip.emplace_back(idx[r], idx[c], gram(r, c));
          }
        }
      }
  Eigen::SparseMatrix<double> normal(n, n);
  normal.setFromTriplets(trip.begin(), trip.end());

  // C1 conditions restricted to the unknowns (fixed weights are zero and drop out).
  Eigen::SparseMatrix<double> cond;
  if (options.continuity != Continuity::C0) {
    const auto full = c1ConditionMatrix(vol);
    std::vector<Eigen::Triplet<double>> ct;
    for (int r = 0; r < full.outerSize(); ++r)
      for (decltype(full)::InnerIterator it(full, r); it; ++it)
        if (unknown[it.col()] >= 0)
          ct.emplace_back(r, unknown[it.col()], it.value());
    cond.resize(full.rows(), n);
    cond.setFromTriplets(ct.begin(), ct.end());
    rep.conditions = static_cast<int>(full.rows());
  }

  Eigen::VectorXd x;
  if (options.continuity == Continuity::C0) {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
    if (solver.info() != Eigen::Success)
      return makeError("fit: the normal equations are singular");
    x = solver.solve(rhs);
  } else if (options.continuity == Continuity::C1Soft) {
    const double w2 = options.softWeight * options.softWeight;
    Eigen::SparseMatrix<double> m =
        normal + w2 * Eigen::SparseMatrix<double>(cond.transpose() * cond);
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(m);
    if (solver.info() != Eigen::Success)
      return makeError("fit: the penalised normal equations are singular");
    x = solver.solve(rhs);
  } else {
    // Exact equality constraints: KKT system min |Ax-b|² s.t. Cx = 0, solved with the augmented
    // Lagrangian method, which tolerates the redundant rows that C1 conditions always contain.
    const double scale = normal.diagonal().mean();
    const double rho = 1e6 * scale;
    Eigen::SparseMatrix<double> ctc = cond.transpose() * cond;
    Eigen::SparseMatrix<double> m = normal + rho * ctc;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(m);
    if (solver.info() != Eigen::Success)
      return makeError("fit: the augmented KKT system is singular");
    Eigen::VectorXd y = Eigen::VectorXd::Zero(cond.rows());
    const double target = 1e-13 * std::max(1.0, rhs.cwiseAbs().maxCoeff() / scale);
    for (int it = 0; it < 500; ++it) {
      x = solver.solve(rhs - cond.transpose() * y);
      const Eigen::VectorXd r = cond * x;
      y += rho * r;
      if (r.size() == 0 || r.cwiseAbs().maxCoeff() < target)
        break;
    }
  }

  for (std::size_t s = 0; s < vol.weightCount(); ++s)
    if (unknown[s] >= 0)
      vol.setWeight(s, static_cast<float>(x[unknown[s]]));
  if (options.continuity != Continuity::C0 && cond.rows() > 0)
    rep.c1Residual = (cond * x).cwiseAbs().maxCoeff();
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

FitError fitError(const BTVolume &v, const std::function<double(const Eigen::Vector3d &)> &f,
                  int perVoxel) {
  // The grid is the same inside every voxel (shift invariance), so the tetrahedron and the
  // Bernstein basis of each local grid point are computed once and reused for all voxels.
  const Partition &part = v.partition();
  const int local = perVoxel * perVoxel * perVoxel;
  const double h = 1.0 / perVoxel;
  std::vector<Eigen::Vector3d> pointOf(local);
  std::vector<int> tetOf(local);
  std::vector<std::array<double, kCubicCount>> basisOf(local);
  for (int n = 0; n < local; ++n) {
    pointOf[n] = h * Eigen::Vector3d(n % perVoxel + 0.5, (n / perVoxel) % perVoxel + 0.5,
                                     n / (perVoxel * perVoxel) + 0.5);
    const Location loc = part.locate(pointOf[n]);
    tetOf[n] = loc.tet;
    basisOf[n] = BezierTet::basis(loc.bary);
  }
  const IVec3 &dims = v.dims();
  const int voxels = dims[0] * dims[1] * dims[2];
  double sum = 0.0;
  double mx = 0.0;
#pragma omp parallel for reduction(+ : sum) reduction(max : mx) schedule(dynamic)
  for (int vi = 0; vi < voxels; ++vi) {
    const IVec3 vox(vi % dims[0], (vi / dims[0]) % dims[1], vi / (dims[0] * dims[1]));
    std::vector<BezierTet::Weights> w(part.tetCount());
    for (int t = 0; t < part.tetCount(); ++t)
      w[t] = v.gather(vox, t);
    const Eigen::Vector3d origin = (v.latticeOffset() + vox).cast<double>();
    for (int n = 0; n < local; ++n) {
      const auto &b = basisOf[n];
      const auto &wt = w[tetOf[n]];
      double val = 0.0;
      for (int a = 0; a < kCubicCount; ++a)
        val += wt[a] * b[a];
      const double e = val - f(origin + pointOf[n]);
      sum += e * e;
      mx = std::max(mx, std::abs(e));
    }
  }
  FitError out;
  out.mse = sum / (static_cast<double>(voxels) * local);
  out.maxAbs = mx;
  out.gridPerVoxel = perVoxel;
  return out;
}

} // namespace btv
