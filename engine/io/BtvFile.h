#pragma once
/// @file BtvFile.h
/// @brief Reading and writing `.btv` BT volume files (format described in docs/format.md).
///
/// Usage:
/// @code
///   if (auto st = writeBtv(volume, "head.btv"); !st) std::cerr << st.error().message;
///   Result<BTVolume> v = readBtv("head.btv");
/// @endcode

#include "core/BTVolume.h"
#include "core/Progress.h"
#include "core/Result.h"

#include <cstdint>
#include <span>
#include <string>

namespace btv {

inline constexpr std::uint32_t kBtvFormatVersion = 2;

Status writeBtv(const BTVolume &volume, const std::string &path);
Result<BTVolume> readBtv(const std::string &path, const ProgressSink &progress = {});
/// Reads a .btv image held in memory (e.g. an embedded resource). `name` is used in messages.
Result<BTVolume> readBtvMemory(std::span<const std::byte> bytes, const std::string &name);

/// Only the header and metadata (no weights), for `btvol info` on large files.
struct BtvHeader {
  std::uint32_t version = 0;
  IVec3 dims = IVec3::Zero();
  IVec3 latticeOffset = IVec3::Zero();
  Placement placement;
  PartitionKind partition = PartitionKind::Freudenthal;
  Continuity continuity = Continuity::C0;
  Precision precision = Precision::Float32;
  std::uint64_t weightCount = 0;
  std::map<std::string, std::string> metadata;
  bool pruned = false;
};
Result<BtvHeader> readBtvHeader(const std::string &path);

} // namespace btv
