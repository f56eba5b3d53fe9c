#include "io/Synthetic.h"

#include "io/ReaderSupport.h"

#include <cmath>
#include <cstdint>
#include <exception>
#include <new>
#include <numbers>
#include <string>
#include <vector>

namespace btv {

namespace {

constexpr int kMinSize = 2;
constexpr int kMaxSize = 1024;
constexpr double kMlFrequency = 6.0; // fM
constexpr double kMlAlpha = 0.25;

constexpr std::string_view kKnownSignals =
    "known signals: ml:N (the Marschner-Lobb signal on [-1,1]^3), sphere:N (the distance from the "
    "centre, in voxels)";

struct Signal {
  std::string_view name;
};

constexpr Signal kSignals[] = {{"ml"}, {"sphere"}};

/// Fills `v` slice by slice with f(i, j, k), reporting progress and honouring cancel.
template <typename F> Status fill(ScalarVolume &v, int n, const ProgressSink &progress, F f) {
  detail::ProgressCounter counter(progress, v.data.size());
  counter.start();
  const auto slice = static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
  for (int k = 0; k < n; ++k) {
    if (counter.cancelled())
      return makeError("cancelled");
    float *out = v.data.data() + static_cast<std::size_t>(k) * slice;
#pragma omp parallel for schedule(static)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        out[static_cast<std::size_t>(i) +
            static_cast<std::size_t>(n) * static_cast<std::size_t>(j)] = f(i, j, k);
    counter.advance(slice);
  }
  return Ok{};
}

Status makeMarschnerLobb(ScalarVolume &v, int n, const ProgressSink &progress) {
  const double h = 2.0 / (n - 1);
  std::vector<double> coord(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    coord[static_cast<std::size_t>(i)] = -1.0 + 2.0 * i / (n - 1);
  const double pi = std::numbers::pi;
  // The radial term depends on (x, y) only and the axial one on z only: evaluate each once.
  const auto nn = static_cast<std::size_t>(n);
  std::vector<double> radial(nn * nn);
  for (std::size_t j = 0; j < nn; ++j)
    for (std::size_t i = 0; i < nn; ++i) {
      const double r = std::sqrt(coord[i] * coord[i] + coord[j] * coord[j]);
      radial[i + nn * j] = std::cos(2.0 * pi * kMlFrequency * std::cos(pi * r / 2.0));
    }
  std::vector<double> axial(nn);
  for (std::size_t k = 0; k < nn; ++k)
    axial[k] = std::sin(pi * coord[k] / 2.0);
  const auto rho = [&](int i, int j, int k) {
    const double rr = radial[static_cast<std::size_t>(i) + nn * static_cast<std::size_t>(j)];
    return static_cast<float>((1.0 - axial[static_cast<std::size_t>(k)] + kMlAlpha * (1.0 + rr)) /
                              (2.0 * (1.0 + kMlAlpha)));
  };
  if (Status s = fill(v, n, progress, rho); !s)
    return s;
  v.placement.spacing = Eigen::Vector3d::Constant(h);
  v.placement.origin = Eigen::Vector3d::Constant(-1.0);
  v.metadata["description"] = "Marschner-Lobb signal (fM = 6, alpha = 0.25)";
  return Ok{};
}

Status makeSphere(ScalarVolume &v, int n, const ProgressSink &progress) {
  const double c = (n - 1) / 2.0;
  const auto dist = [c](int i, int j, int k) {
    const double dx = i - c;
    const double dy = j - c;
    const double dz = k - c;
    return static_cast<float>(std::sqrt(dx * dx + dy * dy + dz * dz));
  };
  if (Status s = fill(v, n, progress, dist); !s)
    return s;
  v.metadata["description"] = "distance from the centre, in voxels";
  return Ok{};
}

Result<ScalarVolume> makeImpl(std::string_view spec, const std::string &op,
                              const ProgressSink &progress) {
  const std::size_t colon = spec.find(':');
  const std::string_view name = spec.substr(0, colon);
  bool known = false;
  for (const Signal &s : kSignals)
    known = known || (colon != std::string_view::npos && s.name == name);
  if (!known)
    return makeError(op + "unknown signal " + detail::quote(name) + " (" +
                     std::string(kKnownSignals) + ")");
  const std::string_view arg = spec.substr(colon + 1);
  int n = 0;
  bool ok = !arg.empty() && arg.size() <= 5;
  for (char ch : arg) {
    if (ch < '0' || ch > '9') {
      ok = false;
      break;
    }
    n = n * 10 + (ch - '0');
  }
  if (!ok || n < kMinSize || n > kMaxSize)
    return makeError(op + "the size must be a whole number from " + std::to_string(kMinSize) +
                     " to " + std::to_string(kMaxSize) + ", got " + detail::quote(arg));

  ScalarVolume v;
  const auto count =
      static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(n);
  if (Status s = detail::allocateSamples(v.data, count); !s)
    return makeError(op + s.error().message);
  v.dims = Eigen::Vector3i::Constant(n);
  v.source = std::string(spec);
  v.metadata["modality"] = "synthetic";
  Status s = name == "ml" ? makeMarschnerLobb(v, n, progress) : makeSphere(v, n, progress);
  if (!s)
    return makeError(op + s.error().message);
  return v;
}

} // namespace

bool isSyntheticSpec(std::string_view spec) {
  for (const Signal &s : kSignals) {
    if (spec.size() > s.name.size() && spec.substr(0, s.name.size()) == s.name &&
        spec[s.name.size()] == ':')
      return true;
  }
  return false;
}

Result<ScalarVolume> makeSynthetic(std::string_view spec, const ProgressSink &progress) {
  const std::string op = "synthetic signal " + detail::quote(spec) + ": ";
  return detail::guarded(op, [&] { return makeImpl(spec, op, progress); });
}

double marschnerLobb(double x, double y, double z) {
  constexpr double pi = std::numbers::pi;
  const double r = std::sqrt(x * x + y * y);
  const double radial = std::cos(2.0 * pi * kMlFrequency * std::cos(pi * r / 2.0));
  return (1.0 - std::sin(pi * z / 2.0) + kMlAlpha * (1.0 + radial)) / (2.0 * (1.0 + kMlAlpha));
}

} // namespace btv
