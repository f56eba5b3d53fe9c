#pragma once
/// @file VolumeCache.h
/// @brief The workstation's names for the engine's volume cache (scene/VolumeCache.h).

#include "scene/VolumeCache.h"

namespace btview {

using VolumeKey = btv::VolumeKey;
using VolumeCache = btv::VolumeCache;

} // namespace btview
