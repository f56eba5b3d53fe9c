#pragma once
/// @file Threads.h
/// @brief The two ways work crosses threads in the workstation, with their hand-overs made
/// visible to ThreadSanitizer.
///
/// - `Mailbox`: calls queued to the thread a mailbox lives in (the render thread, or back to the
///   GUI thread with a frame or a progress value).
/// - `runInPool`: background work on Qt's thread pool (conversion, DICOM search, mesh export),
///   whose result the GUI thread takes from a QFutureWatcher (QThreadPool and QPromise).
///
/// Qt hands work over through its own locks (futexes in libQt6Core), which ThreadSanitizer
/// cannot see unless Qt itself is instrumented. A mailbox hands calls over under a std::mutex,
/// which it sees. For the pool, a BTV_TSAN build tells it the order Qt guarantees (the task
/// starts after it was queued; its result is read after it finished), and nothing more; in
/// other builds those annotations are empty.
///
/// Usage:
/// @code
///   m_renderThread->post([this] { renderPending(); });      // a Mailbox on the render thread
///   m_watcher.setFuture(threads::runInPool(&m_watcher, [request] { return work(request); }));
///   // in the watcher's finished() slot:
///   const Result r = threads::takeResult(m_watcher);
/// @endcode

#include <QFuture>
#include <QFutureWatcher>
#include <QObject>
#include <QPromise>
#include <QThreadPool>

#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <type_traits>
#include <utility>

#if defined(BTV_TSAN)
#include <sanitizer/tsan_interface.h>
#endif

namespace btview::threads {

/// Everything this thread did so far happens before a later acquire(sync) on another thread.
inline void release(const void *sync) {
#if defined(BTV_TSAN)
  __tsan_release(const_cast<void *>(sync));
#else
  (void)sync;
#endif
}

/// Everything done before the latest release(sync) happens before what this thread does next.
inline void acquire(const void *sync) {
#if defined(BTV_TSAN)
  __tsan_acquire(const_cast<void *>(sync));
#else
  (void)sync;
#endif
}

/// @brief Calls queued to the thread this object lives in, run there in order.
///
/// The queue is guarded by a std::mutex and the wake-up is a queued call of drain() that carries
/// no data, so the hand-over is one that ThreadSanitizer sees as well as Qt's. Calls still queued
/// when the mailbox is destroyed are dropped, as Qt drops events of a deleted receiver; an owner
/// makes its mailbox a member, so calls never outlive it.
class Mailbox : public QObject {
  Q_OBJECT

public:
  explicit Mailbox(QObject *parent = nullptr) : QObject(parent) {}
  /// Queues `f` to run on this object's thread. Any thread.
  void post(std::function<void()> f);
  /// Queues `f` and waits until it has run. Not from this object's own thread.
  void call(std::function<void()> f);

private:
  Q_INVOKABLE void drain();

  std::mutex m_mutex;
  std::deque<std::function<void()>> m_calls;
  bool m_scheduled = false;
};

/// Runs `f` on Qt's global thread pool and returns the future of its result, for a
/// QFutureWatcher. `sync` (that watcher) orders `f` before takeResult(watcher) in the watcher's
/// finished() slot. (QThreadPool and QPromise rather than QtConcurrent::run: the latter moves
/// the stored call on the pool thread before any code of ours runs there.)
template <class F> auto runInPool(const void *sync, F &&f) {
  using R = std::invoke_result_t<std::decay_t<F> &>;
  auto promise = std::make_shared<QPromise<R>>();
  QFuture<R> future = promise->future();
  promise->start();
  QThreadPool *pool = QThreadPool::globalInstance();
  std::function<void()> task = [promise, sync, f = std::forward<F>(f)]() mutable {
    acquire(QThreadPool::globalInstance()); // before anything of the task is read
    promise->addResult(f());
    release(sync);
    promise->finish();
  };
  release(pool); // after the task is built: the pool thread reads it
  pool->start(std::move(task));
  return future;
}

/// The result of a runInPool task whose future `watcher` holds, from its finished() slot: what
/// the task did happens before what the caller does with it.
template <class T> T takeResult(const QFutureWatcher<T> &watcher) {
  acquire(&watcher);
  return watcher.result();
}

} // namespace btview::threads
