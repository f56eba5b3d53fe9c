#include "io/DicomVolumes.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>

namespace btv {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// What one image of a multi-volume series is, rounded so that equal values compare equal
/// (NaN as the lowest).
struct VolumeKey {
  int echo = -1;
  long long echoTime = 0;
  std::string kind;
  int temporal = -1;
  long long trigger = 0;
  auto operator<=>(const VolumeKey &) const = default;
};

long long rounded(double v) {
  return std::isnan(v) ? std::numeric_limits<long long>::min() : std::llround(v * 1000.0);
}

std::string kindName(const std::string &k) {
  const std::string l = lower(k);
  if (l == "m" || l == "magnitude")
    return "magnitude";
  if (l == "p" || l == "phase")
    return "phase";
  if (l == "r" || l == "real")
    return "real";
  if (l == "i" || l == "imaginary")
    return "imaginary";
  return l.empty() ? std::string("no image type") : l;
}

/// Whether two of `slices` lie at the same position (to the micrometre).
bool repeatsPositions(const std::vector<DicomSlice> &slices) {
  std::set<std::array<long long, 3>> seen;
  for (const DicomSlice &x : slices)
    if (!seen.insert({std::llround(x.position[0] * 1e3), std::llround(x.position[1] * 1e3),
                      std::llround(x.position[2] * 1e3)})
             .second)
      return true;
  return false;
}

/// The volumes of `s` from `groups` of its slices (in the map's order), each labelled by
/// `label(key, its first slice)`.
template <class Key, class Label>
std::vector<DicomSeries> volumesOf(const DicomSeries &s,
                                   std::map<Key, std::vector<DicomSlice>> &groups, Label label) {
  std::vector<DicomSeries> out;
  int n = 0;
  for (auto &[key, slices] : groups) {
    DicomSeries v = s;
    v.slices = std::move(slices);
    v.volume = ++n;
    v.volumes = static_cast<int>(groups.size());
    v.volumeLabel = label(key, v.slices.front());
    out.push_back(std::move(v));
  }
  return out;
}

} // namespace

/// `s` split into its volumes when its images repeat positions and differ by echo, image type,
/// temporal position or trigger time (dcm2niix's and Slicer's split); else `s` whole. The
/// volumes are ordered by echo, image type, temporal position and trigger time.
std::vector<DicomSeries> splitVolumes(DicomSeries s) {
  if (!repeatsPositions(s.slices))
    return {std::move(s)};
  // The attributes that vary; the key holds only those.
  const auto varies = [&](auto get) {
    for (const DicomSlice &x : s.slices)
      if (get(x) != get(s.slices.front()))
        return true;
    return false;
  };
  const bool echo = varies([](const DicomSlice &x) { return x.echo; });
  const bool te = varies([](const DicomSlice &x) { return rounded(x.echoTime); });
  const bool kind = varies([](const DicomSlice &x) { return x.imageKind; });
  const bool temporal = varies([](const DicomSlice &x) { return x.temporal; });
  const bool trigger = varies([](const DicomSlice &x) { return rounded(x.triggerTime); });
  std::map<VolumeKey, std::vector<DicomSlice>> groups;
  for (DicomSlice &x : s.slices) {
    VolumeKey k;
    if (echo || te) {
      k.echo = x.echo;
      k.echoTime = rounded(x.echoTime);
    }
    if (kind)
      k.kind = x.imageKind;
    if (temporal)
      k.temporal = x.temporal;
    if (trigger && !temporal)
      k.trigger = rounded(x.triggerTime);
    groups[k].push_back(std::move(x));
  }
  s.slices.clear();
  if (groups.size() == 1) {
    s.slices = std::move(groups.begin()->second);
    // Nothing else tells them apart: an enhanced object's dimension index may. Its component
    // that runs through the positions (the in-stack position) is left out; the others make the
    // volumes.
    const std::size_t dims = s.slices.front().dimensionIndex.size();
    const bool indexed =
        dims >= 2 && std::all_of(s.slices.begin(), s.slices.end(), [&](const DicomSlice &x) {
          return x.dimensionIndex.size() == dims;
        });
    for (std::size_t skip = 0; indexed && skip < dims; ++skip) {
      std::map<std::vector<int>, std::vector<DicomSlice>> byIndex;
      for (const DicomSlice &x : s.slices) {
        std::vector<int> key = x.dimensionIndex;
        key.erase(key.begin() + static_cast<std::ptrdiff_t>(skip));
        byIndex[key].push_back(x);
      }
      const bool unique = std::none_of(byIndex.begin(), byIndex.end(),
                                       [](const auto &g) { return repeatsPositions(g.second); });
      if (byIndex.size() < 2 || !unique)
        continue;
      return volumesOf(s, byIndex, [](const std::vector<int> &key, const DicomSlice &) {
        std::string label = "dimension index";
        for (std::size_t i = 0; i < key.size(); ++i)
          label += (i == 0 ? " " : "/") + std::to_string(key[i]);
        return label;
      });
    }
    return {std::move(s)};
  }
  return volumesOf(s, groups, [&](const VolumeKey &, const DicomSlice &first) {
    std::string label;
    std::vector<std::string> parts;
    if (echo || te) {
      std::string e = first.echo >= 0 ? "echo " + std::to_string(first.echo) : "echo";
      if (!std::isnan(first.echoTime)) {
        std::ostringstream t;
        t << e << (first.echo >= 0 ? ", " : " ") << "TE " << first.echoTime << " ms";
        e = t.str();
      }
      parts.push_back(e);
    }
    if (kind)
      parts.push_back(kindName(first.imageKind));
    if (temporal)
      parts.push_back("time point " + std::to_string(first.temporal));
    if (trigger && !temporal) {
      std::ostringstream t;
      t << "trigger " << first.triggerTime << " ms";
      parts.push_back(t.str());
    }
    for (std::size_t i = 0; i < parts.size(); ++i)
      label += (i > 0 ? ", " : "") + parts[i];
    return label;
  });
}

} // namespace btv
