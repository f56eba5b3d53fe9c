#pragma once
/// @file Png.h
/// @brief PNG output of btvol's images, with text chunks (the workstation's keys).

#include "core/Result.h"

#include <cstdint>
#include <map>
#include <string>

namespace btvol {

/// Writes `width` x `height` RGBA8 pixels (rows from the top) to `path` (through `path`.part,
/// renamed when complete), with `text` as PNG text chunks. `what` begins the error messages.
btv::Status writePng(const std::string &path, int width, int height, const std::uint8_t *rgba,
                     const std::map<std::string, std::string> &text, const std::string &what);

} // namespace btvol
