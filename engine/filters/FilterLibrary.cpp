#include "filters/FilterLibrary.h"

#include "filters/EmbeddedFilters.h"
#include "io/BtvFile.h"

#include <cmath>
#include <map>
#include <mutex>
#include <sstream>

namespace btv::FilterLibrary {

namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << std::scientific << v;
  return s.str();
}

struct Cache {
  std::mutex mutex;
  std::map<std::string, Result<BTVolume>> entries;
};
Cache &cache() {
  static Cache c;
  return c;
}

} // namespace

std::string name(FilterKind f, PartitionKind p, Continuity c) {
  return std::string(toString(f)) + "_" + std::string(toString(p)) + "_" + std::string(toString(c));
}

int embeddedCount() {
  return static_cast<int>(embeddedFilters().size());
}

Result<const BTVolume *> getAny(FilterKind f, PartitionKind p, Continuity c) {
  const std::string n = name(f, p, c);
  Cache &ch = cache();
  std::lock_guard lock(ch.mutex);
  auto it = ch.entries.find(n);
  if (it == ch.entries.end()) {
    Result<BTVolume> r = makeError("filter library: " + n + " is not embedded in this build");
    for (const EmbeddedFile &e : embeddedFilters())
      if (e.name == n + ".btv")
        r = readBtvMemory(e.bytes, "filter library " + n);
    it = ch.entries.emplace(n, std::move(r)).first;
  }
  if (!it->second)
    return it->second.error();
  return &it->second.value();
}

std::optional<std::string> unusableReason(const BTVolume &fit) {
  auto it = fit.metadata.find("usable");
  if (it == fit.metadata.end() || it->second != "0")
    return std::nullopt;
  auto note = fit.metadata.find("note");
  return note != fit.metadata.end() ? note->second : std::string("the fit is degenerate");
}

Result<const BTVolume *> get(FilterKind f, PartitionKind p, Continuity c) {
  auto r = getAny(f, p, c);
  if (!r)
    return r;
  if (auto why = unusableReason(*r.value()))
    return makeError("filter " + name(f, p, c) + " is unusable: " + *why);
  return r;
}

std::optional<double> thesisTable51(FilterKind f, PartitionKind p, Continuity c) {
  if (c == Continuity::C1)
    return std::nullopt;
  // Thesis Table 5.1, rows in FilterKind order (bspline, catmull-rom, gauss0.5, gauss0.6,
  // gauss0.7); columns: F C0, F C1, FD C0, FD C1, FC C0, FC C1.
  static const double table[5][6] = {{1.42e-7, 3.21e-5, 2.04e-8, 8.64e-6, 1.94e-9, 2.08e-7},
                                     {7.56e-6, 6.53e-4, 1.30e-6, 2.86e-4, 5.94e-8, 2.28e-5},
                                     {1.25e-6, 1.18e-4, 2.24e-7, 4.60e-5, 1.29e-8, 3.04e-6},
                                     {1.74e-7, 3.11e-5, 2.71e-8, 9.01e-6, 2.35e-9, 2.64e-7},
                                     {3.35e-8, 8.42e-6, 5.10e-9, 1.80e-6, 6.19e-10, 3.50e-8}};
  const int row = static_cast<int>(f);
  const int col = 2 * static_cast<int>(p) + (c == Continuity::C0 ? 0 : 1);
  return table[row][col];
}

Result<BTVolume> fit(FilterKind f, PartitionKind p, Continuity c) {
  FitOptions o;
  o.continuity = c;
  o.softWeight = kSoftWeight;
  o.zeroLayers = 2;
  auto kernel = [f](const Eigen::Vector3d &x) { return kernelValue(f, x); };
  auto r = fitFunction(kernel, p, IVec3::Constant(kSupport), IVec3::Constant(-kSupport / 2), o);
  if (!r)
    return makeError("fit " + name(f, p, c) + ": " + r.error().message);
  BTVolume v = std::move(r.value().volume);
  const FitError e = fitError(v, kernel, kErrorGridPerVoxel);
  // ∫ kernel² / 216 on the same grid: the error of the zero function.
  BTVolume zero(p, v.dims(), v.latticeOffset());
  const FitError z = fitError(zero, kernel, kErrorGridPerVoxel);
  auto &m = v.metadata;
  m["filter"] = std::string(toString(f));
  m["partition"] = std::string(toString(p));
  m["continuity"] = std::string(toString(c));
  m["description"] = std::string(describe(f));
  m["mse"] = fmt(e.mse);
  m["max_error"] = fmt(e.maxAbs);
  m["error_grid"] = std::to_string(kErrorGridPerVoxel * kSupport) + "^3 midpoints";
  m["fit_seconds"] = fmt(r.value().seconds);
  m["c1_residual"] = fmt(r.value().c1Residual);
  m["unknowns"] = std::to_string(r.value().unknowns);
  m["zero_function_mse"] = fmt(z.mse);
  if (auto t = thesisTable51(f, p, c))
    m["thesis_table51"] = fmt(*t);
  // A fit that removes (nearly) all of the kernel's energy is degenerate.
  if (e.mse > 0.5 * z.mse) {
    m["usable"] = "0";
    m["note"] = "exact C1 with zero borders admits only the zero function on the " +
                std::string(toString(p)) + " partition; use c1-soft or face-centered";
  } else {
    m["usable"] = "1";
  }
  return v;
}

} // namespace btv::FilterLibrary
