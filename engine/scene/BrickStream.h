#pragma once
/// @file BrickStream.h
/// @brief The converted bricks of an on-demand conversion on their way to the renderer while
/// the rest convert: after each slab (Pipeline::Options::onSlab) the bricks it finished are
/// packed (packBricks) and queued for the render thread, which appends them to a streamed upload
/// (Renderer::beginStream, Renderer::append) and draws what has arrived.
///
/// The queue holds at most `pendingLimitBytes` of packed bricks: while the render thread is
/// behind, finished bricks wait in the volume, and are packed with a later slab, or from the
/// finished volume (unsent()) once the conversion is done.
///
/// Usage:
/// @code
///   auto stream = std::make_shared<BrickStream>(plan, isovalues, 256 << 20);
///   options.onSlab = [stream](const BTVolume &v, int z0, int z1) { stream->onSlab(v, z0, z1); };
///   stream->setNotify([&] { post(renderThread, drain); });  // on the converting thread
///   // render thread: for (auto &b : stream->take()) renderer.append(*b);
///   // once converted: renderer.append(packBricks(volume, B, stream->unsent(), isovalues));
/// @endcode

#include "core/BTVolume.h"
#include "core/Bricks.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

namespace btv {

class BrickStream {
public:
  /// `planned`: the voxel bricks of `brickSize`³ the conversion converts (nonzero, X fastest),
  /// `isovalues`: what they are converted for.
  BrickStream(int brickSize, std::shared_ptr<const std::vector<std::uint8_t>> planned,
              std::vector<float> isovalues, std::uint64_t pendingLimitBytes);

  /// ConvolveOptions::onSlab: packs the planned bricks that lie wholly in the storage slices
  /// [zFrom, zTo) and were not sent, while the queue has room, and calls the notification.
  void onSlab(const BTVolume &partial, int zFrom, int zTo);
  /// Called (on the converting thread, with the stream's lock held: post, do not take()) after
  /// bricks were queued. No call follows setNotify({}).
  void setNotify(std::function<void()> notify);
  /// The batches queued so far, oldest first; the queue is empty after.
  std::vector<std::shared_ptr<const BrickBatch>> take();
  /// The planned bricks never queued: pack them from the finished volume.
  [[nodiscard]] std::vector<std::uint32_t> unsent() const;

  [[nodiscard]] int brickSize() const { return m_brickSize; }
  [[nodiscard]] const std::shared_ptr<const std::vector<std::uint8_t>> &planned() const {
    return m_planned;
  }
  [[nodiscard]] const std::vector<float> &isovalues() const { return m_isovalues; }
  /// Bricks planned (nonzero in planned()).
  [[nodiscard]] std::size_t plannedCount() const { return m_plannedCount; }
  /// Bricks queued so far (taken or not).
  [[nodiscard]] std::size_t sentBricks() const;
  /// Slabs after which bricks were queued.
  [[nodiscard]] std::size_t batches() const;
  /// Per batch queued, oldest first: the storage slices [zFrom, zTo) converted by then (onSlab).
  [[nodiscard]] std::vector<std::pair<int, int>> batchSlices() const;

private:
  const int m_brickSize;
  const std::shared_ptr<const std::vector<std::uint8_t>> m_planned;
  const std::vector<float> m_isovalues;
  const std::uint64_t m_limit;
  const std::size_t m_plannedCount;
  mutable std::mutex m_mutex;
  std::vector<std::uint8_t> m_sent; ///< per voxel brick
  std::vector<std::shared_ptr<const BrickBatch>> m_queue;
  std::uint64_t m_queuedBytes = 0;
  std::size_t m_sentBricks = 0;
  std::vector<std::pair<int, int>> m_slices; ///< per batch queued
  std::function<void()> m_notify;
};

} // namespace btv
