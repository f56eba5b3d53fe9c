#include "Threads.h"

#include <QMetaObject>
#include <QThread>

#include <condition_variable>
#include <memory>

namespace btview::threads {

void Mailbox::post(std::function<void()> f) {
  bool wake = false;
  {
    const std::lock_guard lock(m_mutex);
    m_calls.push_back(std::move(f));
    wake = !std::exchange(m_scheduled, true);
  }
  // One wake-up per batch; it names the slot and carries nothing.
  if (wake)
    QMetaObject::invokeMethod(this, "drain", Qt::QueuedConnection);
}

void Mailbox::call(std::function<void()> f) {
  Q_ASSERT(QThread::currentThread() != thread());
  // The call and its completion flag live on the heap: the other thread reads nothing of this
  // thread's stack.
  struct Completion {
    std::mutex mutex;
    std::condition_variable changed;
    bool done = false;
  };
  auto completion = std::make_shared<Completion>();
  post([completion, f = std::move(f)] {
    f();
    const std::lock_guard lock(completion->mutex);
    completion->done = true;
    completion->changed.notify_one();
  });
  std::unique_lock lock(completion->mutex);
  completion->changed.wait(lock, [&] { return completion->done; });
}

void Mailbox::drain() {
  std::deque<std::function<void()>> calls;
  {
    const std::lock_guard lock(m_mutex);
    calls.swap(m_calls);
    m_scheduled = false;
  }
  for (std::function<void()> &f : calls)
    f();
}

} // namespace btview::threads
