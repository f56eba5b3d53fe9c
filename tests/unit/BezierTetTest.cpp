#include "core/BezierTet.h"

#include "TestUtil.h"

#include <gtest/gtest.h>

#include <random>

using namespace btv;

namespace {
Eigen::Vector4d randomBary(std::mt19937 &rng) {
  std::exponential_distribution<double> e(1.0);
  Eigen::Vector4d b(e(rng), e(rng), e(rng), e(rng));
  return b / b.sum();
}
BezierTet::Weights randomWeights(std::mt19937 &rng) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  BezierTet::Weights w{};
  for (double &x : w)
    x = u(rng);
  return w;
}
} // namespace

TEST(BezierTet, BasisIsAPartitionOfUnity) {
  std::mt19937 rng(1);
  for (int n = 0; n < 100; ++n) {
    const auto b = BezierTet::basis(randomBary(rng));
    double s = 0.0;
    for (double x : b) {
      EXPECT_GE(x, 0.0);
      s += x;
    }
    EXPECT_NEAR(s, 1.0, 1e-14);
  }
}

TEST(BezierTet, EvaluateMatchesBasisSumAndCornerWeights) {
  std::mt19937 rng(2);
  const auto w = randomWeights(rng);
  for (int n = 0; n < 50; ++n) {
    const Eigen::Vector4d b = randomBary(rng);
    const auto basis = BezierTet::basis(b);
    double s = 0.0;
    for (int i = 0; i < kCubicCount; ++i)
      s += w[i] * basis[i];
    EXPECT_NEAR(BezierTet::evaluate(w, b), s, 1e-13);
  }
  // Interpolates the corner weights.
  EXPECT_NEAR(BezierTet::evaluate(w, {1, 0, 0, 0}), w[cubicIndex(3, 0, 0, 0)], 1e-15);
  EXPECT_NEAR(BezierTet::evaluate(w, {0, 0, 0, 1}), w[cubicIndex(0, 0, 0, 3)], 1e-15);
}

TEST(BezierTet, ReproducesCubicPolynomials) {
  const Partition &p = Partition::get(PartitionKind::FaceCentered);
  const test::RandomCubic f(3);
  std::mt19937 rng(3);
  for (int h = 0; h < p.tetCount(); ++h) {
    const auto w = test::collocate(p, h, Eigen::Vector3d::Zero(), f);
    for (int n = 0; n < 10; ++n) {
      const Eigen::Vector4d b = randomBary(rng);
      Eigen::Vector3d x = Eigen::Vector3d::Zero();
      for (int m = 0; m < 4; ++m)
        x += b[m] * p.tet(h)[m].cast<double>() / 6.0;
      EXPECT_NEAR(BezierTet::evaluate(w, b), f(x), 1e-10);
    }
  }
}

TEST(BezierTet, GradientMatchesFiniteDifferences) {
  const Partition &p = Partition::get(PartitionKind::FaceDivided);
  std::mt19937 rng(4);
  for (int h = 0; h < p.tetCount(); ++h) {
    const auto w = randomWeights(rng);
    const Eigen::Vector4d b = randomBary(rng);
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (int m = 0; m < 4; ++m)
      x += b[m] * p.tet(h)[m].cast<double>() / 6.0;
    const Eigen::Vector3d g = BezierTet::gradient(w, b, p.baryGradient(h));
    const double eps = 1e-6;
    for (int c = 0; c < 3; ++c) {
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      d[c] = eps;
      const double fd = (BezierTet::evaluate(w, p.barycentric(h, x + d)) -
                         BezierTet::evaluate(w, p.barycentric(h, x - d))) /
                        (2 * eps);
      EXPECT_NEAR(g[c], fd, 1e-6 * (1 + std::abs(fd)));
    }
  }
}

TEST(BezierTet, SegmentRestrictionIsTheBlossom) {
  std::mt19937 rng(5);
  for (int n = 0; n < 50; ++n) {
    const auto w = randomWeights(rng);
    const Eigen::Vector4d p = randomBary(rng), q = randomBary(rng);
    const auto c = BezierTet::restrictToSegment(w, p, q);
    for (double t : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0}) {
      const double s = 1 - t;
      const double bern =
          c[0] * s * s * s + 3 * c[1] * s * s * t + 3 * c[2] * s * t * t + c[3] * t * t * t;
      EXPECT_NEAR(bern, BezierTet::evaluate(w, p + t * (q - p)), 1e-12);
    }
    // The blossom is symmetric.
    EXPECT_NEAR(BezierTet::blossom(w, p, q, p), c[1], 1e-13);
  }
}

TEST(BezierTet, BoundsEncloseTheCubic) {
  std::mt19937 rng(6);
  for (int n = 0; n < 20; ++n) {
    const auto w = randomWeights(rng);
    const auto bd = BezierTet::bounds(w);
    for (int k = 0; k < 200; ++k) {
      const double v = BezierTet::evaluate(w, randomBary(rng));
      EXPECT_GE(v, bd.min - 1e-12);
      EXPECT_LE(v, bd.max + 1e-12);
    }
  }
}
