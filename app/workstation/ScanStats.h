#pragma once
/// @file ScanStats.h
/// @brief The workstation's name for the engine's scan statistics (scene/ScanStats.h).

#include "scene/ScanStats.h"

namespace btview {

using ScanStats = btv::ScanStats;

} // namespace btview
