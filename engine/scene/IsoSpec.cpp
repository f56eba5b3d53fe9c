#include "scene/IsoSpec.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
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
    return std::array<std::uint8_t, 3>{235, 156, 125};
  if (name == "bone")
    return std::array<std::uint8_t, 3>{242, 238, 223};
  return std::nullopt;
}

std::optional<std::array<std::uint8_t, 3>> parseColor(const std::string &text) {
  using Rgb = std::array<std::uint8_t, 3>;
  std::string s;
  for (const char c : text)
    s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (auto p = presetColor(s))
    return p;
  if (!s.empty() && s.front() == '#') {
    const std::string hex = s.substr(1);
    if ((hex.size() != 6 && hex.size() != 3) ||
        hex.find_first_not_of("0123456789abcdef") != std::string::npos)
      return std::nullopt;
    const unsigned long v = std::stoul(hex, nullptr, 16);
    if (hex.size() == 3)
      return Rgb{static_cast<std::uint8_t>(((v >> 8) & 15) * 17),
                 static_cast<std::uint8_t>(((v >> 4) & 15) * 17),
                 static_cast<std::uint8_t>((v & 15) * 17)};
    return Rgb{static_cast<std::uint8_t>((v >> 16) & 255),
               static_cast<std::uint8_t>((v >> 8) & 255), static_cast<std::uint8_t>(v & 255)};
  }
  // The CSS named colours most used for surfaces (CSS Color Module Level 4 values).
  static const std::map<std::string, Rgb> named = {
      {"black", {0, 0, 0}},          {"white", {255, 255, 255}},     {"red", {255, 0, 0}},
      {"lime", {0, 255, 0}},         {"green", {0, 128, 0}},         {"blue", {0, 0, 255}},
      {"yellow", {255, 255, 0}},     {"cyan", {0, 255, 255}},        {"aqua", {0, 255, 255}},
      {"magenta", {255, 0, 255}},    {"fuchsia", {255, 0, 255}},     {"orange", {255, 165, 0}},
      {"purple", {128, 0, 128}},     {"pink", {255, 192, 203}},      {"brown", {165, 42, 42}},
      {"gray", {128, 128, 128}},     {"grey", {128, 128, 128}},      {"silver", {192, 192, 192}},
      {"maroon", {128, 0, 0}},       {"navy", {0, 0, 128}},          {"olive", {128, 128, 0}},
      {"teal", {0, 128, 128}},       {"gold", {255, 215, 0}},        {"ivory", {255, 255, 240}},
      {"beige", {245, 245, 220}},    {"wheat", {245, 222, 179}},     {"tan", {210, 180, 140}},
      {"salmon", {250, 128, 114}},   {"coral", {255, 127, 80}},      {"tomato", {255, 99, 71}},
      {"crimson", {220, 20, 60}},    {"orchid", {218, 112, 214}},    {"violet", {238, 130, 238}},
      {"khaki", {240, 230, 140}},    {"skyblue", {135, 206, 235}},   {"steelblue", {70, 130, 180}},
      {"royalblue", {65, 105, 225}}, {"lightgray", {211, 211, 211}}, {"lightgrey", {211, 211, 211}},
      {"darkgray", {169, 169, 169}}, {"darkgrey", {169, 169, 169}},  {"peachpuff", {255, 218, 185}},
      {"bisque", {255, 228, 196}},   {"seashell", {255, 245, 238}},  {"linen", {250, 240, 230}}};
  if (auto it = named.find(s); it != named.end())
    return it->second;
  return std::nullopt;
}

} // namespace btv
