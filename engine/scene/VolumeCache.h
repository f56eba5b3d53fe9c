#pragma once
/// @file VolumeCache.h
/// @brief The converted BT volumes, kept per (source, filter, partition, continuity) within a
/// memory budget, least recently used first out.

#include "scene/Pipeline.h"

#include "core/BTVolume.h"

#include <cstdint>
#include <list>
#include <memory>
#include <string>

namespace btv {

/// @brief Identifies one conversion: the source (a path plus series or raw description) and the
/// filter.
struct VolumeKey {
  std::string source;
  FilterSpec filter;
  bool operator==(const VolumeKey &) const = default;
  /// Pipeline::cacheKey of the two.
  [[nodiscard]] std::string id() const { return Pipeline::cacheKey(source, filter); }
};

/// @brief A small LRU cache of converted volumes. Switching a view back to a filter it showed
/// before is then instant. Volumes are shared: a view keeps its volume alive even after the cache
/// has dropped it, so eviction never pulls a volume from under a view.
///
/// Usage:
/// @code
///   btv::VolumeCache cache(2ull << 30);
///   cache.insert({sourceId, spec}, volume);
///   if (auto v = cache.find({sourceId, spec})) show(v);
/// @endcode
class VolumeCache {
public:
  explicit VolumeCache(std::uint64_t budgetBytes = 2ull << 30) : m_budget(budgetBytes) {}

  /// The volume for `key`, made most recent, or null.
  std::shared_ptr<const BTVolume> find(const VolumeKey &key);
  /// Adds or replaces, then evicts the least recently used entries beyond the budget. The entry
  /// just inserted always stays, even when it alone exceeds the budget.
  void insert(const VolumeKey &key, std::shared_ptr<const BTVolume> volume);
  void clear() { m_entries.clear(); }
  /// Drops the volumes of every source but `source` (a new scan was opened: the others' volumes
  /// would only be used again by reopening them, which reads them anew).
  void retainSource(const std::string &source);

  /// The bytes the cached volumes hold (an on-demand volume's converted bricks only).
  [[nodiscard]] std::uint64_t bytes() const;
  [[nodiscard]] std::size_t size() const { return m_entries.size(); }
  [[nodiscard]] std::uint64_t budget() const { return m_budget; }
  void setBudget(std::uint64_t bytes);

private:
  void evict();
  struct Entry {
    VolumeKey key;
    std::shared_ptr<const BTVolume> volume;
  };
  std::list<Entry> m_entries; ///< most recent first
  std::uint64_t m_budget;
};

} // namespace btv
