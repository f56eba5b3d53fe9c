#include "RenderWorker.h"

#include "RenderEngine.h"

#include "MarchingCubes.h"
#include "SceneRender.h"
#include "Threads.h"

#include "core/Convolve.h"
#include "render/Caps.h"
#include "render/MeshRenderer.h"
#include "render/Residency.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QOffscreenSurface>
#include <QOpenGLContext>

#include <algorithm>
#include <array>
#include <chrono>
#include <future>
#include <set>

namespace btview {

RenderWorker::RenderWorker(QObject *parent)
    : QObject(parent), m_engine(std::make_unique<Engine>()),
      m_surface(std::make_unique<QOffscreenSurface>()) {
  static const int registered = qRegisterMetaType<btview::FrameResult>();
  (void)registered;
  // The surface is made here, on the GUI thread, as Qt requires; the context is made current
  // with it on the render thread.
  if (QOpenGLContext *share = QOpenGLContext::globalShareContext())
    m_surface->setFormat(share->format());
  m_surface->create();
  m_thread.setObjectName(QStringLiteral("btview render"));
  m_context = new threads::Mailbox;
  m_context->moveToThread(&m_thread);
  connect(&m_thread, &QThread::finished, m_context, &QObject::deleteLater);
  m_thread.start();
  m_context->post([this, surface = m_surface.get()] {
    const QString error = m_engine->start(surface);
    if (error.isEmpty())
      m_weightCapacity = btv::weightCapacityBytes();
    {
      const std::lock_guard lock(m_mutex);
      m_glDescription = m_engine->description();
    }
    if (m_backend.load() == Backend::Auto)
      m_engine->cpuBackend.store(btv::isSoftwareRenderer(m_engine->description().toStdString()));
    m_contextMade.store(true);
    if (!error.isEmpty())
      m_inbox.post([this, error] { emit failed(error); });
  });
}

RenderWorker::~RenderWorker() {
  // GL objects must go on the thread whose context they belong to.
  m_context->call([this] { m_engine->stop(); });
  m_thread.quit();
  m_thread.wait();
}

int RenderWorker::addClient() {
  const int client = m_nextClient++;
  m_clients.insert(client);
  return client;
}

void RenderWorker::removeClient(int client) {
  m_clients.remove(client); // frames still on their way to it are discarded (deliver)
  release(client);
}

void RenderWorker::noteGpuState() {
  m_clientBytes = m_engine->clientBytes();
  m_totalBytes = m_engine->gpuBytes();
  m_uploads = m_engine->uploads();
  m_cullPasses = m_engine->cullPasses();
}

void RenderWorker::submit(FrameRequest request) {
  const std::lock_guard lock(m_mutex);
  const int client = request.client;
  if (m_pending.find(client) == m_pending.end())
    m_turns.push_back(client);
  m_pending.insert_or_assign(client, std::move(request));
  schedule();
}

void RenderWorker::schedule() {
  if (m_scheduled || m_turns.empty())
    return;
  m_scheduled = true;
  m_context->post([this] { renderNext(); });
}

void RenderWorker::renderNext() {
  std::optional<FrameRequest> request;
  std::vector<StreamEvent> events; // asked for before the frame taken: handled first
  {
    const std::lock_guard lock(m_mutex);
    m_scheduled = false;
    events.swap(m_streamEvents);
    if (!m_turns.empty()) {
      const int client = m_turns.front();
      m_turns.erase(m_turns.begin());
      auto it = m_pending.find(client);
      request = std::move(it->second);
      m_pending.erase(it);
      ++m_inFlight[client]; // until its last result has reached the GUI thread
    }
  }
  handleStreamEvents(std::move(events));
  if (!request)
    return;
  if (m_engine->streamed(*request)) {
    // Bricks still arrive: those on the GPU are drawn exactly over the preview, continuing the
    // view's last frame; each arrival renders again (streamAdvanced). A slow first frame of
    // them shows itself about every second, like any exact frame; it stops when the view asks
    // for another camera, size or surface, not when it asks again for the same (for the bricks
    // arrived since, or the finished volume: the next frame continues this one).
    m_engine->prepareStreamUnderlay(*request);
    const double arrived = m_engine->streamedFraction(*request);
    Refinement refine;
    refine.everyMs = m_refineEveryMs.load();
    refine.firstChunk = m_refineFirstChunk.load();
    refine.onPartial = [&](GpuFrame partial) {
      if (newerQueuedElsewhere(*request)) {
        m_engine->discard(partial);
        return false;
      }
      deliverPartial(*request, partial, std::min(partial.refined, arrived), 0.0);
      return true;
    };
    FrameResult result = m_engine->render(*request, false, &refine);
    if (result.ok && result.refined < 1.0) {
      stoppedUnseen(request->client);
      return;
    }
    result.refined = std::min(result.refined, arrived);
    if (result.refined >= 1.0)
      result.refined = 0.999; // complete only once the conversion is done
    result.exactFollows = result.ok;
    {
      const std::lock_guard lock(m_mutex);
      noteGpuState();
      schedule();
    }
    deliver(std::move(result), true);
    return;
  }
  // An on-demand volume draws only the isovalues it was converted for. While the window
  // converts the bricks of another one, the preview stands in, marked as such.
  bool awaitingBricks = false;
  if (!request->proxy && !request->view.settings.marchingCubes && request->volume &&
      request->volume->coverage && request->scan)
    for (const btv::IsoSurface &s : request->view.settings.renderSurfaces())
      awaitingBricks = awaitingBricks || !request->volume->coverage->covers(s.value);
  if (awaitingBricks) {
    request->proxy = true;
    request->previewFirst = false;
  }
  const bool exact = !request->proxy && !request->view.settings.marchingCubes;
  if (exact && request->scan &&
      (request->previewFirst || m_engine->slow(*request, m_refineEveryMs.load()))) {
    // The preview now (a flying-edges mesh draws in a fraction of the exact frame's time), then
    // the exact frame refining over it, unless the view has asked for something newer
    // meanwhile.
    FrameRequest preview = *request;
    preview.proxy = true;
    FrameResult first = m_engine->render(preview, false);
    first.exactFollows = first.ok;
    const bool superseded = newerQueued(request->client);
    if (!superseded && first.ok)
      m_engine->keepUnderlay(first.frame);
    deliver(std::move(first), superseded);
    if (superseded) {
      const std::lock_guard lock(m_mutex);
      schedule();
      return;
    }
  }
  // A slow exact frame shows itself about every second while it is drawn, and stops for a
  // newer request of its view.
  Refinement refine;
  refine.underlay = m_engine->underlay();
  refine.everyMs = m_refineEveryMs.load();
  refine.firstChunk = m_refineFirstChunk.load();
  QElapsedTimer clock;
  clock.start();
  refine.onPartial = [&](GpuFrame partial) {
    if (newerQueued(request->client)) {
      m_engine->discard(partial);
      return false;
    }
    deliverPartial(*request, partial, partial.refined,
                   static_cast<double>(clock.nsecsElapsed()) / 1e6);
    return true;
  };
  const bool refining = exact && !m_engine->quick(*request, refine.everyMs);
  FrameResult result = m_engine->render(*request, false, refining ? &refine : nullptr);
  m_engine->dropUnderlay();
  if (result.ok && result.refined < 1.0) {
    stoppedUnseen(request->client);
    return;
  }
  result.exactFollows = awaitingBricks && result.ok;
  result.awaitingBricks = awaitingBricks;
  {
    const std::lock_guard lock(m_mutex);
    noteGpuState();
    schedule(); // the next view's turn, after whatever else was posted meanwhile
  }
  deliver(std::move(result), true);
}

void RenderWorker::setBackend(Backend backend) {
  m_backend.store(backend);
  m_engine->cpuBackend.store(backend == Backend::Cpu ||
                             (backend == Backend::Auto && softwareRendering()));
}

QString RenderWorker::backendName(Backend backend) {
  switch (backend) {
  case Backend::Gl:
    return QStringLiteral("gl");
  case Backend::Cpu:
    return QStringLiteral("cpu");
  case Backend::Auto:
    break;
  }
  return QStringLiteral("auto");
}

std::optional<RenderWorker::Backend> RenderWorker::parseBackend(const QString &name) {
  for (Backend b : {Backend::Gl, Backend::Cpu, Backend::Auto})
    if (name == backendName(b))
      return b;
  return std::nullopt;
}

void RenderWorker::waitForContext() {
  if (!m_contextMade.load())
    m_context->call([] {}); // runs after the start, posted first
}

bool RenderWorker::cpuBackend() const {
  return m_engine->cpuBackend.load();
}

void RenderWorker::setMinimumExactMs(double milliseconds) {
  m_engine->minExactMs.store(std::max(0.0, milliseconds));
}

void RenderWorker::deliverPartial(const FrameRequest &q, const GpuFrame &partial, double refined,
                                  double milliseconds) {
  FrameResult shown = resultFor(q);
  shown.ok = true;
  shown.frame = partial;
  shown.refined = refined;
  shown.exactFollows = true;
  shown.milliseconds = milliseconds;
  deliver(std::move(shown), false);
}

void RenderWorker::stoppedUnseen(int client) {
  // Stopped for a newer frame of the view: nothing more of this one is shown.
  const std::lock_guard lock(m_mutex);
  lastResultIn(client);
  schedule();
}

bool RenderWorker::newerQueued(int client) {
  const std::lock_guard lock(m_mutex);
  noteGpuState();
  return m_pending.find(client) != m_pending.end();
}

bool RenderWorker::newerQueuedElsewhere(const FrameRequest &q) {
  const std::lock_guard lock(m_mutex);
  noteGpuState();
  const auto it = m_pending.find(q.client);
  if (it == m_pending.end())
    return false;
  const FrameRequest &next = it->second;
  // The volume alone may differ: the finished volume continues its placeholder's content
  // (the same identity) and its first frame continues this one.
  const auto frame = [](const FrameRequest &r) {
    return SceneRender::frame(r.view.camera, r.view.settings, r.width, r.height, r.background);
  };
  return !(next.identity == q.identity) || !(frame(next) == frame(q)) || next.proxy != q.proxy ||
         !(next.upload == q.upload);
}

void RenderWorker::lastResultIn(int client) {
  if (auto it = m_inFlight.find(client); it != m_inFlight.end() && --it->second <= 0)
    m_inFlight.erase(it);
}

void RenderWorker::deliver(FrameResult result, bool last) {
  m_inbox.post([this, last, result = std::move(result)] {
    if (last) {
      // The view is busy until its frame is here, not merely rendered.
      const std::lock_guard lock(m_mutex);
      lastResultIn(result.client);
    }
    if (!m_clients.contains(result.client)) {
      discard(result.frame); // its view is gone
      return;
    }
    emit frameReady(result);
  });
}

btv::Result<QImage> RenderWorker::renderAndWait(FrameRequest request,
                                                const std::function<bool(double)> &poll) {
  auto progress = std::make_shared<std::atomic<double>>(0.0);
  auto cancel = std::make_shared<btv::CancelToken>();
  request.progress = progress;
  request.cancel = cancel;
  auto promise = std::make_shared<std::promise<FrameResult>>();
  std::future<FrameResult> future = promise->get_future();
  m_context->post([this, promise, request = std::move(request)] {
    FrameResult result = m_engine->render(request, true);
    {
      const std::lock_guard lock(m_mutex);
      noteGpuState();
    }
    promise->set_value(std::move(result));
  });
  while (future.wait_for(std::chrono::milliseconds(10)) != std::future_status::ready) {
    if (!poll)
      QCoreApplication::processEvents(QEventLoop::ExcludeUserInputEvents, 10);
    else if (!cancel->cancelled() && !poll(progress->load()))
      cancel->cancel();
  }
  FrameResult result = future.get();
  if (!result.ok)
    return btv::makeError(result.error.toStdString());
  return std::move(result.image);
}

void RenderWorker::release(int client) {
  {
    // A frame it queued before it was hidden would show its volume again.
    const std::lock_guard lock(m_mutex);
    m_pending.erase(client);
    std::erase(m_turns, client);
  }
  m_context->post([this, client] {
    m_engine->release(client);
    const std::lock_guard lock(m_mutex);
    noteGpuState();
  });
}

void RenderWorker::attachStream(std::shared_ptr<const btv::BTVolume> placeholder,
                                std::shared_ptr<btv::BrickStream> stream) {
  if (!placeholder || !stream)
    return;
  m_streamPlaceholders[stream.get()] = placeholder;
  queueStreamEvent(StreamEvent{std::move(stream), std::move(placeholder), {}, false});
}

void RenderWorker::endStream(const std::shared_ptr<btv::BrickStream> &stream,
                             std::shared_ptr<const btv::BTVolume> finished) {
  if (!stream)
    return;
  // The views may let the placeholder go before the render thread hands its upload over.
  std::shared_ptr<const btv::BTVolume> placeholder;
  if (auto it = m_streamPlaceholders.find(stream.get()); it != m_streamPlaceholders.end()) {
    placeholder = std::move(it->second);
    m_streamPlaceholders.erase(it);
  }
  queueStreamEvent(StreamEvent{stream, std::move(placeholder), std::move(finished), true});
}

void RenderWorker::queueStreamEvent(StreamEvent event) {
  // Queued with the frames, not behind them: a frame asked for after this call is drawn after
  // it (a stream attached, a finished volume holding the upload), whichever turn of the render
  // thread takes it, and an end never overtakes its stream's start.
  {
    const std::lock_guard lock(m_mutex);
    m_streamEvents.push_back(std::move(event));
  }
  m_context->post([this] {
    std::vector<StreamEvent> due;
    {
      const std::lock_guard lock(m_mutex);
      due.swap(m_streamEvents);
    }
    handleStreamEvents(std::move(due));
  });
}

void RenderWorker::handleStreamEvents(std::vector<StreamEvent> due) {
  if (due.empty())
    return;
  for (const StreamEvent &e : due) {
    if (e.end) {
      m_engine->endStream(e.stream, e.finished);
      continue;
    }
    m_engine->attachStream(e.placeholder, e.stream);
    // Each batch a slab queues brings the render thread here; what was queued before now.
    e.stream->setNotify([this] { m_context->post([this] { drainStreams(); }); });
    drainStreams();
  }
  due.clear(); // the placeholders go on the render thread, after the handover
  const std::lock_guard lock(m_mutex);
  noteGpuState();
}

void RenderWorker::drainStreams() {
  const std::vector<const btv::BTVolume *> advanced = m_engine->drainStreams();
  {
    const std::lock_guard lock(m_mutex);
    noteGpuState();
  }
  for (const btv::BTVolume *v : advanced)
    m_inbox.post([this, v] { emit streamAdvanced(v); });
}

void RenderWorker::pick(std::shared_ptr<const btv::BTVolume> volume, const btv::ViewState &view,
                        int width, int height, QPoint pixel,
                        std::function<void(const PickResult &)> done) {
  m_context->post([this, volume = std::move(volume), view, width, height, pixel,
                   done = std::move(done)]() mutable {
    PickResult r = m_engine->pick(volume, view, width, height, pixel);
    volume.reset(); // not kept on this thread past its answer
    m_inbox.post([r = std::move(r), done = std::move(done)] { done(r); });
  });
}

void RenderWorker::discard(const GpuFrame &frame) {
  if (frame.texture == 0 && frame.fence == nullptr)
    return;
  m_context->post([this, frame] { m_engine->discard(frame); });
}

QString RenderWorker::glDescription() const {
  const std::lock_guard lock(m_mutex);
  return m_glDescription;
}

bool RenderWorker::softwareRendering() const {
  return btv::isSoftwareRenderer(glDescription().toStdString());
}

bool RenderWorker::busy(int client) const {
  const std::lock_guard lock(m_mutex);
  return m_inFlight.find(client) != m_inFlight.end() || m_pending.find(client) != m_pending.end();
}

std::uint64_t RenderWorker::gpuBytes() const {
  const std::lock_guard lock(m_mutex);
  return m_totalBytes;
}

std::uint64_t RenderWorker::gpuBytes(int client) const {
  const std::lock_guard lock(m_mutex);
  const auto it = m_clientBytes.find(client);
  return it == m_clientBytes.end() ? 0 : it->second;
}

} // namespace btview
