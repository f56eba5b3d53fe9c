#include "scene/BrickStream.h"

#include <algorithm>
#include <utility>

namespace btv {

BrickStream::BrickStream(int brickSize, std::shared_ptr<const std::vector<std::uint8_t>> planned,
                         std::vector<float> isovalues, std::uint64_t pendingLimitBytes)
    : m_brickSize(brickSize), m_planned(std::move(planned)), m_isovalues(std::move(isovalues)),
      m_limit(pendingLimitBytes),
      m_plannedCount(
          m_planned ? static_cast<std::size_t>(std::count_if(m_planned->begin(), m_planned->end(),
                                                             [](std::uint8_t b) { return b != 0; }))
                    : 0),
      m_sent(m_planned ? m_planned->size() : 0, 0) {}

void BrickStream::setNotify(std::function<void()> notify) {
  const std::lock_guard lock(m_mutex);
  m_notify = std::move(notify);
}

void BrickStream::onSlab(const BTVolume &partial, int zFrom, int zTo) {
  std::vector<std::uint32_t> bricks;
  {
    const std::lock_guard lock(m_mutex);
    if (!m_planned || m_queuedBytes >= m_limit)
      return; // the render thread is behind: these bricks go with a later slab
    bricks = bricksInSlices(partial.dims(), m_brickSize, m_planned.get(), zFrom, zTo);
    std::erase_if(bricks, [&](std::uint32_t b) { return m_sent[b] != 0; });
  }
  if (bricks.empty())
    return;
  // Packed without the lock: the render thread takes what is queued meanwhile.
  auto batch =
      std::make_shared<const BrickBatch>(packBricks(partial, m_brickSize, bricks, m_isovalues));
  const std::lock_guard lock(m_mutex);
  for (std::uint32_t b : bricks)
    m_sent[b] = 1;
  m_sentBricks += bricks.size();
  m_slices.emplace_back(zFrom, zTo);
  m_queuedBytes += batch->bytes();
  m_queue.push_back(std::move(batch));
  // Under the lock, so that no call follows setNotify({}) (the receiver going away).
  if (m_notify)
    m_notify();
}

std::vector<std::shared_ptr<const BrickBatch>> BrickStream::take() {
  const std::lock_guard lock(m_mutex);
  m_queuedBytes = 0;
  return std::exchange(m_queue, {});
}

std::vector<std::uint32_t> BrickStream::unsent() const {
  const std::lock_guard lock(m_mutex);
  std::vector<std::uint32_t> out;
  if (!m_planned)
    return out;
  for (std::size_t i = 0; i < m_sent.size(); ++i)
    if ((*m_planned)[i] != 0 && m_sent[i] == 0)
      out.push_back(static_cast<std::uint32_t>(i));
  return out;
}

std::size_t BrickStream::sentBricks() const {
  const std::lock_guard lock(m_mutex);
  return m_sentBricks;
}

std::size_t BrickStream::batches() const {
  const std::lock_guard lock(m_mutex);
  return m_slices.size();
}

std::vector<std::pair<int, int>> BrickStream::batchSlices() const {
  const std::lock_guard lock(m_mutex);
  return m_slices;
}

} // namespace btv
