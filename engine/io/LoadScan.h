#pragma once
/// @file LoadScan.h
/// @brief Opens a scan from any supported input: NRRD (.nrrd/.nhdr) or raw with a description.

#include "core/Progress.h"
#include "core/Result.h"
#include "core/ScalarVolume.h"
#include "io/RawReader.h"

#include <optional>
#include <string>

namespace btv {

/// Loads `path`. A raw description, when given, forces raw reading; otherwise the format is taken
/// from the file extension.
Result<ScalarVolume> loadScan(const std::string &path, const std::optional<RawDescription> &raw,
                              const ProgressSink &progress = {});

} // namespace btv
