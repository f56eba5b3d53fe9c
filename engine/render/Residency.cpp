#include "render/Residency.h"

#include "core/Convolve.h"

#include <algorithm>
#include <cmath>

namespace btv {

Result<Renderer *> Residency::acquire(const std::shared_ptr<const BTVolume> &volume,
                                      float lowestIso, const UploadOptions &options) {
  if (!volume)
    return makeError("render: no volume");
  auto it = std::find_if(m_resident.begin(), m_resident.end(),
                         [&](const Resident &r) { return r.volume.lock() == volume; });
  if (it != m_resident.end() && it->adopted) {
    // A stream's upload holds the finished volume's bricks already, for its isovalues.
    it->adopted = false;
    it->options = options;
  }
  if (it != m_resident.end()) {
    // Upload again without pruning when an isovalue moved into the near-background band, and
    // with the new options when they changed.
    if (it->options != options || (std::isfinite(lowestIso) && !it->renderer->canDraw(lowestIso))) {
      it->options = options;
      ++m_uploads;
      if (auto s = uploadFor(*it->renderer, *volume, lowestIso, options); !s) {
        m_resident.erase(it);
        return s.error();
      }
    }
    return it->renderer.get();
  }
  auto r = Renderer::create();
  if (!r)
    return r.error();
  ++m_uploads;
  if (auto s = uploadFor(*r.value(), *volume, lowestIso, options); !s)
    return s.error();
  returnFreedMemory(); // the upload's staging copies
  m_resident.push_back(Resident{volume, std::move(r).value(), options});
  return m_resident.back().renderer.get();
}

Result<Renderer *> Residency::acquireStream(const std::shared_ptr<const BTVolume> &volume,
                                            const StreamOptions &options) {
  if (!volume)
    return makeError("render: no volume");
  if (Renderer *r = find(volume.get()))
    return r;
  auto r = Renderer::create();
  if (!r)
    return r.error();
  ++m_uploads;
  if (auto s = r.value()->beginStream(*volume, options); !s)
    return s.error();
  m_resident.push_back(Resident{volume, std::move(r).value(), UploadOptions{}});
  return m_resident.back().renderer.get();
}

Renderer *Residency::find(const BTVolume *volume) const {
  for (const Resident &r : m_resident)
    if (const auto v = r.volume.lock(); v && v.get() == volume)
      return r.renderer.get();
  return nullptr;
}

bool Residency::adopt(const BTVolume *from, const std::shared_ptr<const BTVolume> &to) {
  for (Resident &r : m_resident)
    if (const auto v = r.volume.lock(); v && v.get() == from) {
      r.volume = to;
      r.adopted = true;
      return true;
    }
  return false;
}

std::size_t Residency::retain(const std::function<bool(const BTVolume &)> &keep) {
  return std::erase_if(m_resident, [&](const Resident &r) {
    const std::shared_ptr<const BTVolume> v = r.volume.lock();
    const bool freed = !v || !keep(*v);
    if (freed)
      m_freedCullPasses += r.renderer->cullPasses();
    return freed;
  });
}

void Residency::retainPasses(const std::function<bool(const BTVolume &, int pass)> &keep) {
  for (const Resident &r : m_resident) {
    const std::shared_ptr<const BTVolume> v = r.volume.lock();
    if (!v)
      continue;
    for (int id : r.renderer->passIds())
      if (!keep(*v, id))
        r.renderer->releasePass(id);
  }
}

std::uint64_t Residency::cullPasses() const {
  std::uint64_t n = m_freedCullPasses;
  for (const Resident &r : m_resident)
    n += r.renderer->cullPasses();
  return n;
}

std::uint64_t Residency::gpuBytes() const {
  std::uint64_t bytes = 0;
  for (const Resident &r : m_resident)
    bytes += r.renderer->gpuBytes();
  return bytes;
}

std::uint64_t Residency::gpuBytes(const BTVolume *volume) const {
  for (const Resident &r : m_resident)
    if (const auto v = r.volume.lock(); v && v.get() == volume)
      return r.renderer->gpuBytes();
  return 0;
}

} // namespace btv
