#include "scene/VolumeCache.h"

namespace btv {

std::shared_ptr<const BTVolume> VolumeCache::find(const VolumeKey &key) {
  for (auto it = m_entries.begin(); it != m_entries.end(); ++it)
    if (it->key == key) {
      m_entries.splice(m_entries.begin(), m_entries, it);
      return m_entries.front().volume;
    }
  return nullptr;
}

void VolumeCache::insert(const VolumeKey &key, std::shared_ptr<const BTVolume> volume) {
  m_entries.remove_if([&](const Entry &e) { return e.key == key; });
  m_entries.push_front(Entry{key, std::move(volume)});
  evict();
}

std::uint64_t VolumeCache::bytes() const {
  std::uint64_t total = 0;
  for (const Entry &e : m_entries)
    total += e.volume ? e.volume->residentWeightBytes() : 0;
  return total;
}

void VolumeCache::retainSource(const std::string &source) {
  m_entries.remove_if([&](const Entry &e) { return e.key.source != source; });
}

void VolumeCache::setBudget(std::uint64_t bytes) {
  m_budget = bytes;
  evict();
}

void VolumeCache::evict() {
  while (m_entries.size() > 1 && bytes() > m_budget)
    m_entries.pop_back();
}

} // namespace btv
