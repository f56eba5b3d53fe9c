#include "scene/IsoSpec.h"

#include <charconv>
#include <cmath>
#include <vector>

namespace btv {

namespace {
/// The whole of `text` as a float (no trailing characters, not empty).
std::optional<float> wholeFloat(const std::string &text) {
  float v = 0.0f;
  const char *begin = text.data() + (text.starts_with('+') ? 1 : 0);
  const char *end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  if (begin == end || ec != std::errc() || ptr != end || !std::isfinite(v))
    return std::nullopt;
  return v;
}
} // namespace

Result<IsoSpec> parseIsoSpec(const std::string &text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t colon; (colon = text.find(':', start)) != std::string::npos; start = colon + 1)
    parts.push_back(text.substr(start, colon - start));
  parts.push_back(text.substr(start));
  const std::string form =
      "--iso takes VALUE[:COLOR[:OPACITY]] with OPACITY in 0..1, not '" + text + "'";
  if (parts.size() > 3)
    return makeError(form);
  IsoSpec s;
  const auto value = wholeFloat(parts[0]);
  if (!value)
    return makeError(form);
  s.value = *value;
  if (parts.size() > 1) {
    if (parts[1].empty())
      return makeError(form);
    s.color = parts[1];
  }
  if (parts.size() > 2) {
    const auto opacity = wholeFloat(parts[2]);
    if (!opacity || !(*opacity >= 0.0f && *opacity <= 1.0f))
      return makeError(form);
    s.opacity = *opacity;
  }
  return s;
}

std::optional<std::array<std::uint8_t, 3>> presetColor(const std::string &name) {
  if (name == "skin")
    return std::array<std::uint8_t, 3>{242, 191, 158};
  if (name == "bone")
    return std::array<std::uint8_t, 3>{242, 235, 214};
  return std::nullopt;
}

} // namespace btv
