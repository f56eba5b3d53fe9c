#include "core/Region.h"

#include <algorithm>
#include <charconv>
#include <sstream>

namespace btv {

Region Region::whole(const Eigen::Vector3i &dims) {
  return Region{Eigen::Vector3i::Zero(), dims - Eigen::Vector3i::Ones()};
}

namespace {

bool parseIndex(std::string_view s, int &out) {
  const auto *end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, out);
  return r.ec == std::errc() && r.ptr == end && out >= 0;
}

} // namespace

Result<Region> Region::parse(const std::string &text) {
  Region r;
  std::string_view rest = text;
  const auto bad = [&](const std::string &why) {
    return makeError("crop \"" + text + "\": " + why +
                     " (expected X0:X1,Y0:Y1,Z0:Z1, inclusive sample indices)");
  };
  for (int axis = 0; axis < 3; ++axis) {
    const std::size_t comma = rest.find(',');
    if ((comma == std::string_view::npos) != (axis == 2))
      return bad("three ranges are needed");
    const std::string_view range = rest.substr(0, comma);
    const std::size_t colon = range.find(':');
    if (colon == std::string_view::npos)
      return bad("a range needs a colon");
    const std::string_view a = range.substr(0, colon), b = range.substr(colon + 1);
    r.lo[axis] = 0;
    r.hi[axis] = -1; // open: to the edge
    for (const auto &[part, index] : {std::pair{a, &r.lo[axis]}, std::pair{b, &r.hi[axis]}})
      if (!part.empty() && !parseIndex(part, *index))
        return bad(std::string(part).append(" is not a sample index"));
    if (r.hi[axis] >= 0 && r.hi[axis] < r.lo[axis])
      return bad("a range ends before it starts");
    rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
  }
  return r;
}

std::string Region::text() const {
  std::ostringstream s;
  for (int axis = 0; axis < 3; ++axis) {
    s << (axis ? "," : "") << lo[axis] << ':';
    if (hi[axis] >= 0)
      s << hi[axis];
  }
  return s.str();
}

Region closedRegion(Region region, const Eigen::Vector3i &dims) {
  for (int axis = 0; axis < 3; ++axis)
    if (region.hi[axis] < 0)
      region.hi[axis] = dims[axis] - 1;
  return region;
}

Result<ScalarVolume> cropScan(const ScalarVolume &scan, const Region &open) {
  const Region region = closedRegion(open, scan.dims);
  for (int axis = 0; axis < 3; ++axis) {
    const char name = static_cast<char>('x' + axis);
    if (region.lo[axis] < 0 || region.hi[axis] >= scan.dims[axis])
      return makeError(scan.source + ": the crop " + region.text() + " reaches beyond the scan's " +
                       std::to_string(scan.dims[axis]) + " samples along " + name);
    if (region.hi[axis] - region.lo[axis] < 1)
      return makeError(scan.source + ": the crop " + region.text() +
                       " keeps fewer than 2 samples along " + name);
  }
  ScalarVolume out;
  out.dims = region.dims();
  out.source = scan.source;
  out.warnings = scan.warnings;
  out.metadata = scan.metadata;
  out.metadata["crop"] = region.text();
  out.placement = scan.placement;
  out.placement.origin = scan.placement.toPatient(region.lo.cast<double>());
  out.data.resize(out.sampleCount());
  float *dst = out.data.data();
  for (int k = region.lo[2]; k <= region.hi[2]; ++k)
    for (int j = region.lo[1]; j <= region.hi[1]; ++j) {
      const float *row = scan.data.data() + scan.index(region.lo[0], j, k);
      dst = std::copy(row, row + out.dims[0], dst);
    }
  return out;
}

} // namespace btv
