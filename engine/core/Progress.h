#pragma once
/// @file Progress.h
/// @brief Progress reporting and cooperative cancellation for long engine operations.

#include <atomic>
#include <functional>

namespace btv {

/// @brief A cancellation flag that a UI thread sets and a worker polls.
class CancelToken {
public:
  void cancel() { m_cancelled.store(true, std::memory_order_relaxed); }
  [[nodiscard]] bool cancelled() const { return m_cancelled.load(std::memory_order_relaxed); }
  void reset() { m_cancelled.store(false, std::memory_order_relaxed); }

private:
  std::atomic<bool> m_cancelled{false};
};

/// @brief What a long operation is given: an optional progress callback (fraction 0..1) and an
/// optional cancel token. Both may be empty. The callback may be called from any worker thread, but
/// never concurrently with itself.
struct ProgressSink {
  std::function<void(double)> onProgress;
  const CancelToken *cancel = nullptr;

  void report(double fraction) const {
    if (onProgress)
      onProgress(fraction);
  }
  [[nodiscard]] bool cancelled() const { return cancel != nullptr && cancel->cancelled(); }
};

} // namespace btv
