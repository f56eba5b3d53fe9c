#pragma once
/// @file IsoSpec.h
/// @brief An isosurface as a command line gives it, "VALUE[:COLOR[:OPACITY]]": one grammar
/// for `btvol render --iso` and `btview --iso`.
///
/// Usage:
/// @code
///   auto s = parseIsoSpec("-500:skin:0.3");
///   if (!s) return fail(s.error().message);
///   // s->value == -500, s->color == "skin", s->opacity == 0.3
/// @endcode

#include "core/Result.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace btv {

/// @brief One parsed --iso argument. The colour is left as written (empty when absent): each
/// program resolves names its own way, with presetColor() for "skin" and "bone".
struct IsoSpec {
  float value = 0.0f;
  std::string color;
  float opacity = 1.0f;
};

/// Parses "VALUE[:COLOR[:OPACITY]]" (OPACITY in 0..1). The error quotes the text.
Result<IsoSpec> parseIsoSpec(const std::string &text);

/// The colours of the skin-over-bone preset, as 8-bit sRGB: "skin" #eb9c7d and "bone" #f2eedf
/// (empty for any other name).
std::optional<std::array<std::uint8_t, 3>> presetColor(const std::string &name);

/// A colour as both programs take it on their command lines, as 8-bit sRGB: "#rrggbb", "#rgb",
/// the preset's "skin" and "bone", or a CSS colour name ("red", "steelblue", ...; case does not
/// matter). Empty for anything else.
std::optional<std::array<std::uint8_t, 3>> parseColor(const std::string &text);

} // namespace btv
